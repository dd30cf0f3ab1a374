"""One verdict: ``add-robot`` decides ``can_stand`` with the very test ``urma check`` runs.

The robot folder being written (all files, ``can_stand: true`` until the verdict) is checked with
:func:`urma_cli.check.check_robot` and the default :class:`~urma_cli.check.CheckConfig` (the
10 s hold with the feed-forward, the zero-action test, compile), exactly as ``urma check`` runs
it. It stands when the hold and zero-action tests pass. When they fail and the gains are ours to
choose (not a paper robot, no ``--kp``), the alternatives are tried in order, each a full
check: kp (and kd) raised by the factor that brings the feed-forward target inside ctrlrange,
by the factor that makes the held stance linearly stable (``check``'s own search), then 2x and
4x (at most :data:`MAX_KP_FACTOR`, kp at most the scaffold's ``GRAVITY_KP_MAX``, kd at most
its bound), never when the feed-forward exceeds the torque limits or the
centre of mass is off the support (no gain fixes those). Otherwise ``can_stand: false`` with the
computed reason: the check's first failure, and whether 10x stiffer PD without torque limits
holds the pose for a second (a gain problem) or not (a model problem), for two-legged robots on
soles the inverted-pendulum numbers (:func:`stiff_hold`: ``urma check``'s hold run,
:func:`urma_cli.physics.hold.simulate`, with stiffened gains). A robot on two point feet is
``can_stand: false`` even when it holds: its support is a line, statically unstable in pitch.
With the verdict written, the
check is run once more as ``urma check`` will run it (for ``can_stand: false`` a 0.5 s hold and
only numerics in the zero-action test) and its result is reported, so the two commands agree.
When add-robot chose the pose itself, a failed verdict is followed by its other heuristic poses
(:mod:`.pipeline`), each judged by :func:`decide` the same way.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..check import CheckConfig, check_robot, compute_feedforward, robot_stance
from ..physics.hold import simulate, stays_up, stiffened
from ..physics.stance import actuator_joints, nominal_ctrl
from ..registry import Robot, load_model, load_robot
from .scaffold import GRAVITY_KP_MAX
from .structure import Structure

MAX_KP_FACTOR = 4.0
STIFF_SECONDS = 1.0


@dataclass
class Verdict:
    can_stand: bool
    note: str
    check: object  # urma_cli.check.RobotCheck of the folder as written (what `urma check` reports)
    kp_factor: float = 1.0  # gains raised by this factor so that the check passes
    tried: list[float] = field(default_factory=list)  # kp factors tried and failed

    def summary(self) -> dict:
        c = self.check
        return {"stood": self.can_stand, "seconds": c.seconds, "check_passed": bool(c.passed),
                "kp_factor": self.kp_factor, "tried_kp_factors": list(self.tried),
                "hold": {k: c.hold.metrics.get(k) for k in ("min_height_ratio", "final_height_ratio", "max_tilt",
                                                            "simulated_seconds", "torque_margin")},
                "reasons": [*c.compile.reasons, *c.hold.reasons, *c.zero_action.reasons]}


def run_check(folder: Path):
    """``urma check FOLDER`` (default configuration) on a robot folder."""
    return check_robot(load_robot(folder), CheckConfig())


def _ctrl_factor(folder: Path) -> float | None:
    """kp factor that brings ``q_nominal + tau_ff / kp`` inside ctrlrange (5 % margin)."""
    robot = load_robot(folder)
    model = load_model(robot.model_path)
    ff = compute_feedforward(robot, model)
    act, _, _ = actuator_joints(model, robot_stance(robot))
    lo, hi = model.actuator_ctrlrange[act].T
    q, dq = robot.nominal_qpos, ff.delta_q
    room = np.where(dq > 0, hi - q, q - lo)
    limited = model.actuator_ctrllimited[act].astype(bool) & (np.abs(dq) > 0)
    if not limited.any() or np.all(np.abs(dq[limited]) <= room[limited]):
        return None
    if np.any(room[limited] <= 0):
        return None  # the nominal pose is at the bound: no gain helps
    return float(1.05 * np.max(np.abs(dq[limited]) / room[limited]))


def _hopeless(check) -> bool:
    """Failures no gain can fix: torque limits, CoM off the support, a model that blew up."""
    text = " ".join(check.hold.reasons + check.zero_action.reasons)
    return any(w in text for w in ("exceeds the torque limit", "cannot carry the weight", "NaN", "unstable"))


def kp_factors(folder: Path, check, kp: float) -> list[float]:
    """The gain factors worth trying, ascending, at most three (kp stays <= the scaffold's
    GRAVITY_KP_MAX)."""
    if _hopeless(check):
        return []
    top = min(MAX_KP_FACTOR, GRAVITY_KP_MAX / kp) if kp > 0 else 1.0
    ctrl = _ctrl_factor(folder)  # below it the target stays outside ctrlrange
    wanted = [f for f in (ctrl, check.hold.metrics.get("stable_kp_factor"), 2.0, MAX_KP_FACTOR) if f]
    out = sorted({round(float(f), 3) for f in wanted if max(1.0, ctrl or 1.0) <= f <= top} - {1.0})
    return out[:3]


def stands(check) -> bool:
    return bool(check.compile.passed and check.hold.passed and check.zero_action.passed)


def decide(folder: Path, st: Structure, kp: float, tune: bool,
           regain: Callable[[float], None], explain: bool = True) -> Verdict:
    """The verdict for the robot folder ``folder`` (written with ``can_stand: true``).
    ``regain(f)`` rewrites model.xml and control.yaml with the gains times ``f`` (1 restores).
    Without ``explain`` a robot that cannot stand gets only the check's first failure as its
    note (add-robot trying other poses; :func:`fall_note` explains the one it keeps)."""
    check = run_check(folder)
    tried: list[float] = []
    if not stands(check) and tune and not point_biped(st):  # (a line support stays false anyway)
        for f in kp_factors(folder, check, kp):
            regain(f)
            attempt = run_check(folder)
            if stands(attempt):
                return _standing(attempt, st, f, tried)
            tried.append(f)
        if tried:
            regain(1.0)
    if stands(check):
        return _standing(check, st, 1.0, tried)
    note = fall_note(check, folder, st, kp, tried) if explain else first_reason(check)
    return Verdict(False, note, check, 1.0, tried)


def _held(check) -> str:
    m = check.hold.metrics
    return (f"urma check's {m.get('simulated_seconds', check.seconds):g} s hold (PD + feed-forward: height "
            f"{m.get('min_height_ratio', 0):.0%}..{m.get('max_height_ratio', 0):.0%} of nominal, tilt <= "
            f"{m.get('max_tilt', 0):.3g} rad)")


def _standing(check, st: Structure, factor: float, tried: list[float]) -> Verdict:
    raised = f" with kp x{factor:g}" if factor != 1.0 else ""
    if point_biped(st):  # a line support: statically unstable in pitch
        note = (f"point feet: the support is the line between them, statically unstable in pitch (held "
                f"{_held(check)}{raised}, but a line support tips over without a policy)")
        return Verdict(False, note, check, factor, tried)
    return Verdict(True, f"holds the nominal pose in {_held(check)}{raised}", check, factor, tried)


def point_biped(st: Structure) -> bool:
    return len(st.feet) < 3 and all(f.geom.kind == "sphere" for f in st.feet)


def first_reason(check) -> str:
    """The check's first failure (compile, hold, zero-action), ``failed`` without one."""
    reasons = [*check.compile.reasons, *check.hold.reasons, *check.zero_action.reasons]
    return reasons[0] if reasons else "failed"


def fall_note(check, folder: Path, st: Structure, kp: float, tried: list[float]) -> str:
    """``stand_note`` of a robot that cannot stand: the check's first failure, the gains tried,
    and why (:func:`stiff_hold` on ``folder`` as written, point feet, the inverted pendulum)."""
    first = first_reason(check)
    also = f"; kp x{', x'.join(f'{f:g}' for f in tried)} tried: no better" if tried else ""
    if point_biped(st):
        why = "; point feet cannot balance statically"
    else:
        why = ("; stands with 10x stiffer PD: statically unstable at these gains (needs the policy)"
               if stiff_hold(load_robot(folder)) else "; falls even with 10x stiffer PD")
    return f"fails urma check's {check.seconds:g} s hold ({first}){also}{why}{pendulum_note(st, kp)}"


def stiff_hold(robot: Robot, seconds: float = STIFF_SECONDS) -> bool:
    """PD alone, 10x stiffer (kp and kd) and without torque limits, holds the nominal pose for
    ``seconds``: the model can stand, the gains cannot hold it. It is ``urma check``'s hold run
    (:func:`urma_cli.physics.hold.simulate`) on the stiffened model, judged by
    :func:`~urma_cli.physics.hold.stays_up` (the run stays sane, the trunk ends above half its
    start height and tilted less than 25 deg): a coarser question than the hold test's 10 % band
    (does the robot stay up at all), asked of a robot that already failed it."""
    stance = robot_stance(robot)
    m = stiffened(load_model(robot.model_path, visual=False), kp=10.0, kd=10.0, force_limits=False)
    return stays_up(simulate(m, stance, nominal_ctrl(m, stance), seconds))


def pendulum_note(st: Structure, kp: float) -> str:
    """Why PD alone cannot hold a two-legged robot on its soles: over its ankles it is an
    inverted pendulum whose gravity stiffness ``m g h_com`` (N m/rad, ``h_com`` the CoM height
    above the floor) the ankle pitch PD of the stance legs (``n_legs * kp``) must exceed."""
    if len(st.feet) != 2 or any(f.geom.kind == "sphere" for f in st.feet):
        return ""
    m = sum(b.mass for b in st.bodies)
    com = sum(b.mass * (W[:3, :3] @ b.com + W[:3, 3]) for b, W in zip(st.bodies, st.world)) / m
    h = float(com[2] + st.nominal_height)
    need = m * 9.81 * h
    return (f"; inverted pendulum over the ankles: holding it needs an ankle stiffness of "
            f"m g h_com = {m:.3g} kg x 9.81 x {h:.3g} m = {need:.0f} N m/rad ({need / 2:.0f} per ankle) "
            f"but kp is {kp:g} (the paper's uniform gains; the policy must balance)"
            if need / 2 > kp else "")
