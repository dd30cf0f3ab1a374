"""How far does one optimizer step move a trained policy, and which parameters move it?

    python benchmarks/probe_step_sensitivity.py                          # the shipped quadruped policy
    python benchmarks/probe_step_sensitivity.py --runs pretrained,runs/teacher_go2 --lr 1e-5 --json

For each run (``--runs``: run folders or ``pretrained`` / ``pretrained:NAME``, as ``--from``
takes them) the probe loads the newest checkpoint, collects ``--rollouts`` PPO rollouts of 16
environments per training robot (no randomisation, penalties at full scale, the first ones
only to leave the reset states), and takes the gradient g of the PPO surrogate on the last one
(advantages normalised per robot, ratio 1). It then applies Adam's first step, ``-lr *
sign(g)``, to one parameter group of the actor at a time (and to the whole actor) and prints:

- ``KL grad``: the mean over samples of KL(pi_old || pi_new), summed over joints: what PPO's KL
  control sees after one step;
- ``rms dmean``: the root-mean-square change of the mean action (action units);
- ``KL random``: the same for a step of the same size in random signs.

Groups: URMA's ``joint_encoder`` / ``foot_encoder`` (description and observation encoders),
``core`` (the shared MLP), ``dec_desc`` (the decoder's description branch g_omega), ``mean``
(the per-joint mean head), ``log_std``; ``other`` is every actor parameter outside them (a
baseline's MLP layers); ``actor`` is all of them at once. The critic is never moved.

Why it exists: the cpu preset's KL-adaptive learning rate settles at 0.04-0.06x for the URMA
quadruped policy against 0.3-0.44x for the single MLP (issue 10); the probe shows where that
comes from in a minute instead of an hour of PPO. The ratios are to the last run of ``--runs``,
measured in the same invocation.
"""

from __future__ import annotations

import argparse
import json
import shutil
import tempfile
from dataclasses import replace
from pathlib import Path

import jax
import jax.numpy as jnp
import numpy as np

from urma_cli.evaluate.runs import resolve_run
from urma_cli.learn import ppo
from urma_cli.learn.checkpoint import load_checkpoint
from urma_cli.learn.config import TrainConfig
from urma_cli.learn.trainer import Trainer

GROUPS = ("joint_encoder", "foot_encoder", "core", "dec_desc", "mean", "log_std")


def group_of(path) -> str | None:
    """The actor parameter group of a parameter path (None: the critic)."""
    name = "/".join(str(getattr(k, "key", k)) for k in path)
    if "critic" in name:
        return None
    return next((g for g in GROUPS if g in name), "other")


def probe(source: str, lr: float, rollouts: int, envs_per_robot: int, seed: int) -> dict:
    run = resolve_run(source)
    cfg = TrainConfig.from_dict(run.train)
    cfg = replace(cfg, envs_per_robot=envs_per_robot, randomize_after=10**12, seed=seed, env_threads=0)
    tmp = Path(tempfile.mkdtemp(prefix="urma-probe-"))
    trainer = Trainer(cfg, tmp / "run")
    try:
        state, _ = load_checkpoint(run.checkpoint, trainer.state)
        trainer.state = ppo.TrainState(state.params, trainer.optimizer.init(state.params))
        trainer.env.set_global_step(10**12)  # the penalties at their final scale, as after training
        for _ in range(rollouts):
            batch, _ = trainer.collect()
        obs, desc_index = batch.network_inputs()
        obs = jax.tree_util.tree_map(jnp.asarray, obs)
        desc_index = None if desc_index is None else jnp.asarray(desc_index)
        actions, old_logp = jnp.asarray(batch.actions), jnp.asarray(batch.logp)
        mask = obs.joint_mask
        adv = ppo.normalize_advantages(jnp.asarray(batch.advantages), obs.robot_id, len(cfg.robots))
        net, params = trainer.net, trainer.state.params

        def dist(p):
            mean, log_std, _, _ = net.apply(p, obs, desc_index)
            return mean, log_std

        def surrogate(p):
            mean, log_std = dist(p)
            return -jnp.mean(adv * jnp.exp(ppo.gaussian_logp(mean, log_std, actions, mask) - old_logp))

        grads = jax.tree_util.tree_leaves(jax.grad(surrogate)(params))
        m0, s0 = dist(params)
        flat, tree = jax.tree_util.tree_flatten_with_path(params)
        key = jax.random.PRNGKey(seed)

        def moved(select, random_signs: bool) -> tuple[float, float]:
            leaves = []
            for i, ((path, x), g) in enumerate(zip(flat, grads)):
                if not select(group_of(path)):
                    leaves.append(x)
                    continue
                d = jnp.sign(jax.random.normal(jax.random.fold_in(key, i), x.shape)) if random_signs else jnp.sign(g)
                leaves.append(x - lr * d)
            m1, s1 = dist(jax.tree_util.tree_unflatten(tree, leaves))
            kl = jnp.mean(ppo.gaussian_kl(m0, s0, m1, s1, mask))
            rms = jnp.sqrt(jnp.sum(jnp.where(mask, (m1 - m0) ** 2, 0.0)) / jnp.maximum(mask.sum(), 1))
            return float(kl), float(rms)

        present = sorted({g for g in (group_of(p) for p, _ in flat) if g is not None})
        rows = {}
        for g in present + ["actor"]:
            select = (lambda x: x is not None) if g == "actor" else (lambda x, g=g: x == g)
            kl, rms = moved(select, False)
            kl_random, _ = moved(select, True)
            count = sum(int(np.prod(x.shape)) for p, x in flat if select(group_of(p)))
            rows[g] = {"params": count, "kl_grad": kl, "rms_dmean": rms, "kl_random": kl_random}
        std = float(jnp.sum(jnp.where(mask, jnp.exp(s0), 0.0)) / jnp.maximum(mask.sum(), 1))
        return {"run": run.label, "arch": cfg.arch, "robots": list(cfg.robots), "samples": int(actions.shape[0]),
                "action_std": std, "lr": lr, "groups": rows}
    finally:
        trainer.close()
        shutil.rmtree(tmp, ignore_errors=True)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--runs", default="pretrained", help="comma-separated runs; ratios are to the last")
    ap.add_argument("--lr", type=float, default=1e-5, help="step size per parameter (Adam's first step)")
    ap.add_argument("--rollouts", type=int, default=3, help="rollouts collected; the gradient is the last one's")
    ap.add_argument("--envs-per-robot", type=int, default=16)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--json", action="store_true", help="print the figures as JSON")
    args = ap.parse_args()
    results = [probe(r, args.lr, args.rollouts, args.envs_per_robot, args.seed) for r in args.runs.split(",")]
    if args.json:
        print(json.dumps(results, indent=2))
        return
    base = results[-1]["groups"]["actor"]
    for res in results:
        print(f"{res['run']} ({res['arch']}, {', '.join(res['robots'])}): {res['samples']} samples, "
              f"action std {res['action_std']:.3f}, step {res['lr']:g} per parameter")
        print(f"  {'group':14s} {'params':>8s} {'KL grad':>10s} {'rms dmean':>10s} {'KL random':>10s}")
        for g, row in res["groups"].items():
            print(f"  {g:14s} {row['params']:8d} {row['kl_grad']:10.2e} {row['rms_dmean']:10.2e} "
                  f"{row['kl_random']:10.2e}")
        a = res["groups"]["actor"]
        if len(results) > 1:
            print(f"  actor vs {results[-1]['run']}: KL grad x{a['kl_grad'] / max(base['kl_grad'], 1e-30):.3g}, "
                  f"rms dmean x{a['rms_dmean'] / max(base['rms_dmean'], 1e-30):.3g}")


if __name__ == "__main__":
    main()
