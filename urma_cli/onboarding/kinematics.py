"""The raw description data (SPEC §3) computed with Pinocchio in the nominal pose.

The model is built from the source URDF with a free-flyer root; joints locked with ``--fix``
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


def _load(path: Path, fmt: str):
    import pinocchio as pin

    try:
        if fmt == "urdf":
            return pin.buildModelFromUrdf(str(path), pin.JointModelFreeFlyer())
        model = pin.buildModelFromMJCF(str(path))
        if model.njoints < 2 or model.joints[1].shortname() != "JointModelFreeFlyer":
            model = pin.buildModelFromMJCF(str(path), pin.JointModelFreeFlyer(), "root")
            if isinstance(model, tuple):
                model = model[0]
        return model
    except Exception as exc:
        raise UrmaError(f"Pinocchio cannot read the model ({str(exc).splitlines()[0]})", path=path) from None


def _set(model, q: np.ndarray, jid: int, value: float) -> None:
    j = model.joints[jid]
    if j.nq == 2:  # continuous joint: (cos, sin)
        q[j.idx_q:j.idx_q + 2] = (np.cos(value), np.sin(value))
    else:
        q[j.idx_q] = value


def describe(path: Path, fmt: str, st: Structure, offsets: dict | None = None) -> dict:
    """``joints`` (position, axis, child_joints) and ``feet`` (position) in the trunk frame."""
    import pinocchio as pin

    full = _load(path, fmt)
    names = list(full.names)
    q_ref = pin.neutral(full)
    nominal = {j.name: j.nominal for j in st.joints} | st.locked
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
    parent_of = {names[i]: names[model.parents[i]] for i in range(2, model.njoints)}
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
            "child_joints": sum(1 for c, p in parent_of.items() if p == j.name),
        })
    out_feet = []
    offsets = offsets or {}
    for f in st.feet:
        top = st.bodies[f.body].top_link  # the foot geom is posed in this link's frame
        if not model.existFrame(top):
            raise UrmaError(f"Pinocchio has no frame for link '{top}' (foot {f.name})", path=path)
        M = data.oMf[model.getFrameId(top)]
        offset = offsets.get(top, np.zeros(3))  # MJCF: Pinocchio's frame is the body frame
        p = M.rotation @ (f.geom.pose[:3, 3] + offset) + M.translation
        out_feet.append({"name": f.name, "position": R0.T @ (p - p0)})
    return {"joints": out_joints, "feet": out_feet, "pin_mass": float(pin.computeTotalMass(full))}
