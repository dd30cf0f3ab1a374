"""When does a policy fall? Fall hazard by time since the last command change, and the risk of a
fall after a change by its size, from saved `urma eval --json` output (urma_cli/evaluate/fall_timing.py).

    urma eval --from pretrained --episodes 64 --seed 1 --json > ev1.json
    python scripts/fall_timing.py ev1.json [ev2.json ...] [--out fall_timing.png]

Prints two tables (all rows of all files pooled) and, with --out, draws them as one PNG.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from urma_cli.evaluate.evaluation import CHANGE_WINDOW_S
from urma_cli.evaluate.fall_timing import (
    bin_labels,
    episodes_of,
    hazard_by_time_since_change,
    per_thousand,
    read_eval_rows,
    risk_per_change,
)


def _load(paths: list[Path]) -> tuple[list[dict], list]:
    """The rows of every file and their episodes; a file that is not `urma eval --json` output
    ends the script with one line naming it."""
    rows, episodes = [], []
    for p in paths:
        try:
            data = read_eval_rows(p)
        except ValueError as exc:
            sys.exit(str(exc))
        try:
            episodes += episodes_of(data)
        except (ValueError, TypeError, KeyError) as exc:
            sys.exit(f"{p}: not an `urma eval --json` file ({exc})")
        rows += data
    return rows, episodes


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("evals", nargs="+", type=Path, help="`urma eval --json` output files")
    ap.add_argument("--out", type=Path, help="PNG to draw the two tables into")
    args = ap.parse_args(argv)
    rows, episodes = _load(args.evals)
    falls = sum(e.fell for e in episodes)
    print(f"{len(episodes)} episodes, {falls} falls ({', '.join(sorted({str(r.get('robot', '?')) for r in rows}))})")

    h = hazard_by_time_since_change(episodes)
    rate = per_thousand(h["falls"], h["steps"])
    first_rate = 1000 * h["first_falls"] / max(h["first_steps"], 1)
    print("\nfalls per 1,000 policy steps, by steps since the last mid-episode command change")
    print(f"  {'on the first command':>22}: {first_rate:6.3f}  ({h['first_falls']} in {h['first_steps']} steps)")
    for lab, r, f, s in zip(bin_labels(h["bins"]), rate, h["falls"], h["steps"]):
        print(f"  {lab:>22}: {r:6.3f}  ({f} in {s} steps)")

    risks = {c: risk_per_change(episodes, c) for c in ("vx", "vy", "yaw")}
    print(f"\nfalls within {CHANGE_WINDOW_S:g} s of a mid-episode change (before the next), by the change's size "
          "per component")
    for c, r in risks.items():
        cells = [f"{lab} {100 * f / n:4.1f}% ({f}/{n})" if n else f"{lab} -" for lab, f, n in
                 zip(bin_labels(r["bins"]), r["falls"], r["changes"])]
        print(f"  |d{c}|: " + ", ".join(cells))

    if args.out is not None:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        fig, (a, b) = plt.subplots(1, 2, figsize=(11, 4))
        labels = ["first\ncommand"] + [s.replace("-", "-\n") for s in bin_labels(h["bins"])]
        a.bar(range(len(labels)), [first_rate] + rate,
              color=["0.6"] + ["tab:red"] * len(rate))
        a.set_xticks(range(len(labels)), labels, fontsize=8)
        a.set_xlabel("policy steps since the last command change (50 per s)")
        a.set_ylabel("falls per 1,000 policy steps")
        a.set_title("fall hazard after a command change")
        width = 0.27
        for i, (c, r) in enumerate(risks.items()):
            pct = [100 * f / n if n else 0.0 for f, n in zip(r["falls"], r["changes"])]
            b.bar([x + (i - 1) * width for x in range(len(pct))], pct, width, label=f"|d{c}|")
        b.set_xticks(range(len(r["bins"])), bin_labels(r["bins"]))
        b.set_xlabel("size of the change in one component (m/s, rad/s)")
        b.set_ylabel(f"% of changes followed by a fall within {CHANGE_WINDOW_S:g} s")
        b.set_title("risk per command change")
        b.legend()
        fig.suptitle(f"{len(episodes)} episodes, {falls} falls: " + ", ".join(str(p.name) for p in args.evals)[:90],
                     fontsize=9)
        fig.tight_layout()
        args.out.parent.mkdir(parents=True, exist_ok=True)
        fig.savefig(args.out, dpi=110)
        print(f"\nwrote {args.out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
