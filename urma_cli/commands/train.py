"""`urma train`: train URMA (or a baseline) with PPO on a set of registry robots."""

from __future__ import annotations

import math
import time
from pathlib import Path
from typing import Optional

import typer
from rich.console import Console, Group
from rich.live import Live
from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn, TimeRemainingColumn
from rich.table import Table
from rich.text import Text

from ..errors import UrmaError

console = Console()

HELP = """Train one locomotion policy for a set of robots with PPO (SPEC §5).

With no options besides --robots it picks the preset for the hardware (paper on a GPU, cpu when JAX runs on the CPU), writes to runs/<YYYYmmdd-HHMMSS>-<arch> and runs until the preset's step budget. Steps are counted per robot, like the paper ("100M steps per robot").

[bold]--preset paper[/]: paper table 4 exactly: 3 envs/robot x 10,880-step rollouts (522,240 samples for 16 robots), minibatch 2,040 samples/robot (16 minibatches), 10 epochs, lr 4e-4 -> 0 over 100M steps/robot, checkpoint every 5M steps/robot.

[bold]--preset cpu[/]: sized by measurement on this project's loaded 2-core machine (see urma_cli/learn/config.py): the update is the bottleneck, so 64 envs/robot x 64-step rollouts (4,096 samples/robot), 2 epochs x 4 minibatches, lr at most 4e-4 -> 0 over 20M steps/robot with a linear warm-up over the first 80 gradient steps, a KL-adaptive factor (<= 1) towards an iteration KL of 0.01 and a KL early stop at 0.02, the penalty curriculum 5x shorter than the paper's (its runs are 5x shorter: T = 2.4M steps for Go2), no randomisation for the first 3M steps/robot (randomised from the first step, a single-robot Go2 policy sank onto its knees and did not track commands within 1.5M steps; unrandomised it reached 0.53 of the xy-tracking maximum at 2.3M), checkpoint every 250k steps/robot. Why: Adam's first steps at 4e-4 moved the policy by approx KL ~195 in iteration 1 (with the warm-up: 0.003); with 1,024-sample minibatches a fixed 4e-4 kept KL at 0.04-0.15 (clip fraction 0.5-0.7) and the gait collapsed, a fixed 1e-4 still had single steps with KL > 0.1. Measured ~320-720 steps/s under load for Unitree Go2 (metrics.csv: steps_per_second, rollout_seconds, update_seconds, lr_scale, kl_stop_fraction).

Explicit options override the preset. The run folder holds config.yaml, metrics.csv, tensorboard/, checkpoints/ and curves.png. Ctrl-C (or SIGTERM) saves a checkpoint and exits; --resume continues from the newest one.
"""


def _robot_table(trainer, row) -> Table:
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


def _summary_line(row) -> str:
    nan = float("nan")
    ppo = (f"KL {row.get('approx_kl', nan):.4f}  clip {row.get('clip_fraction', nan):.2f}  "
           if "approx_kl" in row else f"imitation {row.get('policy_loss', nan):.4f}  ")  # urma distill
    return (f"iter {row['iteration']}  steps/s {row['steps_per_second']:.0f}  "
            f"(rollout {row['rollout_seconds']:.1f}s, update {row['update_seconds']:.1f}s)  " + ppo +
            f"EV {row.get('explained_variance', nan):.2f}  std {row.get('action_std', nan):.2f}  "
            f"lr {row.get('learning_rate', nan):.2e}")


def run_training(trainer, quiet: bool = False, max_iterations: int | None = None) -> str:
    """Run ``trainer`` with a rich live view (progress bar + per-robot table) or plain lines."""
    progress = Progress(TextColumn("[bold]training[/]"), BarColumn(), MofNCompleteColumn(),
                        TextColumn("steps/robot"), TextColumn("{task.fields[sps]} steps/s"),
                        TimeElapsedColumn(), TextColumn("ETA"), TimeRemainingColumn(), console=console)
    budget = trainer.budget
    task = progress.add_task("train", total=budget, completed=trainer.steps_per_robot, sps="–")
    live_view = console.is_terminal and not quiet
    last_print = [0.0]

    if live_view:
        live = Live(Group(progress, ""), console=console, refresh_per_second=4)

        def on_iter(tr, row):
            progress.update(task, completed=min(tr.steps_per_robot, budget), sps=f"{row['steps_per_second']:.0f}")
            live.update(Group(progress, Text(_summary_line(row)), _robot_table(tr, row)))

        with live:
            return trainer.train(on_iter, max_iterations=max_iterations)

    def on_line(tr, row):
        now = time.monotonic()
        if quiet or now - last_print[0] < 10.0 and not tr.done:
            return
        last_print[0] = now
        frac = tr.steps_per_robot / budget
        console.print(f"{tr.steps_per_robot}/{budget} steps/robot ({frac:.1%})  "
                      f"return {row['mean_return']:.2f}  ep.len {row['mean_episode_length']:.0f}  "
                      f"xy {row['xy_tracking_fraction']:.0%}  " + _summary_line(row), highlight=False)

    return trainer.train(on_line, max_iterations=max_iterations)


def finish(console: Console, trainer, status: str, run_dir: Path, resume_command: str, quiet: bool = False) -> None:
    """Close the trainer's run: say where it stopped and, after Ctrl-C/SIGTERM, how to resume
    (then exit 130 after Ctrl-C, 143 after SIGTERM). ``quiet``: say nothing (the processes of a
    distributed run other than process 0), exit codes unchanged."""
    from ..learn.stop import STOP

    if not quiet:
        console.print(f"{status} at {trainer.steps_per_robot} steps/robot (iteration {trainer.iteration}); "
                      f"checkpoint in {Path(run_dir) / 'checkpoints'}", highlight=False)
    if status == "interrupted":
        if not quiet:
            console.print(f"resume with: {resume_command} --resume --run-dir {run_dir}", highlight=False)
        # a process of a distributed run stopped by another's signal exits as that one does
        other = getattr(trainer, "stop_signal", 0)
        raise typer.Exit(STOP.exit_code if STOP.requested else 128 + other if other else 130)


def register(app: typer.Typer) -> None:
    @app.command("train", help=HELP)
    def train(
        robots: str = typer.Option("all", "--robots", "-r",
                                   help="all | quadrupeds | humanoids | bipeds | hexapods | NAME,NAME"),
        exclude: Optional[str] = typer.Option(None, "--exclude", help="comma-separated robots to leave out"),
        arch: Optional[str] = typer.Option(None, "--arch", help="urma | multi_head | padding | single (default: urma)"),
        preset: Optional[str] = typer.Option(None, "--preset", help="paper | cpu (default: by jax backend)"),
        steps: Optional[int] = typer.Option(None, "--steps", help="step budget per robot (with --resume: extends or shortens the run; lr anneals over it)"),
        envs_per_robot: Optional[int] = typer.Option(None, "--envs-per-robot", help="parallel envs per robot"),
        rollout_steps: Optional[int] = typer.Option(None, "--rollout-steps", help="steps per env per iteration"),
        epochs: Optional[int] = typer.Option(None, "--epochs", help="PPO epochs per iteration"),
        minibatches: Optional[int] = typer.Option(None, "--minibatches", help="PPO minibatches per epoch"),
        learning_rate: Optional[float] = typer.Option(None, "--learning-rate",
                                                      help="initial learning rate (annealed linearly to 0 over --steps)"),
        entropy_coef: Optional[float] = typer.Option(
            None, "--entropy-coef", help="entropy bonus per joint (paper: 0; default: the preset's)"),
        seed: Optional[int] = typer.Option(None, "--seed", help="random seed (default: 0)"),
        run_dir: Optional[Path] = typer.Option(None, "--run-dir",
                                               help="run folder (default: runs/<YYYYmmdd-HHMMSS>-<arch>)"),
        resume: bool = typer.Option(False, "--resume",
                                    help="continue the run in --run-dir (default: the newest under runs/)"),
        checkpoint_every: Optional[int] = typer.Option(None, "--checkpoint-every",
                                                       help="steps per robot between checkpoints"),
        no_layer_norm: bool = typer.Option(False, "--no-layer-norm", help="LayerNorm ablation (paper appendix)"),
        readout: Optional[bool] = typer.Option(
            None, "--readout/--no-readout",
            help="URMA variant (not the paper's): each joint also reads the core latent through a vector made "
                 "from its description, plus an offset made from it (default: the preset's)"),
        std_head: Optional[str] = typer.Option(
            None, "--std-head",
            help="URMA log-std head: 'paper' (Dense 1 on g_omega(d_j)) or 'scaled' (its input divided by "
                 "g's width, so the std learns at the baselines' pace; not the paper's)"),
        desc_contrast: Optional[bool] = typer.Option(
            None, "--desc-contrast/--no-desc-contrast",
            help="URMA variant (not the paper's): the description encoders also see each joint's (foot's) "
                 "description relative to the robot's others, so mirrored legs are told apart"),
        init_temperature: Optional[float] = typer.Option(
            None, "--init-temperature", help="URMA attention temperature at step 0 (learnable; paper 1.0; "
                                             "default: the preset's)"),
        threads: Optional[int] = typer.Option(None, "--threads", help="physics threads (default: all cores)"),
        randomize_after: Optional[int] = typer.Option(
            None, "--randomize-after",
            help="steps per robot before domain randomisation, observation noise and dropout start "
                 "(cpu preset: 3M; paper: 0; the mjx backend always randomises from the start)"),
        max_iterations: Optional[int] = typer.Option(None, "--max-iterations", hidden=True),
        quiet: bool = typer.Option(False, "--quiet", "-q", help="no live view; summary at the end only"),
        backend: Optional[str] = typer.Option(None, "--backend",
                                              help="cpu (MuJoCo C engine) | mjx (MJX, whole iteration jitted, "
                                                   "data-parallel over devices) (default: mjx on a GPU, else cpu)"),
        distributed: bool = typer.Option(False, "--distributed",
                                         help="data-parallel over processes/machines (also URMA_DISTRIBUTED=1): "
                                              "every process runs the same command; jax.distributed finds the "
                                              "others from JAX_COORDINATOR_ADDRESS/JAX_NUM_PROCESSES/"
                                              "JAX_PROCESS_ID or SLURM; --envs-per-robot stays the global count, "
                                              "split over the processes; process 0 writes the run folder "
                                              "(README: Training on several machines)"),
    ) -> None:
        from ..learn import distributed as dist

        dist.initialize(distributed)  # before JAX touches a device
        writer = dist.is_writer()  # process 0 (the only one in a one-process run)
        from ..evaluate.runs import refuse_pretrained_output
        from ..learn.config import TrainConfig, default_preset, preset_config, with_overrides
        from ..learn.runlock import LOCK_NAME
        from ..learn.trainer import Trainer, default_run_dir, load_run_config, newest_run_dir
        from ..registry import resolve_robot_set

        refuse_pretrained_output(run_dir, "run (fine-tune a shipped run with `urma finetune --from pretrained`)")
        overrides = dict(steps=steps, envs_per_robot=envs_per_robot, rollout_steps=rollout_steps, seed=seed,
                         checkpoint_every=checkpoint_every, epochs=epochs, minibatches=minibatches,
                         learning_rate=learning_rate, env_threads=threads, randomize_after=randomize_after,
                         entropy_coef=entropy_coef)
        if resume:
            def find_run():  # process 0 reads the run folder; a distributed run's others get its answer
                found = run_dir if run_dir is not None else newest_run_dir()
                if found is None:
                    raise UrmaError("--resume: no run with a checkpoint under runs/ (give --run-dir)")
                if not (found / "config.yaml").is_file():
                    raise UrmaError("--resume: not a run folder (no config.yaml)", path=found)
                return {"run_dir": str(found), "train": load_run_config(found).to_dict()}

            found = dist.agree(find_run)
            run_dir = Path(found["run_dir"])
            cfg = TrainConfig.from_dict(found["train"], path=run_dir / "config.yaml")
            if arch is not None and arch != cfg.arch:
                raise UrmaError(f"--arch {arch} does not match the run's architecture '{cfg.arch}'", path=run_dir)
            cfg = with_overrides(cfg, steps=steps, checkpoint_every=checkpoint_every, env_threads=threads)
        else:
            names = [r.name for r in resolve_robot_set(robots, exclude)]
            arch = arch or "urma"
            cfg = preset_config(preset or default_preset(), names, arch)
            cfg = with_overrides(cfg, layer_norm=False if no_layer_norm else None, decoder_readout=readout,
                                 std_head=std_head, desc_contrast=desc_contrast,
                                 init_temperature=init_temperature, **overrides)

            def new_run_dir():  # process 0 names (date-time) and checks the folder
                chosen = run_dir or default_run_dir(arch)
                # (a .lock alone is what a run that failed to start leaves; runlock.py)
                if chosen.exists() and any(p.name != LOCK_NAME for p in chosen.iterdir()):
                    raise UrmaError("run folder exists; use --resume to continue it or choose another --run-dir",
                                    path=chosen)
                return str(chosen)

            run_dir = Path(dist.agree(new_run_dir))
        from ..env.factory import resolve_backend
        from ..learn.stop import STOP

        with STOP.catching():  # Ctrl-C / SIGTERM: stop after the running iteration (learn/stop.py)
            if resolve_backend(backend) == "mjx":
                from ..learn.jax_trainer import MjxTrainer

                trainer = MjxTrainer(cfg, run_dir, resume=resume)
            else:
                trainer = Trainer(cfg, run_dir, resume=resume)
            try:
                procs = dist.process_count()
                if writer:
                    console.print(f"[bold]urma train[/] {cfg.arch} on {len(cfg.robots)} robot(s) "
                                  f"({', '.join(cfg.robots)}), preset {cfg.preset}: batch {cfg.batch_size} = "
                                  f"{cfg.num_envs} envs x {cfg.rollout_steps} steps, {cfg.ppo.epochs} epochs x "
                                  f"{cfg.ppo.minibatches} minibatches, policy {trainer.policy_params:,} params"
                                  + (f", {procs} processes" if procs > 1 else ""), highlight=False)
                    console.print(f"run folder: {run_dir}" + (f" (resumed at {trainer.steps_per_robot} steps/robot)"
                                                                if resume else ""), highlight=False)
                else:
                    console.print(f"urma train: process {dist.process_index()} of {procs}, "
                                  f"{cfg.num_envs // procs} of the run's {cfg.num_envs} envs; process 0 writes "
                                  f"{run_dir}", highlight=False)
                status = run_training(trainer, quiet=quiet or not writer, max_iterations=max_iterations)
            finally:
                trainer.close()
            finish(console, trainer, status, run_dir, "urma train", quiet=not writer)
