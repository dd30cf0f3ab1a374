"""Description vectors of URMA (paper Sec. 3, SPEC §3): the one place their layout and
normalisation live.

A joint description has 23 values, a foot description 10. Every function here takes plain
floats or numpy arrays with a leading batch shape, so the environment can rebuild the vectors
of thousands of randomised environments in one call.
"""

from .vectors import (
    FOOT_COLUMNS,
    FOOT_DIM,
    GENERAL_COLUMNS,
    GENERAL_DIM,
    JOINT_COLUMNS,
    JOINT_DIM,
    foot_vectors,
    general_vector,
    joint_vectors,
    normalise_position,
)

__all__ = [
    "FOOT_COLUMNS",
    "FOOT_DIM",
    "GENERAL_COLUMNS",
    "GENERAL_DIM",
    "JOINT_COLUMNS",
    "JOINT_DIM",
    "foot_vectors",
    "general_vector",
    "joint_vectors",
    "normalise_position",
]
