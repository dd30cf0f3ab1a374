"""PPO learner throughput: samples per second for one epoch of the jitted update.

    python benchmarks/bench_learner.py                 # cpu preset: URMA (tables / per-sample) vs single MLP
    python benchmarks/bench_learner.py --size both     # + the paper minibatch size (2 of 16 minibatches)
    python benchmarks/bench_learner.py --size paper --full --arch urma,padding --json

URMA is measured twice: with description tables (what the trainer does: each distinct
description's branches computed once per minibatch, learn/descriptions.py) and with one
description copy per sample (before). Every figure is also given as a ratio to the last
``--arch`` (default the single-robot MLP), measured in the same run.

Sizes:
- ``paper``: 16 robots, J_max 24 (Talos), F_max 6 (hexapod), minibatch 32,640 samples; the
  epoch has 16 minibatches (522,240 samples). Without ``--full`` only ``--paper-minibatches``
  of them are run (the per-sample cost is the same, memory and time are not).
- ``cpu``: the cpu preset for one quadruped (J 12, F 4): 64 envs x 64 steps = 4,096 samples
  in 4 minibatches (read from urma_cli.learn.config, so it follows the preset).

The first call (compilation) is not timed; the figure is the median of ``--repeats`` timed
epochs. Synthetic observations of the documented shapes are used (no environment).
"""

from __future__ import annotations

import argparse
import json
import time

import jax
import jax.numpy as jnp
import numpy as np

from urma_cli.learn import ppo
from urma_cli.learn.config import CPU_ENVS_PER_ROBOT, CPU_MINIBATCHES, CPU_ROLLOUT_STEPS
from urma_cli.learn.descriptions import tabled_batch
from urma_cli.learn.networks import make_network, policy_param_count
from urma_cli.learn.synthetic import synthetic_observation


def bench(arch: str, n_samples: int, minibatches: int, j_max: int, f_max: int, num_robots: int, repeats: int,
          distinct: int | None = None):
    """``distinct``: number of distinct description sets in the batch, passed to the update as a
    table (learn/descriptions.py, as the trainer does); None = one description copy per sample."""
    obs = synthetic_observation(n_samples, j_max, f_max, num_robots=num_robots)
    if distinct is not None:  # each sample carries one of `distinct` descriptions, as one env per row does
        rows = np.arange(n_samples) % distinct
        obs = obs._replace(joint_desc=obs.joint_desc[rows], foot_desc=obs.foot_desc[rows])
    net = make_network(arch, j_max, num_robots)
    params = jax.jit(net.init)(jax.random.key(0), jax.tree_util.tree_map(lambda x: x[:2], obs))
    cfg = ppo.PPOConfig(epochs=1, minibatches=minibatches)
    opt = ppo.make_optimizer(cfg)
    state = ppo.TrainState(params, opt.init(params))
    rng = np.random.default_rng(0)
    batch = ppo.Batch(
        obs=jax.tree_util.tree_map(jnp.asarray, obs),
        actions=jnp.asarray(rng.normal(size=(n_samples, j_max)).astype(np.float32)),
        logp=jnp.asarray(rng.normal(size=n_samples).astype(np.float32) - 10.0),
        advantages=jnp.asarray(rng.normal(size=n_samples).astype(np.float32)),
        returns=jnp.asarray(rng.normal(size=n_samples).astype(np.float32)),
        values=jnp.asarray(rng.normal(size=n_samples).astype(np.float32)),
    )
    if distinct is not None:  # as the trainer passes it
        batch = jax.tree_util.tree_map(jnp.asarray, tabled_batch(batch))
    update = ppo.make_update_fn(net, opt, cfg)
    t0 = time.perf_counter()
    state, m = update(state, batch, 1e-4, jax.random.key(1))
    jax.block_until_ready(m)
    compile_s = time.perf_counter() - t0
    times = []
    for i in range(repeats):
        t0 = time.perf_counter()
        state, m = update(state, batch, 1e-4, jax.random.key(2 + i))
        jax.block_until_ready(m)
        times.append(time.perf_counter() - t0)
    dt = float(np.median(times))
    return {"arch": arch, "tables": distinct is not None, "samples": n_samples, "minibatches": minibatches,
            "minibatch_size": n_samples // minibatches,
            "j_max": j_max, "f_max": f_max, "policy_params": policy_param_count(params),
            "first_call_s": round(compile_s, 2), "epoch_s": round(dt, 3), "samples_per_s": round(n_samples / dt, 1),
            "backend": jax.default_backend(), "device": str(jax.devices()[0])}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--arch", default="urma,single",
                    help="comma-separated architectures; the last one is the baseline of the ratios")
    ap.add_argument("--size", default="cpu", choices=["both", "paper", "cpu"])
    ap.add_argument("--full", action="store_true", help="paper size: the whole 16-minibatch epoch")
    ap.add_argument("--paper-minibatches", type=int, default=2)
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--json", action="store_true")
    a = ap.parse_args()
    archs = [x.strip() for x in a.arch.split(",") if x.strip()]
    sizes = []
    if a.size in ("both", "cpu"):  # one robot: its 64 envs carry 64 distinct (randomised) descriptions
        sizes.append(("cpu", CPU_ENVS_PER_ROBOT * CPU_ROLLOUT_STEPS, CPU_MINIBATCHES, 12, 4, 1, CPU_ENVS_PER_ROBOT))
    if a.size in ("both", "paper"):  # 16 robots x 3 envs
        n_mb = 16 if a.full else a.paper_minibatches
        sizes.append(("paper", 32_640 * n_mb, n_mb, 24, 6, 16, 48))
    results = []
    for size, n, mbs, j, f, r, distinct in sizes:
        for arch in archs:
            variants = [distinct, None] if arch == "urma" else [distinct]
            for d in variants:
                results.append(dict(size=size, **bench(arch, n, mbs, j, f, r, a.repeats, d)))
        base = [x for x in results if x["size"] == size and x["arch"] == archs[-1]][0]["samples_per_s"]
        for x in results:
            if x["size"] == size:
                x["ratio_to_" + archs[-1]] = round(x["samples_per_s"] / base, 3)
    if a.json:
        print(json.dumps(results, indent=1))
        return
    for x in results:
        how = "description tables" if x["tables"] else "per-sample descriptions"
        print(f"{x['size']:>5}  {x['arch']:<10} {x['samples']:>7} samples "
              f"({x['minibatches']} x {x['minibatch_size']})  "
              f"{x['samples_per_s']:>9.0f} samples/s per epoch  ratio to {archs[-1]} {x['ratio_to_' + archs[-1]]:.2f}  "
              f"({how}; epoch {x['epoch_s']:.2f} s, first call {x['first_call_s']:.1f} s, "
              f"{x['policy_params']:,} policy params, {x['backend']})")


if __name__ == "__main__":
    main()
