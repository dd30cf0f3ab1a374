"""Static per-robot data the environment needs, read once from a robot's folder.

Everything here is numbers from ``robot.yaml``, ``description.yaml``, ``control.yaml`` and
``rewards.yaml``; no robot has code of its own.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from urma_cli.errors import UrmaError
from urma_cli.registry import REWARD_TERMS, Robot

from .randomization import Nominal
from .task import TaskStatic

MORPH_GROUP = {"quadruped": 0, "biped": 1, "humanoid": 1, "hexapod": 2, "other": 2}


@dataclass
class RobotTable:
    name: str
    J: int
    F: int
    morph_group: int
    foot_observations: bool
    joint_position: np.ndarray   # [J, 3] trunk frame, nominal pose
    joint_axis: np.ndarray       # [J, 3]
    child_joints: np.ndarray     # [J]
    foot_position: np.ndarray    # [F, 3]
    bbox_min: np.ndarray         # [3]
    bbox_size: np.ndarray        # [3]
    size: np.ndarray             # [3] L, W, H
    nominal: Nominal
    coefficients: np.ndarray     # [14] REWARD_TERMS order
    curriculum_steps: float
    nominal_height: float
    height_termination: bool
    min_height: float
    pairs: np.ndarray            # [P, 2] foot indices (left, right)


def _arr(values, n, what, path):
    a = np.asarray(values, dtype=np.float64)
    if a.ndim == 0:
        a = np.full(n, float(a))
    if a.shape != (n,):
        raise UrmaError(f"{what} must be a number or a list of {n}", path=path)
    return a


def _pairs(robot: Robot, feet: list[str]) -> np.ndarray:
    """robot.yaml's symmetry pairs as foot indices [P, 2] (a name, or an index into feet)."""
    idx = [[f if isinstance(f, int) else feet.index(f) for f in pair] for pair in robot.info.symmetry_pairs]
    return np.array(idx, dtype=np.int64).reshape(-1, 2)


def build_table(robot: Robot, physics) -> RobotTable:
    """Read a robot's static arrays; ``physics`` (RobotPhysics) gives model-side nominal values."""
    path = robot.path
    desc = robot.description
    J = len(robot.joints)
    jd = desc.joints  # robot.yaml's order (registry.load_robot checks it)
    col = lambda key: np.array([float(getattr(j, key)) for j in jd])  # noqa: E731
    feet = [f.name for f in robot.feet]
    foot_position = np.array([f.position for f in desc.feet], dtype=np.float64).reshape(-1, 3)
    bmin = np.asarray(desc.bbox.min, dtype=np.float64)
    bmax = np.asarray(desc.bbox.max, dtype=np.float64)
    ctrl = robot.control
    kp = _arr(ctrl.kp, J, "kp", path / "control.yaml")
    kd = _arr(ctrl.kd, J, "kd", path / "control.yaml")
    rng = np.array([[float(v) for v in j.range] for j in jd])
    m = physics.model
    nominal = Nominal(
        kp=kp, kd=kd, sigma_a=float(ctrl.sigma_a),
        torque_limit=col("torque_limit"), velocity_limit=col("velocity_limit"),
        nominal=np.asarray(robot.nominal_qpos, dtype=np.float64),
        range_lo=rng[:, 0], range_hi=rng[:, 1],
        damping=col("damping"), armature=col("armature"), stiffness=col("stiffness"), friction=col("friction"),
        mass=float(desc.mass), trunk_mass=physics.trunk_mass0, n_feet=len(feet),
        friction_ground=float(m.geom_friction[physics.floor_geom, 0]),
        solref=(float(m.geom_solref[physics.floor_geom, 0]), float(m.geom_solref[physics.floor_geom, 1])),
        gravity=float(-m.opt.gravity[2]),
    )
    coefs = robot.rewards.coefficients
    term = robot.info.termination
    h_nom = float(robot.info.nominal_height)
    return RobotTable(
        name=robot.name, J=J, F=len(feet), morph_group=MORPH_GROUP.get(robot.morphology, 2),
        foot_observations=robot.info.foot_observations,
        joint_position=np.array([j.position for j in jd], dtype=np.float64).reshape(J, 3),
        joint_axis=np.array([j.axis for j in jd], dtype=np.float64).reshape(J, 3),
        child_joints=col("child_joints"),
        foot_position=foot_position,
        bbox_min=bmin, bbox_size=np.maximum(bmax - bmin, 1e-6),
        size=np.asarray(desc.size, dtype=np.float64),
        nominal=nominal,
        coefficients=np.array([float(coefs[t]) for t in REWARD_TERMS]),
        curriculum_steps=float(robot.rewards.curriculum_steps),
        nominal_height=h_nom, height_termination=term.kind == "height", min_height=term.height_limit(h_nom),
        pairs=_pairs(robot, feet),
    )


def padded_sizes(tables: list[RobotTable]) -> tuple[int, int, int]:
    """(J_max, F_max, P_max) of a batch: most joints, feet (at least 1) and foot pairs (at least 1)."""
    return (max(t.J for t in tables), max(max(t.F for t in tables), 1), max(max(len(t.pairs) for t in tables), 1))


def batch_static(tables: list[RobotTable], envs_per_robot: int, curriculum_scale: float = 1.0) -> TaskStatic:
    """The per-robot constants of ``envs_per_robot`` rows per robot (rows grouped by robot, in
    the order of ``tables``), padded to :func:`padded_sizes` (numpy)."""
    J, F, P = padded_sizes(tables)
    n = envs_per_robot
    B = n * len(tables)
    s = TaskStatic(
        joint_mask=np.zeros((B, J), bool), foot_real=np.zeros((B, F), bool), foot_mask=np.zeros((B, F), bool),
        pair_left=np.zeros((B, P), np.int64), pair_right=np.zeros((B, P), np.int64),
        pair_mask=np.zeros((B, P), bool), coefficients=np.zeros((B, len(REWARD_TERMS))),
        curriculum_steps=np.zeros(B), nominal_height=np.zeros(B), height_kind=np.zeros(B, bool),
        min_height=np.zeros(B))
    for i, t in enumerate(tables):
        rows = slice(i * n, (i + 1) * n)
        s.joint_mask[rows, :t.J] = True
        s.foot_real[rows, :t.F] = True
        s.foot_mask[rows, :t.F] = t.foot_observations
        p = len(t.pairs)
        if p:
            s.pair_left[rows, :p] = t.pairs[:, 0]
            s.pair_right[rows, :p] = t.pairs[:, 1]
            s.pair_mask[rows, :p] = True
        s.coefficients[rows] = t.coefficients
        s.curriculum_steps[rows] = t.curriculum_steps * curriculum_scale
        s.nominal_height[rows] = t.nominal_height
        s.height_kind[rows] = t.height_termination
        s.min_height[rows] = t.min_height
    return s
