"""When policies fall: fall hazard by time since the last command change, and fall risk per
command change by its size, from ``urma eval --json`` output.

An evaluation's commands come from a schedule fixed by its seed (:func:`.evaluation.command_schedule`),
so the saved JSON (seed, episodes, seconds, and each fall's episode and step) is enough to
rebuild, for every policy step an episode lived, how long ago its command last changed. From
that:

- ``hazard_by_time_since_change``: falls per 1,000 policy steps in bins of steps since the last
  mid-episode command change (steps still on the episode's first command in their own row);
- ``risk_per_change``: for every mid-episode change the robot lived through, whether it fell
  within ``window`` steps (before the next change), in bins of the change's size in one
  command component.

Measured on the shipped ``pretrained`` policy (docs/results, session 10; 1,024 episodes): the
hazard 50-75 steps (1-1.5 s) after a change is 29x that of steps 200 or more after one, and
the risk per change grows with its lateral part (1.7 % below 0.5 m/s, 10.4 % from 1.5 m/s).
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass

import numpy as np

from .evaluation import (
    CHANGE_WINDOW,
    CONTROL_HZ,
    EvalConfig,
    changed_at,
    command_schedule,
    last_change,
    wilson_interval,
)

TIME_BINS = (0, 25, 50, 75, 100, 150, 200)  # steps since the last change; the last bin is open
SIZE_BINS = (0.0, 0.5, 1.0, 1.5)       # |delta| of one command component (m/s or rad/s)
COMPONENTS = {"vx": 0, "vy": 1, "yaw": 2, "xy": None}


@dataclass
class Episode:
    commands: np.ndarray  # [T, 3] the schedule
    length: int           # steps lived (the fall step, or T)
    fell: bool


def episodes_of(rows: Iterable[dict]) -> list[Episode]:
    """Every episode of ``urma eval --json`` rows (one row per robot and run), rebuilt from the
    row's seed, episode count, length and command resampling chance (rows written before it was
    recorded used EvalConfig's 0.002), and its ``fall_episodes``."""
    out = []
    for r in rows:
        for key in ("seed", "episodes", "seconds", "fall_episodes"):
            if key not in r:
                raise ValueError(f"not an `urma eval --json` row (no '{key}')")
        T = max(1, int(round(float(r["seconds"]) * CONTROL_HZ)))
        sched = command_schedule(int(r["seed"]), int(r["episodes"]), T,
                                 float(r.get("command_resample_prob", EvalConfig.command_resample_prob)))
        ends = {int(f["episode"]): int(f["step"]) for f in r["fall_episodes"]}
        out += [Episode(sched[e], ends.get(e, T), e in ends) for e in range(int(r["episodes"]))]
    return out


def hazard_by_time_since_change(episodes: Sequence[Episode], bins: Sequence[int] = TIME_BINS) -> dict:
    """Falls and exposure (policy steps) per bin of steps since the last mid-episode change,
    and for steps still on the first command: ``{"bins", "falls", "steps", "first_falls",
    "first_steps"}``. A fall at step L counts in the bin of step L - 1 (its last step)."""
    edges = np.r_[np.asarray(bins, float), np.inf]
    falls, steps = np.zeros(len(bins), int), np.zeros(len(bins), int)
    first_falls = first_steps = 0
    for ep in episodes:
        T = len(ep.commands)
        last = last_change(ep.commands)
        since = np.arange(T) - last
        lived = slice(0, min(ep.length, T))
        on_first = last[lived] < 0
        first_steps += int(on_first.sum())
        steps += np.histogram(since[lived][~on_first], edges)[0]
        if ep.fell:
            s = min(ep.length, T) - 1
            if last[s] < 0:
                first_falls += 1
            else:
                falls[np.searchsorted(edges, since[s], side="right") - 1] += 1
    return {"bins": list(bins), "falls": falls.tolist(), "steps": steps.tolist(),
            "first_falls": first_falls, "first_steps": first_steps}


def risk_per_change(episodes: Sequence[Episode], component: str = "xy", window: int = CHANGE_WINDOW,
                    bins: Sequence[float] = SIZE_BINS) -> dict:
    """Mid-episode changes lived through and those followed by a fall within ``window`` steps
    (and before the next change), per bin of the change's size in ``component`` (vx, vy, yaw,
    or xy: the norm of the velocity part): ``{"bins", "changes", "falls"}``."""
    if component not in COMPONENTS:
        raise ValueError(f"unknown component '{component}' (choose from {', '.join(COMPONENTS)})")
    k = COMPONENTS[component]
    edges = np.r_[np.asarray(bins, float), np.inf]
    changes, falls = np.zeros(len(bins), int), np.zeros(len(bins), int)
    for ep in episodes:
        c = ep.commands
        ch = np.nonzero(changed_at(c))[0]
        for i, t in enumerate(ch):
            if t >= ep.length:
                break
            d = c[t] - c[t - 1]
            size = float(np.linalg.norm(d[:2])) if k is None else abs(float(d[k]))
            b = np.searchsorted(edges, size, side="right") - 1
            changes[b] += 1
            nxt = ch[i + 1] if i + 1 < len(ch) else len(c)
            if ep.fell and t < ep.length <= min(t + window, nxt):
                falls[b] += 1
    return {"bins": list(bins), "changes": changes.tolist(), "falls": falls.tolist()}


def per_thousand(falls, steps) -> list[float]:
    return [1000.0 * f / s if s else float("nan") for f, s in zip(falls, steps)]


def bin_labels(bins, unit: str = "") -> list[str]:
    """Labels of the bins of :func:`hazard_by_time_since_change` / :func:`risk_per_change`:
    "0-25", ..., ">=200" (the last bin is open)."""
    return [f"{bins[i]:g}-{bins[i + 1]:g}{unit}" for i in range(len(bins) - 1)] + [f">={bins[-1]:g}{unit}"]


__all__ = ["Episode", "bin_labels", "episodes_of", "hazard_by_time_since_change", "risk_per_change",
           "per_thousand"]


def read_eval_rows(path) -> list[dict]:
    """The rows of a saved ``urma eval --json`` file; ``ValueError`` with one line naming the
    file when it does not read or is not a list of rows (the scripts print it and exit)."""
    import json
    from pathlib import Path

    try:
        data = json.loads(Path(path).read_text())
    except (OSError, json.JSONDecodeError) as exc:
        raise ValueError(f"{path}: cannot read an `urma eval --json` file ({exc})") from None
    if not isinstance(data, list) or not all(isinstance(r, dict) for r in data):
        raise ValueError(f"{path}: not an `urma eval --json` file (expected a list of rows)")
    return data


@dataclass
class CheckpointFalls:
    """One robot under one checkpoint, pooled over every evaluation of it (e.g. several seeds)."""

    run: str
    robot: str
    checkpoint: str             # the checkpoint's side file (``checkpoint_path`` of the rows)
    steps_per_robot: int        # as ``steps_of`` counts them (falls_vs_steps.py adds a fine-tune's parent's)
    falls: int
    episodes: int
    xy_errors: list[float]      # one per evaluation

    def fall_interval(self, confidence: float = 0.95) -> tuple[float, float]:
        """Wilson's interval of the fall rate (as ``urma eval`` reports it)."""
        return wilson_interval(self.falls, self.episodes, confidence)


def falls_by_checkpoint(rows: Iterable[dict], steps_of) -> list[CheckpointFalls]:
    """Rows of ``urma eval --json`` pooled per (checkpoint, robot), ordered by run, robot and
    steps; ``steps_of(row)`` gives the steps per robot of the row's checkpoint. Rows without
    ``checkpoint_path`` (written before urma recorded it) raise ``KeyError``."""
    groups: dict[tuple[str, str], CheckpointFalls] = {}
    for r in rows:
        path = str(r["checkpoint_path"])
        g = groups.get((path, r["robot"]))
        if g is None:
            g = groups[(path, r["robot"])] = CheckpointFalls(str(r["run"]), str(r["robot"]), path,
                                                             int(steps_of(r)), 0, 0, [])
        g.falls += int(r["falls"])
        g.episodes += int(r["episodes"])
        g.xy_errors.append(float(r["xy_error"]))
    return sorted(groups.values(), key=lambda g: (g.run, g.robot, g.steps_per_robot))
