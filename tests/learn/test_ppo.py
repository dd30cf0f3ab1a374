"""PPO pieces: GAE against a reference loop, masked Gaussian log-probabilities, learning-rate
annealing, and PPO improving the return of a toy point-mass task within seconds."""

from __future__ import annotations

import math
from dataclasses import replace

import jax
import jax.numpy as jnp
import numpy as np

from urma_cli.learn import ppo
from urma_cli.learn.networks import make_network
from urma_cli.learn.synthetic import synthetic_observation


def test_gae_matches_reference_loop():
    rng = np.random.default_rng(0)
    T, B, gamma, lam = 7, 3, 0.99, 0.9
    r, v = rng.normal(size=(T, B)).astype(np.float32), rng.normal(size=(T, B)).astype(np.float32)
    d = rng.random((T, B)) < 0.3
    last = rng.normal(size=B).astype(np.float32)
    adv, ret = ppo.compute_gae(jnp.asarray(r), jnp.asarray(v), jnp.asarray(d), jnp.asarray(last), gamma, lam)
    ref = np.zeros((T, B))
    nxt_adv, nxt_v = np.zeros(B), last
    for t in reversed(range(T)):
        nd = 1.0 - d[t]
        delta = r[t] + gamma * nxt_v * nd - v[t]
        nxt_adv = delta + gamma * lam * nd * nxt_adv
        ref[t] = nxt_adv
        nxt_v = v[t]
    np.testing.assert_allclose(np.asarray(adv), ref, rtol=1e-5, atol=1e-5)
    np.testing.assert_allclose(np.asarray(ret), ref + v, rtol=1e-5, atol=1e-5)


def test_masked_logp_and_entropy():
    mean = jnp.array([[0.0, 1.0, 5.0]])
    log_std = jnp.array([[0.0, math.log(2.0), 3.0]])
    a = jnp.array([[0.5, 0.0, -100.0]])
    mask = jnp.array([[True, True, False]])
    expected = (-0.5 * 0.25 - 0.5 * math.log(2 * math.pi)) + (-0.5 * 0.25 - math.log(2.0) - 0.5 * math.log(2 * math.pi))
    assert abs(float(ppo.gaussian_logp(mean, log_std, a, mask)[0]) - expected) < 1e-5
    ent = 2 * 0.5 * (1 + math.log(2 * math.pi)) + math.log(2.0)
    assert abs(float(ppo.gaussian_entropy(log_std, mask)[0]) - ent) < 1e-5


def test_gaussian_kl_is_the_expected_log_ratio():
    """The closed form equals E_p[log p - log q] (Monte Carlo, 400k draws), is 0 for equal
    distributions, and ignores masked joints (whose values here are far apart)."""
    mean_p, log_std_p = jnp.array([[0.0, 1.0, 5.0]]), jnp.array([[0.0, math.log(0.5), 3.0]])
    mean_q, log_std_q = jnp.array([[0.3, 0.0, -5.0]]), jnp.array([[math.log(2.0), math.log(0.4), -3.0]])
    mask = jnp.array([[True, True, False]])
    kl = float(ppo.gaussian_kl(mean_p, log_std_p, mean_q, log_std_q, mask)[0])
    draws = mean_p + jnp.exp(log_std_p) * jax.random.normal(jax.random.PRNGKey(0), (400_000, 3))
    mc = ppo.gaussian_logp(mean_p, log_std_p, draws, mask) - ppo.gaussian_logp(mean_q, log_std_q, draws, mask)
    assert kl > 0.5 and abs(float(jnp.mean(mc)) - kl) < 0.01
    assert float(ppo.gaussian_kl(mean_p, log_std_p, mean_p, log_std_p, mask)[0]) == 0.0


def test_learning_rate_anneals_linearly_to_zero():
    cfg = ppo.PPOConfig()
    assert ppo.learning_rate_at(cfg, 0, 100) == 4e-4
    assert abs(ppo.learning_rate_at(cfg, 25, 100) - 3e-4) < 1e-12
    assert ppo.learning_rate_at(cfg, 100, 100) == 0.0
    assert ppo.learning_rate_at(cfg, 150, 100) == 0.0


class PointMass:
    """Batched toy task with the env's Observation layout: two "joints" x_j in [-1, 1] must be
    driven to targets shown in ``general``; x += 0.1 * clip(a); reward exp(-|x - target|² / 0.25);
    episodes are truncated after 20 steps."""

    J, F, T_EP = 2, 1, 20

    def __init__(self, n, seed):
        self.n, self.rng = n, np.random.default_rng(seed)
        self.base = synthetic_observation(n, self.J, self.F, seed=seed)
        self.x = np.zeros((n, self.J))
        self.target = np.zeros((n, self.J))
        self.t = np.zeros(n, int)
        self._reset(np.ones(n, bool))

    def _reset(self, rows):
        k = int(rows.sum())
        self.x[rows] = self.rng.uniform(-1, 1, (k, self.J))
        self.target[rows] = self.rng.uniform(-0.8, 0.8, (k, self.J))
        self.t[rows] = 0

    def obs(self):
        jo = np.zeros((self.n, self.J, 3), np.float32)
        jo[..., 0] = self.x
        g = np.zeros((self.n, 16), np.float32)
        g[:, :2] = self.target
        cg = np.zeros((self.n, 20), np.float32)
        cg[:, :2] = self.target
        cg[:, 2] = self.t / self.T_EP
        return self.base._replace(joint_obs=jo, general=g, critic_general=cg)

    def step(self, a):
        self.x = np.clip(self.x + 0.1 * np.clip(a, -1, 1), -1.5, 1.5)
        reward = np.exp(-np.sum((self.x - self.target) ** 2, -1) / 0.25).astype(np.float32)
        self.t += 1
        trunc = self.t >= self.T_EP
        final = self.obs()
        self._reset(trunc)
        return self.obs(), reward, trunc, final


def _toy_rollout(env, obs, state, act, value, cfg, key, T=40):
    """``T`` steps of ``env`` with the policy's sampled actions: (PPO batch, next obs, key, the
    rollout's mean per-step reward); the value of the truncated episodes' final states is
    bootstrapped into their last reward."""
    bufs = {k: [] for k in ("obs", "a", "logp", "v", "r", "d")}
    raw = []
    for _ in range(T):
        key, k = jax.random.split(key)
        a, logp, v = (np.asarray(x) for x in act(state.params, obs, k))
        nobs, r, trunc, final = env.step(a)
        raw.append(float(r.mean()))
        r = r + cfg.gamma * np.where(trunc, np.asarray(value(state.params, final)), 0.0)
        for name, x in zip(bufs, (obs, a, logp, v, r, trunc)):
            bufs[name].append(x)
        obs = nobs
    stack = lambda xs: jnp.asarray(np.stack(xs))  # noqa: E731
    adv, ret = ppo.compute_gae(stack(bufs["r"]), stack(bufs["v"]), stack(bufs["d"]),
                               value(state.params, obs), cfg.gamma, cfg.gae_lambda)
    flat = lambda x: x.reshape((-1,) + x.shape[2:])  # noqa: E731
    o = jax.tree_util.tree_map(lambda *xs, flat=flat: flat(jnp.asarray(np.stack(xs))), *bufs["obs"])
    batch = ppo.Batch(o, flat(stack(bufs["a"])), flat(stack(bufs["logp"])), flat(adv), flat(ret),
                      flat(stack(bufs["v"])))
    return batch, obs, key, float(np.mean(raw))


def _toy_learner(cfg):
    env = PointMass(64, seed=0)
    net = make_network("single", PointMass.J, 1)
    obs = env.obs()
    params = jax.jit(net.init)(jax.random.key(0), obs)
    opt = ppo.make_optimizer(cfg)
    state = ppo.TrainState(params, opt.init(params))
    return env, net, obs, opt, state


def test_ppo_improves_toy_return():
    cfg = ppo.PPOConfig(epochs=4, minibatches=4, learning_rate=5e-4)
    env, net, obs, opt, state = _toy_learner(cfg)
    act, value, update = ppo.make_act_fn(net), ppo.make_value_fn(net), ppo.make_update_fn(net, opt, cfg)
    key = jax.random.key(1)
    returns = []
    for _ in range(14):
        batch, obs, key, mean_reward = _toy_rollout(env, obs, state, act, value, cfg, key)
        returns.append(mean_reward)
        key, k = jax.random.split(key)
        state, metrics = update(state, batch, cfg.learning_rate, k)
        metrics = jax.device_get(metrics)
        assert all(np.isfinite(float(v)) for v in metrics.values())
    # mean per-step reward of the rollouts: clearly better than the initial random policy
    assert np.mean(returns[-3:]) > np.mean(returns[:2]) + 0.15, returns
    assert set(metrics) >= {"policy_loss", "value_loss", "approx_kl", "clip_fraction", "entropy",
                            "explained_variance", "action_std", "learning_rate", "grad_norm"}


def test_kl_early_stop_skips_the_rest_of_the_update():
    """KL early stop: the first minibatch step (KL 0 before it) is taken; the second sees the
    policy's KL to the rollout's above ``target_kl`` (any real step exceeds 1e-7 here), so it
    and the two steps after it are skipped, and Adam's step count stays at 1 (4 without the stop)."""
    cfg = ppo.PPOConfig(epochs=2, minibatches=2, learning_rate=4e-4, target_kl=1e-7)
    env, net, obs, opt, state = _toy_learner(cfg)
    batch, *_ = _toy_rollout(env, obs, state, ppo.make_act_fn(net), ppo.make_value_fn(net), cfg,
                             jax.random.key(1), T=8)
    state, m = ppo.make_update_fn(net, opt, cfg)(state, batch, 4e-4, jax.random.key(0))
    assert float(m["kl_stop_fraction"]) == 0.75
    counts = [int(x) for x in jax.tree_util.tree_leaves(state.opt_state) if getattr(x, "dtype", None) == jnp.int32]
    assert counts and all(c == 1 for c in counts), counts


def test_first_update_is_small_with_warmup(tmp_path):
    """Regression for the iteration-1 blow-up (approx KL ~195): Adam's first steps are
    ``lr * sign(g)`` per parameter, which at lr 4e-4 moves URMA's mean by O(1) per step on real
    Go2 data. The cpu preset's step-size warm-up keeps the first steps small; without it one
    gradient step at the paper's lr 4e-4 already gives a KL far above PPO's usual ~0.01."""
    from urma_cli.learn.config import preset_config, with_overrides
    from urma_cli.learn.trainer import Trainer

    cfg = with_overrides(preset_config("cpu", ["unitree_go2"]), envs_per_robot=8, rollout_steps=32)
    assert cfg.ppo.warmup_updates > 0
    tr = Trainer(cfg, tmp_path / "run")
    batch, _ = tr.collect()
    tr.close()
    params = tr.state.params
    kls = {}
    for warmup in (0, cfg.ppo.warmup_updates):
        pc = replace(cfg.ppo, epochs=1, minibatches=1, warmup_updates=warmup, learning_rate=4e-4)
        opt = ppo.make_optimizer(pc)
        update = ppo.make_update_fn(tr.net, opt, pc)
        state, _ = update(ppo.TrainState(params, opt.init(params)), batch, pc.learning_rate, jax.random.key(0))
        mean, log_std, _, _ = tr.net.apply(state.params, *batch.network_inputs())
        logratio = ppo.gaussian_logp(mean, log_std, batch.actions, batch.obs.joint_mask) - batch.logp
        kls[warmup] = float(jnp.mean(jnp.exp(logratio) - 1.0 - logratio))
    # with the authors' initialisation (mean's last layer orthogonal 0.01) one full step at the
    # paper's lr stays near PPO's usual KL (Flax's default init gave 4.2 here); the warm-up's
    # first step is 1/warmup_updates of it
    assert 1e-4 < kls[0] < 0.1, kls
    assert kls[cfg.ppo.warmup_updates] < kls[0] / 100, kls
