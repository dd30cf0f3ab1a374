"""The batched multi-robot locomotion environment, on two backends with one contract.

``MultiRobotEnv(robots, EnvConfig(...), seed)`` (CPU: MuJoCo's C engine via mujoco.rollout) and
``MjxMultiRobotEnv`` (mjx_env.py: MuJoCo MJX under JAX) hold ``envs_per_robot`` environments of
every robot in one batch and keep :class:`~urma_cli.env.types.BatchedEnv`; ``make_env``
(factory.py) builds the one a backend name selects. See docs/ARCHITECTURE.md ("Environment
contract") and the module docs of ``types`` (the contract), ``task`` (observations, rewards,
terminations and the composition of a step, as pure array functions), ``cpu_env`` /
``cpu_physics``, ``mjx_env`` / ``mjx_physics``, ``sampling`` and ``randomization`` (SPEC §7).
"""

from .config import GROUPS, MISSING, EnvConfig
from .cpu_env import MultiRobotEnv
from .types import BatchedEnv, Observation, StepResult

__all__ = ["GROUPS", "MISSING", "BatchedEnv", "EnvConfig", "MultiRobotEnv", "Observation", "StepResult"]
