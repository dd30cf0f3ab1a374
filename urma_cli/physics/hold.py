"""Holding the nominal pose in MuJoCo: the one hold run, stiffened gains, stance stability.

:func:`simulate` is the hold test's run: the MuJoCo C engine from the nominal state (trunk at
the nominal height, upright, zero velocity) with a constant ``ctrl``, recording the trunk height
and tilt, trunk-floor contact, foot slip, and where the run stopped being sane. ``urma check``'s
hold (PD + feed-forward) and zero-action (PD alone) tests judge its :class:`Trace`, and so does
``urma add-robot``'s diagnosis of a robot that falls (10x stiffer PD without torque limits,
:func:`stiffened`, judged by :func:`stays_up`).

"Unstable": a non-finite state, MuJoCo's bad-acceleration warning (it resets the state silently
otherwise) or a generalised velocity above ``max_speed`` (100 rad/s or m/s); the run stops there.

:func:`stance_growth` linearises the closed loop (``mjd_transitionFD``) at the held stance and
reports the growth rate of its least stable mode; :func:`stabilising_kp_factor` searches the
smallest kp factor that makes the stance linearly stable (a gain problem, not a model problem).
"""

from __future__ import annotations

import copy
import math
from dataclasses import dataclass

import mujoco
import numpy as np

from .stance import Stance, foot_geom_ids, nominal_ctrl, nominal_qpos, trunk_body_id
from .statics import PinocchioReading, feedforward

MAX_SPEED = 100.0  # |qvel| above this counts as unstable
STABLE_GROWTH = 0.05  # 1/s: a mode growing slower than this counts as stable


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

    @property
    def failed(self) -> bool:
        """The state became non-finite or unstable (the run stopped there)."""
        return self.nonfinite_time is not None or self.unstable_time is not None


def simulate(model, stance: Stance, ctrl: np.ndarray, seconds: float, max_speed: float = MAX_SPEED) -> Trace:
    """Run the MuJoCo C engine from the nominal state with a constant ctrl (see the module
    docstring). One Python step per physics step: the run needs every state (one robot)."""
    data = mujoco.MjData(model)
    data.qpos[:] = nominal_qpos(model, stance)
    data.qvel[:] = 0
    data.ctrl[:] = ctrl
    mujoco.mj_forward(model, data)
    trunk = trunk_body_id(model, stance)
    floor = np.array([model.geom_bodyid[g] == 0 for g in range(model.ngeom)], dtype=bool)
    is_trunk = model.geom_bodyid == trunk
    feet = np.array(foot_geom_ids(model, stance), dtype=int)
    feet_xy0 = data.geom_xpos[feet, :2].copy()
    slip = 0.0
    n = max(1, int(round(seconds / model.opt.timestep)))
    t, h, tilt = np.empty(n + 1), np.empty(n + 1), np.empty(n + 1)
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
        if data.warning[bad].number > 0 or np.abs(data.qvel).max() > max_speed:
            unstable_t = float(data.time)
            last = i
            break
    return Trace(time=t[:last + 1], height=h[:last + 1], tilt=tilt[:last + 1],
                 trunk_contact_time=contact_t, nonfinite_time=nonfinite_t, unstable_time=unstable_t,
                 foot_slip=slip)


def stays_up(trace: Trace, min_height_ratio: float = 0.5, max_tilt_deg: float = 25.0) -> bool:
    """The run ended sane with the trunk above ``min_height_ratio`` of its start height and
    tilted less than ``max_tilt_deg``: a coarse "did not fall", judged on the final state only
    (the hold test proper judges the whole run against the nominal height)."""
    return bool(not trace.failed and trace.height[-1] > min_height_ratio * trace.height[0]
                and np.degrees(trace.tilt[-1]) < max_tilt_deg)


def stiffened(model, kp: float = 1.0, kd: float = 1.0, force_limits: bool = True):
    """An independent copy of ``model`` (``MjModel.__copy__`` copies every buffer) with every
    position actuator's kp and kd scaled, and optionally without actuator force limits."""
    m = copy.copy(model)
    m.actuator_gainprm[:, 0] *= kp
    m.actuator_biasprm[:, 1] *= kp
    m.actuator_biasprm[:, 2] *= kd
    if not force_limits:
        m.actuator_forcelimited[:] = 0
    return m


def stance_growth(model, stance: Stance, ctrl: np.ndarray, settle: float = 0.3) -> tuple[float | None, list[str]]:
    """Growth rate (1/s) of the least stable mode of the closed loop linearised at the state
    reached after ``settle`` seconds with constant ``ctrl``, and the dofs that mode moves most.
    None when the robot has already left the stance by then (height off by > 5 %, tilt > 0.1)."""
    data = mujoco.MjData(model)
    data.qpos[:] = nominal_qpos(model, stance)
    data.ctrl[:] = ctrl
    mujoco.mj_step(model, data, nstep=max(1, int(round(settle / model.opt.timestep))))
    trunk = trunk_body_id(model, stance)
    h = data.xpos[trunk, 2] / float(stance.height)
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


def stabilising_kp_factor(model, stance: Stance, pin: PinocchioReading,
                          factors=(1.25, 1.5, 2.0, 3.0, 4.0)) -> float | None:
    """Smallest factor on every actuator's kp (and its matching feed-forward) that makes the
    held stance linearly stable (growth < :data:`STABLE_GROWTH`), or None."""
    for f in factors:
        m = stiffened(model, kp=f)
        ctrl = nominal_ctrl(m, stance, feedforward(m, stance, pin).delta_q)
        growth = stance_growth(m, stance, ctrl)[0]
        if growth is not None and growth < STABLE_GROWTH:
            return f
    return None
