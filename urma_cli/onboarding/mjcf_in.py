"""MJCF → :class:`SourceRobot` through MuJoCo (``mujoco.MjSpec``), after the defusedxml check.

The file is compiled as it is (meshes relative to its ``meshdir``); the compiled model gives
bodies, joints, inertials and collision geoms. Choices made here: a body becomes a link whose
frame is the body frame moved to the joint anchor (URDF convention: the joint sits at the
link origin); a body without joint is welded (a fixed joint); the world body's own geoms
(floors) and the source's actuators, sensors and visual-only geoms are dropped. Effort
limits come from the actuator force range (or the joint's ``actuatorfrcrange``). MJCF has no
joint velocity limit; this project's convention is ``<custom><numeric
name="velocity_limit/<joint>" data="v"/></custom>`` (one positive number, rad/s or m/s), else
the default of :mod:`.structure`. Several joints in one body and ball joints
are refused. A named collision geom becomes a leaf link welded to its body (so a named foot
geom is a foot). Nominal pose: the keyframe named by ``--pose``, else one named home /
standing / stand, else the first keyframe, else the heuristic of :mod:`.pose`.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..errors import UrmaError
from .geometry import quat_to_mat, transform
from .source import Inertial, Joint, Link, Shape, SourceRobot


VELOCITY_PREFIX = "velocity_limit/"


def read_velocity_limits(m, path: Path) -> dict[str, float]:
    """Joint velocity limits from ``<custom><numeric name="velocity_limit/<joint>" data="v"/>``
    (rad/s for hinges, m/s for slides; this project's convention, MJCF has no such field)."""
    import mujoco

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


def read_mjcf(path: Path) -> SourceRobot:
    import mujoco

    from ..registry import load_spec

    spec = load_spec(path, visual=True)  # package:// mesh files resolved like the registry's
    try:
        m = spec.compile()
    except Exception as exc:
        msg = str(exc).splitlines()[0] if str(exc) else type(exc).__name__
        raise UrmaError(f"MuJoCo cannot compile the MJCF ({msg})", path=path) from None
    J = mujoco.mjtJoint
    G = mujoco.mjtGeom
    roots = [b for b in range(1, m.nbody) if m.body_parentid[b] == 0]
    if len(roots) != 1:
        raise UrmaError(f"expected one robot under <worldbody>, found {len(roots)} bodies", path=path)
    names = [m.body(b).name or f"body{b}" for b in range(m.nbody)]
    offsets = {}
    joints_of: dict[int, list[int]] = {}
    for j in range(m.njnt):
        joints_of.setdefault(int(m.jnt_bodyid[j]), []).append(j)
    for b in range(1, m.nbody):
        js = [j for j in joints_of.get(b, []) if int(m.jnt_type[j]) != int(J.mjJNT_FREE)]
        if len(js) > 1:
            raise UrmaError(f"body '{names[b]}' has {len(js)} joints; one joint per body is supported", path=path)
        for j in js:
            if int(m.jnt_type[j]) == int(J.mjJNT_BALL):
                raise UrmaError(f"joint '{m.joint(j).name}' is a ball joint; only hinge and slide joints are supported", path=path)
        free = [j for j in joints_of.get(b, []) if int(m.jnt_type[j]) == int(J.mjJNT_FREE)]
        if free and b != roots[0]:
            raise UrmaError(f"body '{names[b]}' has a free joint inside the robot", path=path)
        offsets[b] = m.jnt_pos[js[0]].copy() if js else np.zeros(3)

    def body_T(b: int) -> np.ndarray:
        return transform(m.body_pos[b], quat_to_mat(m.body_quat[b]))

    velocity_limits = read_velocity_limits(m, path)
    links: dict[str, Link] = {}
    joints: list[Joint] = []
    for b in range(1, m.nbody):
        o = offsets[b]
        mass = float(m.body_mass[b])
        R = quat_to_mat(m.body_iquat[b])
        inertia = R @ np.diag(m.body_inertia[b]) @ R.T
        link = Link(name=names[b], inertial=Inertial(mass=mass, com=m.body_ipos[b] - o, inertia=inertia) if mass > 0 else None)
        shape_geoms = []
        for g in range(m.ngeom):
            if m.geom_bodyid[g] != b or (m.geom_contype[g] == 0 and m.geom_conaffinity[g] == 0):
                continue
            if int(m.geom_type[g]) == int(G.mjGEOM_PLANE):
                continue
            shape_geoms.append(g)
            T = transform(m.geom_pos[g] - o, quat_to_mat(m.geom_quat[g]))
            t, s = int(m.geom_type[g]), m.geom_size[g]
            if t == int(G.mjGEOM_SPHERE):
                link.shapes.append(Shape("sphere", T, (float(s[0]),)))
            elif t in (int(G.mjGEOM_BOX), int(G.mjGEOM_ELLIPSOID)):
                link.shapes.append(Shape("box", T, tuple(float(x) for x in s[:3])))
            elif t == int(G.mjGEOM_CAPSULE):
                link.shapes.append(Shape("cylinder", T, (float(s[0]), float(s[1] + s[0]))))
            elif t == int(G.mjGEOM_CYLINDER):
                link.shapes.append(Shape("cylinder", T, (float(s[0]), float(s[1]))))
            elif t == int(G.mjGEOM_MESH):
                mid = m.geom_dataid[g]
                a, n = m.mesh_vertadr[mid], m.mesh_vertnum[mid]
                link.shapes.append(Shape("mesh", T, (), points=np.array(m.mesh_vert[a:a + n], dtype=float),
                                         uri=m.mesh(mid).name))
        # a named collision geom (e.g. a foot) becomes a leaf link welded to its body, so that
        # foot detection and foot names work as for URDF foot links
        for sh, g in zip(list(link.shapes), shape_geoms):
            gname = m.geom(g).name
            if gname and gname not in names and gname not in links:
                link.shapes[:] = [x for x in link.shapes if x is not sh]  # identity, not ==
                links[gname] = Link(name=gname, shapes=[Shape(sh.kind, np.eye(4), sh.size, points=sh.points, uri=sh.uri)])
                joints.append(Joint(name=f"{gname}_weld", kind="fixed", parent=names[b], child=gname,
                                    origin=sh.pose, axis=np.array([1.0, 0, 0])))
        links[names[b]] = link
        if b == roots[0]:
            continue
        parent = int(m.body_parentid[b])
        origin = transform(-offsets[parent]) @ body_T(b) @ transform(o)
        js = [j for j in joints_of.get(b, []) if int(m.jnt_type[j]) != int(J.mjJNT_FREE)]
        if not js:
            joints.append(Joint(name=f"{names[b]}_weld", kind="fixed", parent=names[parent], child=names[b],
                                origin=origin, axis=np.array([1.0, 0, 0])))
            continue
        j = js[0]
        dof = m.jnt_dofadr[j]
        effort = 0.0
        for a in range(m.nu):
            if m.actuator_trnid[a, 0] == j and int(m.actuator_trntype[a]) == int(mujoco.mjtTrn.mjTRN_JOINT):
                if m.actuator_forcelimited[a]:
                    effort = max(effort, float(np.abs(m.actuator_forcerange[a]).max()))
                elif m.actuator_ctrllimited[a] and int(m.actuator_biastype[a]) == int(mujoco.mjtBias.mjBIAS_NONE):
                    effort = max(effort, float(np.abs(m.actuator_ctrlrange[a]).max() * abs(m.actuator_gear[a, 0])))
        if effort == 0.0 and m.jnt_actfrclimited[j]:
            effort = float(np.abs(m.jnt_actfrcrange[j]).max())
        limited = bool(m.jnt_limited[j])
        jname = m.joint(j).name or f"{names[b]}_joint"
        joints.append(Joint(
            name=jname, velocity=velocity_limits.get(jname, 0.0),
            kind="hinge" if int(m.jnt_type[j]) == int(J.mjJNT_HINGE) else "slide",
            parent=names[parent], child=names[b], origin=origin, axis=m.jnt_axis[j] / np.linalg.norm(m.jnt_axis[j]),
            lower=float(m.jnt_range[j, 0]) if limited else None, upper=float(m.jnt_range[j, 1]) if limited else None,
            effort=effort, damping=float(m.dof_damping[dof]), friction=float(m.dof_frictionloss[dof]),
            armature=float(m.dof_armature[dof]), stiffness=float(m.jnt_stiffness[j])))
    for l in links.values():
        if l.inertial is not None and not np.isfinite(l.inertial.mass):
            raise UrmaError(f"body '{l.name}': mass is NaN or infinite", path=path)
    keyframes = {}
    for k in range(m.nkey):
        values = {}
        for j in range(m.njnt):
            if int(m.jnt_type[j]) in (int(J.mjJNT_HINGE), int(J.mjJNT_SLIDE)):
                values[m.joint(j).name] = float(m.key_qpos[k, m.jnt_qposadr[j]])
        keyframes[m.key(k).name or f"key{k}"] = values
    src = SourceRobot(name=spec.modelname or path.stem, path=path, format="mjcf", root=names[roots[0]],
                      links=links, joints=joints)
    src.link_offsets = {names[b]: offsets[b] for b in offsets}
    src.keyframes = keyframes
    return src
