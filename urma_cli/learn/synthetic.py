"""Synthetic ``Observation`` batches of the documented shapes (docs/ARCHITECTURE.md).

Used by the network tests and the learner benchmark, which must not depend on robots or the
environment. When ``urma_cli.env`` is importable its ``Observation`` type is used, otherwise
a NamedTuple with the same fields.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

JOINT_OBS, JOINT_DESC, FOOT_OBS, FOOT_DESC, GENERAL, CRITIC_GENERAL = 3, 23, 2, 10, 16, 20


class _Observation(NamedTuple):
    joint_obs: np.ndarray
    joint_desc: np.ndarray
    joint_mask: np.ndarray
    foot_obs: np.ndarray
    foot_desc: np.ndarray
    foot_mask: np.ndarray
    general: np.ndarray
    critic_general: np.ndarray
    robot_id: np.ndarray
    morph_group: np.ndarray


def observation_type():
    try:
        from urma_cli.env import Observation  # type: ignore[attr-defined]

        return Observation
    except Exception:  # the env is optional for these helpers
        return _Observation


def synthetic_observation(batch: int, j_max: int, f_max: int, joints=None, feet=None, num_robots: int = 1,
                          seed: int = 0):
    """Random observation batch; ``joints``/``feet`` [B] give the real counts (rest is padding)."""
    rng = np.random.default_rng(seed)
    joints = np.full(batch, j_max) if joints is None else np.asarray(joints)
    feet = np.full(batch, f_max) if feet is None else np.asarray(feet)
    jm = np.arange(j_max)[None] < joints[:, None]
    fm = np.arange(f_max)[None] < feet[:, None]
    f32 = np.float32
    Obs = observation_type()
    return Obs(
        joint_obs=(rng.uniform(-1, 1, (batch, j_max, JOINT_OBS)) * jm[..., None]).astype(f32),
        joint_desc=(rng.uniform(-1, 1, (batch, j_max, JOINT_DESC)) * jm[..., None]).astype(f32),
        joint_mask=jm,
        foot_obs=(rng.uniform(0, 1, (batch, f_max, FOOT_OBS)) * fm[..., None]).astype(f32),
        foot_desc=(rng.uniform(-1, 1, (batch, f_max, FOOT_DESC)) * fm[..., None]).astype(f32),
        foot_mask=fm,
        general=rng.uniform(-1, 1, (batch, GENERAL)).astype(f32),
        critic_general=rng.uniform(-1, 1, (batch, CRITIC_GENERAL)).astype(f32),
        robot_id=(np.arange(batch) % max(num_robots, 1)).astype(np.int32),
        morph_group=(np.arange(batch) % 3).astype(np.int32),
    )
