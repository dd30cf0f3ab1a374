"""PPO (SPEC §5, paper table 4) with Optax, written to be read top to bottom (CleanRL style).

One iteration = collect ``T`` steps of ``B`` envs (trainer.py), then :func:`compute_gae`,
then :func:`make_update_fn` runs ``epochs x minibatches`` gradient steps as one jitted
function (two nested ``jax.lax.scan``), identical on CPU and GPU.

Choices where SPEC and paper are silent:

- Value loss ``0.5 * (V - R)^2`` without value clipping, times the critic coefficient 1.0.
- Advantages are normalised per robot inside each minibatch (mean 0, std 1 over that robot's
  samples), as the authors' code does (SPEC §5; ``per_robot_advantages``). Without it a robot
  whose returns are large (a tall quadruped that tracks) drowns the signal of one that
  struggles. ``per_robot_advantages=False`` normalises over the whole minibatch.
- Minibatches are drawn per environment when the update is given ``env_ids`` (both trainers
  do): the batch is the rollout's ``[T, B]`` flattened (sample ``i`` is step ``i // B`` of
  environment ``i % B``, ``B = len(env_ids)``), each epoch permutes every environment's ``T``
  steps with a key folded with the environment's global id, and minibatch ``m`` holds
  ``T // minibatches`` steps of *every*
  environment (``T % minibatches`` steps per environment and epoch are left out, as the flat
  scheme leaves out ``N % minibatches`` samples). Every robot then has the same share of every
  minibatch, and the minibatches do not depend on how the environments are split over
  processes: with ``axis_name`` (learn/distributed.py) each process holds the steps of its own
  environments, computes the gradient of its share, and the gradients, the advantage
  statistics, the KL and every metric are averaged with ``lax.pmean``/``psum``, which equals the
  one-process update on the whole batch up to float reassociation. Without ``env_ids`` the
  batch is one pool permuted as a whole (tests, benchmarks).
- Adam with ``eps = 1e-5``; gradients clipped to a global norm of 5.0 before Adam.
- Description tables: when the batch carries ``desc_index`` (learn/descriptions.py) the
  observations hold no per-sample descriptions; every minibatch passes the iteration's table
  of distinct descriptions and each sample's row index to the network, which computes the
  description-only branches once per table row (networks.py). Same values, less work.
- Optional linear warm-up of the step size over the first ``warmup_updates`` gradient steps
  (a factor ``min(1, (k + 1) / warmup_updates)`` on Adam's update, counted in the optimizer
  state so that it survives resuming; the logged ``learning_rate`` is the annealed base rate).
  Why: Adam's bias-corrected first steps are ``lr * sign(g)`` for every one of the ~860k
  parameters, whatever the gradient's size, and in a wide network these coherent moves add up:
  measured on Unitree Go2 (cpu preset batch, /tmp experiment in the learner's report) one
  step at lr 4e-4 moved the policy mean by 0.76 (std 1.0) on average and gave approx KL 4.2;
  16 such steps gave the KL ~195 of iteration 1. At lr 1e-4 the first step gave KL 0.29, i.e.
  KL grows with lr^2 — it is the step size, not a scale problem of observations
  (all within ~[-2, 2]), advantages (normalised per minibatch) or the value loss (actor and
  critic are separate networks; value_coef 0 gave the same first-step KL). ``warmup_updates``
  is 0 (off) for the paper preset, whose numbers are SPEC §5's; the cpu preset uses it.
- Optional KL early stop (``target_kl`` > 0): each minibatch's approx KL is measured at the
  parameters before its gradient step (the forward pass of the loss); once it exceeds
  ``target_kl`` that step and all later steps of the iteration are skipped (parameters and
  Adam state unchanged; jit-friendly, no data-dependent control flow). ``kl_stop_fraction``
  is the fraction of skipped steps. 0 (off) for the paper preset.
- Optional KL-adaptive step size (``adaptive_kl`` > 0, applied by the trainer between
  iterations, :func:`urma_cli.learn.trainer.adapt_lr_scale`): a factor <= 1 on the annealed
  rate, /1.5 when an iteration's KL exceeds 2 x ``adaptive_kl``, x1.5 (up to 1) below half of
  it; saved in checkpoints; the logged ``learning_rate`` is the rate actually used and
  ``lr_scale`` the factor. 0 (off) for the paper preset.
- The learning rate is an explicit input of every update (``optax.inject_hyperparams``), so
  the linear annealing follows environment steps (4e-4 -> 0 over the step budget), survives
  resuming unchanged and is logged exactly.
- Log-probabilities and entropies of the diagonal Gaussian sum over the robot's real joints
  only (``joint_mask``); padding joints carry no probability mass.
- Truncated episodes are bootstrapped by the trainer: ``r_t += gamma * V(s_final)`` where
  ``s_final`` is the last observation before the automatic reset (see trainer.py), then the
  trace is cut (``done = terminated | truncated``) like for terminations.
"""

from __future__ import annotations

import functools
import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any, NamedTuple

import jax
import jax.numpy as jnp
import optax
from jax.flatten_util import ravel_pytree

LOG_2PI = math.log(2.0 * math.pi)


@dataclass(frozen=True)
class PPOConfig:
    gamma: float = 0.99
    gae_lambda: float = 0.9
    clip: float = 0.1
    value_coef: float = 1.0
    entropy_coef: float = 0.0
    max_grad_norm: float = 5.0
    learning_rate: float = 4e-4
    anneal_lr: bool = True
    epochs: int = 10
    minibatches: int = 16
    adam_eps: float = 1e-5
    warmup_updates: int = 0  # gradient steps of linear step-size warm-up (0 = none)
    target_kl: float = 0.0  # skip the iteration's remaining gradient steps above this KL (0 = never)
    adaptive_kl: float = 0.0  # trainer scales the lr down/up (<= 1x) towards this iteration KL (0 = off)
    per_robot_advantages: bool = True  # normalise advantages per robot in each minibatch (authors' code)


class TrainState(NamedTuple):
    params: Any
    opt_state: Any


class Batch(NamedTuple):
    """Flat samples ``[N, ...]`` for the update.

    With ``desc_index`` [N] the observations' ``joint_desc``/``foot_desc`` are ``None`` and
    ``joint_desc_table`` [U, J, 23] / ``foot_desc_table`` [U, F, 10] hold the distinct
    descriptions (not split into minibatches)."""

    obs: Any
    actions: jnp.ndarray
    logp: jnp.ndarray
    advantages: jnp.ndarray
    returns: jnp.ndarray
    values: jnp.ndarray
    desc_index: Any = None
    joint_desc_table: Any = None
    foot_desc_table: Any = None

    def network_inputs(self):
        """``(obs, desc_index)`` to pass to the network for the whole batch."""
        if self.desc_index is None:
            return self.obs, None
        return self.obs._replace(joint_desc=self.joint_desc_table, foot_desc=self.foot_desc_table), self.desc_index


def normalize_advantages(adv, robot_id, num_groups: int, axis_name=None):
    """(adv - mean) / std per robot (``robot_id`` [N] in [0, num_groups)); one group: the whole batch.

    With ``axis_name`` (inside ``shard_map``) ``adv`` is this shard's part of the minibatch and
    the counts, means and variances are summed over the axis: the statistics of the whole
    minibatch, on every shard."""
    psum = (lambda x: jax.lax.psum(x, axis_name)) if axis_name is not None else (lambda x: x)  # noqa: E731
    if num_groups <= 1:
        count, total = psum(jnp.stack([jnp.asarray(adv.shape[0], adv.dtype), adv.sum()]))
        centred = adv - total / count
        return centred / (jnp.sqrt(psum(jnp.sum(centred * centred)) / count) + 1e-8)
    seg = functools.partial(jax.ops.segment_sum, segment_ids=robot_id, num_segments=num_groups)
    n, total = psum(jnp.stack([seg(jnp.ones_like(adv)), seg(adv)]))  # one collective for both
    n = jnp.maximum(n, 1.0)
    centred = adv - (total / n)[robot_id]
    std = jnp.sqrt(psum(seg(centred * centred)) / n)[robot_id]
    return centred / (std + 1e-8)


def make_optimizer(cfg: PPOConfig) -> optax.GradientTransformation:
    def build(learning_rate):
        parts = [optax.clip_by_global_norm(cfg.max_grad_norm), optax.adam(learning_rate, eps=cfg.adam_eps)]
        if cfg.warmup_updates > 0:
            w = float(cfg.warmup_updates)
            parts.append(optax.scale_by_schedule(lambda k: jnp.minimum(1.0, (k + 1.0) / w)))
        return optax.chain(*parts)

    return optax.inject_hyperparams(build)(learning_rate=cfg.learning_rate)


def learning_rate_at(cfg: PPOConfig, step: int, total_steps: int) -> float:
    """Linear annealing from ``learning_rate`` to 0 over ``total_steps`` environment steps."""
    if not cfg.anneal_lr or total_steps <= 0:
        return cfg.learning_rate
    return cfg.learning_rate * max(0.0, 1.0 - step / total_steps)


def gaussian_logp(mean, log_std, actions, mask):
    """log N(a; mean, exp(log_std)) summed over the real joints. Shapes [..., J] -> [...]."""
    z = (actions - mean) * jnp.exp(-log_std)
    per_joint = -0.5 * z * z - log_std - 0.5 * LOG_2PI
    return jnp.sum(jnp.where(mask, per_joint, 0.0), axis=-1)


def gaussian_entropy(log_std, mask):
    return jnp.sum(jnp.where(mask, log_std + 0.5 * (1.0 + LOG_2PI), 0.0), axis=-1)


def gaussian_kl(mean_p, log_std_p, mean_q, log_std_q, mask):
    """KL(p || q) of two diagonal Gaussians, closed form, summed over the real joints. [..., J] -> [...]."""
    per_joint = (log_std_q - log_std_p
                 + (jnp.exp(2 * log_std_p) + (mean_p - mean_q) ** 2) / (2 * jnp.exp(2 * log_std_q)) - 0.5)
    return jnp.sum(jnp.where(mask, per_joint, 0.0), axis=-1)


def compute_gae(rewards, values, dones, last_value, gamma: float, lam: float):
    """Generalised advantage estimation over ``[T, B]`` arrays.

    ``dones[t]`` says the episode ended after step ``t`` (terminated or truncated; truncation
    has been bootstrapped into ``rewards`` already). Returns ``(advantages, returns)``.
    """
    not_done = 1.0 - dones.astype(jnp.float32)
    next_values = jnp.concatenate([values[1:], last_value[None]], axis=0)
    deltas = rewards + gamma * next_values * not_done - values

    def back(adv_next, xs):
        delta, nd = xs
        adv = delta + gamma * lam * nd * adv_next
        return adv, adv

    _, adv = jax.lax.scan(back, jnp.zeros_like(last_value), (deltas, not_done), reverse=True)
    return adv, adv + values


def action_noise(key, shape, dtype, env_ids=None):
    """Standard normal noise ``[B, J]``; with ``env_ids`` [B] row ``b`` is drawn from
    ``fold_in(key, env_ids[b])``, so that an environment's noise does not depend on the batch
    (a process's share of the environments gets the rows the one-process run gives them)."""
    if env_ids is None:
        return jax.random.normal(key, shape, dtype)
    return jax.vmap(lambda e: jax.random.normal(jax.random.fold_in(key, e), shape[1:], dtype))(env_ids)


def make_act_fn(net) -> Callable:
    """Jitted ``act(params, obs, key, desc_index=None, env_ids=None) -> (actions, logp, value)``
    sampling the Gaussian policy (``desc_index``: ``obs`` holds description tables, see
    networks.py; ``env_ids``: per-environment noise, :func:`action_noise`)."""

    @jax.jit
    def act(params, obs, key, desc_index=None, env_ids=None):
        mean, log_std, value, _ = net.apply(params, obs, desc_index)
        noise = action_noise(key, mean.shape, mean.dtype, env_ids)
        actions = jnp.where(obs.joint_mask, mean + jnp.exp(log_std) * noise, 0.0)
        return actions, gaussian_logp(mean, log_std, actions, obs.joint_mask), value

    return act


def make_value_fn(net) -> Callable:
    return jax.jit(lambda params, obs, desc_index=None: net.apply(params, obs, desc_index, method="value"))


def make_update_fn(net, optimizer: optax.GradientTransformation, cfg: PPOConfig,
                   num_robots: int | None = None, axis_name: str | None = None) -> Callable:
    """``update(state, batch, lr, key, env_ids=None) -> (state, metrics)``: all epochs and minibatches.

    ``num_robots``: how many robot ids the batch's ``obs.robot_id`` spans (the env's robots;
    default the network's) for the per-robot advantage normalisation. ``env_ids`` [B]: the
    batch is ``[T, B]`` flattened (``T = N // B`` steps of each environment, time-major) and
    minibatches are drawn per environment (module docs). Jitted; with ``axis_name`` it is the per-shard
    function to run under ``shard_map`` (learn/distributed.py), not jitted, and every
    reduction over samples is also taken over the axis.

    Longer than 80 lines on purpose: the PPO update (advantages, loss, minibatch and epoch loops,
    statistics) reads top to bottom in one place, CleanRL-style."""
    groups = int(num_robots if num_robots is not None else getattr(net, "num_robots", 1))
    groups = groups if cfg.per_robot_advantages else 1
    if axis_name is None:
        pmean = pmean_tree = lambda x: x  # noqa: E731
    else:
        pmean = lambda x: jax.lax.pmean(x, axis_name)  # noqa: E731

        def pmean_tree(tree):  # one collective for the whole tree (not one per leaf)
            flat, unravel = ravel_pytree(tree)
            return unravel(pmean(flat))

    def loss_fn(params, mb: Batch, adv, tables):
        obs, desc_index = mb._replace(joint_desc_table=tables[0], foot_desc_table=tables[1]).network_inputs()
        mean, log_std, value, temps = net.apply(params, obs, desc_index)
        mask = obs.joint_mask
        logp = gaussian_logp(mean, log_std, mb.actions, mask)
        logratio = logp - mb.logp
        ratio = jnp.exp(logratio)
        pg_loss = jnp.maximum(-adv * ratio, -adv * jnp.clip(ratio, 1.0 - cfg.clip, 1.0 + cfg.clip)).mean()
        v_loss = 0.5 * jnp.mean((value - mb.returns) ** 2)
        entropy = gaussian_entropy(log_std, mask).mean()
        loss = pg_loss + cfg.value_coef * v_loss - cfg.entropy_coef * entropy
        # this shard's means (every shard holds the same number of samples) and sums
        stats = {
            "loss": loss,
            "policy_loss": pg_loss,
            "value_loss": v_loss,
            "entropy": entropy,
            "approx_kl": jnp.mean(ratio - 1.0 - logratio),
            "clip_fraction": jnp.mean((jnp.abs(ratio - 1.0) > cfg.clip).astype(jnp.float32)),
            "std_sum": jnp.sum(jnp.where(mask, jnp.exp(log_std), 0.0)),
            "joint_count": mask.sum().astype(jnp.float32),
        }
        return loss, stats

    grad_fn = jax.value_and_grad(loss_fn, has_aux=True)

    def update(state: TrainState, batch: Batch, lr, key, env_ids=None):
        n = batch.advantages.shape[0]
        opt_state = state.opt_state
        opt_state.hyperparams["learning_rate"] = jnp.asarray(lr, jnp.float32)
        state = TrainState(state.params, opt_state)
        tables = (batch.joint_desc_table, batch.foot_desc_table)
        samples = batch._replace(joint_desc_table=None, foot_desc_table=None)
        if env_ids is None:  # one pool of n samples, permuted as a whole
            num_envs, steps = 1, n
        else:
            num_envs = env_ids.shape[0]
            steps = n // num_envs
        mb_steps = steps // cfg.minibatches
        per_env = jax.tree_util.tree_map(lambda x: x.reshape((steps, num_envs) + x.shape[1:]).swapaxes(0, 1),
                                         samples)  # [environment, step, ...]
        rows = jnp.arange(num_envs)[:, None]

        def minibatch_step(carry, idx):  # idx [num_envs, mb_steps]: the steps of each environment
            st, stopped = carry
            mb = jax.tree_util.tree_map(lambda x: x[rows, idx].reshape((-1,) + x.shape[2:]), per_env)
            adv = normalize_advantages(mb.advantages, mb.obs.robot_id, groups, axis_name)
            (_, stats), grads = grad_fn(st.params, mb, adv, tables)
            grads = pmean_tree(grads)  # equal shares: the mean over the whole minibatch
            stats = pmean_tree(stats)  # (the ratio of the means of sums is the ratio of the sums)
            stats["action_std"] = stats.pop("std_sum") / jnp.maximum(stats.pop("joint_count"), 1e-6)
            updates, opt_state = optimizer.update(grads, st.opt_state, st.params)
            new = TrainState(optax.apply_updates(st.params, updates), opt_state)
            if cfg.target_kl > 0:
                stopped = stopped | (stats["approx_kl"] > cfg.target_kl)
                new = jax.tree_util.tree_map(lambda a, b: jnp.where(stopped, a, b), st, new)
            stats["grad_norm"] = optax.tree.norm(grads)
            stats["kl_stop_fraction"] = stopped.astype(jnp.float32)
            return (new, stopped), stats

        def epoch_step(carry, k):
            if env_ids is None:
                perm = jax.random.permutation(k, n)[None]
            else:
                perm = jax.vmap(lambda e: jax.random.permutation(jax.random.fold_in(k, e), steps))(env_ids)
            idx = perm[:, : mb_steps * cfg.minibatches].reshape(num_envs, cfg.minibatches, mb_steps)
            return jax.lax.scan(minibatch_step, carry, idx.transpose(1, 0, 2))

        (state, _), stats = jax.lax.scan(epoch_step, (state, jnp.asarray(False)), jax.random.split(key, cfg.epochs))
        metrics = jax.tree_util.tree_map(jnp.mean, stats)
        resid = batch.returns - batch.values
        mean_r, mean_e = pmean(jnp.stack([jnp.mean(batch.returns), jnp.mean(resid)]))
        var_r, var_e = pmean(jnp.stack([jnp.mean((batch.returns - mean_r) ** 2), jnp.mean((resid - mean_e) ** 2)]))
        metrics["explained_variance"] = jnp.where(var_r > 0, 1.0 - var_e / var_r, jnp.nan)
        metrics["learning_rate"] = jnp.asarray(lr, jnp.float32)
        return state, metrics

    return update if axis_name is not None else jax.jit(update)
