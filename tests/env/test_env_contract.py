"""Both backends keep one env contract (urma_cli/env/types.py) on real registry robots."""

from __future__ import annotations

import inspect

import numpy as np
import pytest

from urma_cli.env import BatchedEnv, EnvConfig, MultiRobotEnv
from urma_cli.env.factory import make_env, resolve_backend
from urma_cli.env.mjx_env import MjxMultiRobotEnv
from urma_cli.env.types import GENERAL_DIM, critic_columns, general_columns, observation_shapes
from urma_cli.errors import UrmaError
from urma_cli.registry import load_robot, robot_names

METHODS = [name for name, v in vars(BatchedEnv).items()
           if callable(v) and not name.startswith("_")]


def _robots(*names):
    have = robot_names()
    missing = [n for n in names if n not in have]
    if missing:
        pytest.skip(f"robot(s) {missing} not in the registry")
    return [load_robot(n) for n in names]


def test_both_backends_have_the_contract_methods_with_the_same_signatures():
    assert {"reset", "step", "set_physics_state", "physics_state", "set_commands"} <= set(METHODS)
    for name in METHODS:
        cpu = inspect.signature(getattr(MultiRobotEnv, name))
        mjx = inspect.signature(getattr(MjxMultiRobotEnv, name))
        assert list(cpu.parameters) == list(mjx.parameters), name
    for name in ("robot_names", "joint_mask", "command", "episode_return"):
        assert hasattr(MjxMultiRobotEnv, name), name


def test_cpu_env_observations_have_the_contract_shapes():
    # unitree_go2: 12 joints, 4 observed feet; silver_badger: no foot observations
    robots = _robots("unitree_go2", "silver_badger")
    with make_env(robots, EnvConfig(envs_per_robot=2, threads=1), seed=0, backend="cpu") as env:
        assert isinstance(env, BatchedEnv)
        obs = env.reset()
        res = env.step(np.zeros((env.num_envs, env.J_max), np.float32))
        shapes = observation_shapes(env.num_envs, env.J_max, env.F_max)
        for o in (obs, res.obs):
            assert {k: v.shape for k, v in o._asdict().items()} == shapes
        # the column blocks name what the env writes there
        gv = obs.general[:, general_columns("general_vector")]
        assert gv.shape[1] == GENERAL_DIM - 9 and np.abs(gv).sum() > 0
        np.testing.assert_allclose(obs.critic_general[:, critic_columns("command")],
                                   obs.general[:, general_columns("command")])
        np.testing.assert_allclose(obs.general[:, general_columns("command")], env.command, atol=1e-6)
        # the curriculum factor reaches the step info on both backends (step_info)
        np.testing.assert_array_equal(res.info["curriculum"], env.curriculum().astype(np.float32))


def test_unknown_backend_is_a_user_error():
    with pytest.raises(UrmaError, match="unknown backend"):
        resolve_backend("tpu")
