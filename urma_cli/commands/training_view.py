"""What `urma train`, `urma distill` and `urma finetune` show while a run trains (a rich live view:
progress bar and per-robot table, or a plain line every 10 s) and when it stops. Not a command;
the run itself is urma_cli/learn/run.py."""

from __future__ import annotations

import math
import time
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from pathlib import Path

import typer
from rich.console import Console, Group
from rich.live import Live
from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn, TimeRemainingColumn
from rich.table import Table
from rich.text import Text

PLAIN_LINE_SECONDS = 10.0


def robot_table(trainer, row) -> Table:
    """Return, episode length and xy tracking per robot (and their mean) of a metrics row."""
    t = Table(show_edge=False, pad_edge=False, header_style="bold")
    t.add_column("robot")
    t.add_column("return", justify="right")
    t.add_column("ep. length", justify="right")
    t.add_column("xy track", justify="right")

    def f(v, fmt="{:.2f}"):
        return "–" if v is None or (isinstance(v, float) and math.isnan(v)) else fmt.format(v)

    for name in trainer.robot_names:
        t.add_row(name, f(row.get(f"return/{name}")), f(row.get(f"episode_length/{name}"), "{:.0f}"),
                  f(row.get(f"xy_tracking_fraction/{name}"), "{:.0%}"))
    if len(trainer.robot_names) > 1:
        t.add_row("[bold]mean[/]", f(row.get("mean_return")), f(row.get("mean_episode_length"), "{:.0f}"),
                  f(row.get("xy_tracking_fraction"), "{:.0%}"))
    return t


def summary_line(row) -> str:
    """An iteration's speed and learner statistics in one line."""
    nan = float("nan")
    ppo = (f"KL {row.get('approx_kl', nan):.4f}  clip {row.get('clip_fraction', nan):.2f}  "
           if "approx_kl" in row else f"imitation {row.get('policy_loss', nan):.4f}  ")  # urma distill
    return (f"iter {row['iteration']}  steps/s {row['steps_per_second']:.0f}  "
            f"(rollout {row['rollout_seconds']:.1f}s, update {row['update_seconds']:.1f}s)  " + ppo +
            f"EV {row.get('explained_variance', nan):.2f}  std {row.get('action_std', nan):.2f}  "
            f"lr {row.get('learning_rate', nan):.2e}")


@contextmanager
def live_progress(console: Console, trainer, quiet: bool = False) -> Iterator[Callable]:
    """The ``progress(trainer, row)`` callback of ``learn.run.train``: a live view on a terminal
    while the block runs, a plain line every 10 s elsewhere, nothing with ``quiet``."""
    progress = Progress(TextColumn("[bold]training[/]"), BarColumn(), MofNCompleteColumn(),
                        TextColumn("steps/robot"), TextColumn("{task.fields[sps]} steps/s"),
                        TimeElapsedColumn(), TextColumn("ETA"), TimeRemainingColumn(), console=console)
    budget = trainer.budget
    task = progress.add_task("train", total=budget, completed=trainer.steps_per_robot, sps="–")

    if console.is_terminal and not quiet:
        live = Live(Group(progress, ""), console=console, refresh_per_second=4)

        def on_iter(tr, row):
            progress.update(task, completed=min(tr.steps_per_robot, budget), sps=f"{row['steps_per_second']:.0f}")
            live.update(Group(progress, Text(summary_line(row)), robot_table(tr, row)))

        with live:
            yield on_iter
        return

    last_print = [0.0]

    def on_line(tr, row):
        now = time.monotonic()
        if quiet or now - last_print[0] < PLAIN_LINE_SECONDS and not tr.done:
            return
        last_print[0] = now
        console.print(f"{tr.steps_per_robot}/{budget} steps/robot ({tr.steps_per_robot / budget:.1%})  "
                      f"return {row['mean_return']:.2f}  ep.len {row['mean_episode_length']:.0f}  "
                      f"xy {row['xy_tracking_fraction']:.0%}  " + summary_line(row), highlight=False)

    yield on_line


def report_end(console: Console, outcome, run_dir: Path, resume_command: str, quiet: bool = False) -> None:
    """Say where the run stopped and, after Ctrl-C/SIGTERM, how to resume it; then exit with the
    outcome's code (130 after Ctrl-C, 143 after SIGTERM). ``quiet``: say nothing (the processes
    of a distributed run other than process 0), exit code unchanged."""
    if not quiet:
        console.print(f"{outcome.status} at {outcome.steps_per_robot} steps/robot (iteration {outcome.iteration}); "
                      f"checkpoint in {Path(run_dir) / 'checkpoints'}", highlight=False)
        if outcome.status == "interrupted":
            console.print(f"resume with: {resume_command} --resume --run-dir {run_dir}", highlight=False)
    if outcome.exit_code:
        raise typer.Exit(outcome.exit_code)
