"""How often does the paper's clip at 0 remove the penalties? The share of policy steps whose
weighted reward sum is below 0, by steps since the last command change and over the steps just
before a fall, with the mean tracking and penalty reward per second (docs/results, session 15).

    python scripts/reward_clip_share.py --from pretrained --robots unitree_a1,unitree_go1 --episodes 32 --seed 1

It runs `urma eval`'s episodes (the same command schedules, mean actions, no randomisation,
final penalty coefficients) and reads each step's weighted reward terms.
"""

from __future__ import annotations

import argparse
import sys

import numpy as np

from urma_cli.errors import UrmaError
from urma_cli.evaluate.evaluation import (
    EvalConfig,
    command_schedule,
    last_change,
    make_env,
    robot_by_robot,
    with_command,
)
from urma_cli.evaluate.policy import Policy
from urma_cli.evaluate.runs import resolve_run
from urma_cli.registry import resolve_robot_set
from urma_cli.robot_records import REWARD_TERMS

TRACKING = np.array([name in ("xy_velocity", "yaw_rate") for name in REWARD_TERMS])
BINS = ((-1, -1), (0, 25), (25, 50), (50, 75), (75, 100), (100, 200), (200, 10**9))


def run(source: str, robots: str, episodes: int, seed: int) -> dict:
    """Per-step records of the evaluation: active mask, steps since the last change, tracking
    and penalty reward [T, B], and the step each row fell at (-1: it did not)."""
    bots = resolve_robot_set(robots)
    policy = Policy(resolve_run(source))
    cfg = EvalConfig(episodes=episodes, seed=seed)
    env = make_env(bots, cfg)
    try:
        policy.bind([r.name for r in bots], env.J_max, env.F_max)
        B, T = env.num_envs, cfg.max_steps
        sched = command_schedule(seed, episodes, T)[np.tile(np.arange(episodes), len(bots))]
        changed = last_change(sched)
        act = robot_by_robot(policy, env, bots)
        obs = with_command(env.reset(), sched[:, 0])
        env.set_commands(sched[:, 0])
        active = np.ones(B, bool)
        fell_at = np.full(B, -1)
        rec = {"active": [], "since": [], "tracking": [], "penalty": []}
        for t in range(T):
            res = env.step(act(obs))
            w = np.stack([res.info["reward_terms"][k] for k in REWARD_TERMS], axis=1)
            rec["active"].append(active.copy())
            rec["since"].append(np.where(changed[:, t] >= 0, t - changed[:, t], -1))
            rec["tracking"].append(w[:, TRACKING].sum(axis=1))
            rec["penalty"].append(w[:, ~TRACKING].sum(axis=1))
            done = np.asarray(res.info["done"]) & active
            fell_at[done & np.asarray(res.terminated)] = t
            active &= ~done
            if not active.any():
                break
            nxt = min(t + 1, T - 1)
            env.set_commands(sched[:, nxt])
            obs = with_command(res.obs, sched[:, nxt])
    finally:
        env.close()
    out = {k: np.array(v) for k, v in rec.items()}
    out["fell_at"] = fell_at
    out["dt"] = env.dt
    return out


def report(r: dict, before: int) -> None:
    active, since, trk, pen = r["active"], r["since"], r["tracking"], r["penalty"]
    clipped = trk + pen < 0
    per_s = 1.0 / r["dt"]
    print(f"{int((r['fell_at'] >= 0).sum())} falls in {active.shape[1]} episodes")
    print(f"{'steps since the last change':>30s} {'steps':>7s} {'clipped':>8s} {'tracking/s':>10s} {'penalty/s':>10s}")

    def row(label, m):
        if m.any():
            print(f"{label:>30s} {int(m.sum()):7d} {100 * clipped[m].mean():7.1f}% "
                  f"{trk[m].mean() * per_s:10.3f} {pen[m].mean() * per_s:10.3f}")

    for lo, hi in BINS:
        sel = (since == -1) if lo == -1 else (since >= lo) & (since < hi)
        row("on the first command" if lo == -1 else f"{lo}-{hi}" if hi < 10**9 else f"{lo} or more", active & sel)
    t = np.arange(active.shape[0])[:, None]
    fell = r["fell_at"][None, :]
    row(f"the {before} steps before a fall", active & (fell >= 0) & (fell - t >= 0) & (fell - t < before))


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--from", dest="source", default="pretrained", help="run folder or pretrained[:NAME]")
    ap.add_argument("--robots", default="unitree_a1,unitree_go1,unitree_go2,anymal_c")
    ap.add_argument("--episodes", type=int, default=32, help="episodes per robot")
    ap.add_argument("--seed", type=int, default=1, help="command schedule seed (as urma eval --seed)")
    ap.add_argument("--before", type=int, default=50, help="steps before a fall to pool")
    a = ap.parse_args(argv)
    if a.episodes < 1 or a.before < 1:
        sys.exit("--episodes and --before must be at least 1")
    try:
        report(run(a.source, a.robots, a.episodes, a.seed), a.before)
    except UrmaError as exc:
        sys.exit(f"urma: error: {exc}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
