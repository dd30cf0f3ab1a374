"""How a policy's falls change along its training: the fall rate of each evaluated checkpoint
against its steps per robot, from saved `urma eval --json` output (seeds of one checkpoint are
pooled; urma_cli/evaluate/fall_timing.py).

    urma eval --from RUN --checkpoint 874 --episodes 64 --seed 1 --json > ev_874_s1.json
    urma eval --from RUN --checkpoint kept/ckpt_00001804.json --episodes 64 --seed 1 --json > ev_1804_s1.json
    python scripts/falls_vs_steps.py ev_*.json [--out falls_vs_steps.png]

Prints one row per run, robot and checkpoint (falls, episodes, the rate's 95 % Wilson interval,
the xy error of each evaluation) and, with --out, draws the rates with their intervals; one
line per run and robot. A checkpoint's steps come from its side file (`checkpoint_path` in the
JSON), so the files must still exist where they were evaluated; for a fine-tuning run (its
config.yaml beside `run_path` has a `finetune` record) the parent's steps per robot are added,
so that a fine-tune sits where its training history puts it.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from urma_cli.errors import UrmaError
from urma_cli.evaluate.fall_timing import falls_by_checkpoint, read_eval_rows
from urma_cli.learn.checkpoint import read_meta
from urma_cli.yamlio import load_yaml


def _rows(paths: list[Path]) -> list[dict]:
    rows = []
    for p in paths:
        try:
            data = read_eval_rows(p)
        except ValueError as exc:
            sys.exit(str(exc))
        missing = [r.get("robot", "?") for r in data if "checkpoint_path" not in r]
        if missing:
            sys.exit(f"{p}: rows without checkpoint_path ({', '.join(missing)}): evaluated by an urma before "
                     "it recorded the checkpoint's path; evaluate again")
        rows += data
    return rows


def _steps_of(row: dict) -> int:
    """The steps per robot of the row's checkpoint, plus its parent's for a fine-tune."""
    path = row["checkpoint_path"]
    try:
        steps = int(read_meta(Path(path))["steps_per_robot"])
    except (UrmaError, KeyError, TypeError, ValueError) as exc:
        sys.exit(f"{path}: cannot read the checkpoint's steps per robot ({exc})")
    config = Path(str(row.get("run_path", ""))) / "config.yaml"
    if row.get("run_path") and config.is_file():
        try:
            record = (load_yaml(config) or {}).get("finetune") or {}
            steps += int(record.get("parent_steps_per_robot", 0))
        except (UrmaError, AttributeError, TypeError, ValueError) as exc:
            sys.exit(f"{config}: cannot read the fine-tuning record ({exc})")
    return steps


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("evals", nargs="+", type=Path, help="`urma eval --json` output files")
    ap.add_argument("--out", type=Path, help="PNG to draw the fall rates into")
    args = ap.parse_args(argv)
    groups = falls_by_checkpoint(_rows(args.evals), _steps_of)
    print(f"{'run':<28} {'robot':<12} {'steps/robot':>12} {'falls':>10} {'rate':>6}  95 % interval   xy error m/s")
    for g in groups:
        lo, hi = g.fall_interval()
        xy = f"{min(g.xy_errors):.3f}-{max(g.xy_errors):.3f}"
        print(f"{g.run:<28} {g.robot:<12} {g.steps_per_robot:>12,} {g.falls:>4}/{g.episodes:<5} "
              f"{100 * g.falls / g.episodes:5.1f}%  {100 * lo:4.1f}-{100 * hi:4.1f} %    {xy}")
    if args.out is not None:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        fig, ax = plt.subplots(figsize=(7, 4))
        for key in dict.fromkeys((g.run, g.robot) for g in groups):
            line = [g for g in groups if (g.run, g.robot) == key]
            x = [g.steps_per_robot / 1e6 for g in line]
            y = [100 * g.falls / g.episodes for g in line]
            ci = [g.fall_interval() for g in line]
            err = [[yi - 100 * lo for yi, (lo, _) in zip(y, ci)], [100 * hi - yi for yi, (_, hi) in zip(y, ci)]]
            ax.errorbar(x, y, yerr=err, marker="o", capsize=3, label=f"{key[0]}: {key[1]}")
        ax.set_xlabel("env steps per robot (millions)")
        ax.set_ylabel("% of 20 s episodes that end in a fall")
        ax.set_ylim(bottom=0)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
        ax.set_title("falls along training (95 % Wilson intervals)", fontsize=10)
        fig.tight_layout()
        args.out.parent.mkdir(parents=True, exist_ok=True)
        fig.savefig(args.out, dpi=110)
        print(f"\nwrote {args.out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
