"""One random stream per environment, so that an environment's randomness does not depend on
the batch it runs in.

``MultiRobotEnv`` draws every random number (commands, resets, pushes, randomised parameters,
observation noise and dropout) from the stream of the environment row it is for. A stream is
counter-based: draw ``c`` of environment ``(robot r, env e)`` at seed ``s`` is a fixed function
of ``(s, key(r), e, c)`` (SplitMix64's finaliser, twice, over a per-environment key from
``numpy.random.SeedSequence(s)``), and the counter of a row only moves when that row draws.
``key(r)`` is :func:`robot_key`, a hash of the robot's *name*, not its position in the env's
robot list. So environment ``e`` of robot ``r`` sees the same numbers whether it is simulated
in a batch of 4 or 4,096 environments, beside any other robots (``urma eval --robots go2`` and
``urma eval --robots all`` give go2 the same commands, resets and pushes), alone in a process
or as process ``k``'s share of a distributed run (``urma_cli/learn/distributed.py``): the
environments of process ``k`` are exactly the rows ``[k * n, (k + 1) * n)`` of each robot in
the one-process environment.

Everything is vectorised over rows: a draw of ``m`` numbers for ``R`` rows is a handful of
numpy operations on ``R x m`` unsigned 64-bit integers (about the cost of
``Generator.random``). Uniform doubles take the top 53 bits.
"""

from __future__ import annotations

import hashlib

import numpy as np

_GAMMA = np.uint64(0x9E3779B97F4A7C15)
_M1 = np.uint64(0xBF58476D1CE4E5B9)
_M2 = np.uint64(0x94D049BB133111EB)
_S30, _S27, _S31, _S11 = (np.uint64(k) for k in (30, 27, 31, 11))
_TO_UNIT = 1.0 / float(1 << 53)


def _mix(z: np.ndarray) -> np.ndarray:
    """SplitMix64's finaliser (a bijection of uint64 with full avalanche), elementwise."""
    z = (z ^ (z >> _S30)) * _M1
    z = (z ^ (z >> _S27)) * _M2
    return z ^ (z >> _S31)


def robot_key(name: str) -> np.uint64:
    """A robot's stream key: the first 8 bytes of the BLAKE2b hash of its name."""
    return np.frombuffer(hashlib.blake2b(name.encode(), digest_size=8).digest(), np.uint64)[0]


class EnvStreams:
    """Counter-based streams for environment rows ``(robot_key[i], env_index[i])`` at ``seed``.

    ``robot_key``: :func:`robot_key` of each row's robot. ``env_index`` is the environment's
    index among all of its robot's environments (global, not the position in this batch)."""

    def __init__(self, seed: int, robot_key: np.ndarray, env_index: np.ndarray):
        base = np.random.SeedSequence(int(seed)).generate_state(2, np.uint64)
        key, env = np.asarray(robot_key, np.uint64), np.asarray(env_index, np.uint64)
        with np.errstate(over="ignore"):
            rid = _mix(key ^ _mix(env + _GAMMA))
            self._key_a = _mix(base[0] + _mix(rid + _GAMMA))
            self._key_b = _mix(base[1] ^ _mix(rid * _M1 + _GAMMA))
        self._counter = np.zeros(len(rid), np.uint64)

    def __len__(self) -> int:
        return len(self._counter)

    def uniform01(self, rows: np.ndarray | slice, m: int) -> np.ndarray:
        """``[len(rows), m]`` doubles in [0, 1): the next ``m`` numbers of each row's stream."""
        key_a, key_b, c = self._key_a[rows], self._key_b[rows], self._counter[rows]
        j = np.arange(1, m + 1, dtype=np.uint64)
        with np.errstate(over="ignore"):
            z = _mix(key_a[:, None] + (c[:, None] + j) * _GAMMA)
            z = _mix(z ^ key_b[:, None])
        self._counter[rows] = c + np.uint64(m)
        return (z >> _S11).astype(np.float64) * _TO_UNIT

    def rows(self, rows=None) -> RowGenerator:
        """A ``numpy.random.Generator``-like view whose draws' first axis is ``rows`` (default: all)."""
        return RowGenerator(self, np.arange(len(self)) if rows is None else np.asarray(rows))


class RowGenerator:
    """``random`` / ``uniform`` / ``integers`` as numpy's Generator, for a fixed set of rows: the
    first axis of ``size`` must be the number of rows, and row ``i`` of the result comes from
    stream ``rows[i]``."""

    def __init__(self, streams: EnvStreams, rows: np.ndarray):
        self.streams, self.index = streams, rows

    def _draw(self, size) -> np.ndarray:
        shape = (size,) if np.isscalar(size) else tuple(size)
        if not shape or shape[0] != len(self.index):
            raise ValueError(f"draw of shape {shape} for {len(self.index)} rows")
        m = int(np.prod(shape[1:], dtype=np.int64))
        return self.streams.uniform01(self.index, m).reshape(shape)

    def random(self, size) -> np.ndarray:
        return self._draw(size)

    def uniform(self, low=0.0, high=1.0, size=None) -> np.ndarray:
        low, high = np.asarray(low, np.float64), np.asarray(high, np.float64)
        return low + (high - low) * self._draw(size)

    def integers(self, low, high, size=None) -> np.ndarray:
        """Integers in ``[low, high)`` (as ``Generator.integers`` with ``endpoint=False``)."""
        span = int(high) - int(low)
        return (int(low) + np.minimum(np.floor(self._draw(size) * span), span - 1)).astype(np.int64)
