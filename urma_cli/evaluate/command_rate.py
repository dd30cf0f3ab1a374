"""The velocity command's rate limit (``--command-slew`` of ``urma eval``, ``render`` and
``export``): numpy only, so that ``urma render`` can check it before MuJoCo is imported."""

from __future__ import annotations

import math

import numpy as np

from ..errors import UrmaError
from ..rate_limit import slew_toward

CONTROL_HZ = 50  # policy steps per second


def check_command_slew(rate: float) -> float:
    """``rate`` if it is a finite number >= 0 (0: step changes), else one UrmaError line."""
    if not (math.isfinite(rate) and rate >= 0):
        raise UrmaError(f"--command-slew must be >= 0 (got {rate})")
    return float(rate)


def slew_limited(sched: np.ndarray, rate: float, dt: float = 1.0 / CONTROL_HZ) -> np.ndarray:
    """Schedules ``sched`` [B, T, 3] followed at most ``rate`` per second per component: each
    step moves at most ``rate * dt`` toward the schedule's value (the first step is the
    schedule's). ``rate`` 0 returns ``sched`` itself (step changes)."""
    if rate <= 0:
        return sched
    out = np.empty_like(sched)
    out[:, 0] = sched[:, 0]
    step = rate * dt
    for t in range(1, sched.shape[1]):
        out[:, t] = slew_toward(np, out[:, t - 1], sched[:, t], step)
    return out
