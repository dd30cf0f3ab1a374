"""Domain randomisation: the ranges of ``robots/<name>/randomization.yaml`` and their sampling.

The file's groups (written by ``urma add-robot`` from ``templates/<morphology>.yaml``) are
``terrain, trunk, feet, joints, control, control_unseen, delay, pushes, initial_state,
observation_noise, observation_dropout``, each with ``enabled`` and ranges ``[lo, hi]``; a
missing group or key is the SPEC §7 value, the default of its field in the record
:class:`urma_cli.robot_records.Randomization` (read once by ``registry.load_robot``). A group is
sampled only when it is enabled both in the file and in :class:`~urma_cli.env.config.EnvConfig`;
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
    commands are resampled with EnvConfig.command_resample_prob and at every reset;
  * a strength ``s`` in [0, 1] (``EnvConfig.randomization_strength``, the trainer's
    ``--randomize-ramp``) moves everything towards the nominal robot, which it is at ``s = 0``:
    a sampled parameter is ``nominal + s * (draw - nominal)`` (the contact stiffness and
    damping, which have no nominal value in MuJoCo's direct form, ``mid + s * (draw - mid)``
    about their range's midpoint ``mid``; the action delay ``round(s * draw)``), and
    :func:`scaled` narrows the per-episode and per-step groups (pushes, initial state, noise,
    dropout), whose ranges are centred on the nominal state, to ``s`` times their width and
    scales their magnitudes (push probability, noise scales, dropout probabilities) by ``s``.
    Measured: the midpoints themselves are not nominal, the joints group's (friction loss 0.33,
    damping 0.1, stiffness 0.25) made a policy trained without them fall in 88 % of Go2
    episodes;
  * ``EnvConfig.randomized_part`` (``urma eval --randomize-part``) sends the sampled values of
    the :data:`SEEN_PARAMETERS` to the physics and the descriptions (``both``, the paper), to
    the physics only (``physics``: the descriptions show the nominal robot) or to the
    descriptions only (``descriptions``: the physics is the nominal robot's); see
    :func:`split_seen`.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, fields, replace

import numpy as np

from urma_cli.robot_records import RANDOMIZATION_GROUPS, Randomization

# groups drawn per episode or per step, with ranges centred on the nominal state
EPISODE_GROUPS = ("pushes", "initial_state", "observation_noise", "observation_dropout")

# the sampled parameters that the descriptions show (sampling.describe; SPEC §3)
SEEN_PARAMETERS = ("nominal", "torque_limit", "velocity_limit", "range_lo", "range_hi", "damping", "armature",
                   "stiffness", "friction", "kp", "kd", "sigma_a", "added_mass")


def _check_strength(strength: float) -> float:
    s = float(strength)
    if not 0.0 <= s <= 1.0:
        raise ValueError(f"randomisation strength must be in [0, 1] (got {strength})")
    return s


def scaled(rec: Randomization, strength: float) -> Randomization:
    """``rec`` with its :data:`EPISODE_GROUPS` at randomisation strength ``strength`` in [0, 1]
    (module docs): their ranges keep the midpoint and ``strength`` times their width, their
    scalar magnitudes are multiplied by ``strength``; switches, modes and the parameter groups
    (interpolated from nominal in :func:`sample_parameters`) stay as written."""
    s = _check_strength(strength)
    if s == 1.0:
        return rec

    def narrow(value):
        if isinstance(value, (bool, str)):
            return value
        if isinstance(value, (int, float)):
            return value * s
        if isinstance(value, tuple) and len(value) == 2 and all(isinstance(v, (int, float)) for v in value):
            lo, hi = value
            mid, half = 0.5 * (lo + hi), 0.5 * s * (hi - lo)
            return (mid - half, mid + half)
        return value  # e.g. the push modes

    groups = {}
    for name in EPISODE_GROUPS:
        group = rec.group(name)
        groups[name] = replace(group, **{f.name: narrow(getattr(group, f.name)) for f in fields(group)
                                         if f.name != "enabled"})
    return replace(rec, **groups)


@dataclass(frozen=True)
class RandomizationSpec:
    """One robot's randomisation ranges (its record), with the EnvConfig switches folded in."""

    resample_probability: float
    ranges: Randomization
    active: Mapping[str, bool]
    strength: float = 1.0  # parameters nominal + strength * (draw - nominal); module docs
    part: str = "both"     # EnvConfig.randomized_part: where the seen parameters go (split_seen)

    @classmethod
    def from_robot(cls, robot, cfg) -> RandomizationSpec:
        rec: Randomization = robot.randomization
        active = {name: rec.group(name).enabled and cfg.group_on(name) for name in RANDOMIZATION_GROUPS}
        prob = cfg.randomization_resample_prob if rec.resample_probability is None else rec.resample_probability
        strength = _check_strength(cfg.randomization_strength)
        return cls(resample_probability=float(prob), ranges=scaled(rec, strength), active=active, strength=strength,
                   part=cfg.randomized_part)

    def on(self, group: str) -> bool:
        return self.active[group]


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
    r = spec.ranges
    ones = np.ones(n)
    # terrain
    if spec.on("terrain"):
        p["ground_friction"] = _u(rng, r.terrain.friction, n)
        p["contact_stiffness"] = _u(rng, r.terrain.contact_stiffness, n)
        p["contact_damping"] = _u(rng, r.terrain.contact_damping, n)
        p["gravity"] = _u(rng, r.terrain.gravity, n)
    else:
        p["ground_friction"] = ones * nom.friction_ground
        p["contact_stiffness"] = ones * np.nan  # nan: keep the model's solref
        p["contact_damping"] = ones * np.nan
        p["gravity"] = ones * nom.gravity
    # trunk
    if spec.on("trunk"):
        p["added_mass"] = _u(rng, r.trunk.added_mass, n)
        p["added_mass"] = np.maximum(p["added_mass"], -0.5 * nom.trunk_mass)
        p["com_shift"] = _u(rng, r.trunk.com_shift, (n, 3))
    else:
        p["added_mass"] = np.zeros(n)
        p["com_shift"] = np.zeros((n, 3))
    # feet
    p["foot_scale"] = _u(rng, r.feet.size_scale, (n, F)) if spec.on("feet") else np.ones((n, F))
    # joints (seen)
    tile = lambda v: np.broadcast_to(v, (n, J)).copy()  # noqa: E731
    if spec.on("joints"):
        g = r.joints
        p["torque_limit"] = nom.torque_limit * _u(rng, g.torque_limit_scale, (n, J))
        p["velocity_limit"] = nom.velocity_limit * _u(rng, g.velocity_limit_scale, (n, J))
        p["nominal"] = nom.nominal + _u(rng, g.nominal_offset, (n, J))
        lo = nom.range_lo + _u(rng, g.range_offset, (n, J))
        hi = nom.range_hi + _u(rng, g.range_offset, (n, J))
        hi = np.maximum(hi, lo + 0.01)
        p["range_lo"], p["range_hi"] = lo, hi
        p["damping"] = _u(rng, g.damping, (n, J))
        p["armature"] = _u(rng, g.armature, (n, J))
        p["stiffness"] = _u(rng, g.stiffness, (n, J))
        p["friction"] = _u(rng, g.friction_loss, (n, J))
    else:
        for k in ("torque_limit", "velocity_limit", "nominal", "range_lo", "range_hi", "damping",
                  "armature", "stiffness", "friction"):
            p[k] = tile(getattr(nom, k))
    # control (seen): kp, kd are per joint arrays [n, J] (offset is per env)
    if spec.on("control"):
        p["kp"] = np.maximum(nom.kp + _u(rng, r.control.kp_offset, n)[:, None], 0.1 * nom.kp)
        p["kd"] = np.maximum(nom.kd + _u(rng, r.control.kd_offset, n)[:, None], 0.0)
        p["sigma_a"] = np.maximum(nom.sigma_a + _u(rng, r.control.sigma_a_offset, n), 1e-3)
    else:
        p["kp"], p["kd"], p["sigma_a"] = tile(nom.kp), tile(nom.kd), ones * nom.sigma_a
    # control (unseen)
    if spec.on("control_unseen"):
        g = r.control_unseen
        p["trunk_mass_scale"] = _u(rng, g.trunk_mass_scale, n)
        p["kp_scale"] = _u(rng, g.kp_scale, (n, J))
        p["kd_scale"] = _u(rng, g.kd_scale, (n, J))
        p["strength"] = _u(rng, g.motor_strength_scale, (n, J))
        p["joint_offset"] = _u(rng, g.joint_position_offset, (n, J))
    else:
        p["trunk_mass_scale"] = ones.copy()
        p["kp_scale"], p["kd_scale"], p["strength"] = np.ones((n, J)), np.ones((n, J)), np.ones((n, J))
        p["joint_offset"] = np.zeros((n, J))
    if spec.on("delay"):
        lo, hi = r.delay.action_delay_steps
        p["delay"] = rng.integers(int(lo), int(hi) + 1, size=n)
    else:
        p["delay"] = np.zeros(n, dtype=np.int64)
    return p if spec.strength == 1.0 else _toward_nominal(p, n, nom, spec)


def nominal_parameters(n: int, nom: Nominal, spec: RandomizationSpec) -> dict[str, np.ndarray]:
    """The parameters of ``n`` environments of the nominal robot (every group off)."""
    return sample_parameters(None, n, nom, replace(spec, active=dict.fromkeys(spec.active, False), strength=1.0))


def split_seen(p: dict[str, np.ndarray], nom: Nominal, spec: RandomizationSpec):
    """(what the physics gets, what the descriptions show) of the sampled parameters ``p``:
    both ``p`` (``spec.part`` "both"), or ``p`` with its :data:`SEEN_PARAMETERS` put back to the
    nominal robot's on the descriptions' side ("physics") or on the physics' side ("descriptions")."""
    if spec.part == "both":
        return p, p
    base = nominal_parameters(len(p["sigma_a"]), nom, spec)
    mixed = {**p, **{k: base[k] for k in SEEN_PARAMETERS}}
    return (p, mixed) if spec.part == "physics" else (mixed, p)


def _toward_nominal(p: dict[str, np.ndarray], n: int, nom: Nominal, spec: RandomizationSpec) -> dict[str, np.ndarray]:
    """The draws ``p`` moved towards the nominal values at ``spec.strength`` (module docs)."""
    s = spec.strength
    base = nominal_parameters(n, nom, spec)
    for key in ("contact_stiffness", "contact_damping"):  # nan = the model's solref: no nominal value
        base[key] = np.full(n, 0.5 * sum(getattr(spec.ranges.terrain, key)))
    out = {k: base[k] + s * (v - base[k]) for k, v in p.items() if k != "delay"}
    out["delay"] = np.floor(s * p["delay"] + 0.5).astype(np.int64)
    return out


def observation_noise_rows(specs: list[RandomizationSpec], envs_per_robot: int) -> tuple[np.ndarray, np.ndarray]:
    """Per-row observation noise scales [B, 4] (q, qdot, angular velocity, gravity) and dropout
    probabilities [B, 2] (joint, foot) of ``envs_per_robot`` rows per robot; 0 where off."""
    n = envs_per_robot
    scale = np.zeros((n * len(specs), 4))
    prob = np.zeros((n * len(specs), 2))
    for i, spec in enumerate(specs):
        rows = slice(i * n, (i + 1) * n)
        if spec.on("observation_noise"):
            g = spec.ranges.observation_noise
            scale[rows] = [float(g.joint_position), float(g.joint_velocity), float(g.angular_velocity),
                           float(g.gravity)]
        if spec.on("observation_dropout"):
            g = spec.ranges.observation_dropout
            prob[rows] = [float(g.joint_probability), float(g.foot_probability)]
    return scale, prob
