"""PNG figures (matplotlib, Agg backend): training curves of several runs, eval bar charts.

``plot_runs``: three panels (episode return, episode length, xy tracking as a fraction of its
maximum) over steps per robot, read from each run's ``metrics.csv``; each run has one colour,
its mean over robots is the thick line and each robot a thin line of the same colour (robot
lines are labelled when there are few). ``plot_eval``: one panel per metric (return, fall rate,
xy error, mean |action|) with a group of bars per robot and one bar per evaluated run/setting;
returns carry their standard deviation, fall rates their 95 % Wilson interval.
Files are written to a temporary name and renamed.
"""

from __future__ import annotations

import math
import os
from collections.abc import Sequence
from pathlib import Path

from ..errors import UrmaError
from ..learn.runlog import read_metrics
from ..yamlio import load_yaml

CURVE_PANELS = (
    ("episode return", "mean_return", "return/{}"),
    ("episode length (steps)", "mean_episode_length", "episode_length/{}"),
    ("xy tracking (fraction of max)", "xy_tracking_fraction", "xy_tracking_fraction/{}"),
)
EVAL_PANELS = (("mean return", "mean_return"), ("fall rate (95% CI)", "fall_rate"), ("xy error (m/s)", "xy_error"),
               ("mean |action|", "mean_abs_action"))


def _pyplot():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def _save(fig, out: Path) -> Path:
    out = Path(out)
    if out.suffix.lower() != ".png":
        raise UrmaError("the figure is written as PNG; give a file name ending in .png", path=out)
    out.parent.mkdir(parents=True, exist_ok=True)
    tmp = out.with_name(f".{out.stem}.tmp.png")
    fig.savefig(tmp, dpi=100)
    os.replace(tmp, out)
    return out


def plot_runs(runs: Sequence[Path], out: Path, labels: Sequence[str] | None = None) -> Path:
    """Training curves of ``runs`` (run folders) on one figure."""
    plt = _pyplot()
    fig, axes = plt.subplots(1, len(CURVE_PANELS), figsize=(6 * len(CURVE_PANELS), 4.5))
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    plotted = 0
    for k, run in enumerate(runs):
        run = Path(run)
        path = run / "metrics.csv"
        if not path.is_file():
            raise UrmaError("no metrics.csv in the run folder", path=run)
        rows = read_metrics(path)
        cfg = load_yaml(run / "config.yaml") if (run / "config.yaml").is_file() else {}
        robots = list((cfg or {}).get("train", {}).get("robots", []))
        if not robots and rows:
            robots = sorted({c.split("/", 1)[1] for c in rows[0] if c.startswith("return/")})
        label = labels[k] if labels else run.name
        colour = colours[k % len(colours)]
        x = [r["steps_per_robot"] for r in rows]
        for ax, (title, mean_key, robot_key) in zip(axes, CURVE_PANELS):
            y = [r.get(mean_key, math.nan) for r in rows]
            if rows and not all(math.isnan(v) for v in y):
                ax.plot(x, y, color=colour, lw=2.2, label=f"{label} (mean)" if len(robots) > 1 else label)
                plotted += 1
            if len(robots) > 1:
                for robot in robots:
                    yr = [r.get(robot_key.format(robot), math.nan) for r in rows]
                    if all(math.isnan(v) for v in yr):
                        continue
                    ax.plot(x, yr, color=colour, lw=0.8, alpha=0.5,
                            label=f"{label}: {robot}" if len(robots) * len(runs) <= 10 else None)
            ax.set_title(title)
    for ax in axes:
        ax.set_xlabel("steps per robot")
        ax.grid(alpha=0.3)
        if ax.get_legend_handles_labels()[0]:
            ax.legend(fontsize=7)
    if not plotted:
        plt.close(fig)
        raise UrmaError("nothing to plot: the runs' metrics.csv have no finished episodes yet")
    fig.tight_layout()
    try:
        return _save(fig, out)
    finally:
        plt.close(fig)


def plot_eval(summaries: Sequence[dict], out: Path, title: str = "") -> Path:
    """Bar chart per robot from ``urma eval`` summaries (one group per robot, one bar per run)."""
    import numpy as np

    plt = _pyplot()
    robots = list(dict.fromkeys(s["robot"] for s in summaries))
    series = list(dict.fromkeys(s["run"] for s in summaries))
    fig, axes = plt.subplots(1, len(EVAL_PANELS), figsize=(max(10, 1.2 * len(robots) * len(EVAL_PANELS)), 4.2))
    width = 0.8 / max(len(series), 1)
    xs = np.arange(len(robots))
    for ax, (name, key) in zip(axes, EVAL_PANELS):
        for k, run in enumerate(series):
            rows = [next((s for s in summaries if s["robot"] == r and s["run"] == run), {}) for r in robots]
            vals = [s.get(key, math.nan) for s in rows]
            err = None
            if key == "mean_return":
                err = [s.get("std_return", 0.0) for s in rows]
            elif key == "fall_rate" and all("fall_rate_ci95" in s for s in rows):
                # asymmetric: from the rate down to the interval's low end and up to its high end
                err = np.maximum(0.0, np.array([[s[key] - s["fall_rate_ci95"][0], s["fall_rate_ci95"][1] - s[key]]
                                                for s in rows]).T)  # (the interval is rounded)
            ax.bar(xs + (k - (len(series) - 1) / 2) * width, vals, width, yerr=err, capsize=2, label=run)
        ax.set_xticks(xs, robots, rotation=40, ha="right", fontsize=8)
        ax.set_title(name)
        ax.grid(axis="y", alpha=0.3)
    if len(series) > 1:
        axes[0].legend(fontsize=7)
    if title:
        fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    try:
        return _save(fig, out)
    finally:
        plt.close(fig)
