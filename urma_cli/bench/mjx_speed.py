"""Speed of the MJX environment (``urma bench env --backend mjx``).

Measured: ``steps_per_call`` policy steps of every environment as one jitted ``lax.scan`` of
:meth:`MjxMultiRobotEnv.step_fn` (every randomisation group on, EnvConfig defaults; random
actions N(0, 0.5) drawn on the device; curriculum at its end), called repeatedly for at least
``seconds``; env steps per second count policy steps of one environment. The first call (XLA
compilation) is timed separately and not part of the rate.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

from urma_cli.env import EnvConfig


@dataclass
class MjxBenchResult:
    robots: list[str]
    envs_per_robot: int
    num_envs: int
    substeps: int
    device: str
    steps_per_call: int
    compile_seconds: float
    env_steps_per_s: float
    calls: int
    unstable: int

    def to_dict(self) -> dict:
        return dict(self.__dict__)


def bench_mjx_env(robots, envs_per_robot: int = 32, seconds: float = 5.0, seed: int = 0, steps_per_call: int = 16,
                  progress=None, bank_size: int = 256) -> MjxBenchResult:
    import jax
    import jax.numpy as jnp

    from urma_cli.env.mjx_env import MjxConfig, MjxMultiRobotEnv

    env = MjxMultiRobotEnv(robots, EnvConfig(envs_per_robot=envs_per_robot), seed=seed,
                           mjx_cfg=MjxConfig(bank_size=bank_size))
    B, J = env.num_envs, env.J_max
    gs = jnp.full((B,), 1e12, jnp.float32)

    def run(state, key):
        def one(carry, _):
            st, k = carry
            k, ka, ks = jax.random.split(k, 3)
            a = 0.5 * jax.random.normal(ka, (B, J))
            st, out = env.step_fn(st, a, ks, gs)
            return (st, k), jnp.sum(out.unstable)
        (state, key), unstable = jax.lax.scan(one, (state, key), None, length=steps_per_call)
        return state, key, jnp.sum(unstable)

    run = jax.jit(run)
    key = jax.random.key(seed)
    key, k0 = jax.random.split(key)
    state = jax.jit(env.initial_state)(k0)
    if progress:
        progress("compiling")
    t0 = time.perf_counter()
    state, key, _ = run(state, key)
    jax.block_until_ready(state)
    compile_s = time.perf_counter() - t0
    if progress:
        progress("environment")
    calls, unstable, t0 = 0, 0, time.perf_counter()
    while True:
        state, key, u = run(state, key)
        jax.block_until_ready(state)
        unstable += int(u)
        calls += 1
        el = time.perf_counter() - t0
        if el >= seconds and calls >= 2:
            break
    return MjxBenchResult(robots=env.robot_names, envs_per_robot=envs_per_robot, num_envs=B,
                          substeps=env.cfg.substeps, device=str(jax.devices()[0].platform),
                          steps_per_call=steps_per_call, compile_seconds=compile_s,
                          env_steps_per_s=calls * steps_per_call * B / el, calls=calls, unstable=unstable)
