"""Where the shipped data lives, in a source checkout or in an installed wheel."""

from __future__ import annotations

import os
from functools import cache
from pathlib import Path

_PKG = Path(__file__).resolve().parent


def _data_dir(name: str) -> Path:
    """`robots/`, `templates/`, `sources/`, `pretrained/`: top level in a checkout,
    `urma_cli/_data/` in a wheel."""
    checkout = _PKG.parent / name
    if checkout.is_dir() and (_PKG.parent / "pyproject.toml").is_file():
        return checkout
    return _PKG / "_data" / name


def registry_dir() -> Path:
    """The shipped registry folder `robots/` (the default `--out` of `urma add-robot`)."""
    return _data_dir("robots")


def templates_dir() -> Path:
    return _data_dir("templates")


def sources_dir() -> Path:
    """Model sources written by this project for robots no package ships (e.g. silver_badger)."""
    return _data_dir("sources")


def pretrained_dir() -> Path:
    """The shipped pretrained runs, one run folder per name: `pretrained/<name>/` (a checkout)
    or `urma_cli/_data/pretrained/<name>/` (a wheel); ``--from pretrained[:NAME]`` reads them.

    The environment variable `URMA_PRETRAINED_DIR` replaces this folder (the tests use it for a
    temporary one; a user can point it at downloaded runs). The folders are read-only data:
    no command writes into them.
    """
    override = os.environ.get("URMA_PRETRAINED_DIR", "").strip()
    if override:
        return Path(override).expanduser().resolve()
    return _data_dir("pretrained")


def robot_search_path() -> list[Path]:
    """`robots/` first, then each folder of the colon-separated `URMA_ROBOT_PATH`."""
    dirs = [registry_dir()]
    for part in os.environ.get("URMA_ROBOT_PATH", "").split(os.pathsep):
        if part.strip():
            dirs.append(Path(part).expanduser().resolve())
    return dirs


@cache
def package_share_dir(package: str) -> Path | None:
    """Root folder of a ROS-style package shipped by an installed Python distribution.

    ``example-robot-data`` (a cmeel wheel) installs its robots under
    ``site-packages/cmeel.prefix/share/example-robot-data/robots/<pkg>``; URDFs name them as
    ``package://<pkg>/...``. Returns the folder holding ``<pkg>`` or None.
    """
    from importlib import metadata

    try:
        dist = metadata.distribution("example-robot-data")
    except metadata.PackageNotFoundError:
        return None
    robots = Path(str(dist.locate_file("cmeel.prefix/share/example-robot-data/robots")))
    if package in ("example-robot-data", "example_robot_data"):
        # ``package://example-robot-data/robots/<pkg>/...``: the package folder is
        # ``share/example-robot-data``, so the root that holds it is ``share``.
        return robots.parent.parent if robots.is_dir() else None
    return robots if (robots / package).is_dir() else None


def resolve_uri(uri: str, base: Path | None = None) -> Path:
    """Resolve ``package://pkg/rel``, ``pkg://example-robot-data/rel`` or a relative path."""
    if uri.startswith("package://"):
        rest = uri[len("package://"):]
        pkg, _, rel = rest.partition("/")
        root = package_share_dir(pkg)
        if root is not None:
            return root / pkg / rel
        if base is not None:
            # look upwards from the file for a folder named like the package
            for parent in [base, *base.parents]:
                if parent.name == pkg:
                    return parent / rel
                if (parent / pkg).is_dir():
                    return parent / pkg / rel
        return Path(rest)
    if uri.startswith("file://"):
        return Path(uri[len("file://"):])
    p = Path(uri)
    if not p.is_absolute() and base is not None:
        p = base / p
    return p
