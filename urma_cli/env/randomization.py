"""Domain randomisation: the ranges of ``robots/<name>/randomization.yaml`` and their sampling.

The file's groups (written by ``urma add-robot`` from ``templates/<morphology>.yaml``) are
``terrain, trunk, feet, joints, control, control_unseen, delay, pushes, initial_state,
observation_noise, observation_dropout``, each with ``enabled`` and ranges ``[lo, hi]``; a
missing group or key falls back to the SPEC §7 value in :data:`DEFAULTS`. A group is sampled
only when it is enabled both in the file and in :class:`~urma_cli.env.config.EnvConfig`;
otherwise the nominal value (``description.yaml`` / ``control.yaml``) is used.

Choices where SPEC is silent:
  * ranges are sampled uniformly, independently per environment (and per joint / foot for
    per-joint quantities; the joint range ends move independently, the range is kept >= 0.01);
  * damping, armature, stiffness and friction loss are sampled as absolute values;
  * ``trunk.added_mass`` is seen (the description's total mass includes it),
    ``control_unseen.trunk_mass_scale`` then scales the trunk mass without the policy seeing it;
  * the motor strength and the unseen kp/kd scales are per joint; the effective actuator gains
    are kp_seen * kp_scale * strength, kd_seen * kd_scale * strength, and the force range
    +- torque_limit * strength;
  * the ground friction is written to every geom (MuJoCo mixes friction by max), the contact
    stiffness/damping as direct solref (-stiffness, -damping) to every geom;
  * the joint velocity limit is enforced by clipping the joint velocities after each policy
    step (MuJoCo has no velocity limit);
  * the action delay holds the previous policy action for one step; delays above 1 act as 1;
  * pushes act on the horizontal (x, y) trunk velocity in the world frame, each push picks
    ``set`` or ``add`` uniformly from ``modes``; ``pushes.probability`` is per step;
  * initial state: joint positions nominal x U(joint_position_scale) per joint, clipped to the
    range; roll/pitch/yaw, joint and trunk velocities uniform; the trunk starts at the nominal
    height, lifted so that no geom penetrates the floor;
  * parameters (all groups above except noise/dropout/pushes/initial state) are resampled per
    environment with ``resample_probability`` per step, and once when the env is created;
    commands are resampled with EnvConfig.command_resample_prob and at every reset.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from urma_cli.errors import UrmaError

DEFAULTS: dict[str, dict[str, Any]] = {
    "terrain": {"friction": [0.001, 2.0], "contact_stiffness": [500.0, 1500.0],
                "contact_damping": [30.0, 130.0], "gravity": [8.81, 10.81]},
    "trunk": {"added_mass": [-0.8, 0.8], "com_shift": [-0.0025, 0.0025]},
    "feet": {"size_scale": [0.97, 1.03]},
    "joints": {"torque_limit_scale": [0.5, 1.5], "velocity_limit_scale": [0.85, 1.15],
               "nominal_offset": [-0.01, 0.01], "range_offset": [-0.05, 0.05],
               "damping": [0.0, 0.2], "armature": [0.009, 0.02], "stiffness": [0.0, 0.5],
               "friction_loss": [0.0, 0.65]},
    "control": {"kp_offset": [-3.0, 3.0], "kd_offset": [-0.1, 0.1], "sigma_a_offset": [-0.03, 0.03]},
    "control_unseen": {"trunk_mass_scale": [0.75, 1.25], "kp_scale": [0.75, 1.25],
                       "kd_scale": [0.75, 1.25], "motor_strength_scale": [0.75, 1.25],
                       "joint_position_offset": [-0.05, 0.05]},
    "delay": {"action_delay_steps": [0, 1]},
    "pushes": {"probability": 0.002, "modes": ["set", "add"], "velocity": [-1.0, 1.0]},
    "initial_state": {"roll_pitch": [-np.pi / 16, np.pi / 16], "yaw": [-np.pi, np.pi],
                      "joint_position_scale": [0.5, 1.5], "joint_velocity": [-0.5, 0.5],
                      "trunk_linear_velocity": [-0.5, 0.5], "trunk_angular_velocity": [-0.5, 0.5]},
    "observation_noise": {"joint_position": 0.01, "joint_velocity": 1.5, "angular_velocity": 0.2,
                          "gravity": 0.05},
    "observation_dropout": {"joint_probability": 0.05, "foot_probability": 0.05},
}


@dataclass
class RandomizationSpec:
    """One robot's randomisation ranges, with the EnvConfig switches folded in."""

    resample_probability: float
    groups: dict[str, dict[str, Any]]
    active: dict[str, bool]

    @classmethod
    def from_robot(cls, robot, cfg) -> "RandomizationSpec":
        raw = robot.randomization or {}
        path = robot.path / "randomization.yaml"
        if not isinstance(raw, dict):
            raise UrmaError("randomization.yaml must be a mapping of groups", path=path)
        if "randomization" in raw and isinstance(raw["randomization"], dict):
            raw = raw["randomization"]
        groups: dict[str, dict[str, Any]] = {}
        active: dict[str, bool] = {}
        for name, defaults in DEFAULTS.items():
            g = raw.get(name, {}) or {}
            if not isinstance(g, dict):
                raise UrmaError(f"group '{name}' must be a mapping", path=path)
            merged = {**defaults, **{k: v for k, v in g.items() if k != "enabled"}}
            for k, v in merged.items():
                if isinstance(defaults.get(k), list) and k != "modes":
                    if not (isinstance(v, (list, tuple)) and len(v) == 2):
                        raise UrmaError(f"{name}.{k} must be a range [lo, hi]", path=path)
                    lo, hi = float(v[0]), float(v[1])
                    if hi < lo:
                        raise UrmaError(f"{name}.{k} has lo > hi", path=path)
                    merged[k] = (lo, hi)
            groups[name] = merged
            active[name] = bool(g.get("enabled", True)) and cfg.group_on(name)
        prob = float(raw.get("resample_probability", cfg.randomization_resample_prob))
        return cls(resample_probability=prob, groups=groups, active=active)

    def on(self, group: str) -> bool:
        return self.active[group]

    def get(self, group: str, key: str):
        return self.groups[group][key]


def _u(rng: np.random.Generator, rng_range, shape):
    lo, hi = rng_range
    return rng.uniform(lo, hi, size=shape)


@dataclass
class Nominal:
    """Nominal (un-randomised) per-robot values the sampler starts from."""

    kp: np.ndarray            # [J]
    kd: np.ndarray            # [J]
    sigma_a: float
    torque_limit: np.ndarray  # [J]
    velocity_limit: np.ndarray
    nominal: np.ndarray
    range_lo: np.ndarray
    range_hi: np.ndarray
    damping: np.ndarray
    armature: np.ndarray
    stiffness: np.ndarray
    friction: np.ndarray
    mass: float               # total
    trunk_mass: float
    n_feet: int
    friction_ground: float
    solref: tuple[float, float]
    gravity: float


# keys of the sampled parameter dictionary, with their per-env shape kind
PARAM_KEYS = (
    "ground_friction", "contact_stiffness", "contact_damping", "gravity",        # [n]
    "added_mass", "com_shift", "foot_scale",                                     # [n], [n,3], [n,F]
    "torque_limit", "velocity_limit", "nominal", "range_lo", "range_hi",         # [n,J]
    "damping", "armature", "stiffness", "friction",                              # [n,J]
    "kp", "kd", "sigma_a",                                                       # [n] (seen)
    "trunk_mass_scale", "kp_scale", "kd_scale", "strength", "joint_offset",      # [n], [n,J]...
    "delay",                                                                     # [n] int
)


def sample_parameters(rng: np.random.Generator, n: int, nom: Nominal, spec: RandomizationSpec) -> dict[str, np.ndarray]:
    """Sample the model/control parameters of ``n`` environments of one robot.

    Returns seen and unseen values; the env applies the physical ones to the per-environment
    MjModel copies and rebuilds the descriptions from the seen ones.
    """
    J = nom.nominal.shape[0]
    F = nom.n_feet
    p: dict[str, np.ndarray] = {}
    ones = np.ones(n)
    # terrain
    if spec.on("terrain"):
        p["ground_friction"] = _u(rng, spec.get("terrain", "friction"), n)
        p["contact_stiffness"] = _u(rng, spec.get("terrain", "contact_stiffness"), n)
        p["contact_damping"] = _u(rng, spec.get("terrain", "contact_damping"), n)
        p["gravity"] = _u(rng, spec.get("terrain", "gravity"), n)
    else:
        p["ground_friction"] = ones * nom.friction_ground
        p["contact_stiffness"] = ones * np.nan  # nan: keep the model's solref
        p["contact_damping"] = ones * np.nan
        p["gravity"] = ones * nom.gravity
    # trunk
    if spec.on("trunk"):
        p["added_mass"] = _u(rng, spec.get("trunk", "added_mass"), n)
        p["added_mass"] = np.maximum(p["added_mass"], -0.5 * nom.trunk_mass)
        p["com_shift"] = _u(rng, spec.get("trunk", "com_shift"), (n, 3))
    else:
        p["added_mass"] = np.zeros(n)
        p["com_shift"] = np.zeros((n, 3))
    # feet
    p["foot_scale"] = _u(rng, spec.get("feet", "size_scale"), (n, F)) if spec.on("feet") else np.ones((n, F))
    # joints (seen)
    tile = lambda v: np.broadcast_to(v, (n, J)).copy()  # noqa: E731
    if spec.on("joints"):
        g = "joints"
        p["torque_limit"] = nom.torque_limit * _u(rng, spec.get(g, "torque_limit_scale"), (n, J))
        p["velocity_limit"] = nom.velocity_limit * _u(rng, spec.get(g, "velocity_limit_scale"), (n, J))
        p["nominal"] = nom.nominal + _u(rng, spec.get(g, "nominal_offset"), (n, J))
        lo = nom.range_lo + _u(rng, spec.get(g, "range_offset"), (n, J))
        hi = nom.range_hi + _u(rng, spec.get(g, "range_offset"), (n, J))
        hi = np.maximum(hi, lo + 0.01)
        p["range_lo"], p["range_hi"] = lo, hi
        p["damping"] = _u(rng, spec.get(g, "damping"), (n, J))
        p["armature"] = _u(rng, spec.get(g, "armature"), (n, J))
        p["stiffness"] = _u(rng, spec.get(g, "stiffness"), (n, J))
        p["friction"] = _u(rng, spec.get(g, "friction_loss"), (n, J))
    else:
        for k in ("torque_limit", "velocity_limit", "nominal", "range_lo", "range_hi", "damping",
                  "armature", "stiffness", "friction"):
            p[k] = tile(getattr(nom, k))
    # control (seen): kp, kd are per joint arrays [n, J] (offset is per env)
    if spec.on("control"):
        p["kp"] = np.maximum(nom.kp + _u(rng, spec.get("control", "kp_offset"), n)[:, None], 0.1 * nom.kp)
        p["kd"] = np.maximum(nom.kd + _u(rng, spec.get("control", "kd_offset"), n)[:, None], 0.0)
        p["sigma_a"] = np.maximum(nom.sigma_a + _u(rng, spec.get("control", "sigma_a_offset"), n), 1e-3)
    else:
        p["kp"], p["kd"], p["sigma_a"] = tile(nom.kp), tile(nom.kd), ones * nom.sigma_a
    # control (unseen)
    if spec.on("control_unseen"):
        g = "control_unseen"
        p["trunk_mass_scale"] = _u(rng, spec.get(g, "trunk_mass_scale"), n)
        p["kp_scale"] = _u(rng, spec.get(g, "kp_scale"), (n, J))
        p["kd_scale"] = _u(rng, spec.get(g, "kd_scale"), (n, J))
        p["strength"] = _u(rng, spec.get(g, "motor_strength_scale"), (n, J))
        p["joint_offset"] = _u(rng, spec.get(g, "joint_position_offset"), (n, J))
    else:
        p["trunk_mass_scale"] = ones.copy()
        p["kp_scale"], p["kd_scale"], p["strength"] = np.ones((n, J)), np.ones((n, J)), np.ones((n, J))
        p["joint_offset"] = np.zeros((n, J))
    if spec.on("delay"):
        lo, hi = spec.get("delay", "action_delay_steps")
        p["delay"] = rng.integers(int(lo), int(hi) + 1, size=n)
    else:
        p["delay"] = np.zeros(n, dtype=np.int64)
    return p


def observation_noise_rows(specs: list[RandomizationSpec], envs_per_robot: int) -> tuple[np.ndarray, np.ndarray]:
    """Per-row observation noise scales [B, 4] (q, qdot, angular velocity, gravity) and dropout
    probabilities [B, 2] (joint, foot) of ``envs_per_robot`` rows per robot; 0 where off."""
    n = envs_per_robot
    scale = np.zeros((n * len(specs), 4))
    prob = np.zeros((n * len(specs), 2))
    for i, spec in enumerate(specs):
        rows = slice(i * n, (i + 1) * n)
        if spec.on("observation_noise"):
            g = spec.groups["observation_noise"]
            scale[rows] = [float(g["joint_position"]), float(g["joint_velocity"]),
                           float(g["angular_velocity"]), float(g["gravity"])]
        if spec.on("observation_dropout"):
            g = spec.groups["observation_dropout"]
            prob[rows] = [float(g["joint_probability"]), float(g["foot_probability"])]
    return scale, prob
