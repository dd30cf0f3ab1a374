"""The simulation-ready MJCF of a robot folder (compiles in MuJoCo and MJX).

Contacts (chosen here): robot geoms ``contype=0 conaffinity=1``, the floor ``contype=1
conaffinity=0`` — so the robot never collides with itself, every robot geom collides with the
floor (feet for contact observations, other geoms for the T12 collision penalty and the
trunk-contact termination). Collision geoms are in group 3, visual meshes in group 2 with
``contype=conaffinity=0`` and no mass. Numbers are written with 6 significant digits so the
file is byte-for-byte reproducible.

Friction (chosen here, measured with ``urma check``'s 10 s hold): elliptic friction cones with
``impratio=100`` (stiff friction relative to the normal force: no contact creep) and point
(sphere) feet with ``condim=6``, ``friction="0.8 0.02 0.01"`` (sliding, torsional, rolling:
without rolling friction a sphere foot rolls away under load). Box soles keep ``condim=3``
(a flat face does not roll) with sliding friction 0.8. Measured on the same machine: Go2 hold
68.6 % -> 99.5 % of nominal height (condim 3 with the elliptic cone alone: 70.9 %, the feet
still roll 214 mm), A1 93.5 % -> 99.5 % (slip 14.7 -> 0.08 mm); the cost in raw physics
speed: see ``urma bench env`` (raw physics steps/s before and after are in the onboarding
report of this change).
"""


from __future__ import annotations

import os
from pathlib import Path
from xml.etree.ElementTree import Element, SubElement, indent, tostring

import numpy as np

from .bodies import VIRTUAL_INERTIA, Geom, principal_inertia
from .geometry import joint_motion, mat_to_quat
from .structure import ControlledJoint, Structure

TIMESTEP = 0.005
CONE = "elliptic"
IMPRATIO = 100
POINT_FOOT = {"condim": "6", "friction": "0.8 0.02 0.01"}
SOLE_FOOT = {"condim": "3", "friction": "0.8 0.005 0.0001"}


def _f(x: float) -> str:
    x = float(x)
    if abs(x) < 1e-12:
        x = 0.0
    s = f"{x:.6g}"
    return "0" if s == "-0" else s


def _v(xs) -> str:
    return " ".join(_f(x) for x in xs)


def _pose(el: Element, T: np.ndarray) -> None:
    p = T[:3, 3]
    if np.any(np.abs(p) > 1e-12):
        el.set("pos", _v(p))
    q = mat_to_quat(T[:3, :3])
    if np.abs(q - [1, 0, 0, 0]).max() > 1e-9:
        el.set("quat", _v(q))


class _MeshAssets:
    """The ``<asset>`` meshes: one per (uri, scale), named after the file's stem (made unique);
    a file outside a package is referenced relative to the robot folder ``dest_dir``."""

    def __init__(self, asset: Element, dest_dir: Path):
        self.asset, self.dest_dir = asset, dest_dir
        self.names: dict[tuple[str, tuple], str] = {}

    def name(self, uri: str, file: Path, scale) -> str:
        key = (uri, tuple(scale))
        if key not in self.names:
            stem = "".join(c if c.isalnum() or c in "_-" else "_" for c in Path(uri).stem)
            mname = stem
            k = 1
            while mname in self.names.values():
                k += 1
                mname = f"{stem}_{k}"
            self.names[key] = mname
            ref = uri
            if not uri.startswith("package://"):
                ref = os.path.relpath(file.resolve(), self.dest_dir.resolve())
            attrs = {"name": mname, "file": ref, "inertia": "shell"}
            if any(abs(s - 1) > 1e-12 for s in scale):
                attrs["scale"] = _v(scale)
            SubElement(self.asset, "mesh", **attrs)
        return self.names[key]


def _collision_geom(el: Element, g: Geom, foot: bool) -> None:
    """A collision primitive (group 3; collides with the floor only; foot friction)."""
    attrs = {}
    if g.name:
        attrs["name"] = g.name
    attrs["type"] = g.kind
    attrs["size"] = _v(g.size)
    gel = SubElement(el, "geom", **attrs)
    _pose(gel, g.pose)
    gel.set("contype", "0")
    gel.set("conaffinity", "1")
    if foot:
        for k, v in (POINT_FOOT if g.kind == "sphere" else SOLE_FOOT).items():
            gel.set(k, v)
    gel.set("group", "3")


def _visual_geom(el: Element, mesh: str, T: np.ndarray) -> None:
    """A visual mesh (group 2; no contacts, no mass)."""
    gel = SubElement(el, "geom", type="mesh", mesh=mesh)
    _pose(gel, T)
    gel.set("contype", "0")
    gel.set("conaffinity", "0")
    gel.set("group", "2")
    gel.set("mass", "0")


def _body(st: Structure, i: int, parent_el: Element, cj: ControlledJoint | None, sites: list[tuple[str, np.ndarray]],
          meshes: _MeshAssets, foot_geoms: set[int], repairs: list[str]) -> Element:
    """Body ``i``: its pose (the trunk at the nominal height on a free joint), inertial, joint,
    connect sites, collision and visual geoms."""
    b = st.bodies[i]
    el = SubElement(parent_el, "body", name=b.name)
    if b.parent is None:
        el.set("pos", _v([0, 0, st.nominal_height]))
        SubElement(el, "freejoint", name="root")
    else:
        motion = _ref_motion(cj, st)
        _pose(el, b.T_parent if motion is None else b.T_parent @ motion)
    if b.virtual:
        diag, V = np.full(3, VIRTUAL_INERTIA), np.eye(3)
    else:
        diag, V = principal_inertia(b.inertia, b.name, repairs)
    ine = SubElement(el, "inertial", pos=_v(b.com), mass=_f(b.mass), diaginertia=_v(diag))
    q = mat_to_quat(V)
    if np.abs(q - [1, 0, 0, 0]).max() > 1e-9:
        ine.set("quat", _v(q))
    if cj is not None:
        SubElement(el, "joint", **_joint_attrs(cj, st))
    for name, pos in sites:
        SubElement(el, "site", name=name, pos=_v(pos))
    for g in b.geoms:
        _collision_geom(el, g, id(g) in foot_geoms)
    for v, T in b.visuals:
        _visual_geom(el, meshes.name(v.uri, v.file, v.scale), T)
    return el


def write_mjcf(name: str, st: Structure, kp: float, kd: float, dest_dir: Path, repairs: list[str]) -> str:
    """MJCF text. ``dest_dir`` (the final robot folder) is where relative mesh paths start;
    inertia repairs are appended to ``repairs``."""
    root = Element("mujoco", model=name)
    SubElement(root, "compiler", angle="radian", autolimits="true", inertiafromgeom="false")
    SubElement(root, "option", timestep=_f(TIMESTEP), integrator="implicitfast", cone=CONE,
               impratio=_f(IMPRATIO))
    foot_geoms = {id(f.geom) for f in st.feet}
    asset = SubElement(root, "asset")
    meshes = _MeshAssets(asset, dest_dir)
    world = SubElement(root, "worldbody")
    SubElement(world, "geom", name="floor", type="plane", size="0 0 0.05", contype="1", conaffinity="0",
               rgba="0.8 0.8 0.8 1")
    joint_of = {j.body: j for j in [*st.joints, *st.passive]}
    sites = _connect_sites(st)
    todo = [(0, world)]
    while todo:  # depth first, children in order (iterative: any depth)
        i, parent_el = todo.pop()
        el = _body(st, i, parent_el, joint_of.get(i), sites.get(i, []), meshes, foot_geoms, repairs)
        todo.extend((c, el) for c in reversed(st.bodies[i].children))
    if not len(asset):
        root.remove(asset)
    act = SubElement(root, "actuator")
    for j in st.joints:
        attrs = dict(name=j.name, joint=j.name, kp=_f(kp), kv=_f(kd), forcerange=_v([-j.torque_limit, j.torque_limit]))
        if not j.continuous:
            attrs["ctrlrange"] = _v([j.lower, j.upper])
        SubElement(act, "position", **attrs)
    _equalities(root, st)
    indent(root, "  ")
    return tostring(root, encoding="unicode") + "\n"


def _controlled(cj: ControlledJoint, st: Structure) -> bool:
    return any(cj is j for j in st.joints)


def _ref_motion(cj: ControlledJoint | None, st: Structure) -> np.ndarray | None:
    """A passive joint starts at its nominal value: its body is written in that pose and the
    joint gets ``ref`` = nominal (MuJoCo's qpos0), so the joint coordinate is unchanged."""
    if cj is None or _controlled(cj, st) or cj.kind not in ("hinge", "slide") or not cj.nominal:
        return None
    return joint_motion(cj.kind, cj.axis, cj.nominal)


def _ref(name: str, st: Structure) -> float:
    """MuJoCo's qpos0 of a joint of the written model (see :func:`_ref_motion`)."""
    return next((j.nominal for j in st.passive if j.name == name and j.kind in ("hinge", "slide")), 0.0)


def _joint_attrs(cj: ControlledJoint, st: Structure) -> dict[str, str]:
    controlled = _controlled(cj, st)
    attrs = {"name": cj.name, "type": cj.kind}
    if cj.kind != "ball":
        attrs["axis"] = _v(cj.axis)
    if not cj.continuous and (controlled or cj.upper > cj.lower):
        attrs["range"] = _v([cj.lower, cj.upper])
    if not controlled and _ref(cj.name, st):
        attrs["ref"] = _f(_ref(cj.name, st))
    if controlled or cj.armature > 0:
        attrs["armature"] = _f(cj.armature)
    if cj.damping > 0:
        attrs["damping"] = _f(cj.damping)
    if cj.friction > 0:
        attrs["frictionloss"] = _f(cj.friction)
    if cj.stiffness > 0:
        attrs["stiffness"] = _f(cj.stiffness)
    return attrs


def _connect_sites(st: Structure) -> dict[int, list[tuple[str, np.ndarray]]]:
    """Body index -> [(site name, position)] of the two ends of every connect constraint."""
    index = {b.name: i for i, b in enumerate(st.bodies)}
    out: dict[int, list[tuple[str, np.ndarray]]] = {}
    connects = [e for e in st.equalities if e.kind == "connect"]
    for k, e in enumerate(connects):
        for end, body, pos in (("a", e.names[0], e.data[:3]), ("b", e.names[1], e.data[3:6])):
            out.setdefault(index[body], []).append((f"connect{k}_{end}", np.asarray(pos)))
    return out


DEFAULT_SOLREF = (0.02, 1.0)
DEFAULT_SOLIMP = (0.9, 0.95, 0.001, 0.5, 2.0)


def _shifted_poly(coef, x0: float, y0: float) -> list[float]:
    """MuJoCo's joint equality is ``y - y0 = P(x - x0)`` (x0, y0: qpos0); the source's
    ``y = Q(x)``: P(u) = Q(u + x0) - y0."""
    from numpy.polynomial import Polynomial

    c = (Polynomial(list(coef)) if x0 == 0 else Polynomial(list(coef))(Polynomial([x0, 1.0]))).coef
    c = [*c, 0.0, 0.0, 0.0, 0.0, 0.0][:5]
    c[0] -= y0
    return c


def _equalities(root: Element, st: Structure) -> None:
    if not st.equalities:
        return
    eq_el = SubElement(root, "equality")
    k = 0
    for e in st.equalities:
        if e.kind == "joint":
            attrs = {"joint1": e.names[0]}
            if e.names[1]:
                attrs["joint2"] = e.names[1]
            x0 = _ref(e.names[1], st) if e.names[1] else 0.0
            attrs["polycoef"] = _v(_shifted_poly(e.data, x0, _ref(e.names[0], st)))
        else:
            attrs = {"site1": f"connect{k}_a", "site2": f"connect{k}_b"}
            k += 1
        el = SubElement(eq_el, e.kind, **attrs)
        if e.solref and tuple(e.solref) != DEFAULT_SOLREF:
            el.set("solref", _v(e.solref))
        if e.solimp and tuple(e.solimp) != DEFAULT_SOLIMP:
            el.set("solimp", _v(e.solimp))
