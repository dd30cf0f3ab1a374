"""Layout and normalisation of the joint (23), foot (10) and general (7) description vectors.

Scales are those of the paper's reference implementation (SPEC §3). Positions are normalised
by the robot's nominal-pose bounding box in the trunk frame: ``(p - bbox_min) / bbox_size``
mapped to [-1, 1].
"""

from __future__ import annotations

import numpy as np

# name, number of values
JOINT_COLUMNS: list[tuple[str, int]] = [
    ("position", 3),
    ("axis", 3),
    ("child_joints", 1),
    ("nominal", 1),
    ("torque_limit", 1),
    ("velocity_limit", 1),
    ("damping", 1),
    ("armature", 1),
    ("stiffness", 1),
    ("friction", 1),
    ("range", 2),
    ("gains", 3),  # kp, kd, sigma_a
    ("mass", 1),
    ("size", 3),  # L, W, H
]
FOOT_COLUMNS: list[tuple[str, int]] = [("position", 3), ("gains", 3), ("mass", 1), ("size", 3)]
GENERAL_COLUMNS: list[tuple[str, int]] = [("gains", 3), ("mass", 1), ("size", 3)]

JOINT_DIM = sum(n for _, n in JOINT_COLUMNS)
FOOT_DIM = sum(n for _, n in FOOT_COLUMNS)
GENERAL_DIM = sum(n for _, n in GENERAL_COLUMNS)
assert (JOINT_DIM, FOOT_DIM, GENERAL_DIM) == (23, 10, 7)

# value / scale - offset  (SPEC §3)
POSITION_RANGE = 4.6  # nominal position and control range: q / 4.6
SCALES = {
    "torque_limit": (500.0, 1.0),
    "velocity_limit": (17.5, 1.0),
    "damping": (5.0, 1.0),
    "armature": (0.1, 1.0),
    "stiffness": (15.0, 1.0),
    "friction": (0.6, 1.0),
    "mass": (85.0, 1.0),
}
GAIN_SCALES = np.array([50.0, 1.0, 0.4])


def _col(x, shape) -> np.ndarray:
    return np.broadcast_to(np.asarray(x, dtype=np.float64), shape)


def normalise_position(p, bbox_min, bbox_size) -> np.ndarray:
    """Positions [..., 3] in the trunk frame to [-1, 1] over the nominal bounding box."""
    p = np.asarray(p, dtype=np.float64)
    size = np.maximum(np.asarray(bbox_size, dtype=np.float64), 1e-6)
    return (p - np.asarray(bbox_min)) / size / 0.5 - 1.0


def general_vector(kp, kd, sigma_a, mass, size) -> np.ndarray:
    """[..., 7]: kp, kd, sigma_a, m, L, W, H normalised (shared tail of joint and foot vectors)."""
    kp, kd, sigma_a, mass = (np.asarray(v, dtype=np.float64) for v in (kp, kd, sigma_a, mass))
    size = np.asarray(size, dtype=np.float64)
    batch = np.broadcast_shapes(kp.shape, kd.shape, sigma_a.shape, mass.shape, size.shape[:-1])
    gains = np.stack([_col(kp, batch), _col(kd, batch), _col(sigma_a, batch)], -1) / GAIN_SCALES - 1.0
    m = (_col(mass, batch) / SCALES["mass"][0] - 1.0)[..., None]
    lwh = np.broadcast_to(size, batch + (3,)) / 1.0 - 1.0
    return np.concatenate([gains, m, lwh], -1)


def joint_vectors(
    *,
    position,
    axis,
    child_joints,
    nominal,
    torque_limit,
    velocity_limit,
    damping,
    armature,
    stiffness,
    friction,
    range_lo,
    range_hi,
    kp,
    kd,
    sigma_a,
    mass,
    size,
    bbox_min,
    bbox_size,
) -> np.ndarray:
    """Joint descriptions [..., J, 23].

    Per-joint arguments have shape [..., J] (position and axis [..., J, 3]); the robot-level
    arguments kp, kd, sigma_a, mass have shape [...] and size, bbox_min, bbox_size [..., 3].
    Values that domain randomisation samples are passed as sampled, so the description shows
    what the policy is meant to see.
    """
    position = np.asarray(position, dtype=np.float64)
    batch_j = position.shape[:-1]
    batch = batch_j[:-1]
    expand = lambda v: np.asarray(v, dtype=np.float64)[..., None, :]  # noqa: E731
    pos = normalise_position(position, expand(bbox_min), expand(bbox_size))
    cols = [
        pos,
        _col(axis, batch_j + (3,)),
        (_col(child_joints, batch_j) - 1.0)[..., None],
        (_col(nominal, batch_j) / POSITION_RANGE)[..., None],
    ]
    for name, value in (
        ("torque_limit", torque_limit),
        ("velocity_limit", velocity_limit),
        ("damping", damping),
        ("armature", armature),
        ("stiffness", stiffness),
        ("friction", friction),
    ):
        scale, offset = SCALES[name]
        cols.append((_col(value, batch_j) / scale - offset)[..., None])
    cols.append(np.stack([_col(range_lo, batch_j), _col(range_hi, batch_j)], -1) / POSITION_RANGE)
    general = general_vector(kp, kd, sigma_a, mass, size)  # [..., 7]
    general = np.broadcast_to(general.reshape(batch + (1, 7)), batch_j + (7,))
    cols.append(general)
    return np.concatenate(cols, -1)


def foot_vectors(*, position, kp, kd, sigma_a, mass, size, bbox_min, bbox_size) -> np.ndarray:
    """Foot descriptions [..., F, 10]: normalised nominal position and the general part."""
    position = np.asarray(position, dtype=np.float64)
    batch_f = position.shape[:-1]
    batch = batch_f[:-1]
    pos = normalise_position(
        position,
        np.asarray(bbox_min, dtype=np.float64)[..., None, :],
        np.asarray(bbox_size, dtype=np.float64)[..., None, :],
    )
    general = general_vector(kp, kd, sigma_a, mass, size)
    general = np.broadcast_to(general.reshape(batch + (1, 7)), batch_f + (7,))
    return np.concatenate([pos, general], -1)
