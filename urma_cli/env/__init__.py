"""The batched multi-robot locomotion environment (CPU: MuJoCo's C engine via mujoco.rollout).

``MultiRobotEnv(robots, EnvConfig(...), seed)`` holds ``envs_per_robot`` environments of every
robot in one batch; see docs/ARCHITECTURE.md ("Environment contract") and the module docs of
``env`` (step), ``task`` (observations, rewards, terminations as pure array functions),
``randomization`` (SPEC §7) and ``cpu_backend`` (physics).
"""

from .config import GROUPS, MISSING, EnvConfig
from .env import MultiRobotEnv, Observation, StepResult

__all__ = ["GROUPS", "MISSING", "EnvConfig", "MultiRobotEnv", "Observation", "StepResult"]
