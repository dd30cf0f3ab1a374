"""Backend selection: ``make_env(robots, cfg, seed, backend)`` builds the env of ``cpu`` or ``mjx``.

Both keep :class:`~urma_cli.env.types.BatchedEnv`. JAX and MJX are imported only when the MJX
backend is asked for (or ``auto`` has to look for a GPU), so the CPU path starts without them.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from urma_cli.errors import UrmaError
from urma_cli.registry import Robot

from .config import EnvConfig
from .cpu_env import MultiRobotEnv
from .types import BatchedEnv

if TYPE_CHECKING:
    from .mjx_env import MjxConfig

BACKENDS = ("cpu", "mjx")


def default_backend() -> str:
    """``mjx`` when JAX runs on a GPU, else ``cpu``."""
    import jax

    return "mjx" if jax.default_backend() == "gpu" else "cpu"


def resolve_backend(name: str | None) -> str:
    """``cpu`` or ``mjx`` for a backend name (None / ``auto``: :func:`default_backend`)."""
    if name is None or name == "auto":
        return default_backend()
    if name not in BACKENDS:
        raise UrmaError(f"unknown backend '{name}' (choose from {', '.join(BACKENDS)})")
    return name


def make_env(robots: list[Robot], cfg: EnvConfig | None = None, seed: int = 0, backend: str | None = None,
             mjx_cfg: MjxConfig | None = None) -> BatchedEnv:
    """The environment of the chosen backend (``cpu``: MultiRobotEnv, ``mjx``: MjxMultiRobotEnv)."""
    if resolve_backend(backend) == "cpu":
        return MultiRobotEnv(robots, cfg, seed)
    from .mjx_env import MjxMultiRobotEnv

    return MjxMultiRobotEnv(robots, cfg, seed, mjx_cfg=mjx_cfg)
