"""MJCF → :class:`SourceRobot` through MuJoCo (``mujoco.MjSpec``), after the defusedxml check.

The file is compiled by MuJoCo from its own path, so everything MuJoCo reads is read as MuJoCo
reads it: ``<include>``, ``meshdir`` / ``texturedir`` / ``assetdir``, default classes and
``childclass``, ``angle="degree"``, ``eulerseq``, ``inheritrange``. The compiled model gives
bodies, joints, inertials, collision geoms, actuators, keyframes and equality constraints.
Joint coordinates are the source's (a joint ``ref`` only says where the XML pose is).

Choices made here: a body becomes a link whose frame is the body frame moved to the anchor of
its last joint (URDF convention: the joint sits at the link origin); a body with several joints
is split into a chain, one massless *virtual* link per joint but the last (``<joint>_link``), so
that every joint keeps its own description; a body without joint is welded (a fixed joint). A
joint with a ``ref`` keeps the source's coordinate (the link origin is the pose at 0). The
world body's own geoms (floors), sensors, tendons and visual-only geoms are dropped. Controlled joints are
those a joint actuator drives (every hinge and slide when the source has no actuator); the
others (ball joints included) stay in the model as passive joints. Effort limits: actuator force
range times gear, else ``|ctrlrange| x gain x gear`` of a motor-like actuator (no bias), and the
joint's ``actuatorfrcrange`` (the smaller when both). MJCF has no joint velocity limit; this
project's convention is ``<custom><numeric name="velocity_limit/<joint>" data="v"/></custom>``
(one positive number, rad/s or m/s), else the default of :mod:`.structure`. A named collision
geom becomes a leaf link welded to its body (so a named foot geom is a foot); named sites are
kept for ``--feet``. Equality constraints of kind joint and connect are kept; weld, tendon and
flex constraints, tendon/site actuators, joints on the root other than a free joint and free
joints inside the robot are refused with one line naming the element. Nominal pose: the
keyframe named by ``--pose``, else one named home / standing / stand, else the first keyframe,
else the heuristic of :mod:`.pose`.
"""

from __future__ import annotations

from pathlib import Path

import mujoco
import numpy as np

from ..errors import UrmaError
from ..registry import load_spec
from .geometry import joint_motion, quat_to_mat, transform
from .source import Equality, Inertial, Joint, Link, Shape, SourceRobot
from .xmlsafe import check_depth, included_files, read_xml, xml_depth

VELOCITY_PREFIX = "velocity_limit/"
VIRTUAL_SUFFIX = "_link"


def read_velocity_limits(m, path: Path) -> dict[str, float]:
    """Joint velocity limits from ``<custom><numeric name="velocity_limit/<joint>" data="v"/>``
    (rad/s for hinges, m/s for slides; this project's convention, MJCF has no such field)."""
    out: dict[str, float] = {}
    for i in range(m.nnumeric):
        name = m.numeric(i).name
        if not name.startswith(VELOCITY_PREFIX):
            continue
        joint = name[len(VELOCITY_PREFIX):]
        if mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, joint) < 0:
            raise UrmaError(f"custom numeric '{name}' names no joint of the model", path=path)
        adr, size = int(m.numeric_adr[i]), int(m.numeric_size[i])
        v = float(m.numeric_data[adr]) if size >= 1 else float("nan")
        if size != 1 or not (np.isfinite(v) and v > 0):
            raise UrmaError(f"custom numeric '{name}' must be one positive number", path=path)
        out[joint] = v
    return out


def _compile(path: Path):
    spec = load_spec(path, visual=True)  # meshes resolved against meshdir, package:// too
    try:
        return spec, spec.compile()
    except Exception as exc:
        msg = str(exc).splitlines()[0] if str(exc) else type(exc).__name__
        raise UrmaError(f"MuJoCo cannot compile the MJCF ({msg})", path=path) from None


def _jtype(m, j: int) -> str:
    J = mujoco.mjtJoint
    return {int(J.mjJNT_FREE): "free", int(J.mjJNT_BALL): "ball", int(J.mjJNT_SLIDE): "slide"}.get(
        int(m.jnt_type[j]), "hinge")


def _joint_name(m, j: int) -> str:
    return m.joint(j).name or f"{m.body(int(m.jnt_bodyid[j])).name or 'body'}_joint{j}"


def _check_tree(m, joints_of: dict[int, list[int]], path: Path) -> int:
    """The root body; refuses several robots, joints on the root other than a free joint and
    free joints inside the robot."""
    roots = [b for b in range(1, m.nbody) if m.body_parentid[b] == 0]
    if len(roots) != 1:
        names = ", ".join(m.body(b).name or f"body {b}" for b in roots[:4]) + (" ..." if len(roots) > 4 else "")
        raise UrmaError(f"expected one robot under <worldbody>, found {len(roots)} bodies ({names})", path=path)
    root = roots[0]
    for b, js in joints_of.items():
        free = [j for j in js if _jtype(m, j) == "free"]
        if free and b != root:
            raise UrmaError(f"body '{m.body(b).name}' has a free joint inside the robot", path=path)
        if b == root and len(free) < len(js):
            other = ", ".join(_joint_name(m, j) for j in js if j not in free)
            raise UrmaError(f"root body '{m.body(b).name}' has joint(s) {other}: only a free joint (a floating "
                            "base) or none is supported on the root (a planar or fixed-base model?)", path=path)
    return root


def _actuator_effort(m, a: int) -> float:
    """Largest joint torque actuator ``a`` can apply (0 when unbounded)."""
    gear = abs(float(m.actuator_gear[a, 0]))
    if m.actuator_forcelimited[a]:
        return float(np.abs(m.actuator_forcerange[a]).max()) * gear
    if m.actuator_ctrllimited[a] and int(m.actuator_biastype[a]) == int(mujoco.mjtBias.mjBIAS_NONE):
        return float(np.abs(m.actuator_ctrlrange[a]).max() * abs(m.actuator_gainprm[a, 0])) * gear
    return 0.0


def _actuated(m, path: Path) -> dict[int, float]:
    """{joint id: torque limit (0 = none given)} of the joints joint actuators drive."""
    T = mujoco.mjtTrn
    out: dict[int, float] = {}
    for a in range(m.nu):
        name = m.actuator(a).name or f"#{a}"
        if int(m.actuator_trntype[a]) not in (int(T.mjTRN_JOINT), int(T.mjTRN_JOINTINPARENT)):
            kind = str(mujoco.mjtTrn(int(m.actuator_trntype[a]))).split("mjTRN_")[-1].lower()
            raise UrmaError(f"actuator '{name}' drives a {kind}; only joint actuators are supported", path=path)
        j = int(m.actuator_trnid[a, 0])
        if _jtype(m, j) not in ("hinge", "slide"):
            raise UrmaError(f"actuator '{name}' drives the {_jtype(m, j)} joint '{_joint_name(m, j)}'; only "
                            "hinge and slide joints can be controlled", path=path)
        out[j] = max(out.get(j, 0.0), _actuator_effort(m, a))
    return out


def _effort(m, j: int, actuator: float) -> float:
    frc = float(np.abs(m.jnt_actfrcrange[j]).max()) if m.jnt_actfrclimited[j] else 0.0
    given = [x for x in (actuator, frc) if x > 0]
    return min(given) if given else 0.0


def _shape(m, g: int, offset: np.ndarray) -> Shape | None:
    G = mujoco.mjtGeom
    T = transform(m.geom_pos[g] - offset, quat_to_mat(m.geom_quat[g]))
    t, s = int(m.geom_type[g]), m.geom_size[g]
    if t == int(G.mjGEOM_SPHERE):
        return Shape("sphere", T, (float(s[0]),))
    if t in (int(G.mjGEOM_BOX), int(G.mjGEOM_ELLIPSOID)):
        return Shape("box", T, tuple(float(x) for x in s[:3]))
    if t == int(G.mjGEOM_CAPSULE):
        return Shape("cylinder", T, (float(s[0]), float(s[1] + s[0])))
    if t == int(G.mjGEOM_CYLINDER):
        return Shape("cylinder", T, (float(s[0]), float(s[1])))
    if t == int(G.mjGEOM_MESH):
        mid = m.geom_dataid[g]
        a, n = m.mesh_vertadr[mid], m.mesh_vertnum[mid]
        return Shape("mesh", T, (), points=np.array(m.mesh_vert[a:a + n], dtype=float), uri=m.mesh(mid).name)
    return None  # planes, height fields, SDFs: no collision shape here


def _body_link(m, b: int, name: str, offset: np.ndarray) -> tuple[Link, list[tuple[Shape, int]]]:
    """The link of body ``b`` (inertial and collision shapes in the link frame) and its
    (shape, geom id) pairs."""
    mass = float(m.body_mass[b])
    R = quat_to_mat(m.body_iquat[b])
    inertia = R @ np.diag(m.body_inertia[b]) @ R.T
    link = Link(name=name,
                inertial=Inertial(mass=mass, com=m.body_ipos[b] - offset, inertia=inertia) if mass > 0 else None)
    pairs = []
    for g in np.flatnonzero(m.geom_bodyid == b):
        if m.geom_contype[g] == 0 and m.geom_conaffinity[g] == 0:
            continue  # visual only
        sh = _shape(m, int(g), offset)
        if sh is not None:
            link.shapes.append(sh)
            pairs.append((sh, int(g)))
    return link, pairs


def _named_geom_links(m, link: Link, pairs, taken) -> tuple[list[Link], list[Joint]]:
    """A named collision geom (e.g. a foot) becomes a leaf link welded to its body, so that
    foot detection and foot names work as for URDF foot links."""
    links, joints = [], []
    for sh, g in pairs:
        gname = m.geom(g).name
        if gname and gname not in taken:
            link.shapes[:] = [x for x in link.shapes if x is not sh]  # identity, not ==
            links.append(Link(name=gname, shapes=[Shape(sh.kind, np.eye(4), sh.size, points=sh.points, uri=sh.uri)]))
            joints.append(Joint(name=f"{gname}_weld", kind="fixed", parent=link.name, child=gname,
                                origin=sh.pose, axis=np.array([1.0, 0, 0])))
            taken.add(gname)
    return links, joints


def _joint(m, j: int, parent: str, child: str, origin: np.ndarray, actuated: dict[int, float],
           velocity: dict[str, float]) -> Joint:
    kind = _jtype(m, j)
    name = _joint_name(m, j)
    dof = int(m.jnt_dofadr[j])
    axis = m.jnt_axis[j] / np.linalg.norm(m.jnt_axis[j]) if kind != "ball" else np.array([0.0, 0, 1])
    lower = upper = None
    if kind != "ball" and m.jnt_limited[j]:
        lower, upper = float(m.jnt_range[j, 0]), float(m.jnt_range[j, 1])
    return Joint(name=name, kind=kind, parent=parent, child=child, origin=origin, axis=axis, lower=lower, upper=upper,
                 effort=_effort(m, j, actuated.get(j, 0.0)), velocity=velocity.get(name, 0.0),
                 damping=float(m.dof_damping[dof]), friction=float(m.dof_frictionloss[dof]),
                 armature=float(m.dof_armature[dof]), stiffness=float(m.jnt_stiffness[j]),
                 actuated=j in actuated, continuous=kind == "hinge" and not m.jnt_limited[j],
                 ref=float(m.qpos0[m.jnt_qposadr[j]]) if kind in ("hinge", "slide") else 0.0)


def _at_zero(m, j: int, origin: np.ndarray) -> np.ndarray:
    """The joint origin at coordinate 0 when the body's XML pose is at ``ref`` (MuJoCo's
    qpos0), so that joint coordinates stay the source's."""
    ref = float(m.qpos0[m.jnt_qposadr[j]]) if _jtype(m, j) in ("hinge", "slide") else 0.0
    if not ref:
        return origin
    return origin @ joint_motion(_jtype(m, j), m.jnt_axis[j] / np.linalg.norm(m.jnt_axis[j]), -ref)


def _chain(m, b: int, js: list[int], parent: str, child: str, origin: np.ndarray, taken: set[str],
           actuated: dict[int, float], velocity: dict[str, float], notes: list[str]) -> tuple[list[Link], list[Joint]]:
    """The joints of body ``b`` from ``parent`` to ``child``: one joint per link, a virtual link
    between two joints. ``origin``: parent link frame <- anchor of the first joint."""
    links, joints = [], []
    for k, j in enumerate(js):
        origin = _at_zero(m, j, origin)
        last = k == len(js) - 1
        name = child
        if not last:
            name = f"{_joint_name(m, j)}{VIRTUAL_SUFFIX}"
            while name in taken:
                name += "_"
            taken.add(name)
            links.append(Link(name=name, virtual=True))
        joints.append(_joint(m, j, parent, name, origin, actuated, velocity))
        if not last:
            origin = transform(m.jnt_pos[js[k + 1]] - m.jnt_pos[j])
            parent = name
    if len(js) > 1:
        notes.append(f"body '{child}' has {len(js)} joints: split into a chain with "
                     f"{len(js) - 1} massless link(s) ({', '.join(l.name for l in links)})")
    return links, joints


def _keyframes(m, joints: list[Joint]) -> dict[str, dict[str, float]]:
    out = {}
    for k in range(m.nkey):
        values = {}
        for jt in joints:
            if jt.kind in ("hinge", "slide"):
                j = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, jt.name)
                if j >= 0:
                    values[jt.name] = float(m.key_qpos[k, int(m.jnt_qposadr[j])])
        out[m.key(k).name or f"key{k}"] = values
    return out


def _equalities(m, names: list[str], offsets: dict[int, np.ndarray], notes: list[str], path: Path) -> list[Equality]:
    """Joint couplings and connect (ball-socket) constraints; anything else refused."""
    E, O = mujoco.mjtEq, mujoco.mjtObj
    out = []
    for e in range(m.neq):
        label = m.eq(e).name or f"#{e}"
        t = int(m.eq_type[e])
        kind = str(mujoco.mjtEq(t)).split("mjEQ_")[-1].lower()
        if not m.eq_active0[e]:
            notes.append(f"equality '{label}' ({kind}) is inactive in the source: left out")
            continue
        sol = dict(solref=tuple(float(x) for x in m.eq_solref[e]), solimp=tuple(float(x) for x in m.eq_solimp[e]))
        o1, o2 = int(m.eq_obj1id[e]), int(m.eq_obj2id[e])
        if t == int(E.mjEQ_JOINT):
            for j in (o1, o2):
                if j >= 0 and _jtype(m, j) not in ("hinge", "slide"):
                    raise UrmaError(f"equality '{label}' couples the {_jtype(m, j)} joint '{_joint_name(m, j)}'; "
                                    "only hinge and slide joints can be coupled", path=path)
            out.append(Equality("joint", (_joint_name(m, o1), _joint_name(m, o2) if o2 >= 0 else ""),
                                tuple(float(x) for x in m.eq_data[e, :5]), f"equality '{label}'", **sol))
        elif t == int(E.mjEQ_CONNECT):
            if int(m.eq_objtype[e]) == int(O.mjOBJ_SITE):
                b1, b2 = int(m.site_bodyid[o1]), int(m.site_bodyid[o2])
                a1, a2 = m.site_pos[o1], m.site_pos[o2]
            else:  # MuJoCo computes the anchor in body 2 from qpos0 (eq_data[3:6])
                b1, b2, a1, a2 = o1, o2, m.eq_data[e, :3], m.eq_data[e, 3:6]
            if b1 <= 0 or b2 <= 0:
                raise UrmaError(f"equality '{label}' connects the robot to the world; a floating base is "
                                "required", path=path)
            data = (*(a1 - offsets[b1]), *(a2 - offsets[b2]))
            out.append(Equality("connect", (names[b1], names[b2]), tuple(float(x) for x in data),
                                f"equality '{label}'", **sol))
        else:
            raise UrmaError(f"equality '{label}' is a {kind} constraint; only joint and connect equalities are "
                            "supported", path=path)
    return out


def _sites(m, names: list[str], offsets: dict[int, np.ndarray]) -> dict[str, tuple[str, np.ndarray, float]]:
    out = {}
    for s in range(m.nsite):
        b = int(m.site_bodyid[s])
        if b > 0 and m.site(s).name:
            T = transform(m.site_pos[s] - offsets[b], quat_to_mat(m.site_quat[s]))
            out[m.site(s).name] = (names[b], T, float(m.site_size[s, 0]))
    return out


def _source_files(path: Path, xml_root) -> list[tuple[str, Path]]:
    """The included files (checked safely, their body nesting bounded) before MuJoCo reads them."""
    includes = included_files(path, xml_root)
    depth = max(xml_depth(r, "body") for r in [xml_root, *(inc for _, _, inc in includes)])
    check_depth(depth, "body tree", path)
    return [(name, f) for name, f, _ in includes]


def _asset_files(spec, path: Path) -> list[tuple[str, Path]]:
    """Mesh files (already resolved by ``load_spec``) and texture files the model reads."""
    out = [(str(mesh.file), Path(mesh.file)) for mesh in spec.meshes if mesh.file]
    for tex in spec.textures:
        if tex.file:
            f = Path(tex.file) if Path(tex.file).is_absolute() else path.parent / spec.texturedir / tex.file
            out.append((tex.file, f))
    return out


def read_mjcf(path: Path, xml_root=None) -> SourceRobot:
    files = _source_files(path, xml_root if xml_root is not None else read_xml(path, "MJCF"))
    spec, m = _compile(path)
    joints_of: dict[int, list[int]] = {}
    for j in range(m.njnt):
        joints_of.setdefault(int(m.jnt_bodyid[j]), []).append(j)
    root = _check_tree(m, joints_of, path)
    names = [m.body(b).name or f"body{b}" for b in range(m.nbody)]
    actuated = _actuated(m, path)
    if m.nu == 0:
        actuated = {j: 0.0 for j in range(m.njnt) if _jtype(m, j) in ("hinge", "slide")}
    movable = {b: [j for j in js if _jtype(m, j) != "free"] for b, js in joints_of.items()}
    offsets = {b: (m.jnt_pos[movable[b][-1]].copy() if movable.get(b) else np.zeros(3)) for b in range(m.nbody)}
    velocity = read_velocity_limits(m, path)
    notes: list[str] = []
    links: dict[str, Link] = {}
    joints: list[Joint] = []
    taken = set(names)
    for b in range(1, m.nbody):
        link, pairs = _body_link(m, b, names[b], offsets[b])
        extra_links, welds = _named_geom_links(m, link, pairs, taken)
        links.update({l.name: l for l in extra_links})
        joints += welds
        links[names[b]] = link
        if b == root:
            continue
        parent = int(m.body_parentid[b])
        body_T = transform(m.body_pos[b], quat_to_mat(m.body_quat[b]))
        js = movable.get(b, [])
        origin = transform(-offsets[parent]) @ body_T @ transform(offsets[b] if not js else m.jnt_pos[js[0]])
        if not js:
            joints.append(Joint(name=f"{names[b]}_weld", kind="fixed", parent=names[parent], child=names[b],
                                origin=origin, axis=np.array([1.0, 0, 0])))
            continue
        chain_links, chain_joints = _chain(m, b, js, names[parent], names[b], origin, taken, actuated, velocity, notes)
        links.update({l.name: l for l in chain_links})
        joints += chain_joints
    for l in links.values():
        if l.inertial is not None and not np.isfinite(l.inertial.mass):
            raise UrmaError(f"body '{l.name}': mass is NaN or infinite", path=path)
    passive = [j.name for j in joints if j.kind != "fixed" and not j.actuated]
    if m.nu == 0:
        notes.append("the source has no actuators: every hinge and slide joint is controlled")
    elif passive:
        notes.append(f"{len(passive)} joint(s) without an actuator in the source stay passive "
                     f"(simulated, not controlled): {', '.join(passive[:6])}" + (" ..." if len(passive) > 6 else ""))
    if m.ntendon:
        notes.append(f"{m.ntendon} tendon(s) of the source left out")
    src = SourceRobot(name=spec.modelname or path.stem, path=path, format="mjcf", root=names[root],
                      links=links, joints=joints, notes=notes)
    src.link_offsets = {names[b]: offsets[b] for b in range(1, m.nbody)}
    src.keyframes = _keyframes(m, joints)
    src.equalities = _equalities(m, names, offsets, notes, path)
    src.sites = _sites(m, names, offsets)
    src.files = files + _asset_files(spec, path)
    return src
