"""Statics of a robot standing still: the joint torques that hold its nominal pose.

The feed-forward ``tau = g(q) - sum_f J_f^T lambda_f`` is the generalised gravity ``g(q)`` minus
what vertical contact forces ``lambda`` (that carry the weight) do at the joints; ``urma check``'s
hold test applies it as a position-target offset ``tau / kp``, and ``urma add-robot`` sizes its
gains from it (the scaffold's gravity floor on kp). Choices where the task is silent:

* Contact model: one vertical point force per foot geom (spheres, capsules, ...); a box foot
  (flat sole) gets four vertical point forces at the corners of its lowest face, so a flat foot
  can carry a moment. The forces are the minimum-norm solution (pseudo-inverse) of the six
  floating-base equations, or the bounded least-squares solution with all forces >= 0 when the
  minimum-norm one would pull on the floor; what no pushing forces can balance (centre of mass
  outside the support, e.g. point feet) is reported. Horizontal forces are not used (they would
  need a friction model to be meaningful).
* Joint springs (``stiffness`` with ``springref``) are part of the feed-forward, so that the PD
  target offset cancels them at the nominal pose.
* Gravity and Jacobians come from Pinocchio, read from the meshless MJCF (MuJoCo's own
  ``to_xml`` of the compiled spec, so classes and defaults are resolved), cross-checked against
  MuJoCo (mass, gravity torques, foot positions); when Pinocchio cannot read the model, MuJoCo's
  own gravity and Jacobians are used and a note says so.
* Torque limit of a joint: its actuator's force range when limited, else the record's
  ``torque_limit`` (description.yaml), else the joint's actuator-force range, else none.
"""

from __future__ import annotations

import math
import tempfile
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import mujoco
import numpy as np

from ..errors import UrmaError
from ..registry import strip_meshes
from .stance import Stance, actuator_joints, foot_geom_ids, free_joint, nominal_qpos


@dataclass
class Feedforward:
    """Torques holding the nominal pose and their position-target form."""

    tau: np.ndarray            # [nu] feed-forward joint torque, actuator order
    delta_q: np.ndarray        # [nu] tau / kp
    torque_limit: np.ndarray   # [nu]
    margin: float              # 1 - max |tau| / limit
    foot_forces: dict[str, float]  # vertical force carried per foot (N)
    weight: float              # m g (N)
    source: str                # "pinocchio" or "mujoco"
    notes: list[str] = field(default_factory=list)
    reasons: list[str] = field(default_factory=list)


@dataclass(frozen=True)
class PinocchioReading:
    """Pinocchio's model of a robot, or why Pinocchio could not read it (``model`` None)."""

    model: Any | None  # pinocchio.Model
    error: str = ""


# --------------------------------------------------------------------------- models

def meshless_spec(xml: str) -> mujoco.MjSpec:
    """The MjSpec of an MJCF text without its mesh geoms and mesh assets (collision geometry is
    primitives: what the statics and the hold test simulate), parsed in memory."""
    try:
        spec = mujoco.MjSpec.from_string(xml)
    except Exception as exc:  # mujoco raises ValueError with its own message
        raise UrmaError(f"MuJoCo cannot read the model: {str(exc).splitlines()[0]}") from None
    strip_meshes(spec)
    return spec


def pinocchio_model(spec: mujoco.MjSpec):
    """The Pinocchio model (free flyer first) of a meshless MjSpec: MuJoCo's ``to_xml`` of the
    compiled spec, handed to Pinocchio's MJCF reader (which reads files only: a temporary one)."""
    import pinocchio as pin

    spec.compile()
    xml = spec.to_xml()
    with tempfile.TemporaryDirectory() as tmp:
        p = Path(tmp) / "model.xml"
        p.write_text(xml)
        return pin.buildModelFromMJCF(str(p))


def read_pinocchio(spec: mujoco.MjSpec) -> PinocchioReading:
    """:func:`pinocchio_model`, with the reason instead of an exception when it cannot be read."""
    try:
        return PinocchioReading(pinocchio_model(spec))
    except Exception as exc:  # any reader failure: the statics fall back to MuJoCo
        return PinocchioReading(None, str(exc))


# --------------------------------------------------------------------------- geometry

def support_points(model, data, gid: int) -> np.ndarray:
    """World points where a foot geom carries vertical load: its lowest point, or for a box
    the four corners of its lowest face."""
    pos = data.geom_xpos[gid]
    R = data.geom_xmat[gid].reshape(3, 3)
    size = model.geom_size[gid]
    if model.geom_type[gid] == mujoco.mjtGeom.mjGEOM_BOX:
        corners = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)]) * size
        world = pos + corners @ R.T
        low = np.argsort(world[:, 2])[:4]
        return world[low]
    # sphere / capsule / ellipsoid / cylinder: the contact is below the geom centre; the
    # vertical-force Jacobian row is the same anywhere on the vertical through the point
    return pos[None, :].copy()


def geom_bottom(model, data, gid: int) -> float:
    """Lowest z of a geom (exact for sphere, capsule, box; bounding sphere otherwise)."""
    t = model.geom_type[gid]
    pos = data.geom_xpos[gid]
    R = data.geom_xmat[gid].reshape(3, 3)
    s = model.geom_size[gid]
    if t == mujoco.mjtGeom.mjGEOM_SPHERE:
        return float(pos[2] - s[0])
    if t == mujoco.mjtGeom.mjGEOM_CAPSULE:
        return float(pos[2] - abs(R[2, 2]) * s[1] - s[0])
    if t == mujoco.mjtGeom.mjGEOM_BOX:
        return float(pos[2] - np.abs(R[2, :]) @ s)
    if t == mujoco.mjtGeom.mjGEOM_CYLINDER:
        return float(pos[2] - abs(R[2, 2]) * s[1] - math.hypot(R[2, 0], R[2, 1]) * s[0])
    return float(pos[2] - model.geom_rbound[gid])


# --------------------------------------------------------------------------- gravity and Jacobians

def _pinocchio_dofs(pmodel, model, data) -> tuple[np.ndarray, np.ndarray]:
    """Pinocchio's configuration of MuJoCo's ``data.qpos`` and, for every MuJoCo dof, its
    Pinocchio velocity index (joints matched by name; the free flyer first in both)."""
    if pmodel.nv != model.nv:
        raise RuntimeError(f"Pinocchio reads {pmodel.nv} dofs, MuJoCo {model.nv}")
    q = np.zeros(pmodel.nq)
    mj_to_pin_v = np.full(model.nv, -1, dtype=int)
    for jid in range(model.njnt):
        name = mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_JOINT, jid)
        jt = int(model.jnt_type[jid])
        qa, da = int(model.jnt_qposadr[jid]), int(model.jnt_dofadr[jid])
        if jt == int(mujoco.mjtJoint.mjJNT_FREE):
            pj = next((i for i in range(1, pmodel.njoints)
                       if pmodel.joints[i].shortname() == "JointModelFreeFlyer"), None)
            if pj is None:
                raise RuntimeError("Pinocchio model has no free flyer")
            iq, iv = pmodel.joints[pj].idx_q, pmodel.joints[pj].idx_v
            w, x, y, z = data.qpos[qa + 3:qa + 7]
            q[iq:iq + 7] = np.r_[data.qpos[qa:qa + 3], x, y, z, w]
            mj_to_pin_v[da:da + 6] = np.arange(iv, iv + 6)
            continue
        if name is None or not pmodel.existJointName(name):
            raise RuntimeError(f"joint '{name}' not found by name in the Pinocchio model")
        jm = pmodel.joints[pmodel.getJointId(name)]
        if jt == int(mujoco.mjtJoint.mjJNT_BALL):  # (w, x, y, z) -> (x, y, z, w); local angular velocity
            w, x, y, z = data.qpos[qa:qa + 4]
            q[jm.idx_q:jm.idx_q + 4] = [x, y, z, w]
            mj_to_pin_v[da:da + 3] = np.arange(jm.idx_v, jm.idx_v + 3)
            continue
        if jm.nq == 2:  # unbounded revolute: (cos, sin)
            q[jm.idx_q:jm.idx_q + 2] = [math.cos(data.qpos[qa]), math.sin(data.qpos[qa])]
        else:
            q[jm.idx_q] = data.qpos[qa]
        mj_to_pin_v[da] = jm.idx_v
    if (mj_to_pin_v < 0).any() or len(set(mj_to_pin_v.tolist())) != model.nv:
        raise RuntimeError("could not map every MuJoCo dof to Pinocchio")
    return q, mj_to_pin_v


def pinocchio_gravity_and_jacobians(pmodel, model, data, points: list[np.ndarray],
                                    point_bodies: list[int]) -> tuple[np.ndarray, np.ndarray, float]:
    """Generalised gravity g(q) and vertical point Jacobian rows, both in MuJoCo dof order, at
    MuJoCo's ``data.qpos`` (after ``mj_kinematics``), computed by Pinocchio; and Pinocchio's
    total mass. Raises RuntimeError when the two models do not match (dofs, names, frames)."""
    import pinocchio as pin

    pdata = pmodel.createData()
    pmodel.gravity.linear = np.asarray(model.opt.gravity, dtype=float)
    q, mj_to_pin_v = _pinocchio_dofs(pmodel, model, data)
    g_pin = pin.computeGeneralizedGravity(pmodel, pdata, q)
    pin.computeJointJacobians(pmodel, pdata, q)
    pin.updateFramePlacements(pmodel, pdata)
    total_mass_pin = float(sum(pmodel.inertias[i].mass for i in range(pmodel.njoints)))
    rows = []
    for pt, bid in zip(points, point_bodies):
        bname = mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_BODY, bid)
        if not pmodel.existFrame(bname):
            raise RuntimeError(f"body '{bname}' is not a Pinocchio frame")
        fid = pmodel.getFrameId(bname)
        frame_pos = pdata.oMf[fid].translation
        if np.linalg.norm(frame_pos - data.xpos[bid]) > 1e-4:
            raise RuntimeError(f"body '{bname}' is at {np.round(frame_pos, 4).tolist()} in Pinocchio, "
                               f"{np.round(data.xpos[bid], 4).tolist()} in MuJoCo")
        pj = pmodel.frames[fid].parentJoint
        J = pin.getJointJacobian(pmodel, pdata, pj, pin.ReferenceFrame.LOCAL_WORLD_ALIGNED)
        r = pt - pdata.oMi[pj].translation
        jz = J[2] + r[1] * J[3] - r[0] * J[4]   # z row of the point's linear velocity
        rows.append(jz[mj_to_pin_v])
    return g_pin[mj_to_pin_v], np.array(rows), total_mass_pin


def mujoco_gravity_and_jacobians(model, data, points, point_bodies) -> tuple[np.ndarray, np.ndarray]:
    """The same from MuJoCo: ``qfrc_bias`` at rest and ``mj_jac`` z rows."""
    d = mujoco.MjData(model)
    d.qpos[:] = data.qpos
    d.qvel[:] = 0
    mujoco.mj_forward(model, d)
    g = d.qfrc_bias.copy()
    rows = []
    for pt, bid in zip(points, point_bodies):
        jacp = np.zeros((3, model.nv))
        mujoco.mj_jac(model, d, jacp, None, np.asarray(pt, dtype=float), bid)
        rows.append(jacp[2].copy())
    return g, np.array(rows)


def gravity_and_jacobians(model, data, points, point_bodies,
                          pin: PinocchioReading) -> tuple[np.ndarray, np.ndarray, str, list[str]]:
    """(g, vertical Jacobian rows, source "pinocchio" | "mujoco", notes): Pinocchio's,
    cross-checked against MuJoCo's, or MuJoCo's when Pinocchio cannot be used."""
    g_mj, rows_mj = mujoco_gravity_and_jacobians(model, data, points, point_bodies)
    try:
        if pin.model is None:
            raise RuntimeError(pin.error)
        g, rows, mass_pin = pinocchio_gravity_and_jacobians(pin.model, model, data, points, point_bodies)
    except Exception as exc:  # a model Pinocchio cannot read: keep going with MuJoCo
        return g_mj, rows_mj, "mujoco", [f"Pinocchio could not be used ({str(exc).splitlines()[0][:120]}); "
                                         "feed-forward from MuJoCo gravity and Jacobians"]
    notes = []
    mass_mj = float(np.sum(model.body_mass))
    if abs(mass_pin - mass_mj) > 1e-3 * max(mass_mj, 1e-9):
        notes.append(f"Pinocchio mass {mass_pin:.4g} kg != MuJoCo {mass_mj:.4g} kg")
    dg = np.max(np.abs(g - g_mj)) if g.size else 0.0
    if dg > 1e-3 * max(1.0, float(np.max(np.abs(g_mj)))):
        notes.append(f"Pinocchio and MuJoCo gravity torques differ by up to {dg:.3g} N m")
    if rows.size and np.max(np.abs(rows - rows_mj)) > 1e-6:
        notes.append("Pinocchio and MuJoCo foot Jacobians differ "
                     f"(max {np.max(np.abs(rows - rows_mj)):.3g})")
    return g, rows, "pinocchio", notes


# --------------------------------------------------------------------------- forces and torques

def solve_contact_forces(A: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Vertical contact forces ``lambda`` with ``A lambda = b`` (the floating-base rows).

    The minimum-norm solution (pseudo-inverse) when it pushes everywhere; otherwise (it pulls
    somewhere, e.g. at a corner of a flat foot) the bounded least-squares solution with
    ``lambda >= 0`` and a small minimum-norm regularisation.
    """
    lam, *_ = np.linalg.lstsq(A, b, rcond=None)
    scale = max(float(np.abs(b).max()), 1e-9)
    if lam.min() >= -1e-9 * scale:
        return lam
    from scipy.optimize import lsq_linear

    eps = 1e-4
    Aw = np.vstack([A, eps * np.eye(A.shape[1])])
    bw = np.concatenate([b, np.zeros(A.shape[1])])
    return lsq_linear(Aw, bw, bounds=(0.0, np.inf), lsmr_tol="auto", tol=1e-12).x


def torque_limits(model, act: np.ndarray, joints: tuple[str, ...], recorded: Mapping[str, float]) -> np.ndarray:
    """Per actuator: its force range when limited, else ``recorded[joint]`` (description.yaml
    torque_limit), else the joint's actuator-force range when limited, else inf."""
    out = np.full(len(act), np.inf)
    for k, (a, name) in enumerate(zip(act, joints)):
        lo, hi = model.actuator_forcerange[a]
        if model.actuator_forcelimited[a] and hi > 0:
            out[k] = min(abs(lo), abs(hi))
        elif recorded.get(name):
            out[k] = float(recorded[name])
        else:
            jid = model.actuator_trnid[a, 0]
            lo, hi = model.jnt_actfrcrange[jid]
            if model.jnt_actfrclimited[jid] and hi > 0:
                out[k] = min(abs(lo), abs(hi))
    return out


def _unbalanced(model, data, resid: np.ndarray, weight: float, points: list[np.ndarray]) -> str | None:
    """Why the vertical forces cannot carry the weight (the floating-base residual), or None."""
    if np.linalg.norm(resid) <= 1e-3 * max(weight, 1e-9):
        return None
    # the unbalanced moment over the weight is how far the CoM is off the support
    offset = float(np.linalg.norm(resid[3:])) / max(weight, 1e-9)
    root = int(model.jnt_bodyid[np.flatnonzero(model.jnt_type == mujoco.mjtJoint.mjJNT_FREE)[0]])
    com = data.subtree_com[root, :2] - np.mean(np.array(points)[:, :2], axis=0)
    return (f"the feet cannot carry the weight with vertical forces: unbalanced "
            f"{np.linalg.norm(resid[3:]):.3g} N m, i.e. the centre of mass is about "
            f"{offset * 1000:.0f} mm outside the support (CoM at x {com[0] * 1000:+.0f} mm, "
            f"y {com[1] * 1000:+.0f} mm from the mean foot position)")


def _spring_torques(model, data, tau_full: np.ndarray) -> None:
    """Add the joint springs' ``k (q - springref)`` (the feed-forward cancels them too)."""
    for j in range(model.njnt):
        if int(model.jnt_type[j]) in (int(mujoco.mjtJoint.mjJNT_HINGE), int(mujoco.mjtJoint.mjJNT_SLIDE)) \
                and model.jnt_stiffness[j]:
            qa, da = int(model.jnt_qposadr[j]), int(model.jnt_dofadr[j])
            tau_full[da] += model.jnt_stiffness[j] * (data.qpos[qa] - model.qpos_spring[qa])


def feedforward(model, stance: Stance, pin: PinocchioReading) -> Feedforward:
    """Feed-forward torques (actuator order) that hold the nominal pose with the weight
    distributed over the feet; see the module docstring for the contact model. ``pin`` is the
    Pinocchio model of the same (meshless) MJCF; only gains may differ from it."""
    data = mujoco.MjData(model)
    data.qpos[:] = nominal_qpos(model, stance)
    mujoco.mj_kinematics(model, data)
    mujoco.mj_comPos(model, data)
    act, _, dadr = actuator_joints(model, stance)
    points, bodies, owner = [], [], []
    for k, gid in enumerate(foot_geom_ids(model, stance)):
        for pt in support_points(model, data, gid):
            points.append(pt)
            bodies.append(int(model.geom_bodyid[gid]))
            owner.append(k)
    owner = np.array(owner)
    g, rows, source, notes = gravity_and_jacobians(model, data, points, bodies, pin)

    # base equations: g_base = J_base^T lambda (the 6 free-joint dofs of the floating base)
    b0 = int(model.jnt_dofadr[free_joint(model, stance)])
    base = np.arange(b0, b0 + 6)
    A = rows[:, base].T                      # [6, P]
    lam = solve_contact_forces(A, g[base])
    weight = float(np.sum(model.body_mass) * np.linalg.norm(model.opt.gravity))
    problem = _unbalanced(model, data, A @ lam - g[base], weight, points)
    tau_full = g - rows.T @ lam
    _spring_torques(model, data, tau_full)
    tau = tau_full[dadr]
    other = np.setdiff1d(np.arange(model.nv), np.r_[base, dadr])  # unactuated joints must not need torque
    if other.size and np.max(np.abs(tau_full[other])) > 1e-2:
        notes.append(f"unactuated joints need up to {np.max(np.abs(tau_full[other])):.3g} N m")
    kp = model.actuator_gainprm[act, 0]
    if (kp <= 0).any():
        raise UrmaError("an actuator has kp <= 0 (not a position actuator)", path=stance.model_file)
    limit = torque_limits(model, act, stance.joints, stance.torque_limits)
    margin = float(1.0 - np.max(np.abs(tau) / limit)) if len(tau) else 1.0
    forces = {name: float(lam[owner == k].sum()) for k, name in enumerate(stance.feet)}
    return Feedforward(tau=tau, delta_q=tau / kp, torque_limit=limit, margin=margin, foot_forces=forces,
                       weight=weight, source=source, notes=notes, reasons=[problem] if problem else [])
