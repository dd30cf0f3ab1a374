"""The robot folder, written atomically.

The files are written into a hidden temporary folder beside the destination (:func:`staged`)
and renamed into place at the end (:func:`publish`); a failure (an error, Ctrl-C) removes the
temporary folder and any ``--out`` folders the run created, so it leaves nothing behind.
:class:`RobotFiles` writes the six files of the folder with the gains scaled by a factor (the
verdict tries higher gains on the staged folder itself: what ``urma check`` will read).
"""

from __future__ import annotations

import contextlib
import os
import shutil
import tempfile
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path

from ..errors import UrmaError
from ..yamlio import dump_yaml
from .mjcf_out import write_mjcf
from .scaffold import GRAVITY_KP_MAX, KD_BOUNDS, ScaffoldResult
from .structure import Structure


def check_out_dir(out_dir: Path) -> None:
    """``--out`` must be a folder or a path that can become one (refused before any work)."""
    p = out_dir
    while not p.exists() and p != p.parent:
        if p.is_symlink():
            raise UrmaError("--out is a dangling symlink or a symlink loop", path=p)
        p = p.parent
    if not p.is_dir():
        raise UrmaError("--out " + ("is a file, not a folder" if p == out_dir else f"cannot be made: {p} is a file"),
                        path=out_dir)
    if not os.access(p, os.W_OK | os.X_OK):
        raise UrmaError(f"--out: no permission to write into {p}", path=out_dir)


def _make_dirs(out_dir: Path) -> list[Path]:
    """Create ``out_dir`` and its missing parents; returns those created (innermost first)."""
    missing = []
    p = out_dir
    while not p.exists():
        missing.append(p)
        p = p.parent
    try:
        out_dir.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise UrmaError(f"cannot create the folder ({exc.strerror})", path=out_dir) from None
    return missing


def _remove_dirs(created: list[Path]) -> None:
    """Remove the folders :func:`_make_dirs` created, if still empty (a failed run leaves nothing)."""
    for p in created:
        with contextlib.suppress(OSError):
            p.rmdir()


@contextlib.contextmanager
def staged(out_dir: Path, name: str) -> Iterator[Path]:
    """A new hidden temporary folder in ``out_dir`` (created with its parents as needed),
    removed with the folders created for it when the block raises anything."""
    created = _make_dirs(out_dir)
    try:
        tmp = Path(tempfile.mkdtemp(prefix=f".{name}.", dir=out_dir))
    except OSError as exc:
        _remove_dirs(created)
        raise UrmaError(f"cannot write into the folder ({exc.strerror})", path=out_dir) from None
    try:
        yield tmp
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        _remove_dirs(created)
        raise


def publish(tmp: Path, dest: Path) -> None:
    """Rename the staged folder ``tmp`` to ``dest`` (an existing one is moved aside first, then
    removed: ``dest`` is never half old, half new)."""
    os.chmod(tmp, 0o755)
    if dest.exists():
        old = Path(tempfile.mkdtemp(prefix=f".{dest.name}.old.", dir=dest.parent))
        os.replace(dest, old / dest.name)
        os.replace(tmp, dest)
        shutil.rmtree(old, ignore_errors=True)
    else:
        os.replace(tmp, dest)


@dataclass
class RobotFiles:
    """The files of the robot folder being written into ``path``, with the gains scaled by a
    factor (``dest``: the final folder, where model.xml's relative mesh paths start)."""

    path: Path
    name: str
    st: Structure
    dest: Path
    repairs: list[str]
    info: dict
    description: dict
    control_base: dict
    scaf: ScaffoldResult | None

    def control(self, factor: float) -> dict:
        c = dict(self.control_base)
        if factor != 1.0:  # the scaffold's bounds and rounding (apply_gravity_floor)
            c["kp"] = round(min(float(c.get("kp", 20.0)) * factor, GRAVITY_KP_MAX), 4)
            c["kd"] = round(min(float(c.get("kd", 0.5)) * factor, KD_BOUNDS[1]), 4)
        return c

    def write(self, factor: float) -> None:
        c = self.control(factor)
        scratch = list(self.repairs)  # the inertia repairs are recorded once, by the first write_mjcf
        (self.path / "model.xml").write_text(
            write_mjcf(self.name, self.st, float(c.get("kp", 20.0)), float(c.get("kd", 0.5)), self.dest, scratch))
        (self.path / "robot.yaml").write_text(dump_yaml(self.info))
        (self.path / "description.yaml").write_text(dump_yaml(self.description))
        (self.path / "control.yaml").write_text(dump_yaml(c))
        if self.scaf is not None:
            (self.path / "rewards.yaml").write_text(dump_yaml(self.scaf.rewards))
            (self.path / "randomization.yaml").write_text(dump_yaml(self.scaf.randomization))
