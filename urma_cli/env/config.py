"""Configuration of the batched multi-robot environment.

Every randomisation group switches on and off here (``EnvConfig.evaluation()`` switches all of
them off); the ranges themselves are per robot data in ``robots/<name>/randomization.yaml``
(see :mod:`urma_cli.env.randomization`). A group runs only when it is on both here and in the
robot's file (``enabled: true``).
"""

from __future__ import annotations

import math
import os
from dataclasses import dataclass, fields, replace

from urma_cli.errors import UrmaError
from urma_cli.robot_records import RANDOMIZATION_GROUPS

# Observation value used for dropped (missing) observations: "set to 0" (paper, SPEC §7).
# `urma eval --drop feet` writes this into the foot observations.
MISSING = 0.0

# The randomisation groups an EnvConfig can switch: the groups of randomization.yaml, in its
# order (robot_records.RANDOMIZATION_GROUPS; the commands read it, parse_groups and
# check_groups there without importing this package and MuJoCo with it):
#   terrain             ground friction, contact stiffness/damping, gravity      (unseen)
#   trunk               added trunk mass (seen), CoM shift (unseen)
#   feet                foot geom size (unseen)
#   joints              torque/velocity limits, nominal, range, damping, armature, stiffness, friction (seen)
#   control             kp, kd, sigma_a offsets (seen)
#   control_unseen      trunk mass, kp, kd, motor strength scales, joint position offsets (unseen)
#   delay               action delay of 0 or 1 policy step
#   pushes              trunk velocity set or added
#   initial_state       random orientation, joint positions and velocities
#   observation_noise, observation_dropout
GROUPS = RANDOMIZATION_GROUPS

# The groups that change MjModel parameters (every environment then has its own model copy).
MODEL_GROUPS = ("terrain", "trunk", "feet", "joints", "control", "control_unseen")

# Where a sampled *seen* parameter (one the descriptions show: randomization.SEEN_PARAMETERS)
# goes: "both" (SPEC §3, the paper: the physics, and the descriptions show it), "physics" (the
# descriptions keep the nominal robot's value) or "descriptions" (the physics keeps it). The
# last two tell a policy's falls from reading the descriptions apart from the physics
# (`urma eval --randomize-part`); unseen parameters are randomised as usual in all three.
RANDOMIZED_PARTS = ("both", "physics", "descriptions")


def check_randomized_part(part: str, option: str = "--randomize-part") -> None:
    """Refuse a ``part`` that is not one of :data:`RANDOMIZED_PARTS`, naming ``option``."""
    if part not in RANDOMIZED_PARTS:
        raise UrmaError(f"{option} must be one of {', '.join(RANDOMIZED_PARTS)} (got {part!r})")


@dataclass(frozen=True)
class EnvConfig:
    """Options of :class:`urma_cli.env.MultiRobotEnv` (defaults: SPEC §1, §6, §7)."""

    envs_per_robot: int = 16
    threads: int = 0                  # physics threads; 0 = all CPU cores
    timestep: float = 0.005           # MuJoCo timestep (s)
    substeps: int = 4                 # physics steps per policy step (policy at 50 Hz)
    episode_steps: int = 1000         # 20 s; then `truncated`
    command_resample_prob: float = 0.002
    randomization_resample_prob: float = 0.002  # default when randomization.yaml gives none
    curriculum: bool = True           # penalty ramp min(t/T, 1); False = final coefficients
    curriculum_scale: float = 1.0     # multiplies every robot's ramp length T (rewards.yaml)
    reward_clip: bool = True          # the step's reward clipped at 0 from below (SPEC §6); False: signed
    fall_penalty: float = 0.0         # subtracted from the reward of a step that ends in a fall (paper: 0)
    # > 0: the tracking terms T1, T2 follow the command at most this much per second per component
    # (m/s or rad/s per s; the observation keeps the raw command); 0, the paper: the raw command
    reward_command_slew: float = 0.0
    # randomisation groups (see GROUPS)
    terrain: bool = True
    trunk: bool = True
    feet: bool = True
    joints: bool = True
    control: bool = True
    control_unseen: bool = True
    delay: bool = True
    pushes: bool = True
    initial_state: bool = True
    observation_noise: bool = True
    observation_dropout: bool = True
    # instability guard: |qvel| or |qpos| above this (or NaN) resets the environment
    unstable_threshold: float = 1.0e3
    # ranges narrowed about their midpoints, magnitudes scaled (randomization.scaled): 1 = as written
    randomization_strength: float = 1.0
    randomized_part: str = "both"     # RANDOMIZED_PARTS

    @property
    def dt(self) -> float:
        """Control period (s): timestep * substeps = 0.02."""
        return self.timestep * self.substeps

    @property
    def num_threads(self) -> int:
        return self.threads if self.threads > 0 else (os.cpu_count() or 1)

    def group_on(self, group: str) -> bool:
        return bool(getattr(self, group))

    @classmethod
    def unrandomized(cls, **overrides) -> EnvConfig:
        """Every randomisation group off, observation noise and dropout included."""
        return cls(**{**{g: False for g in GROUPS}, **overrides})

    @classmethod
    def evaluation(cls, **overrides) -> EnvConfig:
        """All randomisation, noise and dropout off; final penalty coefficients."""
        return cls.unrandomized(**{"curriculum": False, **overrides})

    def with_groups(self, on: bool, groups=GROUPS) -> EnvConfig:
        return replace(self, **{g: on for g in groups})

    def to_dict(self) -> dict:
        return {f.name: getattr(self, f.name) for f in fields(self)}


def check_batch(robots, cfg: EnvConfig, first_env: int = 0) -> None:
    """The arguments of a batched env (either backend): one or more distinct robots, at least
    one environment per robot, a non-negative first environment index."""
    if not robots:
        raise UrmaError("the environment needs at least one robot")
    names = [r.name for r in robots]
    if len(set(names)) != len(names):
        raise UrmaError(f"robot listed twice: {', '.join(sorted(n for n in set(names) if names.count(n) > 1))}")
    if cfg.envs_per_robot < 1:
        raise UrmaError("envs_per_robot must be >= 1")
    if first_env < 0:
        raise UrmaError("first_env must be >= 0")
    if not 0.0 <= cfg.randomization_strength <= 1.0:
        raise UrmaError(f"randomization_strength must be in [0, 1] (got {cfg.randomization_strength})")
    check_randomized_part(cfg.randomized_part, "randomized_part")
    if not (math.isfinite(cfg.fall_penalty) and cfg.fall_penalty >= 0):
        raise UrmaError(f"fall_penalty must be a finite number >= 0 (got {cfg.fall_penalty})")
    if not (math.isfinite(cfg.reward_command_slew) and cfg.reward_command_slew >= 0):
        raise UrmaError(f"reward_command_slew must be a finite number >= 0 (got {cfg.reward_command_slew})")
