"""The environment contract both backends keep (docs/ARCHITECTURE.md, "Environment contract").

:class:`Observation` and :class:`StepResult` are what ``reset`` / ``step`` return on either
backend (numpy on the host); :class:`BatchedEnv` is the interface the learner and the
evaluation use, kept by :class:`~urma_cli.env.cpu_env.MultiRobotEnv` and
:class:`~urma_cli.env.mjx_env.MjxMultiRobotEnv`. The observation sizes are defined here and in
``descriptors/`` (the description lengths) and nowhere else: consumers (synthetic batches,
ONNX export, evaluation) read them from this module.
"""

from __future__ import annotations

from typing import Any, NamedTuple, Protocol, runtime_checkable

import numpy as np

import descriptors
from urma_cli.registry import REWARD_TERMS

# --------------------------------------------------------------------------- observation sizes
JOINT_OBS_DIM = 3                          # q - q_nominal, qdot x 0.1, a_{t-1} x 0.1
FOOT_OBS_DIM = 2                           # contact flag, time since last contact
JOINT_DESC_DIM = descriptors.JOINT_DIM     # 23
FOOT_DESC_DIM = descriptors.FOOT_DIM       # 10

# Column blocks of the actor's and the critic's general observations, in order.
GENERAL_LAYOUT = (("ang_vel", 3), ("command", 3), ("gravity", 3), ("general_vector", descriptors.GENERAL_DIM))
GENERAL_DIM = sum(n for _, n in GENERAL_LAYOUT)                       # 16
CRITIC_LAYOUT = (("lin_vel", 3), ("actor", GENERAL_DIM), ("height", 1))
CRITIC_GENERAL_DIM = sum(n for _, n in CRITIC_LAYOUT)                 # 20


def _columns(layout, name: str) -> slice:
    start = 0
    for key, n in layout:
        if key == name:
            return slice(start, start + n)
        start += n
    raise KeyError(name)


def general_columns(name: str) -> slice:
    """Columns of block ``name`` (GENERAL_LAYOUT) in ``Observation.general``."""
    return _columns(GENERAL_LAYOUT, name)


def critic_columns(name: str) -> slice:
    """Columns of block ``name`` in ``Observation.critic_general``; the actor's blocks are
    addressed by their GENERAL_LAYOUT names too (they sit inside the ``actor`` block)."""
    if any(key == name for key, _ in CRITIC_LAYOUT):
        return _columns(CRITIC_LAYOUT, name)
    inner, offset = general_columns(name), _columns(CRITIC_LAYOUT, "actor").start
    return slice(inner.start + offset, inner.stop + offset)


class Observation(NamedTuple):
    """Padded observations of all environments (numpy float32 / bool / int32; a JAX pytree)."""

    joint_obs: np.ndarray       # [B, J_max, JOINT_OBS_DIM]
    joint_desc: np.ndarray      # [B, J_max, JOINT_DESC_DIM]
    joint_mask: np.ndarray      # [B, J_max] bool
    foot_obs: np.ndarray        # [B, F_max, FOOT_OBS_DIM]
    foot_desc: np.ndarray       # [B, F_max, FOOT_DESC_DIM]
    foot_mask: np.ndarray       # [B, F_max] bool
    general: np.ndarray         # [B, GENERAL_DIM]
    critic_general: np.ndarray  # [B, CRITIC_GENERAL_DIM]
    robot_id: np.ndarray        # [B] int32
    morph_group: np.ndarray     # [B] int32


def observation_shapes(batch: int, j_max: int, f_max: int) -> dict[str, tuple[int, ...]]:
    """The shape of every :class:`Observation` field for ``batch`` rows of ``j_max`` joints and
    ``f_max`` feet."""
    return {
        "joint_obs": (batch, j_max, JOINT_OBS_DIM), "joint_desc": (batch, j_max, JOINT_DESC_DIM),
        "joint_mask": (batch, j_max), "foot_obs": (batch, f_max, FOOT_OBS_DIM),
        "foot_desc": (batch, f_max, FOOT_DESC_DIM), "foot_mask": (batch, f_max),
        "general": (batch, GENERAL_DIM), "critic_general": (batch, CRITIC_GENERAL_DIM),
        "robot_id": (batch,), "morph_group": (batch,),
    }


class StepResult(NamedTuple):
    obs: Observation
    reward: np.ndarray          # [B] float32
    terminated: np.ndarray      # [B] bool
    truncated: np.ndarray       # [B] bool
    info: dict[str, Any]


@runtime_checkable
class BatchedEnv(Protocol):
    """What both backends offer (host side, numpy in and out; docs/ARCHITECTURE.md)."""

    robots: list                # registry.Robot, in row-group order
    num_envs: int               # B = len(robots) * envs_per_robot
    J_max: int
    F_max: int
    robot_index: np.ndarray     # [B] int32: which robot each row is
    total_unstable: int         # unstable rows reset so far

    @property
    def robot_names(self) -> list[str]: ...

    @property
    def joint_mask(self) -> np.ndarray: ...         # [B, J_max] bool

    @property
    def command(self) -> np.ndarray: ...            # [B, 3] commands of the current state

    @property
    def episode_return(self) -> np.ndarray: ...     # [B] return so far of the current episodes

    def reset(self) -> Observation: ...

    def step(self, actions: np.ndarray) -> StepResult: ...

    def set_global_step(self, n) -> None: ...

    def curriculum(self) -> np.ndarray: ...

    def set_commands(self, command) -> None: ...

    def set_physics_state(self, row: int, qpos=None, qvel=None) -> None: ...

    def physics_state(self, row: int) -> tuple[np.ndarray, np.ndarray]: ...

    def close(self) -> None: ...


def step_info(*, weighted, xy_error, yaw_error, unstable, done, episode_return, episode_length,
              curriculum) -> dict[str, Any]:
    """``StepResult.info`` from one step's numpy arrays (both backends; ``final_obs`` is added
    by the env on steps where a row was truncated). ``episode_return`` / ``episode_length`` are
    kept where ``done`` and 0 elsewhere; ``weighted`` [B, 14] is in REWARD_TERMS order."""
    unstable = np.asarray(unstable, bool)
    done = np.asarray(done, bool)
    w32 = np.asarray(weighted, np.float32)
    return {
        "reward_terms": {k: w32[:, i] for i, k in enumerate(REWARD_TERMS)},
        "xy_error": np.asarray(xy_error, np.float32),
        "yaw_error": np.asarray(yaw_error, np.float32),
        "unstable": int(unstable.sum()),
        "unstable_mask": unstable,
        "done": done.copy(),
        "episode_return": np.where(done, episode_return, 0.0).astype(np.float32),
        "episode_length": np.where(done, episode_length, 0).astype(np.int64),
        "curriculum": np.asarray(curriculum, np.float32),
    }
