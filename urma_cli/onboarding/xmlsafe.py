"""Reading robot description files safely.

Every XML file is first parsed with :mod:`defusedxml`, which refuses DTDs with entity
declarations (billion laughs), external entities and external DTDs; only a file that passes
is handed to the real parsers (yourdfpy / Pinocchio / MuJoCo). That includes every MJCF
``<include>`` (:func:`included_files`). Also here, each a one-line UrmaError: missing files,
dangling symlinks and symlink loops (:func:`check_file`), trees deeper than :data:`MAX_DEPTH`
(:func:`check_depth`: a generated 10,000-link chain is refused in a second instead of a
recursion error), and the list of files a model reads from outside its folder or package
(:func:`outside_files`, noted in the add-robot report).
"""

from __future__ import annotations

import errno
import os
from pathlib import Path
from xml.etree.ElementTree import Element

import defusedxml
import defusedxml.ElementTree as SafeET

from ..errors import UrmaError, read_bytes

MAX_DEPTH = 256  # joints/bodies from the root: a legged robot has a few tens


def check_file(path: str | Path) -> None:
    """A one-line UrmaError when ``path`` cannot be opened: missing, a dangling symlink, a
    symlink loop, a folder."""
    path = Path(path)
    try:
        os.stat(path)
    except FileNotFoundError:
        if path.is_symlink():
            raise UrmaError(f"dangling symlink (points to {os.readlink(path)})", path=path) from None
        raise UrmaError("file not found", path=path) from None
    except OSError as exc:
        if exc.errno == errno.ELOOP:
            raise UrmaError("symlink loop (the link points back to itself)", path=path) from None
        raise UrmaError(f"cannot read ({exc.strerror})", path=path) from None
    if path.is_dir():
        raise UrmaError("is a folder, not a file", path=path)


def tree_depth(parent_of: dict[str, str]) -> int:
    """Depth of the deepest node of a child -> parent map (iterative; cycles count once)."""
    depth: dict[str, int] = {}
    for node in parent_of:
        chain, n = [], node
        while n in parent_of and n not in depth and len(chain) <= len(parent_of):
            chain.append(n)
            n = parent_of[n]
        d = depth.get(n, 0)
        for c in reversed(chain):
            d += 1
            depth[c] = d
    return max(depth.values(), default=0)


def check_depth(depth: int, what: str, path: Path) -> None:
    if depth > MAX_DEPTH:
        raise UrmaError(f"the {what} is {depth} levels deep (more than {MAX_DEPTH}): not a legged robot "
                        "(a generated chain?)", path=path)


def source_roots(model: Path) -> list[Path]:
    """Folders a model may read from without a note: its own folder, the ROS package it is in
    (nearest folder with a package.xml) and the installed example-robot-data."""
    from ..paths import package_share_dir

    model = model.resolve()
    roots = [model.parent]
    pkg = next((p for p in model.parents if (p / "package.xml").is_file()), None)
    if pkg is not None:
        roots.append(pkg)
    share = package_share_dir("example-robot-data")
    if share is not None:
        roots.append(share.resolve())
    return roots


def outside_files(model: Path, files: list[tuple[str, Path]]) -> list[str]:
    """Names (as the source writes them) of the files read from outside :func:`source_roots`;
    ``package://`` files are inside their package by definition."""
    roots = source_roots(model)
    out = []
    for uri, f in files:
        if uri.startswith("package://") or uri.startswith("package:/"):
            continue
        real = Path(os.path.realpath(f))
        if not any(real.is_relative_to(r) for r in roots) and uri not in out:
            out.append(uri)
    return out


def included_files(path: Path, root: Element) -> list[tuple[str, Path, Element]]:
    """Every MJCF ``<include file=...>`` (nested ones too, iteratively), each checked with
    :func:`read_xml` before MuJoCo reads it; paths are relative to the main file's folder.
    Returns (name as written, path, parsed root)."""
    out: list[tuple[str, Path, Element]] = []
    todo = [root]
    while todo:
        el = todo.pop()
        for inc in el.iter("include"):
            name = inc.get("file") or ""
            f = Path(name) if Path(name).is_absolute() else path.parent / name
            if not name or any(f == g for _, g, _ in out):
                continue
            if len(out) >= 1000:
                raise UrmaError("more than 1000 <include> files (an include cycle?)", path=path)
            check_file(f)
            sub = read_xml(f, "MJCF include")
            out.append((name, f, sub))
            todo.append(sub)
    return out


def xml_depth(root: Element, tag: str) -> int:
    """Deepest nesting of ``tag`` elements (iterative)."""
    best, todo = 0, [(root, 0)]
    while todo:
        el, d = todo.pop()
        d += el.tag == tag
        best = max(best, d)
        todo.extend((c, d) for c in el)
    return best


def read_xml(path: str | Path, kind: str = "XML") -> Element:
    """Parse ``path`` safely and return its root element, or raise a one-line UrmaError."""
    path = Path(path)
    check_file(path)  # missing, dangling or looping symlink, folder: refused with its own line
    data = read_bytes(path)
    if not data.strip():
        raise UrmaError(f"empty file (expected {kind})", path=path)
    try:
        root = SafeET.fromstring(data, forbid_dtd=False, forbid_entities=True, forbid_external=True)
    except defusedxml.EntitiesForbidden:
        raise UrmaError(f"refused: the {kind} declares entities (entity expansion is not allowed)", path=path) from None
    except defusedxml.ExternalReferenceForbidden:
        raise UrmaError(f"refused: the {kind} references external entities", path=path) from None
    except defusedxml.DTDForbidden:
        raise UrmaError(f"refused: the {kind} has a DTD", path=path) from None
    except SafeET.ParseError as exc:
        raise UrmaError(f"not valid {kind} ({exc}); the file may be truncated", path=path) from None
    except Exception as exc:  # any other parser failure is still the file's problem
        raise UrmaError(f"not valid {kind} ({exc})", path=path) from None
    return root


def detect_format(path: str | Path, root: Element) -> str:
    """``urdf`` or ``mjcf`` from the root tag."""
    if root.tag == "robot":
        return "urdf"
    if root.tag == "mujoco":
        return "mjcf"
    raise UrmaError(f"neither URDF (<robot>) nor MJCF (<mujoco>): root element is <{root.tag}>", path=path)
