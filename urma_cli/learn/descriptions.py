"""Tables of distinct description vectors, so that description-only work is done once per description.

A description (SPEC §3: 23 values per joint, 10 per foot) changes only when an environment is
reset or re-randomised, yet every observation carries its own copy. :func:`description_table`
finds the distinct (joint, foot) description sets of a batch of observations and returns each
sample's row; the networks (networks.py) then compute the attention weights, the decoder's
g_omega(d_j) and the log-std head once per row and gather them per sample.

The table's row count is rounded up to a power of two (at least ``MIN_ROWS``; the extra rows
repeat row 0 and are never indexed), so a jitted function sees only a handful of shapes.
"""

from __future__ import annotations

import numpy as np

MIN_ROWS = 8


def _bucket(n: int, cap: int) -> int:
    size = MIN_ROWS
    while size < n:
        size *= 2
    return max(min(size, cap), n)


def description_table(joint_desc: np.ndarray, foot_desc: np.ndarray):
    """``(index [N] int32, joint_table [U, J, Dj], foot_table [U, F, Df])`` with
    ``joint_table[index] == joint_desc`` and ``foot_table[index] == foot_desc`` exactly.

    ``joint_desc`` [N, J, Dj] and ``foot_desc`` [N, F, Df] (any float dtype, numpy)."""
    joint_desc, foot_desc = np.asarray(joint_desc), np.asarray(foot_desc)
    n = joint_desc.shape[0]
    rows = np.ascontiguousarray(np.concatenate([joint_desc.reshape(n, -1), foot_desc.reshape(n, -1)], axis=1))
    keys = rows.view(np.dtype((np.void, rows.dtype.itemsize * rows.shape[1]))).ravel()
    _, first, inverse = np.unique(keys, return_index=True, return_inverse=True)
    size = _bucket(len(first), n)
    pick = np.concatenate([first, np.full(size - len(first), first[0], dtype=first.dtype)])
    return inverse.reshape(-1).astype(np.int32), joint_desc[pick], foot_desc[pick]


def tabled_batch(batch):
    """The same PPO batch (``ppo.Batch``, numpy or jax arrays) with its per-sample descriptions
    moved into a table of distinct ones: ``obs.joint_desc``/``foot_desc`` become None and
    ``desc_index``, ``joint_desc_table``, ``foot_desc_table`` are set."""
    o = batch.obs
    # padding rows zeroed (they are in every env; networks.contrast_descriptions relies on it)
    joint_desc = np.where(np.asarray(o.joint_mask)[..., None], np.asarray(o.joint_desc), 0.0).astype(o.joint_desc.dtype)
    foot_desc = np.where(np.asarray(o.foot_mask)[..., None], np.asarray(o.foot_desc), 0.0).astype(o.foot_desc.dtype)
    index, joint_table, foot_table = description_table(joint_desc, foot_desc)
    return batch._replace(obs=batch.obs._replace(joint_desc=None, foot_desc=None), desc_index=index,
                          joint_desc_table=joint_table, foot_desc_table=foot_table)
