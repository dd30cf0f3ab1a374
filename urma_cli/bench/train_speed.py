"""End-to-end training speed of several architectures, side by side (``urma bench train``).

Each measurement is a real ``urma train`` run (learn/run.py: the same config, env, rollout,
PPO update and metrics as a user's run) in a throw-away run folder, stopped after
``iterations`` iterations. Its figure is the median over the iterations after the first
``skip`` (the first ones pay JAX compilation) of the trainer's own per-iteration timing:

    env steps/s = batch size / (rollout seconds + update seconds)

The architectures are run in alternating rounds (urma, single, urma, single, ...) so that other
load on the machine touches all of them alike; a ratio is formed within each round (each arch
against the last one, the baseline) and the median over the rounds is reported with its range.
"""

from __future__ import annotations

import tempfile
from collections.abc import Callable
from dataclasses import asdict, dataclass, field
from pathlib import Path

import numpy as np

from ..errors import UrmaError
from ..learn import run
from ..registry import resolve_robot_set


@dataclass
class ArchSpeed:
    """One architecture's medians per round (env steps/s, rollout and update seconds per iteration)."""

    arch: str
    steps_per_s: list[float] = field(default_factory=list)
    rollout_s: list[float] = field(default_factory=list)
    update_s: list[float] = field(default_factory=list)


def _median(xs: list[float]) -> float:
    return float(np.median(xs)) if xs else float("nan")


@dataclass
class TrainSpeed:
    robots: list[str]
    preset: str
    batch_size: int
    iterations: int
    skip: int
    archs: list[ArchSpeed]

    @property
    def baseline(self) -> str:
        return self.archs[-1].arch

    def summaries(self) -> list[dict]:
        """Per arch: medians over the rounds, and the ratio to the baseline formed within each
        round (its median, min and max; the rounds' figures under ``rounds``)."""
        base = self.archs[-1].steps_per_s
        out = []
        for a in self.archs:
            ratios = [x / b for x, b in zip(a.steps_per_s, base, strict=True)]
            out.append({"arch": a.arch, "steps_per_s": _median(a.steps_per_s), "rollout_s": _median(a.rollout_s),
                        "update_s": _median(a.update_s), "ratio": _median(ratios),
                        "ratio_min": min(ratios, default=float("nan")),
                        "ratio_max": max(ratios, default=float("nan")),
                        "rounds": {**asdict(a), "ratios": ratios}})
        return out

    def to_dict(self) -> dict:
        return {"robots": self.robots, "preset": self.preset, "batch_size": self.batch_size,
                "iterations": self.iterations, "skip": self.skip, "baseline": self.baseline,
                "archs": self.summaries()}


def _one_run(robots: str, arch: str, preset: str, iterations: int, skip: int, folder: Path,
             **options) -> tuple[int, dict]:
    """A short training run; returns the batch size and the medians of its iterations after ``skip``."""
    plan = run.new_run(robots, arch=arch, preset=preset, run_dir=folder, checkpoint_every=10**12, **options)
    rows: list[dict] = []
    trainer = run.make_trainer(plan.cfg, plan.run_dir, backend="cpu")
    run.train(trainer, lambda _t, row: rows.append(row), max_iterations=iterations)
    timed = rows[skip:]
    return plan.cfg.batch_size, {k: float(np.median([r[k] for r in timed]))
                                 for k in ("steps_per_second", "rollout_seconds", "update_seconds")}


def bench_train(robots: str = "unitree_go2", archs: tuple[str, ...] = ("urma", "single"), preset: str = "cpu",
                iterations: int = 15, skip: int = 3, rounds: int = 2, threads: int = 0,
                envs_per_robot: int | None = None, rollout_steps: int | None = None,
                progress: Callable[[str], None] | None = None) -> TrainSpeed:
    """``rounds`` alternating rounds of one short run per arch; ratios to ``archs[-1]``.
    ``envs_per_robot`` / ``rollout_steps``: None keeps the preset's."""
    options = {"env_threads": threads or None, "envs_per_robot": envs_per_robot, "rollout_steps": rollout_steps}
    if iterations <= skip:
        raise UrmaError(f"--iterations ({iterations}) must be larger than --skip ({skip})")
    names = [r.name for r in resolve_robot_set(robots)]  # refuses an unknown robot before any run
    results = [ArchSpeed(a) for a in archs]
    batch = 0
    with tempfile.TemporaryDirectory(prefix="urma-bench-train-") as tmp:
        for k in range(rounds):
            for res in results:
                if progress is not None:
                    progress(f"round {k + 1}/{rounds}: {res.arch}, {iterations} iterations")
                batch, m = _one_run(robots, res.arch, preset, iterations, skip, Path(tmp) / f"{res.arch}-{k}",
                                    **options)
                res.steps_per_s.append(m["steps_per_second"])
                res.rollout_s.append(m["rollout_seconds"])
                res.update_s.append(m["update_seconds"])
    return TrainSpeed(names, preset, batch, iterations, skip, results)
