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
from dataclasses import dataclass
from typing import Any, Callable, NamedTuple

import jax
import jax.numpy as jnp
import optax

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


def normalize_advantages(adv, robot_id, num_groups: int):
    """(adv - mean) / std per robot (``robot_id`` [N] in [0, num_groups)); one group: the whole batch."""
    if num_groups <= 1:
        return (adv - adv.mean()) / (adv.std() + 1e-8)
    seg = functools.partial(jax.ops.segment_sum, segment_ids=robot_id, num_segments=num_groups)
    n = jnp.maximum(seg(jnp.ones_like(adv)), 1.0)
    centred = adv - (seg(adv) / n)[robot_id]
    std = jnp.sqrt(seg(centred * centred) / n)[robot_id]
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


def make_act_fn(net) -> Callable:
    """Jitted ``act(params, obs, key, desc_index=None) -> (actions, logp, value)`` sampling the
    Gaussian policy (``desc_index``: ``obs`` holds description tables, see networks.py)."""

    @jax.jit
    def act(params, obs, key, desc_index=None):
        mean, log_std, value, _ = net.apply(params, obs, desc_index)
        noise = jax.random.normal(key, mean.shape, mean.dtype)
        actions = jnp.where(obs.joint_mask, mean + jnp.exp(log_std) * noise, 0.0)
        return actions, gaussian_logp(mean, log_std, actions, obs.joint_mask), value

    return act


def make_value_fn(net) -> Callable:
    return jax.jit(lambda params, obs, desc_index=None: net.apply(params, obs, desc_index, method="value"))


def make_update_fn(net, optimizer: optax.GradientTransformation, cfg: PPOConfig,
                   num_robots: int | None = None) -> Callable:
    """Jitted ``update(state, batch, lr, key) -> (state, metrics)``: all epochs and minibatches.

    ``num_robots``: how many robot ids the batch's ``obs.robot_id`` spans (the env's robots;
    default the network's) for the per-robot advantage normalisation."""
    groups = int(num_robots if num_robots is not None else getattr(net, "num_robots", 1))
    groups = groups if cfg.per_robot_advantages else 1

    def loss_fn(params, mb: Batch, tables):
        obs, desc_index = mb._replace(joint_desc_table=tables[0], foot_desc_table=tables[1]).network_inputs()
        mean, log_std, value, temps = net.apply(params, obs, desc_index)
        mask = obs.joint_mask
        logp = gaussian_logp(mean, log_std, mb.actions, mask)
        logratio = logp - mb.logp
        ratio = jnp.exp(logratio)
        adv = normalize_advantages(mb.advantages, obs.robot_id, groups)
        pg_loss = jnp.maximum(-adv * ratio, -adv * jnp.clip(ratio, 1.0 - cfg.clip, 1.0 + cfg.clip)).mean()
        v_loss = 0.5 * jnp.mean((value - mb.returns) ** 2)
        entropy = gaussian_entropy(log_std, mask).mean()
        loss = pg_loss + cfg.value_coef * v_loss - cfg.entropy_coef * entropy
        n_real = jnp.maximum(mask.sum(), 1)
        stats = {
            "loss": loss,
            "policy_loss": pg_loss,
            "value_loss": v_loss,
            "entropy": entropy,
            "approx_kl": jnp.mean(ratio - 1.0 - logratio),
            "clip_fraction": jnp.mean((jnp.abs(ratio - 1.0) > cfg.clip).astype(jnp.float32)),
            "action_std": jnp.sum(jnp.where(mask, jnp.exp(log_std), 0.0)) / n_real,
        }
        return loss, stats

    grad_fn = jax.value_and_grad(loss_fn, has_aux=True)

    @jax.jit
    def update(state: TrainState, batch: Batch, lr, key):
        n = batch.advantages.shape[0]
        mb_size = n // cfg.minibatches
        opt_state = state.opt_state
        opt_state.hyperparams["learning_rate"] = jnp.asarray(lr, jnp.float32)
        state = TrainState(state.params, opt_state)
        tables = (batch.joint_desc_table, batch.foot_desc_table)
        samples = batch._replace(joint_desc_table=None, foot_desc_table=None)

        def minibatch_step(carry, idx):
            st, stopped = carry
            mb = jax.tree_util.tree_map(lambda x: jnp.take(x, idx, axis=0), samples)
            (_, stats), grads = grad_fn(st.params, mb, tables)
            updates, opt_state = optimizer.update(grads, st.opt_state, st.params)
            new = TrainState(optax.apply_updates(st.params, updates), opt_state)
            if cfg.target_kl > 0:
                stopped = stopped | (stats["approx_kl"] > cfg.target_kl)
                new = jax.tree_util.tree_map(lambda a, b: jnp.where(stopped, a, b), st, new)
            stats["grad_norm"] = optax.tree.norm(grads)
            stats["kl_stop_fraction"] = stopped.astype(jnp.float32)
            return (new, stopped), stats

        def epoch_step(carry, k):
            perm = jax.random.permutation(k, n)[: mb_size * cfg.minibatches]
            return jax.lax.scan(minibatch_step, carry, perm.reshape(cfg.minibatches, mb_size))

        (state, _), stats = jax.lax.scan(epoch_step, (state, jnp.asarray(False)), jax.random.split(key, cfg.epochs))
        metrics = jax.tree_util.tree_map(jnp.mean, stats)
        var_r = jnp.var(batch.returns)
        metrics["explained_variance"] = jnp.where(var_r > 0, 1.0 - jnp.var(batch.returns - batch.values) / var_r,
                                                  jnp.nan)
        metrics["learning_rate"] = jnp.asarray(lr, jnp.float32)
        return state, metrics

    return update
