"""Synthetic ``Observation`` batches of the env contract's shapes (urma_cli/env/types.py).

Used by the network tests and the learner benchmark, which must not depend on robots or on
stepping an environment: the values are random, the shapes and masks are the contract's.
"""

from __future__ import annotations

import numpy as np

from urma_cli.env.types import Observation, observation_shapes


def synthetic_observation(batch: int, j_max: int, f_max: int, joints=None, feet=None, num_robots: int = 1,
                          seed: int = 0) -> Observation:
    """Random observation batch; ``joints``/``feet`` [B] give the real counts (rest is padding)."""
    rng = np.random.default_rng(seed)
    shape = observation_shapes(batch, j_max, f_max)
    joints = np.full(batch, j_max) if joints is None else np.asarray(joints)
    feet = np.full(batch, f_max) if feet is None else np.asarray(feet)
    jm = np.arange(j_max)[None] < joints[:, None]
    fm = np.arange(f_max)[None] < feet[:, None]
    f32 = np.float32
    return Observation(
        joint_obs=(rng.uniform(-1, 1, shape["joint_obs"]) * jm[..., None]).astype(f32),
        joint_desc=(rng.uniform(-1, 1, shape["joint_desc"]) * jm[..., None]).astype(f32),
        joint_mask=jm,
        foot_obs=(rng.uniform(0, 1, shape["foot_obs"]) * fm[..., None]).astype(f32),
        foot_desc=(rng.uniform(-1, 1, shape["foot_desc"]) * fm[..., None]).astype(f32),
        foot_mask=fm,
        general=rng.uniform(-1, 1, shape["general"]).astype(f32),
        critic_general=rng.uniform(-1, 1, shape["critic_general"]).astype(f32),
        robot_id=(np.arange(batch) % max(num_robots, 1)).astype(np.int32),
        morph_group=(np.arange(batch) % 3).astype(np.int32),
    )
