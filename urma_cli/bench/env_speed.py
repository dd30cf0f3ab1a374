"""Speed of the environment against raw batched MuJoCo physics (``urma bench env``).

Both measurements use the same compiled models (the env's, with its sensors), the same number
of environments per robot, substeps and physics threads (the env's Stepper):

raw   ``mujoco.rollout`` only: one call per robot per policy step, controls = nominal pose plus
      random offsets (pre-drawn), each call starting from the previous final state; every round
      of blocks starts from a copy of the env's current states (same situations simulated);
plain the same on the robot's plain ``model.xml`` (no env sensors, one shared model), reported as
      ``raw_plain_steps_per_s`` / ``ratio_plain`` (what the env's sensors and per-environment
      model copies cost on top);
env   ``MultiRobotEnv.step`` with every randomisation group on (EnvConfig defaults), random
      actions N(0, 0.5) (pre-drawn), curriculum at its end (all penalties computed).

Env steps per second count policy steps of one environment (B per batch step). The two are
measured in alternating blocks of 5 batch steps (``seconds`` of each in total) so that other load
on the machine affects both alike.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import mujoco
import numpy as np

from urma_cli.env import EnvConfig, MultiRobotEnv
from urma_cli.registry import load_model

FULL = mujoco.mjtState.mjSTATE_FULLPHYSICS.value


class _RawBatch:
    """One robot's batch for raw stepping (the Stepper's batch interface) with pre-drawn controls."""

    def __init__(self, models, datas, state, controls):
        self.models, self.datas = models, datas
        self.state = np.ascontiguousarray(state, dtype=np.float64).copy()
        self.controls = controls
        self.control = controls[0]
        n, nstate = self.state.shape
        m = models[0]
        self.out_state = np.zeros((n, controls.shape[2], nstate))
        self.out_sens = np.zeros((n, controls.shape[2], m.nsensordata)) if m.nsensordata else None
        self.warmstart = np.zeros((n, m.nv))

    def prepare(self, i):
        self.control = self.controls[i]
        self.state[:, 0] = 0.0

    def finish(self):
        self.state[:] = self.out_state[:, -1]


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
    raw_plain_steps_per_s: float
    ratio_plain: float
    raw_batches: int
    env_batches: int
    unstable: int

    def to_dict(self) -> dict:
        return dict(self.__dict__)


def _interleaved(fns, seconds: float, block: int = 5, before=None) -> list[tuple[int, float]]:
    """Run ``block`` calls of each function in turn until each has run ``seconds``; returns
    [(calls, time)] per function. Alternating keeps a load change on the machine from favouring
    one of them. ``before()`` runs (untimed) before each round."""
    for f in fns:
        f()
    calls = [0] * len(fns)
    times = [0.0] * len(fns)
    while min(times) < seconds:
        if before is not None:
            before()
        for i, f in enumerate(fns):
            t0 = time.perf_counter()
            for _ in range(block):
                f()
            times[i] += time.perf_counter() - t0
            calls[i] += block
    return list(zip(calls, times))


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
        raw, plain = [], []
        for s in env.slots:
            ph = s.phys
            ctrl = s.table.nominal.nominal + s.table.nominal.sigma_a * rng.normal(size=(16, ph.n, ph.nu)) * 0.5
            control = np.ascontiguousarray(np.repeat(ctrl[:, :, None, :], ph.substeps, axis=2))
            raw.append(_RawBatch(list(ph.models), ph.datas, ph.state, control))
            m = load_model(s.robot.model_path)
            m.opt.timestep = cfg.timestep
            d = mujoco.MjData(m)
            s0 = np.empty(mujoco.mj_stateSize(m, FULL))
            mujoco.mj_getState(m, d, s0, FULL)
            state = np.tile(s0, (ph.n, 1))
            state[:, 1:1 + m.nq] = ph.state[:, ph.qpos_i:ph.qpos_i + ph.nq]
            plain.append(_RawBatch([m] * ph.n, [mujoco.MjData(m) for _ in ph.datas], state, control))
        k = [0]

        def raw_step(batches=raw):
            i = k[0] % 16
            k[0] += 1
            for b in batches:
                b.prepare(i)
            env.stepper.run(batches, cfg.substeps)
            for b in batches:
                b.finish()

        def plain_step():
            raw_step(plain)

        def sync():
            # raw blocks start from the env's current states, so that both simulate the same
            # situations (the env keeps resetting fallen robots; a raw batch alone would not)
            for s, r, p in zip(env.slots, raw, plain):
                r.state[:] = s.phys.state
                p.state[:, 1:1 + s.phys.nq + s.phys.nv] = s.phys.state[:, 1:1 + s.phys.nq + s.phys.nv]

        def env_step():
            i = k[0] % 16
            k[0] += 1
            env.step(bank[i])

        if progress:
            progress("raw physics, environment and plain-model physics (interleaved)")
        unstable0 = env.total_unstable
        (nr, tr), (ne, te), (np_, tp) = _interleaved([raw_step, env_step, plain_step], seconds, before=sync)
        raw_sps = nr * B / tr
        env_sps = ne * B / te
        plain_sps = np_ * B / tp
        return BenchResult(
            robots=env.robot_names, envs_per_robot=envs_per_robot, num_envs=B, threads=cfg.num_threads,
            substeps=cfg.substeps, raw_steps_per_s=raw_sps, env_steps_per_s=env_sps,
            ratio=env_sps / raw_sps, raw_plain_steps_per_s=plain_sps, ratio_plain=env_sps / plain_sps,
            raw_batches=nr, env_batches=ne, unstable=env.total_unstable - unstable0)
    finally:
        env.close()
