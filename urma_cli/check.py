"""`urma check`: the physical sanity check of an onboarded robot (no randomisation).

Three tests per robot, each starting from the nominal pose with the trunk at
``robot.yaml: nominal_height`` (feet just touching), identity orientation, zero velocity:

``compile``
    ``model.xml`` compiles in MuJoCo with and without visual meshes, the two compiled models
    agree on the robot's mass, ``mjx.put_model`` accepts it and (optionally, ``mjx_step``) one
    ``jax.jit(mjx.step)`` runs on the CPU with a finite result. The jitted step is opt-in: its
    XLA compile takes 15-40 s per robot on a 2-core CPU (A1: 17 s, Go2 with condim-6 elliptic
    contacts: 41 s), too slow for ``check all`` by default.
``hold``
    PD at the nominal pose plus the feed-forward that holds it: the joint torques
    ``tau = g(q) - sum_f J_f^T lambda_f`` (Pinocchio, from the meshless model.xml) with
    vertical contact forces ``lambda`` that carry the weight, expressed as a position-target
    offset ``ctrl = q_nominal + tau / kp``. Passes when for the whole run the trunk height
    stays within ``height_tolerance`` (10 %) of nominal, the trunk tilt stays below
    ``max_tilt`` (0.3 rad), the trunk never touches the floor, nothing is NaN or unstable,
    and the feed-forward fits the torque limits (margin ``1 - max|tau_ff| / tau_limit >= 0``).
``zero_action``
    PD alone (``ctrl = q_nominal``). Reports the settled height ratio (the sag a policy must
    correct). Passes when nothing is NaN or unstable and the trunk stays upright (tilt below
    ``max_tilt``) for the first ``upright_seconds`` (1 s). For a robot with ``can_stand:
    false`` (``robot.yaml: stand_note`` says why, e.g. a humanoid whose ankles are an inverted
    pendulum the paper's uniform PD gains cannot hold) only "nothing is NaN or unstable" is
    required: a robot that cannot stand even when held is not expected to stay upright
    without a policy, but its model must still simulate sanely while it falls.

Choices where the task is silent:

* Contact model of the feed-forward: one vertical point force per foot geom (spheres,
  capsules, ...); a box foot (flat sole) gets four vertical point forces at the corners of
  its lowest face, so a flat foot can carry a moment. The forces are the minimum-norm
  solution (pseudo-inverse) of the six floating-base equations, or the bounded least-squares
  solution with all forces >= 0 when the minimum-norm one would pull on the floor; what no
  pushing forces can balance (centre of mass outside the support, e.g. point feet) is reported.
  Horizontal forces are not used (they would need a friction model to be meaningful).
* Diagnosis: the hold test also linearises the closed loop (``mjd_transitionFD``) at the held
  stance after ``settle`` (0.5 s) and reports the growth rate of its least stable mode; when
  the hold fails, it searches the smallest kp factor (1.25 ... 4) that makes the stance
  linearly stable, which tells a gain problem from a model problem.
* Joint springs (``stiffness`` with ``springref``) are part of the feed-forward, so that the
  PD target offset cancels them at the nominal pose.
* Trunk height is the z position of the ``robot.yaml: trunk`` body frame (the free-joint
  body when the trunk is not named). ``final_height_ratio`` is the mean ratio over the last
  ``settle_window`` (0.5 s) of the run (the settled value), ``min_height_ratio`` the minimum
  over the whole run.
* "Unstable": a non-finite state, MuJoCo's bad-acceleration warning (it resets the state
  silently otherwise) or a generalised velocity above ``max_speed`` (100 rad/s or m/s).
* ``check all`` includes held-out robots: they must be physically sane too.
* A robot with ``can_stand: false`` gets ``unstand_seconds`` (0.5 s) of hold (the same
  pass criteria in that window) and no upright requirement in the zero-action test; the
  problems of its feed-forward (CoM off the support, torque limits, target outside ctrlrange:
  why it cannot stand) are notes, not failures.
* Pinocchio and MuJoCo are cross-checked (mass, gravity torques, foot positions); when
  Pinocchio cannot read the model, MuJoCo's own gravity and Jacobians are used and a note
  says so.
"""

from __future__ import annotations

import math
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from .errors import UrmaError
from .registry import Robot, load_model, load_spec


@dataclass
class CheckConfig:
    seconds: float = 10.0          # simulated time of hold and zero-action tests
    unstand_seconds: float = 0.5   # hold time for robots with can_stand: false
    height_tolerance: float = 0.10  # hold: trunk height within +-10 % of nominal
    max_tilt: float = 0.3          # rad, angle between trunk z axis and world z
    upright_seconds: float = 1.0   # zero-action: upright for this long
    settle_window: float = 0.5     # s averaged for final_height_ratio
    max_speed: float = 100.0       # |qvel| above this counts as unstable
    mjx_step: bool = False         # also jit and run one mjx.step on the CPU (15-40 s)
    min_torque_margin: float = 0.0


@dataclass
class TestResult:
    name: str
    passed: bool
    reasons: list[str] = field(default_factory=list)
    metrics: dict[str, Any] = field(default_factory=dict)
    notes: list[str] = field(default_factory=list)

    def to_dict(self) -> dict[str, Any]:
        return {"passed": self.passed, "reasons": list(self.reasons), **self.metrics,
                "notes": list(self.notes)}


@dataclass
class RobotCheck:
    name: str
    passed: bool
    compile: TestResult
    hold: TestResult
    zero_action: TestResult
    can_stand: bool = True
    stand_note: str = ""
    seconds: float = 10.0

    def to_dict(self) -> dict[str, Any]:
        return {
            "name": self.name,
            "passed": self.passed,
            "can_stand": self.can_stand,
            "stand_note": self.stand_note,
            "compile": self.compile.to_dict(),
            "hold": self.hold.to_dict(),
            "zero_action": self.zero_action.to_dict(),
        }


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


@dataclass
class Trace:
    """What one simulated run measured."""

    time: np.ndarray           # [T] s
    height: np.ndarray         # [T] trunk height (m)
    tilt: np.ndarray           # [T] rad
    trunk_contact_time: float | None
    nonfinite_time: float | None
    unstable_time: float | None
    foot_slip: float = 0.0     # largest horizontal foot displacement from the start (m)

    @property
    def ended(self) -> float:
        return float(self.time[-1]) if len(self.time) else 0.0


# --------------------------------------------------------------------------- model helpers

def _mj():
    import mujoco

    return mujoco


def _mjx():
    """mujoco.mjx, imported with its stdout chatter (it prints 'Failed to import warp' when the
    optional Warp backend is absent) swallowed, so that ``--json`` output stays valid JSON."""
    import contextlib
    import io

    with contextlib.redirect_stdout(io.StringIO()):
        from mujoco import mjx
    return mjx


def trunk_body_id(model, robot: Robot) -> int:
    """The body whose height and tilt are judged: robot.yaml ``trunk`` or the free-joint body."""
    mujoco = _mj()
    name = robot.info.get("trunk")
    if isinstance(name, dict):
        name = name.get("body") or name.get("name")
    if name:
        bid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, str(name))
        if bid >= 0:
            return bid
        raise UrmaError(f"trunk body '{name}' is not in model.xml", path=robot.path / "robot.yaml")
    free = [j for j in range(model.njnt) if model.jnt_type[j] == mujoco.mjtJoint.mjJNT_FREE]
    if not free:
        raise UrmaError("model.xml has no free joint", path=robot.model_path)
    return int(model.jnt_bodyid[free[0]])


def actuator_joints(model, robot: Robot) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """For each robot.yaml joint: actuator id, qpos address, dof address (checked by name)."""
    mujoco = _mj()
    act, qadr, dadr = [], [], []
    for name in robot.joints:
        jid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, name)
        if jid < 0:
            raise UrmaError(f"joint '{name}' of robot.yaml is not in model.xml", path=robot.model_path)
        aids = [a for a in range(model.nu)
                if model.actuator_trntype[a] == mujoco.mjtTrn.mjTRN_JOINT and model.actuator_trnid[a, 0] == jid]
        if not aids:
            raise UrmaError(f"joint '{name}' has no actuator in model.xml", path=robot.model_path)
        act.append(aids[0])
        qadr.append(int(model.jnt_qposadr[jid]))
        dadr.append(int(model.jnt_dofadr[jid]))
    return np.array(act), np.array(qadr), np.array(dadr)


def nominal_qpos(model, robot: Robot) -> np.ndarray:
    """qpos of the nominal pose: trunk free joint at (0, 0, nominal_height), upright."""
    mujoco = _mj()
    q = model.qpos0.copy()
    free = [j for j in range(model.njnt) if model.jnt_type[j] == mujoco.mjtJoint.mjJNT_FREE]
    if not free:
        raise UrmaError("model.xml has no free joint", path=robot.model_path)
    a = int(model.jnt_qposadr[free[0]])
    h = robot.info.get("nominal_height")
    if h is None:
        raise UrmaError("robot.yaml has no nominal_height", path=robot.path / "robot.yaml")
    q[a:a + 7] = [0.0, 0.0, float(h), 1.0, 0.0, 0.0, 0.0]
    _, qadr, _ = actuator_joints(model, robot)
    q[qadr] = robot.nominal_qpos
    return q


def foot_geom_ids(model, robot: Robot) -> list[int]:
    mujoco = _mj()
    ids = []
    for f in robot.feet:
        gname = f.get("geom")
        gid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, str(gname)) if gname else -1
        if gid < 0:
            raise UrmaError(f"foot geom '{gname}' (foot {f.get('name')}) is not in model.xml",
                            path=robot.model_path)
        ids.append(gid)
    return ids


def _support_points(model, data, gid: int) -> np.ndarray:
    """World points where a foot geom carries vertical load: its lowest point, or for a box
    the four corners of its lowest face."""
    mujoco = _mj()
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
    mujoco = _mj()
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


# --------------------------------------------------------------------------- feed-forward

def pinocchio_model(model_path: Path):
    """The Pinocchio model (free flyer first) of a model.xml, read from its meshless form."""
    import pinocchio as pin

    spec = load_spec(model_path, visual=False)
    spec.compile()
    xml = spec.to_xml()
    with tempfile.TemporaryDirectory() as tmp:
        p = Path(tmp) / "model.xml"
        p.write_text(xml)
        return pin.buildModelFromMJCF(str(p))


def _pinocchio_gravity_and_jacobians(robot: Robot, model, data, points: list[np.ndarray],
                                     point_bodies: list[int]):
    """Generalised gravity g(q) and vertical point Jacobian rows, both in MuJoCo dof order,
    computed by Pinocchio from the meshless model.xml. Also returns cross-check notes."""
    import pinocchio as pin

    mujoco = _mj()
    pmodel = pinocchio_model(robot.model_path)
    pdata = pmodel.createData()
    pmodel.gravity.linear = np.asarray(model.opt.gravity, dtype=float)

    # MuJoCo joint -> Pinocchio joint by name; Pinocchio has the free-flyer first as well
    nq_ok = pmodel.nv == model.nv
    if not nq_ok:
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
        pj = pmodel.getJointId(name)
        jm = pmodel.joints[pj]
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

    g_pin = pin.computeGeneralizedGravity(pmodel, pdata, q)
    pin.computeJointJacobians(pmodel, pdata, q)
    pin.updateFramePlacements(pmodel, pdata)
    g = g_pin[mj_to_pin_v]
    notes: list[str] = []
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
    return g, np.array(rows), total_mass_pin, notes


def _mujoco_gravity_and_jacobians(model, data, points, point_bodies):
    mujoco = _mj()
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


def compute_feedforward(robot: Robot, model) -> Feedforward:
    """Feed-forward torques (actuator order) that hold the nominal pose with the weight
    distributed over the feet; see the module docstring for the contact model."""
    mujoco = _mj()
    data = mujoco.MjData(model)
    data.qpos[:] = nominal_qpos(model, robot)
    mujoco.mj_kinematics(model, data)
    mujoco.mj_comPos(model, data)
    act, qadr, dadr = actuator_joints(model, robot)
    feet = foot_geom_ids(model, robot)
    notes: list[str] = []
    reasons: list[str] = []

    points, bodies, owner = [], [], []
    for k, gid in enumerate(feet):
        for pt in _support_points(model, data, gid):
            points.append(pt)
            bodies.append(int(model.geom_bodyid[gid]))
            owner.append(k)
    owner = np.array(owner)

    g_mj, rows_mj = _mujoco_gravity_and_jacobians(model, data, points, bodies)
    source = "pinocchio"
    try:
        g, rows, mass_pin, pin_notes = _pinocchio_gravity_and_jacobians(robot, model, data, points, bodies)
        notes += pin_notes
        mass_mj = float(np.sum(model.body_mass))
        if abs(mass_pin - mass_mj) > 1e-3 * max(mass_mj, 1e-9):
            notes.append(f"Pinocchio mass {mass_pin:.4g} kg != MuJoCo {mass_mj:.4g} kg")
        dg = np.max(np.abs(g - g_mj)) if g.size else 0.0
        if dg > 1e-3 * max(1.0, float(np.max(np.abs(g_mj)))):
            notes.append(f"Pinocchio and MuJoCo gravity torques differ by up to {dg:.3g} N m")
        if rows.size and np.max(np.abs(rows - rows_mj)) > 1e-6:
            notes.append("Pinocchio and MuJoCo foot Jacobians differ "
                         f"(max {np.max(np.abs(rows - rows_mj)):.3g})")
    except Exception as exc:  # a model Pinocchio cannot read: keep going with MuJoCo
        g, rows = g_mj, rows_mj
        source = "mujoco"
        notes.append(f"Pinocchio could not be used ({str(exc).splitlines()[0][:120]}); "
                     "feed-forward from MuJoCo gravity and Jacobians")

    # base equations: g_base = J_base^T lambda (the 6 free-joint dofs of the floating base)
    free = [j for j in range(model.njnt) if model.jnt_type[j] == mujoco.mjtJoint.mjJNT_FREE]
    base = np.arange(int(model.jnt_dofadr[free[0]]), int(model.jnt_dofadr[free[0]]) + 6)
    A = rows[:, base].T                      # [6, P]
    lam = solve_contact_forces(A, g[base])
    resid = A @ lam - g[base]
    weight = float(np.sum(model.body_mass) * np.linalg.norm(model.opt.gravity))
    if np.linalg.norm(resid) > 1e-3 * max(weight, 1e-9):
        # the unbalanced moment over the weight is how far the CoM is off the support
        offset = float(np.linalg.norm(resid[3:])) / max(weight, 1e-9)
        root = int(model.jnt_bodyid[free[0]])
        com = data.subtree_com[root, :2] - np.mean(np.array(points)[:, :2], axis=0)
        reasons.append(f"the feet cannot carry the weight with vertical forces: unbalanced "
                       f"{np.linalg.norm(resid[3:]):.3g} N m, i.e. the centre of mass is about "
                       f"{offset * 1000:.0f} mm outside the support (CoM at x {com[0] * 1000:+.0f} mm, "
                       f"y {com[1] * 1000:+.0f} mm from the mean foot position)")
    tau_full = g - rows.T @ lam
    # joint springs: passive force -k (q - springref) is cancelled by the feed-forward too
    for j in range(model.njnt):
        if int(model.jnt_type[j]) in (int(mujoco.mjtJoint.mjJNT_HINGE), int(mujoco.mjtJoint.mjJNT_SLIDE)) \
                and model.jnt_stiffness[j]:
            qa, da = int(model.jnt_qposadr[j]), int(model.jnt_dofadr[j])
            tau_full[da] += model.jnt_stiffness[j] * (data.qpos[qa] - model.qpos_spring[qa])
    tau = tau_full[dadr]
    # unactuated joints must not need torque
    other = np.setdiff1d(np.arange(model.nv), np.r_[base, dadr])
    if other.size and np.max(np.abs(tau_full[other])) > 1e-2:
        notes.append(f"unactuated joints need up to {np.max(np.abs(tau_full[other])):.3g} N m")

    kp = model.actuator_gainprm[act, 0]
    if (kp <= 0).any():
        raise UrmaError("an actuator has kp <= 0 (not a position actuator)", path=robot.model_path)
    limit = _torque_limits(robot, model, act)
    margin = float(1.0 - np.max(np.abs(tau) / limit)) if len(tau) else 1.0
    forces = {}
    for k, f in enumerate(robot.feet):
        forces[str(f.get("name", k))] = float(lam[owner == k].sum())
    return Feedforward(tau=tau, delta_q=tau / kp, torque_limit=limit, margin=margin,
                       foot_forces=forces, weight=weight, source=source, notes=notes, reasons=reasons)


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


def _torque_limits(robot: Robot, model, act: np.ndarray) -> np.ndarray:
    """Actuator force range when limited, else description.yaml torque_limit, else inf."""
    desc = {j.get("name"): j for j in robot.description.get("joints", []) if isinstance(j, dict)}
    out = np.full(len(act), np.inf)
    for k, (a, name) in enumerate(zip(act, robot.joints)):
        lo, hi = model.actuator_forcerange[a]
        if model.actuator_forcelimited[a] and hi > 0:
            out[k] = min(abs(lo), abs(hi))
        elif desc.get(name, {}).get("torque_limit"):
            out[k] = float(desc[name]["torque_limit"])
        else:
            jid = model.actuator_trnid[a, 0]
            lo, hi = model.jnt_actfrcrange[jid]
            if model.jnt_actfrclimited[jid] and hi > 0:
                out[k] = min(abs(lo), abs(hi))
    return out


# --------------------------------------------------------------------------- simulation

def simulate(model, robot: Robot, ctrl: np.ndarray, seconds: float, cfg: CheckConfig) -> Trace:
    """Run the MuJoCo C engine from the nominal state with a constant ctrl."""
    mujoco = _mj()
    data = mujoco.MjData(model)
    data.qpos[:] = nominal_qpos(model, robot)
    data.qvel[:] = 0
    data.ctrl[:] = ctrl
    mujoco.mj_forward(model, data)
    trunk = trunk_body_id(model, robot)
    floor = np.array([model.geom_bodyid[g] == 0 for g in range(model.ngeom)], dtype=bool)
    is_trunk = model.geom_bodyid == trunk
    feet = np.array(foot_geom_ids(model, robot), dtype=int)
    feet_xy0 = data.geom_xpos[feet, :2].copy()
    slip = 0.0
    n = max(1, int(round(seconds / model.opt.timestep)))
    t = np.empty(n + 1)
    h = np.empty(n + 1)
    tilt = np.empty(n + 1)
    t[0], h[0], tilt[0] = 0.0, data.xpos[trunk, 2], math.acos(np.clip(data.xmat[trunk, 8], -1, 1))
    contact_t = nonfinite_t = unstable_t = None
    bad = mujoco.mjtWarning.mjWARN_BADQACC
    # MuJoCo resets a non-finite state to qpos0 and only counts a warning, so check both
    bad_state = (mujoco.mjtWarning.mjWARN_BADQPOS, mujoco.mjtWarning.mjWARN_BADQVEL)
    last = n
    for i in range(1, n + 1):
        mujoco.mj_step(model, data)
        t[i] = data.time
        h[i] = data.xpos[trunk, 2]
        tilt[i] = math.acos(min(1.0, max(-1.0, data.xmat[trunk, 8])))
        if feet.size:
            slip = max(slip, float(np.max(np.abs(data.geom_xpos[feet, :2] - feet_xy0))))
        if data.ncon and contact_t is None:
            g = data.contact.geom
            if ((floor[g[:, 0]] & is_trunk[g[:, 1]]) | (floor[g[:, 1]] & is_trunk[g[:, 0]])).any():
                contact_t = float(data.time)
        if not (np.isfinite(data.qpos).all() and np.isfinite(data.qvel).all()) or \
                any(data.warning[w].number > 0 for w in bad_state):
            nonfinite_t = float(data.time)
            last = i
            break
        if data.warning[bad].number > 0 or np.abs(data.qvel).max() > cfg.max_speed:
            unstable_t = float(data.time)
            last = i
            break
    return Trace(time=t[:last + 1], height=h[:last + 1], tilt=tilt[:last + 1],
                 trunk_contact_time=contact_t, nonfinite_time=nonfinite_t, unstable_time=unstable_t,
                 foot_slip=slip)


def _height_metrics(trace: Trace, nominal: float, cfg: CheckConfig) -> dict[str, float]:
    ratio = trace.height / nominal
    window = trace.time >= trace.ended - cfg.settle_window - 1e-9
    finite = np.isfinite(ratio)
    return {
        "min_height_ratio": round(float(np.min(ratio[finite])), 4) if finite.any() else None,
        "max_height_ratio": round(float(np.max(ratio[finite])), 4) if finite.any() else None,
        "final_height_ratio": round(float(np.mean(ratio[window & finite])), 4) if (window & finite).any() else None,
        "max_tilt": round(float(np.max(trace.tilt[np.isfinite(trace.tilt)])), 4) if np.isfinite(trace.tilt).any() else None,
        "simulated_seconds": round(trace.ended, 4),
        "foot_slip_mm": round(1000 * trace.foot_slip, 2),
        "sink_rate_per_s": _sink_rate(trace, nominal),
    }


def _sink_rate(trace: Trace, nominal: float) -> float | None:
    """Height-ratio change per second over the last second (negative: still sinking)."""
    last = trace.time >= trace.ended - 1.0 - 1e-9
    if last.sum() < 3 or trace.ended < 1.0 or not np.isfinite(trace.height[last]).all():
        return None
    slope = np.polyfit(trace.time[last], trace.height[last] / nominal, 1)[0]
    return round(float(slope), 4)


def _failure_reasons(trace: Trace) -> list[str]:
    out = []
    if trace.nonfinite_time is not None:
        out.append(f"state became NaN/inf at t={trace.nonfinite_time:.3f} s")
    if trace.unstable_time is not None:
        out.append(f"simulation unstable at t={trace.unstable_time:.3f} s")
    return out


# --------------------------------------------------------------------------- the three tests

def check_compile(robot: Robot, cfg: CheckConfig):
    """Returns (TestResult, collision model or None)."""
    reasons, notes, metrics = [], [], {}
    model = None
    t0 = time.perf_counter()
    try:
        model = load_model(robot.model_path, visual=False)
    except UrmaError as exc:
        reasons.append(f"MuJoCo (collision model): {exc}")
    metrics["compile_seconds"] = round(time.perf_counter() - t0, 3)
    try:
        vis = load_model(robot.model_path, visual=True)
        if model is not None:
            m_c, m_v = float(np.sum(model.body_mass)), float(np.sum(vis.body_mass))
            metrics["mass"] = round(m_c, 4)
            if abs(m_c - m_v) > 1e-6 * max(m_c, 1e-9):
                reasons.append(f"visual and collision models differ in mass ({m_v:.4g} vs {m_c:.4g} kg): "
                               "mass must not come from mesh geoms")
    except UrmaError as exc:
        reasons.append(f"MuJoCo (visual model): {exc}")
    if model is not None:
        try:
            actuator_joints(model, robot)
            foot_geom_ids(model, robot)
            trunk_body_id(model, robot)
        except UrmaError as exc:
            reasons.append(str(exc))
        mjx = _mjx()
        try:
            mx = mjx.put_model(model)
        except Exception as exc:
            mx = None
            reasons.append(f"mjx.put_model failed: {type(exc).__name__}: {str(exc).splitlines()[0][:200]}")
        if mx is not None and cfg.mjx_step:
            try:
                import jax

                t0 = time.perf_counter()
                with jax.default_device(jax.devices("cpu")[0]):
                    dx = mjx.make_data(mx)
                    q0 = nominal_qpos(model, robot) if not reasons else model.qpos0
                    dx = dx.replace(qpos=jax.numpy.asarray(q0))
                    dx = jax.jit(mjx.step)(mx, dx)
                    qpos = np.asarray(jax.block_until_ready(dx.qpos))
                metrics["mjx_step_seconds"] = round(time.perf_counter() - t0, 2)
                if not np.isfinite(qpos).all():
                    reasons.append("mjx.step gave a non-finite state")
            except Exception as exc:
                reasons.append(f"mjx.step failed: {type(exc).__name__}: {str(exc).splitlines()[0][:200]}")
        elif mx is not None:
            notes.append("mjx.step not run (put_model only)")
    return TestResult("compile", not reasons, reasons, metrics, notes), model


def check_hold(robot: Robot, model, cfg: CheckConfig) -> TestResult:
    can_stand = bool(robot.info.get("can_stand", True))
    seconds = cfg.seconds if can_stand else min(cfg.seconds, cfg.unstand_seconds)
    nominal = float(robot.info["nominal_height"])
    ff = compute_feedforward(robot, model)
    act, _, _ = actuator_joints(model, robot)
    ctrl = np.zeros(model.nu)
    ctrl[act] = robot.nominal_qpos + ff.delta_q
    reasons = list(ff.reasons) if can_stand else []
    notes = list(ff.notes) + ([] if can_stand else list(ff.reasons))
    lo, hi = model.actuator_ctrlrange[act].T
    limited = model.actuator_ctrllimited[act].astype(bool)
    outside = limited & ((ctrl[act] < lo - 1e-9) | (ctrl[act] > hi + 1e-9))
    if outside.any():  # (for a robot that cannot stand, like the feed-forward's own problems, a note)
        names = [robot.joints[k] for k in np.flatnonzero(outside)]
        (reasons if can_stand else notes).append(f"feed-forward target outside ctrlrange for {', '.join(names[:4])}")
    trace = simulate(model, robot, ctrl, seconds, cfg)
    m = _height_metrics(trace, nominal, cfg)
    m["torque_margin"] = round(ff.margin, 4)
    m["max_feedforward_torque"] = round(float(np.max(np.abs(ff.tau))), 4) if len(ff.tau) else 0.0
    m["foot_forces"] = {k: round(v, 3) for k, v in ff.foot_forces.items()}
    m["feedforward_source"] = ff.source
    if ff.margin < cfg.min_torque_margin:
        k = int(np.argmax(np.abs(ff.tau) / ff.torque_limit))
        (reasons if can_stand else notes).append(f"feed-forward exceeds the torque limit ({robot.joints[k]}: "
                                                 f"{ff.tau[k]:.3g} of {ff.torque_limit[k]:.3g} N m)")
    reasons += _failure_reasons(trace)
    if trace.nonfinite_time is None and trace.unstable_time is None:
        lo_r, hi_r = 1.0 - cfg.height_tolerance, 1.0 + cfg.height_tolerance
        if m["min_height_ratio"] is not None and m["min_height_ratio"] < lo_r:
            i = int(np.argmax(trace.height / nominal < lo_r))
            reasons.append(f"trunk sank to {m['min_height_ratio']:.0%} of nominal height "
                           f"(below {lo_r:.0%} from t={trace.time[i]:.2f} s)")
        if m["max_height_ratio"] is not None and m["max_height_ratio"] > hi_r:
            reasons.append(f"trunk rose to {m['max_height_ratio']:.0%} of nominal height")
        if m["max_tilt"] is not None and m["max_tilt"] > cfg.max_tilt:
            i = int(np.argmax(trace.tilt > cfg.max_tilt))
            reasons.append(f"trunk tilted {m['max_tilt']:.2f} rad (> {cfg.max_tilt} from t={trace.time[i]:.2f} s)")
    if trace.trunk_contact_time is not None:
        reasons.append(f"trunk touched the floor at t={trace.trunk_contact_time:.2f} s")
    rate = m.get("sink_rate_per_s")
    if reasons:
        pass  # a fall explains the slip; no creep note
    elif rate is not None and rate < -0.005:
        notes.append(f"trunk still sinking at the end ({rate:+.1%} of nominal height per s, feet slid "
                     f"{m['foot_slip_mm']:.1f} mm): contact creep or a slow tipping mode")
    elif m["foot_slip_mm"] > 5:
        notes.append(f"feet slid {m['foot_slip_mm']:.1f} mm while holding (soft friction: contact creep)")
    if can_stand and trace.nonfinite_time is None and trace.unstable_time is None:
        growth, mode = stance_growth(model, robot, ctrl)
        m["stance_growth_per_s"] = None if growth is None else round(growth, 4)
        if growth is not None and growth > 0.05:
            msg = (f"the held stance is linearly unstable under PD (mode doubling every "
                   f"{math.log(2) / growth:.2f} s, mostly {', '.join(mode)})")
            if reasons:
                factor = stabilising_kp_factor(robot, model)
                m["stable_kp_factor"] = factor
                msg += (f"; kp x{factor:g} would make it stable" if factor
                        else "; kp x4 does not stabilise it either")
            notes.append(msg)
    if not can_stand:
        notes.append(f"can_stand: false, held {seconds:g} s only: {robot.info.get('stand_note', '')}".rstrip(": "))
    return TestResult("hold", not reasons, reasons, m, notes)


def stance_growth(model, robot: Robot, ctrl: np.ndarray, settle: float = 0.3) -> tuple[float | None, list[str]]:
    """Growth rate (1/s) of the least stable mode of the closed loop linearised at the state
    reached after ``settle`` seconds with constant ``ctrl``, and the dofs that mode moves most.
    None when the robot has already left the stance by then (height off by > 5 %, tilt > 0.1)."""
    mujoco = _mj()
    data = mujoco.MjData(model)
    data.qpos[:] = nominal_qpos(model, robot)
    data.ctrl[:] = ctrl
    mujoco.mj_step(model, data, nstep=max(1, int(round(settle / model.opt.timestep))))
    trunk = trunk_body_id(model, robot)
    h = data.xpos[trunk, 2] / float(robot.info["nominal_height"])
    if not np.isfinite(data.qpos).all() or abs(h - 1.0) > 0.05 or data.xmat[trunk, 8] < math.cos(0.1):
        return None, []
    nx = 2 * model.nv + model.na
    A = np.zeros((nx, nx))
    mujoco.mjd_transitionFD(model, data, 1e-6, 1, A, None, None, None)
    ev, vec = np.linalg.eig(A)
    k = int(np.argmax(np.abs(ev)))
    growth = float(np.log(max(np.abs(ev[k]), 1e-300)) / model.opt.timestep)
    v = np.abs(vec[:model.nv, k])
    base = ["x", "y", "z", "roll", "pitch", "yaw"]
    names = []
    for i in np.argsort(-v)[:3]:
        j = int(model.dof_jntid[i])
        if model.jnt_type[j] == mujoco.mjtJoint.mjJNT_FREE:
            names.append(f"trunk {base[i - int(model.jnt_dofadr[j])]}")
        else:
            names.append(mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_JOINT, j))
    return growth, names


def stabilising_kp_factor(robot: Robot, model, factors=(1.25, 1.5, 2.0, 3.0, 4.0)) -> float | None:
    """Smallest factor on every actuator's kp (and its matching feed-forward) that makes the
    held stance linearly stable (growth < 0.05/s), or None."""
    act, _, _ = actuator_joints(model, robot)
    for f in factors:
        m = _copy_model(model)
        m.actuator_gainprm[:, 0] *= f
        m.actuator_biasprm[:, 1] *= f
        ff = compute_feedforward(robot, m)
        ctrl = np.zeros(m.nu)
        ctrl[act] = robot.nominal_qpos + ff.delta_q
        growth = stance_growth(m, robot, ctrl)[0]
        if growth is not None and growth < 0.05:
            return f
    return None


def _copy_model(model):
    """An independent MjModel (MjModel.__copy__ copies every buffer: mj_copyModel)."""
    import copy

    return copy.copy(model)


def check_zero_action(robot: Robot, model, cfg: CheckConfig) -> TestResult:
    can_stand = bool(robot.info.get("can_stand", True))
    nominal = float(robot.info["nominal_height"])
    act, _, _ = actuator_joints(model, robot)
    ctrl = np.zeros(model.nu)
    ctrl[act] = robot.nominal_qpos
    trace = simulate(model, robot, ctrl, cfg.seconds, cfg)
    m = _height_metrics(trace, nominal, cfg)
    reasons = _failure_reasons(trace)
    window = min(cfg.upright_seconds, cfg.seconds)
    early = trace.time <= window + 1e-9
    notes = []
    if not can_stand:  # PD alone cannot hold it even with the feed-forward: only numerics are judged
        notes.append("can_stand: false: only NaN/instability judged (falling is expected)")
    elif trace.tilt[early].max() > cfg.max_tilt:
        i = int(np.argmax(trace.tilt > cfg.max_tilt))
        reasons.append(f"trunk tilted over {cfg.max_tilt} rad at t={trace.time[i]:.2f} s "
                       f"(must stay upright for {window:g} s)")
    if trace.trunk_contact_time is not None:
        notes.append(f"trunk touched the floor at t={trace.trunk_contact_time:.2f} s")
    if reasons:
        try:
            ff = compute_feedforward(robot, model)
            k = int(np.argmax(np.abs(ff.delta_q)))
            notes.append(f"PD alone must deflect {robot.joints[k]} by {ff.delta_q[k]:+.2f} rad "
                         f"(tau {ff.tau[k]:+.3g} N m / kp {ff.tau[k] / ff.delta_q[k]:.3g}) to carry the weight")
        except Exception:  # the diagnosis is optional
            pass
    m["settled_height_ratio"] = m["final_height_ratio"]
    return TestResult("zero_action", not reasons, reasons, m, notes)


def _start_notes(robot: Robot, model) -> list[str]:
    """How the nominal start looks: foot gap/penetration, integrator, armature."""
    mujoco = _mj()
    data = mujoco.MjData(model)
    data.qpos[:] = nominal_qpos(model, robot)
    mujoco.mj_kinematics(model, data)
    notes = []
    bottoms = [geom_bottom(model, data, g) for g in foot_geom_ids(model, robot)]
    if bottoms:
        lo, hi = min(bottoms), max(bottoms)
        if lo < -2e-3 or hi > 5e-3:
            notes.append(f"at nominal_height the feet are {-hi * 1000:.1f}..{-lo * 1000:.1f} mm into the floor "
                         "(negative: above it)")
    _, _, dadr = actuator_joints(model, robot)
    if np.min(model.dof_armature[dadr]) <= 0:
        notes.append("some actuated joints have no armature")
    names = {0: "euler", 1: "rk4", 2: "implicit", 3: "implicitfast"}
    integ = names.get(int(model.opt.integrator), str(model.opt.integrator))
    if integ not in ("implicitfast", "implicit"):
        notes.append(f"integrator is {integ} (implicitfast recommended)")
    return notes


def check_robot(robot: Robot, cfg: CheckConfig | None = None) -> RobotCheck:
    cfg = cfg or CheckConfig()
    can_stand = bool(robot.info.get("can_stand", True))
    note = str(robot.info.get("stand_note", "") or "")
    comp, model = check_compile(robot, cfg)
    if model is None or not comp.passed and any("not in model.xml" in r or "no actuator" in r for r in comp.reasons):
        skipped = ["not run: the model did not compile"]
        hold = TestResult("hold", False, skipped, {"min_height_ratio": None, "final_height_ratio": None,
                                                    "torque_margin": None})
        zero = TestResult("zero_action", False, skipped, {"min_height_ratio": None, "final_height_ratio": None})
    else:
        try:
            comp.notes += _start_notes(robot, model)
            hold = check_hold(robot, model, cfg)
        except UrmaError as exc:
            hold = TestResult("hold", False, [str(exc)], {"min_height_ratio": None, "final_height_ratio": None,
                                                          "torque_margin": None})
        try:
            zero = check_zero_action(robot, model, cfg)
        except UrmaError as exc:
            zero = TestResult("zero_action", False, [str(exc)],
                              {"min_height_ratio": None, "final_height_ratio": None})
    passed = comp.passed and hold.passed and zero.passed
    return RobotCheck(robot.name, passed, comp, hold, zero, can_stand, note, cfg.seconds)


__all__ = ["pinocchio_model", "CheckConfig", "TestResult", "RobotCheck", "Feedforward", "Trace", "check_robot",
           "check_compile", "check_hold", "check_zero_action", "compute_feedforward", "simulate",
           "nominal_qpos"]
