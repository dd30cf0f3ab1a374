"""Speed of the environment against raw batched MuJoCo physics (``urma bench env``).

Both measurements use the same compiled models (the env's, with its sensors), the same number
of environments per robot, substeps and thread pool:

raw   ``mujoco.rollout`` only: one call per robot per policy step, controls = nominal pose plus
      random offsets (pre-drawn), each call starting from the previous final state;
env   ``MultiRobotEnv.step`` with every randomisation group on (EnvConfig defaults), random
      actions N(0, 0.5) (pre-drawn), curriculum at its end (all penalties computed).

Env steps per second count policy steps of one environment (B per batch step). The two are
measured in alternating blocks of 5 batch steps (``seconds`` of each in total) so that other load
on the machine affects both alike.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np

from .config import EnvConfig
from .env import MultiRobotEnv


@dataclass
class BenchResult:
    robots: list[str]
    envs_per_robot: int
    num_envs: int
    threads: int
    substeps: int
    raw_steps_per_s: float
    env_steps_per_s: float
    ratio: float
    raw_batches: int
    env_batches: int
    unstable: int

    def to_dict(self) -> dict:
        return dict(self.__dict__)


def _interleaved(fn_a, fn_b, seconds: float, block: int = 5) -> tuple[int, float, int, float]:
    """Run ``block`` calls of a, then of b, alternating until each has run ``seconds``; returns
    (calls_a, time_a, calls_b, time_b). Alternating keeps a load change on the machine from
    favouring one of the two."""
    fn_a()
    fn_b()
    na = nb = 0
    ta = tb = 0.0
    while ta < seconds or tb < seconds:
        t0 = time.perf_counter()
        for _ in range(block):
            fn_a()
        ta += time.perf_counter() - t0
        t0 = time.perf_counter()
        for _ in range(block):
            fn_b()
        tb += time.perf_counter() - t0
        na += block
        nb += block
    return na, ta, nb, tb


def bench_env(robots, envs_per_robot: int = 32, seconds: float = 5.0, threads: int = 0, seed: int = 0,
              progress=None) -> BenchResult:
    cfg = EnvConfig(envs_per_robot=envs_per_robot, threads=threads)
    env = MultiRobotEnv(robots, cfg, seed=seed)
    try:
        env.set_global_step(10**12)
        env.reset()
        B, J = env.num_envs, env.J_max
        rng = np.random.default_rng(seed)
        bank = (rng.normal(size=(16, B, J)) * 0.5).astype(np.float32)
        # raw physics on the same models (the env's per-environment randomised copies)
        raw = []
        for s in env.slots:
            ph = s.phys
            models = list(ph.models)
            state = ph.state.copy()
            ctrl = s.table.nominal.nominal + s.table.nominal.sigma_a * rng.normal(size=(16, ph.n, ph.nu)) * 0.5
            control = np.repeat(ctrl[:, :, None, :], ph.substeps, axis=2)
            raw.append((ph, models, state, np.ascontiguousarray(control),
                        np.zeros((ph.n, ph.substeps, ph.nstate)), np.zeros((ph.n, ph.substeps, ph.nsens)),
                        np.zeros((ph.n, ph.nv))))
        k = [0]

        def raw_step():
            i = k[0] % 16
            k[0] += 1
            for ph, models, state, control, out, sens, ws in raw:
                state[:, 0] = 0.0
                env._pool.rollout(models, ph.datas, state, control[i], skip_checks=True, nstep=ph.substeps,
                                  initial_warmstart=ws, state=out, sensordata=sens, chunk_size=None)
                state[:] = out[:, -1]

        def env_step():
            i = k[0] % 16
            k[0] += 1
            env.step(bank[i])

        if progress:
            progress("raw physics and environment (interleaved)")
        unstable0 = env.total_unstable
        nr, tr, ne, te = _interleaved(raw_step, env_step, seconds)
        raw_sps = nr * B / tr
        env_sps = ne * B / te
        return BenchResult(
            robots=env.robot_names, envs_per_robot=envs_per_robot, num_envs=B, threads=cfg.num_threads,
            substeps=cfg.substeps, raw_steps_per_s=raw_sps, env_steps_per_s=env_sps,
            ratio=env_sps / raw_sps, raw_batches=nr, env_batches=ne, unstable=env.total_unstable - unstable0)
    finally:
        env.close()
