"""Policy and value networks: URMA (SPEC §4, paper eq. 2-3) and the paper's baselines.

Every network is a ``flax.linen`` module whose ``__call__(obs)`` takes an ``Observation``
pytree (jnp arrays, batch ``B``) and returns ``(mean [B, J_max], log_std [B, J_max],
value [B])``. The mean is clipped to ±10 (before the env multiplies it by sigma_a), the
standard deviation to [1e-8, 2.0] (paper table 4). Outputs for padding joints are
meaningless and are masked out by the learner (log-probabilities and entropies sum over
``joint_mask`` only); URMA additionally never lets padding joints or feet influence any
real joint.

Choices made where SPEC and paper are silent (documented here, tested in
tests/learn/test_networks.py):

- The learnable temperature is stored as ``log tau`` (so that it stays positive) and
  initialised to ``log 1.0``; the softmax divides by ``exp(log tau) + 0.015``.
- ``f_psi`` (Dense 4 -> ELU) is also used for feet (Dense 4 on the 2 foot values).
- The actor core ends with the linear Dense 128 of SPEC §4 (no activation); the critic core
  is 512 -> LN -> ELU -> 256 -> ELU -> 128 -> ELU -> 1.
- Initialisation as in the authors' code (SPEC §4): orthogonal with gain sqrt(2) on the hidden
  Dense layers of the cores, decoders and MLP baselines, orthogonal 0.01 on the mean's last
  Dense, orthogonal 0.1 with bias log(1.0) = 0 on URMA's log-std Dense (the baselines' state-
  independent log-std vector starts at 0), orthogonal 1.0 on the critics' output; biases zero.
  The attention encoders' Dense layers keep Flax's default (LeCun normal) — SPEC is silent.
  Why it matters: with Flax's default on the mean's last layer every joint of a fresh URMA
  policy shared a random offset of up to +-1 action unit and the first Adam step moved the
  means ~47x more (issue 10).
- Description tables (speed, no change of values): everything that depends only on a
  description vector — the attention weights softmax(f_phi(d)/tau), the decoder's
  g_omega(d_j), its share of the mean's first layer and the log-std head — is computed on
  ``obs.joint_desc`` / ``obs.foot_desc`` as given and, when ``desc_index`` [B] is passed,
  gathered per sample afterwards: the learner then passes a table of the U distinct
  descriptions of a batch (U ~ number of environments, the batch has thousands of samples)
  instead of one copy per sample. Gradients flow through the gather.
- Actor and critic are separate networks (no shared parameters).
- Baselines (no description vectors, they see the padded joint order):
  ``multi_head`` = one input encoder and one output decoder per morphology group
  (0 quadruped, 1 biped/humanoid, 2 hexapod/other) around a shared core; all three heads are
  evaluated and each row picks its group's output (jit-friendly, 3x the head FLOPs).
  ``padding`` = one MLP on the zero-padded flat observation plus a one-hot robot id over the
  training robot list. Both use a state-independent log-std vector per joint (per group for
  multi-head), initialised to 0 (std 1.0). The default widths give 430k ± 10k policy
  parameters at the paper's dimensions (J_max 24, F_max 6, 16 robots); the trainer re-solves
  the first width for the actual robot set (:func:`budget_config`), so the budget holds for
  any J_max / F_max / number of robots (URMA's own count does not depend on them).
- ``single`` = plain MLP 512 -> LN -> ELU -> 256 -> ELU -> 128 -> ELU -> J for one robot.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass

import flax.linen as nn
import jax
import jax.numpy as jnp

from ..env.types import critic_columns

ARCHS = ("urma", "multi_head", "padding", "single")
STD_HEADS = ("paper", "scaled")

MEAN_CLIP = 10.0
LOG_STD_MIN = float(jnp.log(1e-8))
LOG_STD_MAX = float(jnp.log(2.0))
NUM_MORPH_GROUPS = 3


@dataclass(frozen=True)
class NetworkConfig:
    """Sizes of SPEC §4 (reference implementation). ``layer_norm=False`` is the paper's ablation."""

    arch: str = "urma"
    layer_norm: bool = True
    joint_latent: int = 64
    foot_latent: int = 32
    obs_embed: int = 4
    core: tuple[int, ...] = (512, 256, 128)
    decoder: int = 128
    init_temperature: float = 1.0
    min_temperature: float = 0.015
    # opt-in, not the paper's URMA (``urma train --readout``): each joint also reads the core
    # latent through its own description-made vector and gets a description-made offset,
    # mean_j += <core / rms(core), W_r g_j + b_r> / C + (w_o . g_j + b_o)  (see URMAActor)
    decoder_readout: bool = False
    # log-std head (SPEC §4: Dense 1 on g_omega(d_j)). "scaled" (opt-in, ``urma train --std-head
    # scaled``) divides its input by g's width: Adam moves each of the Dense's G weights by ~lr per
    # step, so the paper head's log-std moves up to ~lr * sum_k |g_k| (~100 lr) per step, where the
    # baselines' free log-std vector moves by ~lr; scaled, it moves by ~lr * mean_k |g_k|
    std_head: str = "paper"
    # opt-in (``urma train --desc-contrast``): the description inputs of f_phi and g_omega are
    # [d_j, (d_j - mean_R d) / (std_R d + 0.1)], the robot's joints' (feet's) mean and spread per
    # value (see contrast_descriptions)
    desc_contrast: bool = False
    # opt-in, every arch (``urma train --actor-lin-vel``): the actor also reads the trunk's linear
    # velocity in its own frame, the critic's ``lin_vel`` block (see actor_general)
    actor_lin_vel: bool = False
    # baselines
    head_width: int = 256  # multi-head: per-group encoder width
    head_decoder: int = 104  # multi-head: per-group decoder width
    padding_core: tuple[int, ...] = (576, 424, 256)
    single_core: tuple[int, ...] = (512, 256, 128)


HIDDEN_INIT = nn.initializers.orthogonal(2.0 ** 0.5)
MEAN_OUT_INIT = nn.initializers.orthogonal(0.01)
LOG_STD_INIT = nn.initializers.orthogonal(0.1)
VALUE_OUT_INIT = nn.initializers.orthogonal(1.0)


def _dense(width: int, name: str, init=HIDDEN_INIT):
    return nn.Dense(width, kernel_init=init, bias_init=nn.initializers.zeros, name=name)


def _gather(x, index):
    """Rows of a per-description array for each sample (identity without an index)."""
    return x if index is None else jnp.take(x, index, axis=0)


def _norm(x, on: bool, name: str | None = None):
    return nn.LayerNorm(epsilon=1e-6, name=name)(x) if on else x


def actor_general(obs, lin_vel: bool = False) -> jnp.ndarray:
    """The actor's general input: ``obs.general`` [B, 16], with ``lin_vel`` followed by the trunk's
    linear velocity in the trunk frame [B, 3] (m/s, the critic's ``lin_vel`` columns).

    Why an option: the paper's actor does not see it (the critic does), and the shipped
    quadruped policy falls mostly 1-1.5 s after the command reverses sideways (docs/results,
    session 10), when it cannot tell how fast its trunk is still sliding; the pipeline rerun with
    it fell as often (session 11). legged_gym's actors read it; on a robot it is a state
    estimate. It carries no observation noise and is never dropped (the critic's copy has
    neither)."""
    if not lin_vel:
        return obs.general
    return jnp.concatenate([obs.general, obs.critic_general[:, critic_columns("lin_vel")]], axis=-1)


def flat_obs(obs, critic: bool = False, lin_vel: bool = False) -> jnp.ndarray:
    """Zero-padded flat observation of the baselines: joints, feet, general (critic: 20; an actor
    with ``lin_vel``: 19, see :func:`actor_general`)."""
    B = obs.joint_obs.shape[0]
    jo = jnp.where(obs.joint_mask[..., None], obs.joint_obs, 0.0).reshape(B, -1)
    fo = jnp.where(obs.foot_mask[..., None], obs.foot_obs, 0.0).reshape(B, -1)
    g = obs.critic_general if critic else actor_general(obs, lin_vel)
    return jnp.concatenate([jo, fo, g], axis=-1)


def contrast_descriptions(desc, mask=None):
    """``[d_j, (d_j - mean d) / (std d + 0.1)]`` over the robot's real rows of ``desc``
    [..., N, D] -> [..., N, 2 D]. Real rows: ``mask`` [..., N] when given (rows outside it are
    zeroed first), else the rows that are not all zero (the envs zero padding rows, and
    ``descriptions.tabled_batch`` zeroes them by the mask before building a table).

    Why: the description vectors of one robot's joints share most of their values (gains, mass,
    size, and for mirrored legs all but a sign): on Go2 FL_hip and FR_hip have cosine 0.986, and
    the paper's f_phi (Dense -> LayerNorm, which removes the scale) gives them attention
    weights with cosine 0.996 at tau 1 (0.93 at 0.1), so the core sees little more than the sum
    of mirrored joints' states. The contrast part is what tells the robot's joints apart."""
    if mask is not None:
        desc = jnp.where(mask[..., None], desc, 0.0)
    real = jnp.any(desc != 0, axis=-1, keepdims=True)
    n = jnp.maximum(jnp.sum(real, axis=-2, keepdims=True), 1)
    mean = jnp.sum(jnp.where(real, desc, 0.0), axis=-2, keepdims=True) / n
    c = jnp.where(real, desc - mean, 0.0)
    std = jnp.sqrt(jnp.sum(c * c, axis=-2, keepdims=True) / n)
    return jnp.concatenate([desc, c / (std + 0.1)], axis=-1)


class AttentionEncoder(nn.Module):
    """z = Σ_j mask_j · softmax(f_phi(d_j) / (tau + tau_min)) ⊗ f_psi(o_j)  (paper eq. 2)."""

    latent: int
    obs_embed: int
    layer_norm: bool
    init_temperature: float
    min_temperature: float
    desc_contrast: bool = False

    @nn.compact
    def __call__(self, obs, desc, mask, desc_index=None):
        if self.desc_contrast:  # a description table (desc_index) has its padding rows zeroed
            desc = contrast_descriptions(desc, mask if desc_index is None else None)
        h = nn.Dense(self.latent, name="desc_in")(desc)
        h = nn.elu(_norm(h, self.layer_norm, "desc_ln"))
        h = jnp.tanh(nn.Dense(self.latent, name="desc_out")(h))
        log_tau = self.param("log_temperature", nn.initializers.constant(jnp.log(self.init_temperature)), ())
        tau = jnp.exp(log_tau) + self.min_temperature
        attn = _gather(jax.nn.softmax(h / tau, axis=-1), desc_index)  # [B, N, latent]
        emb = nn.elu(nn.Dense(self.obs_embed, name="obs_embed")(obs))  # [B, N, obs_embed]
        m = mask.astype(attn.dtype)[..., None]
        z = jnp.einsum("bnl,bne->ble", attn * m, emb)  # masked sum over joints
        return z.reshape(z.shape[0], -1), emb, tau


class ConcatDense(nn.Module):
    """``Dense(concat([broadcast(core), emb_j, g_j]))`` per joint, computed without the concatenation.

    The parameters are exactly ``nn.Dense``'s (``kernel`` [C + E + G, width], ``bias``), but the
    core latent, which is the same for every joint of a sample, is multiplied once per sample
    instead of once per joint: ``core @ K_c`` [B, width] is broadcast and added to
    ``emb_j @ K_e + g_j @ K_g`` [B, J, width]. Same values (up to float rounding), ~180k fewer
    multiply-adds per sample for 12 joints (the per-joint decoder is the largest cost of the
    update on the CPU).
    """

    features: int

    @nn.compact
    def __call__(self, core, emb, g, desc_index=None):
        # g may be a description table [U, J, G]: its product is gathered per sample (module doc)
        c, e = core.shape[-1], emb.shape[-1]
        kernel = self.param("kernel", HIDDEN_INIT, (c + e + g.shape[-1], self.features))
        bias = self.param("bias", nn.initializers.zeros, (self.features,))
        per_sample = core @ kernel[:c] + bias
        return per_sample[:, None, :] + emb @ kernel[c:c + e] + _gather(g @ kernel[c + e:], desc_index)


def _encoders(c: NetworkConfig, obs, desc_index=None):
    """The joint and foot attention encoders of an URMA actor or critic (called inside its
    compact ``__call__``, so the submodules are that module's ``joint_encoder`` and
    ``foot_encoder``): ((z_joints, f_psi(o_j), tau_j), (z_feet, f_psi(o_f), tau_f))."""
    joints = AttentionEncoder(c.joint_latent, c.obs_embed, c.layer_norm, c.init_temperature,
                              c.min_temperature, c.desc_contrast, name="joint_encoder")(
        obs.joint_obs, obs.joint_desc, obs.joint_mask, desc_index)
    feet = AttentionEncoder(c.foot_latent, c.obs_embed, c.layer_norm, c.init_temperature,
                            c.min_temperature, c.desc_contrast, name="foot_encoder")(
        obs.foot_obs, obs.foot_desc, obs.foot_mask, desc_index)
    return joints, feet


class URMAActor(nn.Module):
    cfg: NetworkConfig

    @nn.compact
    def __call__(self, obs, desc_index=None):
        c = self.cfg
        (zj, emb_j, tau_j), (zf, _, tau_f) = _encoders(c, obs, desc_index)
        x = jnp.concatenate([actor_general(obs, c.actor_lin_vel), zj, zf], axis=-1)
        for i, w in enumerate(c.core):
            x = _dense(w, f"core_{i}")(x)
            if i == 0:
                x = _norm(x, c.layer_norm, "core_ln")
            if i < len(c.core) - 1:
                x = nn.elu(x)
        # universal morphology decoder, per joint (g on the description table, gathered below)
        d = obs.joint_desc
        if c.desc_contrast:
            d = contrast_descriptions(d, obs.joint_mask if desc_index is None else None)
        g = _dense(c.decoder, "dec_desc_in")(d)
        g = nn.elu(_norm(g, c.layer_norm, "dec_desc_ln"))
        g = _dense(c.decoder, "dec_desc_out")(g)  # [U or B, J, 128]
        h = ConcatDense(c.decoder, name="mean_in")(x, jax.lax.stop_gradient(emb_j), g, desc_index)
        h = nn.elu(_norm(h, c.layer_norm, "mean_ln"))
        mean = _dense(1, "mean_out", MEAN_OUT_INIT)(h)[..., 0]
        if c.decoder_readout:
            # <x / rms(x), W_r g_j + b_r> / C: without the normalisation the bilinear form's Adam
            # steps (every entry of W_r moves by ~lr at once) change the mean by O(10) per step
            r = _gather(_dense(x.shape[-1], "readout", MEAN_OUT_INIT)(g), desc_index)  # [B, J, C]
            x_hat = x * jax.lax.rsqrt(jnp.mean(x * x, axis=-1, keepdims=True) + 1e-6)
            mean = mean + jnp.einsum("bc,bjc->bj", x_hat, r) / x.shape[-1]
            # and a per-joint offset straight from the description, learned as fast as the log-std
            mean = mean + _gather(_dense(1, "offset", MEAN_OUT_INIT)(g)[..., 0], desc_index)
        mean = jnp.clip(mean, -MEAN_CLIP, MEAN_CLIP)
        g_std = g / g.shape[-1] if c.std_head == "scaled" else g
        log_std = _gather(_dense(1, "log_std", LOG_STD_INIT)(g_std)[..., 0], desc_index)
        log_std = jnp.clip(log_std, LOG_STD_MIN, LOG_STD_MAX)
        return mean, log_std, jnp.stack([tau_j, tau_f])


class URMACritic(nn.Module):
    cfg: NetworkConfig

    @nn.compact
    def __call__(self, obs, desc_index=None):
        (zj, _, _), (zf, _, _) = _encoders(self.cfg, obs, desc_index)
        c = self.cfg
        x = jnp.concatenate([obs.critic_general, zj, zf], axis=-1)
        return _mlp(x, c.core, c.layer_norm, 1, "core", VALUE_OUT_INIT)[..., 0]


def _mlp(x, widths, layer_norm: bool, out: int, prefix: str, out_init: Callable = HIDDEN_INIT):
    for i, w in enumerate(widths):
        x = _dense(w, f"{prefix}_{i}")(x)
        if i == 0:
            x = _norm(x, layer_norm, f"{prefix}_ln")
        x = nn.elu(x)
    return _dense(out, f"{prefix}_out", out_init)(x)


def _mlp_policy_or_value(module: nn.Module, x, widths, layer_norm: bool, j_max: int, critic: bool):
    """The flat-MLP baselines' output (called inside ``module``'s compact ``__call__``): the value
    [B] for a critic, else (mean clipped ±10, a state-independent log-std per joint, no temperatures)."""
    if critic:
        return _mlp(x, widths, layer_norm, 1, "mlp", VALUE_OUT_INIT)[..., 0]
    mean = _mlp(x, widths, layer_norm, j_max, "mlp", MEAN_OUT_INIT)
    log_std = jnp.broadcast_to(module.param("log_std", nn.initializers.zeros, (j_max,)), mean.shape)
    return jnp.clip(mean, -MEAN_CLIP, MEAN_CLIP), jnp.clip(log_std, LOG_STD_MIN, LOG_STD_MAX), jnp.zeros((0,))


class MultiHeadNet(nn.Module):
    """Per-morphology encoder and decoder heads around a shared core (actor or critic)."""

    cfg: NetworkConfig
    j_max: int
    critic: bool = False

    @nn.compact
    def __call__(self, obs, desc_index=None):  # no description input: desc_index is unused
        c = self.cfg
        x = flat_obs(obs, self.critic, c.actor_lin_vel)
        out_dim = 1 if self.critic else self.j_max
        out_init = VALUE_OUT_INIT if self.critic else MEAN_OUT_INIT
        group = jnp.clip(obs.morph_group, 0, NUM_MORPH_GROUPS - 1)
        enc = jnp.stack([nn.elu(_norm(_dense(c.head_width, f"enc_{k}")(x), c.layer_norm, f"enc_ln_{k}"))
                         for k in range(NUM_MORPH_GROUPS)], axis=1)  # [B, G, W]
        h = jnp.take_along_axis(enc, group[:, None, None], axis=1)[:, 0]
        for i, w in enumerate(c.core[:-1]):
            h = nn.elu(_dense(w, f"core_{i}")(h))
        outs = []
        for k in range(NUM_MORPH_GROUPS):
            d = nn.elu(_norm(_dense(c.head_decoder, f"dec_{k}")(h), c.layer_norm, f"dec_ln_{k}"))
            outs.append(_dense(out_dim, f"dec_out_{k}", out_init)(d))
        out = jnp.take_along_axis(jnp.stack(outs, 1), group[:, None, None], axis=1)[:, 0]
        if self.critic:
            return out[..., 0]
        log_std = self.param("log_std", nn.initializers.zeros, (NUM_MORPH_GROUPS, self.j_max))[group]
        return jnp.clip(out, -MEAN_CLIP, MEAN_CLIP), jnp.clip(log_std, LOG_STD_MIN, LOG_STD_MAX), jnp.zeros((0,))


class PaddingNet(nn.Module):
    """MLP on the zero-padded flat observation plus a one-hot id over the training robots."""

    cfg: NetworkConfig
    j_max: int
    num_robots: int
    critic: bool = False

    @nn.compact
    def __call__(self, obs, desc_index=None):  # no description input: desc_index is unused
        c = self.cfg
        onehot = jax.nn.one_hot(obs.robot_id, self.num_robots)
        x = jnp.concatenate([flat_obs(obs, self.critic, c.actor_lin_vel), onehot], axis=-1)
        return _mlp_policy_or_value(self, x, c.padding_core, c.layer_norm, self.j_max, self.critic)


class SingleNet(nn.Module):
    """Plain MLP for single-robot runs (flat observation of the one robot)."""

    cfg: NetworkConfig
    j_max: int
    critic: bool = False

    @nn.compact
    def __call__(self, obs, desc_index=None):  # no description input: desc_index is unused
        c = self.cfg
        x = flat_obs(obs, self.critic, c.actor_lin_vel)
        return _mlp_policy_or_value(self, x, c.single_core, c.layer_norm, self.j_max, self.critic)


class ActorCritic(nn.Module):
    """Actor and critic side by side: ``apply(params, obs) -> (mean, log_std, value, temperatures)``.

    ``apply(params, obs, desc_index)``: ``obs.joint_desc`` / ``obs.foot_desc`` are tables of
    distinct descriptions [U, ...] and ``desc_index`` [B] picks each sample's row (module doc).

    ``temperatures`` is ``[joint tau, foot tau]`` (effective, including the minimum) for URMA
    and empty for the baselines.
    """

    cfg: NetworkConfig
    j_max: int
    num_robots: int

    def setup(self):
        a = self.cfg.arch
        if a == "urma":
            self.actor, self.critic = URMAActor(self.cfg), URMACritic(self.cfg)
        elif a == "multi_head":
            self.actor = MultiHeadNet(self.cfg, self.j_max)
            self.critic = MultiHeadNet(self.cfg, self.j_max, critic=True)
        elif a == "padding":
            self.actor = PaddingNet(self.cfg, self.j_max, self.num_robots)
            self.critic = PaddingNet(self.cfg, self.j_max, self.num_robots, critic=True)
        elif a == "single":
            self.actor = SingleNet(self.cfg, self.j_max)
            self.critic = SingleNet(self.cfg, self.j_max, critic=True)
        else:  # guarded by the config layer; a programming error here
            raise ValueError(f"unknown architecture {a!r}")

    def __call__(self, obs, desc_index=None):
        mean, log_std, temps = self.actor(obs, desc_index)
        return mean, log_std, self.critic(obs, desc_index), temps

    def policy(self, obs, desc_index=None):
        return self.actor(obs, desc_index)

    def value(self, obs, desc_index=None):
        return self.critic(obs, desc_index)


URMA_POLICY_PARAMS = 431_648  # URMA's actor at the SPEC §4 sizes (independent of joints and robots)


def budget_config(cfg: NetworkConfig, sample_obs, j_max: int, num_robots: int,
                  target: int = URMA_POLICY_PARAMS) -> NetworkConfig:
    """The baseline's first width (multi-head per-group encoder, padding MLP first layer) chosen
    so that its policy has ``target`` parameters for this robot set's J_max, F_max and number
    of robots (paper: all architectures 430k ± 10k). URMA and single are returned unchanged.
    The count is affine in that width, so two ``eval_shape`` counts solve for it."""
    from dataclasses import replace

    if cfg.arch not in ("multi_head", "padding"):
        return cfg

    def with_width(w: int) -> NetworkConfig:
        if cfg.arch == "multi_head":
            return replace(cfg, head_width=w)
        return replace(cfg, padding_core=(w,) + tuple(cfg.padding_core[1:]))

    def count(w: int) -> int:
        net = ActorCritic(with_width(w), j_max=j_max, num_robots=num_robots)
        return policy_param_count(jax.eval_shape(net.init, jax.random.key(0), sample_obs))

    a, b = count(128), count(256)
    w = max(16, int(round(128 + (target - a) * 128 / (b - a))))
    return with_width(w)


def make_network(arch: str, j_max: int, num_robots: int, layer_norm: bool = True) -> ActorCritic:
    return ActorCritic(NetworkConfig(arch=arch, layer_norm=layer_norm), j_max=j_max, num_robots=num_robots)


def count_params(tree) -> int:
    return int(sum(x.size for x in jax.tree_util.tree_leaves(tree)))


def policy_param_count(params) -> int:
    """Parameters of the actor only (the paper's "policy network parameters")."""
    return count_params(params["params"]["actor"])


def reset_action_std(params, std: float):
    """``params`` with the actor's exploration noise set to ``std`` on every joint, the mean
    untouched (``urma finetune --init-std``). URMA's log-std head (a Dense on g_omega(d_j)) gets
    a zero kernel and the bias log(std); the baselines' free log-std vectors are filled with
    log(std). Returns a new tree; ``params`` is not changed."""
    if not (std > 0 and LOG_STD_MIN < math.log(std) <= LOG_STD_MAX):
        raise ValueError(f"std {std} outside ({math.exp(LOG_STD_MIN):.0e}, {math.exp(LOG_STD_MAX):g}]")
    actor = dict(params["params"]["actor"])
    value = jnp.float32(math.log(std))
    if isinstance(actor.get("log_std"), Mapping):  # URMA: Dense(1) on the description latent
        head = actor["log_std"]
        actor["log_std"] = {"kernel": jnp.zeros_like(head["kernel"]), "bias": jnp.full_like(head["bias"], value)}
    elif "log_std" in actor:
        actor["log_std"] = jnp.full_like(actor["log_std"], value)
    else:
        raise ValueError("the actor has no log-std parameters")
    return {**params, "params": {**params["params"], "actor": actor}}
