"""The MJX trainer: rollout (``lax.scan`` over T policy steps), GAE and all PPO epochs as one
jitted function on the accelerator, data-parallel over devices (``urma train --backend mjx``).

:class:`MjxTrainer` is :class:`urma_cli.learn.trainer.Trainer` (run folder, config.yaml,
metrics.csv, tensorboard, checkpoints, resume, Ctrl-C handling are all inherited) with the
environment replaced by :class:`urma_cli.env.mjx_env.MjxMultiRobotEnv` and ``iterate``
replaced by one call of :func:`make_iteration_fn`'s function. Nothing of PPO is rewritten:
the policy sampling and log-probabilities are :func:`ppo.gaussian_logp`, the advantages
:func:`ppo.compute_gae`, the update :func:`ppo.make_update_fn` (traced inside the iteration).

Per iteration the host sends the learning rate and the curriculum step and gets back the
metrics and the per-step episode ends (``done``, return, length; [T, B]) for the episode
statistics; there is no host round trip per environment step.

Data parallelism (learn/distributed.py, the CPU trainer's design): the environments of every
robot are split over the devices of the mesh (all devices of all processes), the PPO update is
the same :func:`ppo.make_update_fn` under ``shard_map`` (per-device gradients and statistics,
averaged with ``pmean``; minibatches drawn per environment), and
``--envs-per-robot`` is the global count. Process 0 writes the run folder.

Same choices as the CPU trainer: truncated episodes are bootstrapped with ``V(final_obs)``
(the observation before the automatic reset; the critic call sits in a ``lax.cond`` so it
costs nothing in steps without truncation), lr annealing by environment steps per robot, the env state
is not checkpointed (resume restarts episodes). The iteration time is reported as
``rollout_seconds`` with ``update_seconds = 0`` because rollout and update are one fused
program; the first iteration includes the XLA compilation (tens of seconds to minutes on CPU).
"""

from __future__ import annotations

import math
import time
from dataclasses import replace
from pathlib import Path
from typing import Any, NamedTuple

import jax
import jax.numpy as jnp
import numpy as np

from ..env import EnvConfig
from ..env.mjx_env import MjxMultiRobotEnv
from ..registry import REWARD_TERMS
from . import distributed, ppo
from .config import TrainConfig
from .ppo import learning_rate_at
from .stop import STOP
from .trainer import TRACKING_SIGMA, Trainer, adapt_lr_scale


class Rollout(NamedTuple):
    obs: Any
    actions: Any
    logp: Any
    values: Any
    rewards: Any
    dones: Any
    episode_return: Any
    episode_length: Any
    xy_frac: Any
    yaw_frac: Any
    xy_term: Any
    terms: Any


def make_iteration_fn(env, net, update_fn, cfg: TrainConfig, mesh=None):
    """``iteration(train_state, env_state, key, lr, global_step) -> (train_state, env_state, key,
    metrics, stats)``, jitted (with env-sharded / replicated shardings when ``mesh`` is given).

    ``update_fn(state, batch, lr, key, env_ids)``: the PPO update on the flat ``[T, B]`` batch
    (``ppo.make_update_fn``, under ``distributed.shard_mapped_update``)."""
    T = cfg.rollout_steps
    gamma, lam = float(cfg.ppo.gamma), float(cfg.ppo.gae_lambda)

    def iteration(train_state, env_state, key, lr, global_step):
        params = train_state.params

        def one_step(carry, _):
            es, k = carry
            k, k_act, k_env = jax.random.split(k, 3)
            obs = es.obs
            mean, log_std, value, _ = net.apply(params, obs)
            noise = jax.random.normal(k_act, mean.shape, mean.dtype)
            actions = jnp.where(obs.joint_mask, mean + jnp.exp(log_std) * noise, 0.0)
            logp = ppo.gaussian_logp(mean, log_std, actions, obs.joint_mask)
            es, out = env.step_fn(es, actions, k_env, global_step)
            # truncation bootstrap with V(final state); the critic runs only when a row was truncated
            v_final = jax.lax.cond(jnp.any(out.truncated),
                                   lambda o: net.apply(params, o, method="value").astype(value.dtype),
                                   lambda o: value, out.final_obs)
            reward = out.reward + gamma * jnp.where(out.truncated & ~out.terminated, v_final, 0.0)
            step = Rollout(obs=obs, actions=actions, logp=logp, values=value, rewards=reward.astype(jnp.float32),
                           dones=out.done, episode_return=out.episode_return, episode_length=out.episode_length,
                           xy_frac=jnp.exp(-out.xy_error ** 2 / TRACKING_SIGMA),
                           yaw_frac=jnp.exp(-out.yaw_error ** 2 / TRACKING_SIGMA),
                           xy_term=out.reward_terms[:, 0], terms=jnp.mean(out.reward_terms, axis=0))
            return (es, k), step

        (env_state, key), tr = jax.lax.scan(one_step, (env_state, key), None, length=T)
        last_value = net.apply(params, env_state.obs, method="value")
        adv, ret = ppo.compute_gae(tr.rewards, tr.values, tr.dones, last_value, gamma, lam)
        flat = lambda x: x.reshape((-1,) + x.shape[2:])  # noqa: E731
        batch = ppo.Batch(obs=jax.tree_util.tree_map(flat, tr.obs), actions=flat(tr.actions), logp=flat(tr.logp),
                          advantages=flat(adv), returns=flat(ret), values=flat(tr.values))
        key, k_upd = jax.random.split(key)
        env_ids = jnp.arange(tr.rewards.shape[1], dtype=jnp.int32)
        train_state, metrics = update_fn(train_state, batch, lr, k_upd, env_ids)
        stats = {"done": tr.dones, "episode_return": tr.episode_return, "episode_length": tr.episode_length,
                 "xy_frac": tr.xy_frac.mean(axis=0), "yaw_frac": tr.yaw_frac.mean(axis=0),
                 "xy_term": tr.xy_term.mean(axis=0), "terms": tr.terms.mean(axis=0),
                 "reward": tr.rewards.mean()}
        return train_state, env_state, key, metrics, stats

    if mesh is None:
        return jax.jit(iteration)
    rep, env_sh = distributed.replicated(mesh), distributed.env_sharding(mesh)
    return jax.jit(iteration, in_shardings=(rep, env_sh, rep, rep, rep),
                   out_shardings=(rep, env_sh, rep, rep, rep))


class MjxTrainer(Trainer):
    """The trainer of ``--backend mjx`` (see module docs)."""

    GLOBAL_ENV = True  # every process describes the whole run's env; the mesh shards it

    def __init__(self, cfg: TrainConfig, run_dir: Path, resume: bool = False, mesh=None, env_cfg=None,
                 mjx_cfg=None):
        self.mesh = mesh if mesh is not None else distributed.make_mesh()
        distributed.check_divisible(cfg.envs_per_robot, self.mesh)
        hosts = jax.process_count()
        self._hosts = hosts

        def factory(robots, c: TrainConfig, seed: int):
            base = env_cfg or EnvConfig()

            # every host builds the same (global) env description; each materialises its shard
            return MjxMultiRobotEnv(robots, replace(base, **c.env_options(), **c.randomized_env_options()), seed=seed,
                                    mjx_cfg=mjx_cfg)

        # the fused MJX loop keeps one env for the whole run: randomisation from the first step
        cfg = replace(cfg, randomize_after=0, randomize_ramp=0)
        super().__init__(cfg, run_dir, resume=resume, env_factory=factory)
        # per-robot advantages; per-device gradients and statistics, averaged over the mesh
        body = ppo.make_update_fn(self.net, self.optimizer, cfg.ppo, len(self.robots), axis_name=distributed.ENV_AXIS)
        sharded = distributed.shard_mapped_update(body, self.mesh)
        update = lambda st, b, lr, k, ids: sharded(st, b, lr, jax.random.key_data(k), ids)  # noqa: E731
        self.iteration_fn = make_iteration_fn(self.env, self.net, update, cfg, self.mesh)
        init = jax.jit(self.env.initial_state, out_shardings=distributed.env_sharding(self.mesh))
        self.key, k_env = jax.random.split(self.key)
        self.env_state = init(k_env)
        self.env.state = None  # the host copy is not used by the fused loop
        self.state = distributed.put_replicated(self.state, self.mesh)
        self.key = distributed.put_replicated(self.key, self.mesh)

    def config_record(self) -> dict[str, Any]:
        rec = super().config_record()
        rec["backend"] = "mjx"
        rec["mjx"] = {"bank_size": self.env.mjx_cfg.bank_size, "devices": int(self.mesh.devices.size),
                      "hosts": int(self._hosts)}
        return rec

    @property
    def batch_per_iteration(self) -> int:
        return self.env.num_envs * self.cfg.rollout_steps

    def iterate(self) -> dict[str, Any]:
        t0 = time.perf_counter()
        # the CPU trainer's KL-adaptive factor on the annealed rate
        lr = learning_rate_at(self.cfg.ppo, self.steps_per_robot, self.cfg.steps) * self.lr_scale
        rep = lambda x: distributed.put_replicated(jnp.asarray(x, jnp.float32), self.mesh)  # noqa: E731
        state, env_state, key, m, stats = self.iteration_fn(
            self.state, self.env_state, self.key, rep(lr), rep(self.env.global_step))
        m = {name: float(v) for name, v in jax.device_get(m).items()}
        self._check_finite(m, state, None)
        self.state, self.env_state, self.key = state, env_state, key
        self.lr_scale = adapt_lr_scale(self.lr_scale, m.get("approx_kl", math.nan), self.cfg.ppo.adaptive_kl)
        m["lr_scale"] = self.lr_scale
        if self._hosts > 1:  # every process stops after the same iteration
            self._stop_all = distributed.any_process(STOP.requested)
        stats = jax.device_get(stats)
        t1 = time.perf_counter()
        done = np.asarray(stats["done"])
        ret, length = np.asarray(stats["episode_return"]), np.asarray(stats["episode_length"])
        for t, i in zip(*np.nonzero(done)):
            s = self.stats[self.robot_names[self.robot_index[i]]]
            s.returns.append(float(ret[t, i]))
            s.lengths.append(float(length[t, i]))
        roll = {"xy_frac": np.asarray(stats["xy_frac"]), "yaw_frac": np.asarray(stats["yaw_frac"]),
                "xy_term": np.asarray(stats["xy_term"]), "episodes": int(done.sum()),
                "terms": {name: float(v) for name, v in zip(REWARD_TERMS, np.asarray(stats["terms"]))},
                "reward": float(stats["reward"])}
        self.iteration += 1
        self.global_step += self.batch_per_iteration
        self.wall_time += t1 - t0
        self.env.set_global_step(self.steps_per_robot)
        return self._row(m, roll, t1 - t0, 0.0)

    def _row(self, m, roll, t_roll, t_upd):
        row = super()._row(m, roll, t_roll, t_upd)
        row["steps_per_second"] = self.batch_per_iteration / max(t_roll + t_upd, 1e-9)
        return row
