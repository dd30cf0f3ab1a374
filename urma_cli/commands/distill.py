"""`urma distill`: teach an URMA policy its per-robot teachers' actions (DAgger), then let PPO continue."""

from __future__ import annotations

from contextlib import closing
from pathlib import Path

import typer
from rich.console import Console

from ..errors import UrmaError
from ..evaluate.runs import refuse_pretrained_output
from ..learn.stop import STOP
from .train import (
    FALL_PENALTY_HELP,
    RANDOMIZE_ONLY_HELP,
    RANDOMIZE_PART_HELP,
    REWARD_CLIP_HELP,
    REWARD_COMMAND_SLEW_HELP,
    randomize_groups_option,
)
from .training_view import live_progress, report_end

console = Console()

HELP = """Distil single-robot teacher runs into one URMA policy (DAgger), in an ordinary run folder that PPO continues.

Each --teacher is a finished single-robot run (e.g. `urma train --robots unitree_go2 --arch single`); the student is URMA on all the teachers' robots. Every iteration the multi-robot env runs for --rollout-steps steps, each environment acting with its teacher with probability beta (1 at the start, linearly to 0 over the first --teacher-decay of --steps) and with the student otherwise; the student regresses its teachers' mean actions on every visited state, its critic the rollout's GAE returns and its log-std the teachers' (urma_cli/learn/distill.py). Not the paper's method (the paper trains URMA with PPO from scratch): on a 2-core CPU URMA from scratch stands but does not learn to track within a session, while each single MLP walks in about 15 minutes.

Afterwards: `urma train --resume --run-dir RUN --steps N` continues the same run with PPO (the preset's settings), and eval/render/export/finetune take the run like any other.
"""


def register(app: typer.Typer) -> None:
    @app.command("distill", help=HELP)
    def distill(
        teacher: list[str] = typer.Option(..., "--teacher", "-t",
                                          help="a single-robot run to imitate (repeat: one per robot): its folder "
                                               "(newest checkpoint) or one of its checkpoints, "
                                               "RUN/checkpoints/ckpt_<N>.json"),
        steps: int = typer.Option(1_000_000, "--steps", help="distillation budget, env steps per robot"),
        teacher_decay: float = typer.Option(0.5, "--teacher-decay",
                                            help="fraction of --steps over which teacher-driven envs go 1 -> 0"),
        ppo_steps: int = typer.Option(20_000_000, "--ppo-steps",
                                      help="the step budget config.yaml records for the PPO continuation "
                                           "(its lr anneals over it; `train --resume --steps` changes it)"),
        randomize_after: int | None = typer.Option(
            None, "--randomize-after",
            help="steps per robot (distillation and the PPO that continues the run) before domain "
                 "randomisation, observation noise and dropout start; recorded in config.yaml "
                 "(default: the preset's, cpu 3M)"),
        command_resample_prob: float | None = typer.Option(
            None, "--command-resample-prob",
            help="per env and step, the chance of a new velocity command, in distillation and the PPO that "
                 "continues the run (default 0.002, the paper's; see `urma train --help`)"),
        reward_clip: bool | None = typer.Option(None, "--reward-clip/--no-reward-clip",
                                                help="for the PPO that continues the run: " + REWARD_CLIP_HELP),
        fall_penalty: float | None = typer.Option(None, "--fall-penalty",
                                                  help="for the PPO that continues the run: " + FALL_PENALTY_HELP),
        reward_command_slew: float | None = typer.Option(
            None, "--reward-command-slew", metavar="R",
            help="for the PPO that continues the run: " + REWARD_COMMAND_SLEW_HELP),
        teacher_command_slew: bool = typer.Option(
            False, "--teacher-command-slew",
            help="the teachers act on the command rate-limited as --reward-command-slew R says (which this "
                 "needs), the student on the raw one: it learns the teachers' gradual response to a step in "
                 "the command (urma_cli/learn/distill.py)"),
        randomize_only: str | None = typer.Option(None, "--randomize-only", metavar="GROUP,...",
                                                  help=RANDOMIZE_ONLY_HELP + " (distillation and its PPO)"),
        randomize_part: str | None = typer.Option(None, "--randomize-part", metavar="PART",
                                                  help=RANDOMIZE_PART_HELP + " (distillation and its PPO)"),
        epochs: int = typer.Option(4, "--epochs", help="regression epochs per iteration"),
        minibatches: int = typer.Option(4, "--minibatches", help="regression minibatches per epoch"),
        envs_per_robot: int | None = typer.Option(None, "--envs-per-robot", help="default: the preset's"),
        rollout_steps: int | None = typer.Option(None, "--rollout-steps", help="default: the preset's"),
        readout: bool = typer.Option(False, "--readout", help="the student uses URMA's --readout variant"),
        desc_contrast: bool = typer.Option(False, "--desc-contrast",
                                           help="the student uses URMA's --desc-contrast variant"),
        actor_lin_vel: bool = typer.Option(False, "--actor-lin-vel",
                                           help="the student's actor also sees the trunk's linear velocity "
                                                "(`urma train --help`); the teachers need not"),
        preset: str | None = typer.Option(None, "--preset", help="paper | cpu (default: by jax backend)"),
        run_dir: Path | None = typer.Option(None, "--run-dir",
                                            help="run folder (default: runs/<YYYYmmdd-HHMMSS>-urma-distill)"),
        seed: int = typer.Option(0, "--seed"),
        threads: int | None = typer.Option(None, "--threads", help="physics threads (default: all cores)"),
        checkpoint_every: int | None = typer.Option(None, "--checkpoint-every",
                                                    help="steps per robot between checkpoints"),
        max_iterations: int | None = typer.Option(None, "--max-iterations", hidden=True),
        quiet: bool = typer.Option(False, "--quiet", "-q", help="no live view; summary at the end only"),
    ) -> None:
        # learn.distill and learn.run load JAX and MuJoCo (about 3 s, measured with python -X
        # importtime): imported when the command runs, so that `urma --help` does not pay it
        from ..learn import run
        from ..learn.distill import DistillTrainer, load_teachers

        if not 0.0 <= teacher_decay <= 1.0:
            raise UrmaError(f"--teacher-decay must be in [0, 1] (got {teacher_decay})")
        if steps <= 0 or epochs <= 0 or minibatches <= 0:
            raise UrmaError("--steps, --epochs and --minibatches must be positive")
        refuse_pretrained_output(run_dir, "run")
        teachers = load_teachers(teacher)
        names = list(teachers)
        plan = run.new_distill_run(names, steps, ppo_steps, preset, run_dir, envs_per_robot=envs_per_robot,
                                   rollout_steps=rollout_steps, seed=seed, env_threads=threads,
                                   checkpoint_every=checkpoint_every, decoder_readout=readout or None,
                                   desc_contrast=desc_contrast or None, actor_lin_vel=actor_lin_vel or None,
                                   randomize_after=randomize_after,
                                   command_resample_prob=command_resample_prob, reward_clip=reward_clip,
                                   fall_penalty=fall_penalty, reward_command_slew=reward_command_slew,
                                   randomize_groups=randomize_groups_option(randomize_only),
                                   randomize_part=randomize_part)
        cfg, run_dir = plan.cfg, plan.run_dir
        with STOP.catching():
            trainer = DistillTrainer(cfg, run_dir, teachers, steps, teacher_decay, epochs, minibatches,
                                     teacher_command_slew=teacher_command_slew)
            with closing(trainer):
                console.print(f"[bold]urma distill[/] {len(names)} teacher(s) -> urma on {', '.join(names)}: "
                              f"{steps} steps/robot, batch {cfg.batch_size}, {epochs} epochs x {minibatches} "
                              f"minibatches, policy {trainer.policy_params:,} params", highlight=False)
                console.print(f"run folder: {run_dir}", highlight=False)
                with live_progress(console, trainer, quiet=quiet) as progress:
                    outcome = run.train(trainer, progress, max_iterations=max_iterations)
            report_end(console, outcome, run_dir, "urma train")
            console.print(f"continue with PPO: urma train --resume --run-dir {run_dir} --steps N", highlight=False)
