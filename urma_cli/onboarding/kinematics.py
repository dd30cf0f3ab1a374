"""The raw description data (SPEC §3) computed with Pinocchio in the nominal pose.

The model is built from the source URDF with a free-flyer root (:func:`urdf_pinocchio`), or
(MJCF sources) from the meshless model.xml written from the structure, in memory, the same reader
as ``urma check`` (:func:`.models.structure_pinocchio`): MuJoCo resolves what the source file uses
(includes, classes, degrees, several joints in one body) and the description is that of the
simulated model. Joints locked with ``--fix``
are removed with ``pin.buildReducedModel`` at their nominal value. The trunk sits at the
origin with identity orientation, so world coordinates are trunk-frame coordinates.
Axes come from each joint's motion subspace (``getJointJacobian``, LOCAL) rotated to the
trunk frame; foot positions are the foot geoms' centres attached to Pinocchio's link frames.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..errors import UrmaError
from .structure import Structure


def urdf_pinocchio(path: Path):
    """Pinocchio's model of a URDF with a free-flyer root (one-line error when it cannot)."""
    import pinocchio as pin

    try:
        return pin.buildModelFromUrdf(str(path), pin.JointModelFreeFlyer())
    except Exception as exc:
        raise UrmaError(f"Pinocchio cannot read the model ({str(exc).splitlines()[0]})", path=path) from None


def _set(model, q: np.ndarray, jid: int, value: float) -> None:
    j = model.joints[jid]
    if j.nq == 2:  # continuous joint: (cos, sin)
        q[j.idx_q:j.idx_q + 2] = (np.cos(value), np.sin(value))
    elif j.nq == 1:
        q[j.idx_q] = value  # (ball joints stay at their neutral orientation)


def _child_joints(model, names: list[str], controlled: set[str]) -> dict[str, int]:
    """Controlled joints whose nearest controlled ancestor is each joint."""
    count = {n: 0 for n in controlled}
    for i in range(2, model.njoints):
        if names[i] not in controlled:
            continue
        p = model.parents[i]
        while p > 1 and names[p] not in controlled:
            p = model.parents[p]
        if p > 1:
            count[names[p]] += 1
    return count


def describe(full, st: Structure, frames: str, path: Path) -> dict:
    """``joints`` (position, axis, child_joints) and ``feet`` (position) in the trunk frame, from
    the Pinocchio model ``full`` of the source URDF (``frames="urdf"``: :func:`urdf_pinocchio`)
    or of the model.xml written from ``st`` (``frames="model"``); ``path`` is the source named in
    errors."""
    import pinocchio as pin

    names = list(full.names)
    q_ref = pin.neutral(full)
    nominal = {j.name: j.nominal for j in [*st.passive, *st.joints]} | st.locked
    for jid in range(2, full.njoints):
        _set(full, q_ref, jid, nominal.get(names[jid], 0.0))
    lock_ids = [names.index(n) for n in st.locked if n in names]
    model = pin.buildReducedModel(full, lock_ids, q_ref) if lock_ids else full
    data = model.createData()
    q = pin.neutral(model)
    names = list(model.names)
    missing = [j.name for j in st.joints if j.name not in names]
    if missing:
        raise UrmaError(f"Pinocchio does not see joint(s) {', '.join(missing[:3])}", path=path)
    for jid in range(2, model.njoints):
        _set(model, q, jid, nominal.get(names[jid], 0.0))
    pin.forwardKinematics(model, data, q)
    pin.updateFramePlacements(model, data)
    pin.computeJointJacobians(model, data, q)

    T0 = data.oMi[1]  # the free flyer = trunk frame
    R0, p0 = T0.rotation, T0.translation
    out_joints = []
    children = _child_joints(model, names, {j.name for j in st.joints})
    for j in st.joints:
        jid = names.index(j.name)
        M = data.oMi[jid]
        J = pin.getJointJacobian(model, data, jid, pin.ReferenceFrame.LOCAL)
        col = J[:, model.joints[jid].idx_v]
        local = col[3:] if j.kind == "hinge" else col[:3]
        axis = R0.T @ (M.rotation @ local)
        axis = axis / np.linalg.norm(axis)
        out_joints.append({
            "name": j.name,
            "position": R0.T @ (M.translation - p0),
            "axis": axis,
            "child_joints": children[j.name],
        })
    out_feet = []
    for f in st.feet:
        # the foot geom is posed in the body frame: the top link's frame (URDF), the body (model)
        top = st.bodies[f.body].top_link if frames == "urdf" else st.bodies[f.body].name
        if not model.existFrame(top):
            raise UrmaError(f"Pinocchio has no frame for link '{top}' (foot {f.name})", path=path)
        M = data.oMf[model.getFrameId(top)]
        p = M.rotation @ f.geom.pose[:3, 3] + M.translation
        out_feet.append({"name": f.name, "position": R0.T @ (p - p0)})
    return {"joints": out_joints, "feet": out_feet, "pin_mass": float(pin.computeTotalMass(full))}
