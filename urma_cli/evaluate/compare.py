"""One or more runs evaluated the same way (``urma eval``, ``urma eval --compare``): the same
robots, command schedule and reward, one summary per robot and run.

    comparison = Comparison.build([resolve_run("runs/a"), resolve_run("runs/b")], EvalConfig(episodes=2))
    summaries = [s for k in range(len(comparison.runs)) for s in comparison.evaluate(k)]

Every run is scored with the reward of the first run's penalty curriculum (evaluation.py: the
return the first run was optimising), unless ``final_penalties``.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace
from typing import Any

from ..registry import Robot, resolve_robot_set
from .evaluation import EvalConfig, evaluate
from .policy import Policy
from .runs import RunInfo


@dataclass(frozen=True)
class Comparison:
    runs: tuple[RunInfo, ...]
    labels: tuple[str, ...]       # one per run, unique (run names, numbered when two are alike)
    policies: tuple[Policy, ...]
    robots: tuple[Robot, ...]
    cfg: EvalConfig               # with the first run's curriculum unless final_penalties

    @classmethod
    def build(cls, runs: Sequence[RunInfo], cfg: EvalConfig, robots: str | None = None, exclude: str | None = None,
              final_penalties: bool = False) -> Comparison:
        """``robots``: all | group | NAME,NAME (default: the first run's training robots), less
        ``exclude``."""
        cfg.validate()
        policies = tuple(Policy(r) for r in runs)
        if not final_penalties:  # every run is scored with the reward of the first run's curriculum
            cfg = replace(cfg, curriculum_steps=policies[0].curriculum_steps,
                          curriculum_scale=policies[0].cfg.curriculum_scale)
        robot_set = resolve_robot_set(robots or ",".join(runs[0].robots), exclude)
        labels = [r.label for r in runs]
        if len(set(labels)) < len(labels):
            labels = [f"{r.label}[{k}]" for k, r in enumerate(runs)]
        return cls(tuple(runs), tuple(labels), policies, tuple(robot_set), cfg)

    def unseen(self, k: int) -> list[str]:
        """The robots run ``k`` was not trained on (evaluated zero-shot)."""
        train = self.policies[k].train_robots
        return [r.name for r in self.robots if r.name not in train]

    def evaluate(self, k: int, progress: Callable[[int, int], None] | None = None) -> list[dict[str, Any]]:
        """Run ``k``'s summaries, one per robot (RobotResult.summary() plus ``run`` (its label),
        ``run_path``, ``checkpoint`` and ``zero_shot``)."""
        run, unseen = self.runs[k], set(self.unseen(k))
        out = []
        for res in evaluate(self.policies[k], list(self.robots), self.cfg, progress=progress):
            s = res.summary()
            s.update(run=self.labels[k], run_path=str(run.path), checkpoint=run.checkpoint.name,
                     checkpoint_path=str(run.checkpoint),
                     zero_shot=res.robot in unseen)
            out.append(s)
        return out
