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

The physics is :mod:`urma_cli.physics`: the feed-forward and its contact model in
:mod:`~urma_cli.physics.statics`, the run both tests judge, "unstable", and the stance's linear
stability in :mod:`~urma_cli.physics.hold`. This module reads the registry robot, runs them and
judges. Choices where the task is silent:

* Diagnosis: the hold test also linearises the closed loop at the held stance after 0.3 s and
  reports the growth rate of its least stable mode; when the hold fails, it searches the
  smallest kp factor (1.25 ... 4) that makes the stance linearly stable, which tells a gain
  problem from a model problem.
* Trunk height is the z position of the ``robot.yaml: trunk`` body frame (the free-joint
  body when the trunk is not named). ``final_height_ratio`` is the mean ratio over the last
  ``settle_window`` (0.5 s) of the run (the settled value), ``min_height_ratio`` the minimum
  over the whole run.
* ``check all`` includes held-out robots: they must be physically sane too.
* A robot with ``can_stand: false`` gets ``unstand_seconds`` (0.5 s) of hold (the same
  pass criteria in that window) and no upright requirement in the zero-action test; the
  problems of its feed-forward (CoM off the support, torque limits, target outside ctrlrange:
  why it cannot stand) are notes, not failures.
"""

from __future__ import annotations

import contextlib
import io
import math
import time
from dataclasses import dataclass, field
from typing import Any

import mujoco
import numpy as np

from .errors import UrmaError
from .physics.hold import Trace, simulate, stabilising_kp_factor, stance_growth
from .physics.stance import Stance, actuator_joints, foot_geom_ids, nominal_ctrl, nominal_qpos, trunk_body_id
from .physics.statics import Feedforward, PinocchioReading, feedforward, geom_bottom, read_pinocchio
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


# --------------------------------------------------------------------------- the registry robot

def robot_stance(robot: Robot) -> Stance:
    """The stance of a registry robot (its robot.yaml and description.yaml)."""
    return Stance.from_record(robot.info, robot.description, robot.path)


def robot_pinocchio(robot: Robot) -> PinocchioReading:
    """Pinocchio's model of the robot's meshless model.xml (or why it cannot be read)."""
    try:
        spec = load_spec(robot.model_path, visual=False)
    except UrmaError as exc:
        return PinocchioReading(None, str(exc))
    return read_pinocchio(spec)


def compute_feedforward(robot: Robot, model) -> Feedforward:
    """:func:`urma_cli.physics.statics.feedforward` of a registry robot in ``model`` (its
    model.xml compiled, possibly with other gains)."""
    return feedforward(model, robot_stance(robot), robot_pinocchio(robot))


def _can_stand(robot: Robot) -> bool:
    return robot.info.can_stand


def _mjx():
    """mujoco.mjx, imported with its stdout chatter (it prints 'Failed to import warp' when the
    optional Warp backend is absent) swallowed, so that ``--json`` output stays valid JSON."""
    with contextlib.redirect_stdout(io.StringIO()):
        from mujoco import mjx
    return mjx


# --------------------------------------------------------------------------- metrics

def _height_metrics(trace: Trace, nominal: float, cfg: CheckConfig) -> dict[str, float]:
    ratio = trace.height / nominal
    window = trace.time >= trace.ended - cfg.settle_window - 1e-9
    finite = np.isfinite(ratio)
    return {
        "min_height_ratio": round(float(np.min(ratio[finite])), 4) if finite.any() else None,
        "max_height_ratio": round(float(np.max(ratio[finite])), 4) if finite.any() else None,
        "final_height_ratio": round(float(np.mean(ratio[window & finite])), 4) if (window & finite).any() else None,
        "max_tilt": (round(float(np.max(trace.tilt[np.isfinite(trace.tilt)])), 4)
                     if np.isfinite(trace.tilt).any() else None),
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


# --------------------------------------------------------------------------- compile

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
        stance = robot_stance(robot)
        try:
            actuator_joints(model, stance)
            foot_geom_ids(model, stance)
            trunk_body_id(model, stance)
        except UrmaError as exc:
            reasons.append(str(exc))
        _check_mjx(model, stance, cfg, reasons, notes, metrics)
    return TestResult("compile", not reasons, reasons, metrics, notes), model


def _check_mjx(model, stance: Stance, cfg: CheckConfig, reasons: list[str], notes: list[str],
               metrics: dict[str, Any]) -> None:
    """``mjx.put_model`` and, with ``cfg.mjx_step``, one jitted ``mjx.step`` on the CPU."""
    mjx = _mjx()
    try:
        mx = mjx.put_model(model)
    except Exception as exc:
        reasons.append(f"mjx.put_model failed: {type(exc).__name__}: {str(exc).splitlines()[0][:200]}")
        return
    if not cfg.mjx_step:
        notes.append("mjx.step not run (put_model only)")
        return
    try:
        import jax

        t0 = time.perf_counter()
        with jax.default_device(jax.devices("cpu")[0]):
            dx = mjx.make_data(mx)
            q0 = nominal_qpos(model, stance) if not reasons else model.qpos0
            dx = dx.replace(qpos=jax.numpy.asarray(q0))
            dx = jax.jit(mjx.step)(mx, dx)
            qpos = np.asarray(jax.block_until_ready(dx.qpos))
        metrics["mjx_step_seconds"] = round(time.perf_counter() - t0, 2)
        if not np.isfinite(qpos).all():
            reasons.append("mjx.step gave a non-finite state")
    except Exception as exc:
        reasons.append(f"mjx.step failed: {type(exc).__name__}: {str(exc).splitlines()[0][:200]}")


# --------------------------------------------------------------------------- hold

def _feedforward_problems(model, stance: Stance, ff: Feedforward, ctrl: np.ndarray, cfg: CheckConfig) -> list[str]:
    """What keeps the feed-forward from holding: its own reasons (CoM off the support), a target
    outside ctrlrange, a torque beyond the limits."""
    problems = list(ff.reasons)
    act, _, _ = actuator_joints(model, stance)
    lo, hi = model.actuator_ctrlrange[act].T
    limited = model.actuator_ctrllimited[act].astype(bool)
    outside = limited & ((ctrl[act] < lo - 1e-9) | (ctrl[act] > hi + 1e-9))
    if outside.any():
        names = [stance.joints[k] for k in np.flatnonzero(outside)]
        problems.append(f"feed-forward target outside ctrlrange for {', '.join(names[:4])}")
    if ff.margin < cfg.min_torque_margin:
        k = int(np.argmax(np.abs(ff.tau) / ff.torque_limit))
        problems.append(f"feed-forward exceeds the torque limit ({stance.joints[k]}: "
                        f"{ff.tau[k]:.3g} of {ff.torque_limit[k]:.3g} N m)")
    return problems


def _hold_reasons(trace: Trace, m: dict[str, Any], nominal: float, cfg: CheckConfig) -> list[str]:
    """The run's failures: NaN / unstable, height out of the band, tilt, trunk on the floor."""
    reasons = _failure_reasons(trace)
    if not trace.failed:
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
    return reasons


def _creep_note(m: dict[str, Any]) -> list[str]:
    """A held robot whose trunk still sinks or whose feet slid (a fall explains the slip)."""
    rate = m.get("sink_rate_per_s")
    if rate is not None and rate < -0.005:
        return [f"trunk still sinking at the end ({rate:+.1%} of nominal height per s, feet slid "
                f"{m['foot_slip_mm']:.1f} mm): contact creep or a slow tipping mode"]
    if m["foot_slip_mm"] > 5:
        return [f"feet slid {m['foot_slip_mm']:.1f} mm while holding (soft friction: contact creep)"]
    return []


def _stability_note(model, stance: Stance, pin: PinocchioReading, ctrl: np.ndarray, failed: bool,
                    m: dict[str, Any]) -> list[str]:
    """The held stance's least stable mode when it grows; for a failed hold, the kp factor
    that would make it stable (metrics ``stance_growth_per_s``, ``stable_kp_factor``)."""
    growth, mode = stance_growth(model, stance, ctrl)
    m["stance_growth_per_s"] = None if growth is None else round(growth, 4)
    if growth is None or growth <= 0.05:
        return []
    msg = (f"the held stance is linearly unstable under PD (mode doubling every "
           f"{math.log(2) / growth:.2f} s, mostly {', '.join(mode)})")
    if failed:
        factor = stabilising_kp_factor(model, stance, pin)
        m["stable_kp_factor"] = factor
        msg += (f"; kp x{factor:g} would make it stable" if factor
                else "; kp x4 does not stabilise it either")
    return [msg]


def check_hold(robot: Robot, model, cfg: CheckConfig) -> TestResult:
    """The hold test (module docstring): PD + feed-forward at the nominal pose."""
    can_stand = _can_stand(robot)
    seconds = cfg.seconds if can_stand else min(cfg.seconds, cfg.unstand_seconds)
    nominal = float(robot.info.nominal_height)
    stance, pin = robot_stance(robot), robot_pinocchio(robot)
    ff = feedforward(model, stance, pin)
    ctrl = nominal_ctrl(model, stance, ff.delta_q)
    problems = _feedforward_problems(model, stance, ff, ctrl, cfg)
    # (for a robot that cannot stand, the feed-forward's problems are why: notes)
    reasons = problems if can_stand else []
    notes = list(ff.notes) + ([] if can_stand else problems)
    trace = simulate(model, stance, ctrl, seconds, cfg.max_speed)
    m = _height_metrics(trace, nominal, cfg)
    m["torque_margin"] = round(ff.margin, 4)
    m["max_feedforward_torque"] = round(float(np.max(np.abs(ff.tau))), 4) if len(ff.tau) else 0.0
    m["foot_forces"] = {k: round(v, 3) for k, v in ff.foot_forces.items()}
    m["feedforward_source"] = ff.source
    reasons += _hold_reasons(trace, m, nominal, cfg)
    if not reasons:
        notes += _creep_note(m)
    if can_stand and not trace.failed:
        notes += _stability_note(model, stance, pin, ctrl, bool(reasons), m)
    if not can_stand:
        notes.append(f"can_stand: false, held {seconds:g} s only: {robot.info.stand_note}".rstrip(": "))
    return TestResult("hold", not reasons, reasons, m, notes)


# --------------------------------------------------------------------------- zero action

def check_zero_action(robot: Robot, model, cfg: CheckConfig) -> TestResult:
    """The zero-action test (module docstring): PD alone at the nominal pose."""
    can_stand = _can_stand(robot)
    nominal = float(robot.info.nominal_height)
    stance = robot_stance(robot)
    trace = simulate(model, stance, nominal_ctrl(model, stance), cfg.seconds, cfg.max_speed)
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


# --------------------------------------------------------------------------- the robot

def _start_notes(robot: Robot, model) -> list[str]:
    """How the nominal start looks: foot gap/penetration, integrator, armature."""
    stance = robot_stance(robot)
    data = mujoco.MjData(model)
    data.qpos[:] = nominal_qpos(model, stance)
    mujoco.mj_kinematics(model, data)
    notes = []
    bottoms = [geom_bottom(model, data, g) for g in foot_geom_ids(model, stance)]
    if bottoms:
        lo, hi = min(bottoms), max(bottoms)
        if lo < -2e-3 or hi > 5e-3:
            notes.append(f"at nominal_height the feet are {-hi * 1000:.1f}..{-lo * 1000:.1f} mm into the floor "
                         "(negative: above it)")
    _, _, dadr = actuator_joints(model, stance)
    if np.min(model.dof_armature[dadr]) <= 0:
        notes.append("some actuated joints have no armature")
    names = {0: "euler", 1: "rk4", 2: "implicit", 3: "implicitfast"}
    integ = names.get(int(model.opt.integrator), str(model.opt.integrator))
    if integ not in ("implicitfast", "implicit"):
        notes.append(f"integrator is {integ} (implicitfast recommended)")
    return notes


def _not_run(name: str, reason: str, hold: bool) -> TestResult:
    metrics = {"min_height_ratio": None, "final_height_ratio": None}
    if hold:
        metrics["torque_margin"] = None
    return TestResult(name, False, [reason], metrics)


def check_robot(robot: Robot, cfg: CheckConfig | None = None) -> RobotCheck:
    cfg = cfg or CheckConfig()
    note = robot.info.stand_note
    comp, model = check_compile(robot, cfg)
    if model is None or not comp.passed and any("not in model.xml" in r or "no actuator" in r for r in comp.reasons):
        hold = _not_run("hold", "not run: the model did not compile", hold=True)
        zero = _not_run("zero_action", "not run: the model did not compile", hold=False)
    else:
        try:
            comp.notes += _start_notes(robot, model)
            hold = check_hold(robot, model, cfg)
        except UrmaError as exc:
            hold = _not_run("hold", str(exc), hold=True)
        try:
            zero = check_zero_action(robot, model, cfg)
        except UrmaError as exc:
            zero = _not_run("zero_action", str(exc), hold=False)
    passed = comp.passed and hold.passed and zero.passed
    return RobotCheck(robot.name, passed, comp, hold, zero, _can_stand(robot), note, cfg.seconds)


__all__ = ["CheckConfig", "TestResult", "RobotCheck", "check_robot", "check_compile", "check_hold",
           "check_zero_action", "compute_feedforward", "robot_stance", "robot_pinocchio"]
