"""How often does the paper's clip at 0 remove the penalties? The share of policy steps whose
weighted reward sum is below 0, by steps since the last command change and over the steps just
before a fall, with the mean tracking and penalty reward per second (docs/results, session 15).

    python scripts/reward_clip_share.py --from pretrained --robots unitree_a1,unitree_go1 --episodes 32 --seed 1

It runs `urma eval`'s episodes (its evaluation loop, through ``evaluate(on_step=...)``: the
same command schedules, mean actions, no randomisation, final penalty coefficients) and reads
each step's weighted reward terms.
"""

from __future__ import annotations

import argparse
import sys

import numpy as np

from urma_cli.env.task import TRACKING_TERMS
from urma_cli.errors import UrmaError
from urma_cli.evaluate.evaluation import CONTROL_HZ, EvalConfig, command_schedule, evaluate, last_change
from urma_cli.evaluate.policy import Policy
from urma_cli.evaluate.runs import resolve_run
from urma_cli.registry import resolve_robot_set
from urma_cli.robot_records import REWARD_TERMS

TRACKING = np.array([name in TRACKING_TERMS for name in REWARD_TERMS])
BINS = ((-1, -1), (0, 25), (25, 50), (50, 75), (75, 100), (100, 200), (200, 10**9))


def run(source: str, robots: str, episodes: int, seed: int) -> dict:
    """Per-step records of `urma eval`'s episodes (evaluation.evaluate's own loop, seen through
    its ``on_step`` hook): active mask, steps since the last change, tracking and penalty reward
    [T, B], and the step each row fell at (-1: it did not)."""
    bots = resolve_robot_set(robots)
    cfg = EvalConfig(episodes=episodes, seed=seed)
    sched = command_schedule(seed, episodes, cfg.max_steps)[np.tile(np.arange(episodes), len(bots))]
    changed = last_change(sched)
    fell_at = np.full(sched.shape[0], -1)
    rec = {"active": [], "since": [], "tracking": [], "penalty": []}

    def on_step(t, res, active):
        w = np.stack([res.info["reward_terms"][k] for k in REWARD_TERMS], axis=1)
        rec["active"].append(active)
        rec["since"].append(np.where(changed[:, t] >= 0, t - changed[:, t], -1))
        rec["tracking"].append(w[:, TRACKING].sum(axis=1))
        rec["penalty"].append(w[:, ~TRACKING].sum(axis=1))
        fell_at[active & np.asarray(res.info["done"]) & np.asarray(res.terminated)] = t

    evaluate(Policy(resolve_run(source)), bots, cfg, on_step=on_step)
    out = {k: np.array(v) for k, v in rec.items()}
    out["fell_at"] = fell_at
    return out


def report(r: dict, before: int) -> None:
    active, since, trk, pen = r["active"], r["since"], r["tracking"], r["penalty"]
    clipped = trk + pen < 0
    per_s = CONTROL_HZ  # the weighted terms include dt = 1 / CONTROL_HZ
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
