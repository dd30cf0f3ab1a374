"""Falls of several policies side by side, from saved `urma eval --json` output: falls per robot
and the fall hazard by time since the last command change, one colour per policy.

    python scripts/compare_falls.py "default=ev_d1.json,ev_d2.json" "slew2=ev_s1.json,ev_s2.json" --out F.png

Each argument is LABEL=FILE[,FILE...]; the files of one label are pooled. Prints one line per
label (falls per robot, all, episodes) and, with --out, draws both panels into one PNG.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from urma_cli.evaluate.fall_timing import (
    bin_labels,
    episodes_of,
    hazard_by_time_since_change,
    per_thousand,
    read_eval_rows,
)


def _group(arg: str) -> tuple[str, list[dict]]:
    """LABEL=FILE[,FILE...] -> (label, the rows of its files); a bad argument or file ends the
    script with one line naming it."""
    label, sep, files = arg.partition("=")
    if not sep or not label or not files:
        sys.exit(f"{arg!r}: give LABEL=FILE[,FILE...]")
    rows = []
    for f in files.split(","):
        try:
            rows += read_eval_rows(Path(f))
        except ValueError as exc:
            sys.exit(str(exc))
    return label, rows


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("groups", nargs="+", help="LABEL=FILE[,FILE...] (`urma eval --json` output)")
    ap.add_argument("--out", type=Path, help="PNG to draw the comparison into")
    args = ap.parse_args(argv)
    groups = [_group(g) for g in args.groups]
    robots = sorted({str(r.get("robot", "?")) for _, rows in groups for r in rows})
    table, hazards = {}, {}
    for label, rows in groups:
        try:
            h = hazard_by_time_since_change(episodes_of(rows))
        except (ValueError, TypeError, KeyError) as exc:
            sys.exit(f"{label}: not `urma eval --json` output ({exc})")
        hazards[label] = h
        falls = {rb: sum(len(r["fall_episodes"]) for r in rows if r.get("robot", "?") == rb) for rb in robots}
        episodes = sum(int(r["episodes"]) for r in rows)
        table[label] = falls
        print(f"{label:>16}: " + ", ".join(f"{rb} {n}" for rb, n in falls.items()) +
              f"; all {sum(falls.values())} of {episodes} episodes")
    if args.out is None:
        return 0
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np

    fig, (a, b) = plt.subplots(1, 2, figsize=(12, 4.2))
    width = 0.8 / len(groups)
    x = np.arange(len(robots))
    # one colour per label: matplotlib's default cycle repeats after 10, tab20 holds 20
    colours = plt.get_cmap("tab10" if len(groups) <= 10 else "tab20").colors
    for i, (label, falls) in enumerate(table.items()):
        c = colours[i % len(colours)]
        a.bar(x + (i - (len(groups) - 1) / 2) * width, [falls[rb] for rb in robots], width,
              label=f"{label} ({sum(falls.values())})", color=c)
        h = hazards[label]
        b.plot(range(len(h["bins"])), per_thousand(h["falls"], h["steps"]), marker="o", label=label, color=c)
    a.set_xticks(x, robots)
    a.set_ylabel("falls")
    a.set_title("falls per robot (all in the legend)")
    a.set_ylim(top=a.get_ylim()[1] * (1.0 + 0.06 * len(groups)))  # room for the legend above the bars
    a.legend(fontsize=8, ncol=2 if len(groups) > 6 else 1)
    bins = next(iter(hazards.values()))["bins"]  # every label's hazard is binned alike
    b.set_xticks(range(len(bins)), bin_labels(bins), fontsize=8)
    b.set_xlabel("policy steps since the last mid-episode command change")
    b.set_ylabel("falls per 1,000 steps")
    b.set_title("fall hazard after a command change")
    b.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(args.out, dpi=110)
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
