"""Run-folder logs: ``metrics.csv`` (one row per iteration), TensorBoard events, ``curves.png``.

Per-robot columns are ``<metric>/<robot>``. Episode returns and lengths are means over the
last ``EPISODE_WINDOW`` finished episodes of that robot (NaN before the first one finishes);
tracking rewards are per-step means over the iteration's rollout.
"""

from __future__ import annotations

import csv
import math
from pathlib import Path
from typing import Any

from ..errors import UrmaError
from ..registry import REWARD_TERMS

GLOBAL_COLUMNS = [
    "iteration", "global_step", "steps_per_robot", "wall_time", "steps_per_second",
    "mean_return", "mean_episode_length", "episode_length_fraction", "xy_tracking", "xy_tracking_fraction",
    "yaw_tracking", "episodes", "loss", "policy_loss", "value_loss", "entropy", "approx_kl", "clip_fraction",
    "explained_variance", "action_std", "learning_rate", "grad_norm", "temperature_joints", "temperature_feet",
    "rollout_seconds", "update_seconds", "kl_stop_fraction", "lr_scale", "randomized",
]
ROBOT_METRICS = ["return", "episode_length", "xy_tracking_fraction"]


def columns(robots: list[str]) -> list[str]:
    """Global columns, the 14 weighted reward terms (per-step means as the env returns them:
    coefficient x curriculum x dt x term; ``step_reward`` is the clipped total incl. bootstrap),
    then the per-robot columns."""
    return (GLOBAL_COLUMNS + ["step_reward"] + [f"reward/{t}" for t in REWARD_TERMS]
            + [f"{m}/{r}" for m in ROBOT_METRICS for r in robots])


class MetricsCSV:
    """Append-only CSV; on resume rows after the restored iteration are dropped first."""

    def __init__(self, path: Path, robots: list[str], resume_iteration: int | None = None):
        self.path = path
        self.cols = columns(robots)
        if resume_iteration is not None and path.is_file():
            with open(path, newline="") as fh:
                rows = [r for r in csv.DictReader(fh) if int(float(r["iteration"])) <= resume_iteration]
            with open(path, "w", newline="") as fh:
                w = csv.DictWriter(fh, self.cols, extrasaction="ignore")
                w.writeheader()
                w.writerows(rows)
        elif not path.is_file():
            with open(path, "w", newline="") as fh:
                csv.DictWriter(fh, self.cols).writeheader()

    def append(self, row: dict[str, Any]) -> None:
        with open(self.path, "a", newline="") as fh:
            w = csv.DictWriter(fh, self.cols, extrasaction="ignore")
            w.writerow({k: _fmt(row.get(k, "")) for k in self.cols})


def _fmt(v):
    """Numbers as text; NaN and infinities as ``nan``/``inf``/``-inf`` (an empty cell means
    "not logged", e.g. a column a run does not have)."""
    if isinstance(v, float):
        return f"{v:.6g}"  # '%g' writes nan, inf, -inf
    return v


def read_metrics(path: Path) -> list[dict[str, float]]:
    """Rows of a metrics.csv as floats (empty or unparsable cells: NaN). One clear error for a
    file that is not text."""
    try:
        with open(path, newline="", encoding="utf-8") as fh:
            return [{k: _float(v) for k, v in r.items() if k is not None} for r in csv.DictReader(fh)]
    except UnicodeDecodeError as exc:
        raise UrmaError(f"metrics file is not UTF-8 text (byte {exc.start})", path=path) from None
    except csv.Error as exc:
        raise UrmaError(f"metrics file is not a readable CSV ({exc})", path=path) from None


def _float(v) -> float:
    try:
        return float(v) if v not in ("", None) else math.nan
    except (TypeError, ValueError):
        return math.nan


class TensorBoard:
    def __init__(self, folder: Path, purge_step: int | None = None):
        from tensorboardX import SummaryWriter

        self.writer = SummaryWriter(logdir=str(folder), purge_step=purge_step)

    def log(self, row: dict[str, Any], step: int) -> None:
        for k, v in row.items():
            if k in ("iteration", "global_step", "steps_per_robot"):
                continue
            if isinstance(v, (int, float)) and not (isinstance(v, float) and math.isnan(v)):
                self.writer.add_scalar(k, v, step)
        self.writer.flush()

    def close(self) -> None:
        self.writer.close()


def plot_curves(metrics_path: Path, out: Path, robots: list[str], max_episode_length: int | None = None) -> None:
    """Learning curves over steps per robot (matplotlib Agg), written atomically."""
    import os

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    rows = read_metrics(metrics_path)
    if not rows:
        return
    x = [r["steps_per_robot"] for r in rows]
    fig, axes = plt.subplots(2, 3, figsize=(15, 8))
    panels = [
        ("episode return", [("mean", "mean_return")] + [(r, f"return/{r}") for r in robots]),
        ("episode length", [("mean", "mean_episode_length")] + [(r, f"episode_length/{r}") for r in robots]),
        ("xy tracking (fraction of max)", [("mean", "xy_tracking_fraction")]
         + [(r, f"xy_tracking_fraction/{r}") for r in robots]),
        ("losses", [("policy", "policy_loss"), ("value", "value_loss")]),
        ("PPO", [("approx KL", "approx_kl"), ("clip fraction", "clip_fraction"),
                 ("explained variance", "explained_variance")]),
        ("policy", [("action std", "action_std"), ("lr x 1000", "learning_rate"),
                    ("tau joints", "temperature_joints"), ("tau feet", "temperature_feet")]),
    ]
    robot_labels = len(robots) <= 16  # one legend entry per robot up to the paper's 16
    for ax, (title, series) in zip(axes.ravel(), panels):
        for label, key in series:
            y = [r.get(key, math.nan) for r in rows]
            if key == "learning_rate":
                y = [v * 1000 for v in y]
            if all(math.isnan(v) for v in y):
                continue
            hide = label in robots and not robot_labels
            ax.plot(x, y, label=None if hide else label,
                    lw=2.0 if label == "mean" else 1.0, alpha=1.0 if label == "mean" else 0.7)
        if title == "PPO" and len(rows) > 2:
            # the first update's KL (Adam's first steps) would flatten the rest of the curve
            ys = [v for r in rows[1:] for v in (r.get("approx_kl", math.nan), r.get("clip_fraction", math.nan),
                                                  r.get("explained_variance", math.nan)) if not math.isnan(v)]
            if ys:
                ax.set_ylim(min(-0.05, min(ys)), max(1.05, max(ys)))
        if title == "episode length" and max_episode_length:
            ax.axhline(max_episode_length, color="k", ls=":", lw=0.8)
        ax.set_title(title)
        ax.set_xlabel("steps per robot")
        ax.grid(alpha=0.3)
        handles = ax.get_legend_handles_labels()[0]
        if handles:
            ax.legend(fontsize=6 if len(handles) > 5 else 7, ncol=2 if len(handles) > 5 else 1)
    fig.tight_layout()
    tmp = out.with_name(f".{out.stem}.tmp.png")
    fig.savefig(tmp, dpi=90)
    plt.close(fig)
    os.replace(tmp, out)
