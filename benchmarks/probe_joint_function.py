"""How fast does a policy network learn a joint-specific function of the whole state?

    python benchmarks/probe_joint_function.py                       # URMA variants vs the single MLP on Go2
    python benchmarks/probe_joint_function.py --variants urma,urma:tau=0.1,urma:readout,single

A supervised probe of the actor alone, on real observations (no RL): 64 Go2 envs take random
actions for 160 steps (every second observation kept, 5,120 samples); the target of joint j is
``tanh(2 W_j . x)`` with ``x`` the standardised flat observation (all joints, feet and the
general vector) and ``W_j`` random per joint, i.e. what a locomotion policy must be able to
represent: each joint's action depends on its own row of weights over everybody's state. The
actor's mean is regressed on it with Adam (lr 4e-4, global-norm clip 5, minibatch 1,024, as the
cpu preset's PPO steps) and scored by R^2 on a held-out quarter after 150, 300, 450 and 600
gradient steps. The last variant is the baseline of the printed ratios (same run).

Why it exists: URMA's per-joint decoder reads one shared core latent, and on Go2 alone the
policy learned its joints 3-5x slower than the single MLP (issue 10); the probe measures that
in two minutes instead of an hour of PPO. Variant syntax: ``urma``, ``single``, or ``urma:``
followed by ``tau=<initial temperature>``, ``readout`` and/or ``contrast`` (``--desc-contrast``)
joined with ``+``.
"""

from __future__ import annotations

import argparse
import json
import time

import jax
import jax.numpy as jnp
import numpy as np
import optax

from urma_cli.env import EnvConfig, MultiRobotEnv
from urma_cli.learn.networks import ActorCritic, NetworkConfig, flat_obs
from urma_cli.registry import load_robot

CHECKPOINTS = (150, 300, 450, 600)


def collect(robots, envs_per_robot: int = 64, steps: int = 160, seed: int = 0):
    env = MultiRobotEnv(robots, EnvConfig.unrandomized(envs_per_robot=envs_per_robot), seed=seed)
    try:
        env.reset()
        rng = np.random.default_rng(seed)
        kept = []
        for t in range(steps):
            res = env.step(rng.normal(size=(env.num_envs, env.J_max)).astype(np.float32) * 0.7)
            if t % 2 == 0:
                kept.append(res.obs)
        return jax.tree_util.tree_map(lambda *x: np.concatenate(x), *kept), env.J_max
    finally:
        env.close()


def targets(obs, j_max: int, seed: int = 1) -> np.ndarray:
    x = np.asarray(flat_obs(obs))
    x = (x - x.mean(0)) / (x.std(0) + 1e-6)
    w = np.random.default_rng(seed).normal(size=(j_max, x.shape[1])) / np.sqrt(x.shape[1])
    return np.where(obs.joint_mask, np.tanh(2.0 * x @ w.T), 0.0).astype(np.float32)


def parse_variant(spec: str) -> NetworkConfig:
    arch, _, opts = spec.partition(":")
    kw = {}
    for opt in filter(None, opts.split("+")):
        if opt == "readout":
            kw["decoder_readout"] = True
        elif opt == "contrast":
            kw["desc_contrast"] = True
        elif opt.startswith("tau="):
            kw["init_temperature"] = float(opt[4:])
        else:
            raise SystemExit(f"unknown variant option '{opt}' in '{spec}'")
    return NetworkConfig(arch=arch, **kw)


def probe(cfg: NetworkConfig, obs, y: np.ndarray, j_max: int, num_robots: int, lr: float = 4e-4,
          minibatch: int = 1024, seed: int = 0) -> dict:
    n = y.shape[0]
    idx = np.random.default_rng(2).permutation(n)
    train, test = idx[: n * 3 // 4], idx[n * 3 // 4:]
    take = lambda i: jax.tree_util.tree_map(lambda a: jnp.asarray(a[i]), obs)  # noqa: E731
    net = ActorCritic(cfg, j_max=j_max, num_robots=num_robots)
    params = net.init(jax.random.key(seed), take(train[:2]))
    opt = optax.chain(optax.clip_by_global_norm(5.0), optax.adam(lr))
    state = opt.init(params)

    def loss(p, o, target):
        mean = net.apply(p, o, method="policy")[0]
        return jnp.sum(jnp.where(o.joint_mask, (mean - target) ** 2, 0.0)) / jnp.sum(o.joint_mask)

    @jax.jit
    def step(p, s, o, target):
        value, grads = jax.value_and_grad(loss)(p, o, target)
        updates, s = opt.update(grads, s, p)
        return optax.apply_updates(p, updates), s, value

    evaluate = jax.jit(loss)
    test_obs, test_y = take(test), jnp.asarray(y[test])
    base = float(np.mean(y[test][np.asarray(obs.joint_mask)[test]] ** 2))
    rng = np.random.default_rng(3)
    r2 = []
    t0 = time.perf_counter()
    for k in range(1, CHECKPOINTS[-1] + 1):
        i = rng.choice(train, minibatch)
        params, state, _ = step(params, state, take(i), jnp.asarray(y[i]))
        if k in CHECKPOINTS:
            r2.append(round(1.0 - float(evaluate(params, test_obs, test_y)) / base, 4))
    return {"r2": r2, "seconds": round(time.perf_counter() - t0, 1)}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--robots", default="unitree_go2", help="comma-separated registry robots")
    ap.add_argument("--variants", default="urma,urma:tau=0.1,urma:tau=0.1+readout,single",
                    help="comma-separated; the last is the baseline of the ratios")
    ap.add_argument("--json", action="store_true")
    a = ap.parse_args()
    robots = [load_robot(n) for n in a.robots.split(",")]
    obs, j_max = collect(robots)
    y = targets(obs, j_max)
    specs = [s.strip() for s in a.variants.split(",") if s.strip()]
    results = [dict(variant=s, **probe(parse_variant(s), obs, y, j_max, len(robots))) for s in specs]
    base = results[-1]["r2"][0]
    for r in results:
        r["ratio_at_150"] = round(r["r2"][0] / base, 3) if base else None
    if a.json:
        print(json.dumps(results, indent=1))
        return
    print(f"R^2 of a joint-specific function of the state ({a.robots}, {y.shape[0]} samples) after "
          + "/".join(map(str, CHECKPOINTS)) + " Adam steps")
    for r in results:
        print(f"  {r['variant']:<24} " + " ".join(f"{x:.3f}" for x in r["r2"])
              + f"   ratio to {specs[-1]} at 150: {r['ratio_at_150']:.2f}   ({r['seconds']:.0f} s)")


if __name__ == "__main__":
    main()
