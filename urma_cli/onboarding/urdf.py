"""URDF → :class:`SourceRobot` (yourdfpy on a file that passed the defusedxml check).

Validation (each a one-line UrmaError naming the file): a link with two parents, joints
naming unknown links, more than one root, a tree deeper than :data:`.xmlsafe.MAX_DEPTH`,
unsupported joint types (floating / planar / ball inside the tree), NaN/inf or negative masses
and inertias, missing mesh files, a ``<mimic>`` naming an unknown joint.

A ``<mimic joint=J multiplier=k offset=c>`` joint becomes a passive joint coupled to J by a
joint equality ``q = c + k q_J`` (no actuator: it is neither controlled, observed nor
described). A ``continuous`` joint is an unlimited hinge (no range in model.xml; noted).

Visual meshes are kept for rendering (referenced, never copied): STL/OBJ as they are, other
formats (COLLADA ``.dae``) converted here by :func:`urma_cli.meshes.convert` into the mesh
cache, which ``registry.load_spec(visual=True)`` reads; the report notes each converted file
and its number of material colours. A visual that cannot be converted (a corrupt ``.dae``) is
left out with a note naming it: collisions never use it, so the robot still onboards.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from ..errors import UrmaError
from ..paths import resolve_uri
from .geometry import package_uri
from .source import Equality, Inertial, Joint, Link, Shape, SourceRobot, Visual
from .xmlsafe import check_depth, tree_depth

_KINDS = {"revolute": "hinge", "continuous": "hinge", "prismatic": "slide", "fixed": "fixed"}


def _finite(values, what: str, path: Path) -> None:
    arr = np.asarray(values, dtype=float)
    if not np.all(np.isfinite(arr)):
        raise UrmaError(f"{what} is NaN or infinite", path=path)


def _mesh_file(uri: str, path: Path, what: str, files: list[tuple[str, Path]]) -> Path:
    f = resolve_uri(uri, path.parent)
    if not f.is_file():
        raise UrmaError(f"{what} mesh file does not exist: {uri}", path=path)
    files.append((uri, f))
    return f


def _visual_uri(uri: str, file: Path) -> str:
    # package://<pkg>/<rel> for files of the installed example-robot-data (also when the URDF
    # spells them package://example-robot-data/robots/<pkg>/...); other package:// URIs stay;
    # plain relative paths are made relative to the robot folder by the writer
    return package_uri(file) or uri


def read_urdf(path: Path, xml_root) -> SourceRobot:
    root = _check_tree(path, xml_root)
    r = _load_yourdfpy(path)
    links: dict[str, Link] = {}
    files: list[tuple[str, Path]] = []
    converted: dict[Path, int | None] = {}  # visual file -> its colours (None: cannot be converted)
    visual_notes: list[str] = []
    for l in r.links:
        link = Link(name=l.name, inertial=_inertial(l, path))
        _add_collisions(link, l, path, files)
        _add_visuals(link, l, path, files, converted, visual_notes)
        links[l.name] = link
    joints = [_joint(j, path) for j in r.joints]
    for jt in joints:
        _finite([jt.effort, jt.velocity, jt.damping, jt.friction], f"joint '{jt.name}': limits/dynamics", path)
    src = SourceRobot(name=r.name or path.stem, path=path, format="urdf", root=root, links=links, joints=joints)
    src.notes.extend(visual_notes + _converted_note(converted))
    src.equalities = _mimics(r, joints, path)
    src.files = files
    return src


def _check_tree(path: Path, xml_root) -> str:
    """Sanity on the raw tree before yourdfpy (clear messages for the common breakages); the root link."""
    link_names = [l.get("name") for l in xml_root.findall("link")]
    if not link_names:
        raise UrmaError("URDF has no <link>", path=path)
    if len(set(link_names)) != len(link_names):
        dup = sorted({n for n in link_names if link_names.count(n) > 1})[0]
        raise UrmaError(f"link '{dup}' is defined twice", path=path)
    parents: dict[str, str] = {}
    for j in xml_root.findall("joint"):
        jname, jtype = j.get("name"), j.get("type")
        c, p = j.find("child"), j.find("parent")
        if c is None or p is None:
            raise UrmaError(f"joint '{jname}' has no parent or child", path=path)
        child, parent = c.get("link"), p.get("link")
        if child not in link_names or parent not in link_names:
            raise UrmaError(f"joint '{jname}' names an unknown link", path=path)
        if child in parents:
            raise UrmaError(f"link '{child}' has two parents ({parents[child]} and {parent})", path=path)
        parents[child] = parent
        if jtype not in _KINDS:
            if jtype in ("floating", "planar", "ball", "spherical"):
                raise UrmaError(
                    f"joint '{jname}' has type '{jtype}'; only revolute, continuous, prismatic "
                    "and fixed joints are supported inside the robot", path=path)
            raise UrmaError(f"joint '{jname}' has an unknown type '{jtype}'", path=path)
    roots = [n for n in link_names if n not in parents]
    if len(roots) != 1:
        raise UrmaError(
            f"the links form {len(roots)} separate trees (roots: {', '.join(roots[:4])}) or a cycle",
            path=path)
    check_depth(tree_depth(parents), "link tree", path)
    return roots[0]


def _load_yourdfpy(path: Path):
    """The parsed ``yourdfpy`` robot (no meshes loaded, no scene graph)."""
    import yourdfpy

    try:
        u = yourdfpy.URDF.load(
            str(path), build_scene_graph=False, load_meshes=False,
            build_collision_scene_graph=False, load_collision_meshes=False)
    except Exception as exc:
        raise UrmaError(f"cannot read the URDF ({str(exc).splitlines()[0] if str(exc) else type(exc).__name__})",
                        path=path) from None
    return u.robot


def _pose(origin) -> np.ndarray:
    return np.asarray(origin if origin is not None else np.eye(4), dtype=float)


def _mesh_scale(mesh) -> tuple[float, ...]:
    scale = tuple(float(s) for s in (mesh.scale if mesh.scale is not None else (1, 1, 1)))
    return scale * 3 if len(scale) == 1 else scale


def _inertial(l, path: Path) -> Inertial | None:
    """A link's inertial in the link frame (inertia rotated out of the inertial origin), checked."""
    if l.inertial is None:
        return None
    m = float(l.inertial.mass if l.inertial.mass is not None else 0.0)
    I = np.asarray(l.inertial.inertia if l.inertial.inertia is not None else np.zeros((3, 3)), dtype=float)
    T = _pose(l.inertial.origin)
    _finite([m], f"link '{l.name}': mass", path)
    _finite(I, f"link '{l.name}': inertia", path)
    _finite(T, f"link '{l.name}': inertial origin", path)
    if m < 0:
        raise UrmaError(f"link '{l.name}': negative mass {m:g}", path=path)
    R = T[:3, :3]
    return Inertial(mass=m, com=T[:3, 3].copy(), inertia=R @ I @ R.T)


def _add_collisions(link: Link, l, path: Path, files: list[tuple[str, Path]]) -> None:
    """The link's collision boxes, spheres, cylinders (half sizes) and meshes (files checked)."""
    for c in l.collisions:
        T = _pose(c.origin)
        _finite(T, f"link '{l.name}': collision origin", path)
        g = c.geometry
        if g.box is not None:
            size = tuple(float(s) / 2 for s in g.box.size)
            link.shapes.append(Shape("box", T, size))
        elif g.sphere is not None:
            link.shapes.append(Shape("sphere", T, (float(g.sphere.radius),)))
        elif g.cylinder is not None:
            link.shapes.append(Shape("cylinder", T, (float(g.cylinder.radius), float(g.cylinder.length) / 2)))
        elif g.mesh is not None:
            f = _mesh_file(g.mesh.filename, path, f"link '{l.name}': collision", files)
            link.shapes.append(Shape("mesh", T, (), file=f, uri=g.mesh.filename, scale=_mesh_scale(g.mesh)))
        for s in link.shapes[-1:]:
            _finite(s.size, f"link '{l.name}': collision size", path)


def _add_visuals(link: Link, l, path: Path, files: list[tuple[str, Path]],
                 converted: dict[Path, int | None], notes: list[str]) -> None:
    """The link's visual meshes that MuJoCo can render (converted ones included; see :func:`_visual_usable`)."""
    for v in l.visuals:
        g = v.geometry
        if g is None or g.mesh is None:
            continue
        f = _mesh_file(g.mesh.filename, path, f"link '{l.name}': visual", files)
        if not _visual_usable(f, g.mesh.filename, converted, notes):
            continue
        link.visuals.append(Visual(pose=_pose(v.origin), uri=_visual_uri(g.mesh.filename, f), file=f,
                                   scale=_mesh_scale(g.mesh)))


def _joint(j, path: Path) -> Joint:
    """One URDF joint: unit axis, limits (0/0 and continuous: none), effort, velocity, dynamics."""
    kind = _KINDS[j.type]
    T = _pose(j.origin)
    _finite(T, f"joint '{j.name}': origin", path)
    axis = np.asarray(j.axis if j.axis is not None else (1.0, 0.0, 0.0), dtype=float)
    _finite(axis, f"joint '{j.name}': axis", path)
    if kind != "fixed":
        n = float(np.linalg.norm(axis))
        if n < 1e-9:
            raise UrmaError(f"joint '{j.name}': zero axis", path=path)
        axis = axis / n
    lim, dyn = j.limit, j.dynamics
    lower = upper = None
    effort = velocity = 0.0
    if lim is not None:
        effort = float(lim.effort or 0.0)
        velocity = float(lim.velocity or 0.0)
        if j.type != "continuous" and lim.lower is not None and lim.upper is not None:
            lower, upper = float(lim.lower), float(lim.upper)
            if not (math.isfinite(lower) and math.isfinite(upper)) or lower > upper:
                raise UrmaError(f"joint '{j.name}': bad limits [{lower}, {upper}]", path=path)
            if lower == upper and kind != "fixed":
                lower = upper = None  # 0/0 limits mean "not given" in many exporters
    return Joint(
        name=j.name, kind=kind, parent=j.parent, child=j.child, origin=T, axis=axis,
        lower=lower, upper=upper, effort=abs(effort), velocity=abs(velocity),
        damping=float(getattr(dyn, "damping", 0.0) or 0.0) if dyn is not None else 0.0,
        friction=float(getattr(dyn, "friction", 0.0) or 0.0) if dyn is not None else 0.0,
        continuous=j.type == "continuous",
    )


def _visual_usable(file: Path, uri: str, converted: dict[Path, int | None], notes: list[str]) -> bool:
    """A visual mesh MuJoCo reads (STL/OBJ), or one :mod:`urma_cli.meshes` converts for rendering
    (COLLADA ...: converted here once, which fills the cache and proves the file decodes); a
    file that cannot be converted is left out with a note (collisions never use it)."""
    from .. import meshes

    if not meshes.needs_conversion(file):
        return True
    if file not in converted:
        if not meshes.convertible(file):
            converted[file] = None
            notes.append(f"visual mesh {uri}: MuJoCo cannot read {file.suffix} files and trimesh cannot "
                         "convert them: left out")
        else:
            try:
                converted[file] = len({part.rgba for part in meshes.convert(file)})
            except UrmaError as exc:
                converted[file] = None
                notes.append(f"visual mesh {uri} left out: {str(exc).removeprefix(f'{file}: ')}")
    return converted[file] is not None


def _converted_note(converted: dict[Path, int | None]) -> list[str]:
    done = [(f, n) for f, n in converted.items() if n is not None]
    if not done:
        return []
    kinds = "/".join(sorted({f.suffix.lower().lstrip(".").upper() for f, _ in done}))
    listed = ", ".join(f"{f.name} ({n})" for f, n in done)
    return [f"{len(done)} {kinds} visual mesh file(s) converted to STL for rendering (cached outside the "
            f"robot folder), material colours per file: {listed}"]


def _mimics(r, joints: list[Joint], path: Path) -> list[Equality]:
    """``<mimic>`` → a passive joint and a joint equality ``q = offset + multiplier q_J``."""
    by_name = {j.name: j for j in joints}
    out = []
    for j in r.joints:
        mim = getattr(j, "mimic", None)
        if mim is None or by_name[j.name].kind == "fixed":
            continue
        target = by_name.get(mim.joint)
        if target is None or target.kind == "fixed":
            raise UrmaError(f"joint '{j.name}': <mimic> names {'no joint' if target is None else 'the fixed joint'} "
                            f"'{mim.joint}'", path=path)
        k = float(mim.multiplier if mim.multiplier is not None else 1.0)
        c = float(mim.offset if mim.offset is not None else 0.0)
        _finite([k, c], f"joint '{j.name}': mimic multiplier/offset", path)
        by_name[j.name].actuated = False
        out.append(Equality("joint", (j.name, mim.joint), (c, k, 0.0, 0.0, 0.0), f"<mimic> of joint '{j.name}'"))
    return out
