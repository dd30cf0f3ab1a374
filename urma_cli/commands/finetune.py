"""`urma finetune`: continue a run on target robots with the learning rate divided by 3."""

from __future__ import annotations

from contextlib import closing
from pathlib import Path

import typer
from rich.console import Console

from ..errors import UrmaError
from ..evaluate.runs import CHECKPOINT_HELP, resolve_run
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

HELP = """Fine-tune a run on target robots with the learning rate divided by 3 (paper §4.3).

A new run folder starts from the run's newest checkpoint and trains only on the targets with the source run's learning rate divided by 3 (annealed linearly to 0 over the fine-tuning budget; Adam moments fresh). The randomisation schedule continues: a parent trained with domain randomisation is fine-tuned with it from the first step; a parent not yet randomised (the shipped `pretrained` never was) is fine-tuned without it for what is left of its randomize_after; --randomize-after N says otherwise (0: randomised from the start).

Targets the source run trained on (the paper's fine-tuning): the reward curriculum continues at the parent's step count, the action std starts at the parent's, and so does the cpu preset's KL-adaptive factor on the learning rate (--lr-scale; a fresh factor of 1 restarted the shipped default, which ended at x0.039, at 9x its last step size and cost falls: docs/results, session 21). A target new to the source run (the parent usually falls on it): --curriculum restart ramps the penalties in again from zero, as a run from scratch does, and --init-std 1 resets every joint's action std to 1 with the parent's mean kept (a converged parent's std is small, and under the KL-adaptive learning rate so are its steps). That recipe walked on both held-out quadrupeds within 1M steps, 0 falls in 16 episodes, where the parent's std fell and training from scratch with the same budget stood still (docs/results, sessions 12-13). Both options default to auto, which picks by this rule; one new target among the parent's robots is enough (measured on the four quadrupeds plus silver_badger: the four fell as often as before, and silver_badger walked, where with the parent's curriculum and std it fell in 114 of 128 episodes; session 14). Give them to choose yourself (--init-std parent keeps the parent's std).

Default budget: 20M steps per robot for the paper preset (as in the paper), 1M steps per robot for the cpu preset (about 500 iterations of 32 envs x 64 steps; tens of minutes for one robot on two cores). The new config.yaml records the parent (run, checkpoint, robots, steps) and both learning rates; `urma train --resume` is not the way to continue it, `urma finetune --resume --run-dir DIR` is.

Targets outside the training set: URMA just works (zero-shot start). multi_head and single runs are fine-tuned with observations padded to the parent's joint/foot counts; the padding baseline is refused unless the targets are exactly its training robots (its one-hot robot id has no entry for a new robot).

--backend cpu trains with the MuJoCo C engine, --backend mjx with the fully jitted MJX trainer (as `urma train --backend`); the default is the source run's backend (the fine-tuning run's own with --resume). On mjx a multi_head/single parent needs targets with exactly its joint and foot counts (observations cannot be padded inside the jitted step).

Without --from the newest run under runs/ is used. --from pretrained uses the shipped pretrained policy (pretrained/urma_quadrupeds_long), --from pretrained:NAME another shipped run; shipped runs are read-only (the fine-tuning run is written under runs/)."""


def parse_init_std(text: str) -> float | str | None:
    """``--init-std``: a number, ``parent`` (None: the parent's std) or ``auto``."""
    word = text.strip().lower()
    if word in ("auto", "parent"):
        return None if word == "parent" else "auto"
    try:
        return float(word)
    except ValueError:
        raise UrmaError(f"--init-std {text!r}: give a number (an action std, e.g. 1), parent or auto") from None


def register(app: typer.Typer) -> None:
    @app.command("finetune", help=HELP)
    def finetune(
        target: str | None = typer.Option(None, "--target", "-t",
                                          help="robots to fine-tune on: NAME[,NAME] or a group"),
        from_: Path | None = typer.Option(None, "--from",
                                          help="source run: a run folder, runs/NAME, or pretrained / "
                                               "pretrained:NAME (a shipped, read-only run) "
                                               "(default: newest under runs/)"),
        checkpoint: str | None = typer.Option(None, "--checkpoint", help=CHECKPOINT_HELP),
        steps: int | None = typer.Option(None, "--steps",
                                         help="fine-tuning budget, steps per robot (default: by preset)"),
        run_dir: Path | None = typer.Option(None, "--run-dir",
                                            help="new run folder (default: runs/<YYYYmmdd-HHMMSS>-<arch>-finetune, "
                                                 "also for a pretrained source)"),
        envs_per_robot: int | None = typer.Option(None, "--envs-per-robot",
                                                  help="parallel envs per robot (default: the parent's)"),
        rollout_steps: int | None = typer.Option(None, "--rollout-steps",
                                                 help="steps per env per iteration (default: the parent's)"),
        checkpoint_every: int | None = typer.Option(None, "--checkpoint-every",
                                                    help="steps per robot between checkpoints"),
        seed: int | None = typer.Option(None, "--seed", help="random seed (default: the parent's)"),
        randomize_after: int | None = typer.Option(
            None, "--randomize-after",
            help="fine-tuning steps per robot before domain randomisation, noise and dropout start (default: "
                 "what is left of the parent's; 0 for a randomised parent; the mjx backend always randomises)"),
        curriculum: str = typer.Option("auto", "--curriculum",
                                       help="penalty curriculum: continue (at the parent's steps) | restart (ramp "
                                            "in again from zero) | auto (restart when a target is new to the "
                                            "source run, else continue)"),
        init_std: str = typer.Option(
            "auto", "--init-std", metavar="S|parent|auto",
            help="start every joint's action std at S (action units; a run from scratch starts at 1), the "
                 "parent's mean kept: more exploration and, under the KL-adaptive learning rate, larger steps; "
                 "parent: the parent's std; auto: 1 when a target is new to the source run, else parent"),
        lr_scale: str = typer.Option(
            "auto", "--lr-scale", metavar="parent|fresh|auto",
            help="where the KL-adaptive factor on the learning rate (cpu preset) starts: parent: the parent's "
                 "at its checkpoint (continue at its last step size); fresh: 1 (lr_parent / 3 as the schedule "
                 "says); auto: fresh when a target is new to the source run, else parent"),
        lr_divisor: float | None = typer.Option(
            None, "--lr-divisor", metavar="D",
            help="the learning rate is the parent's divided by D, then annealed to 0 over --steps (default and "
                 "the paper: 3; each fine-tune of a fine-tune divides again)"),
        reward_clip: bool | None = typer.Option(None, "--reward-clip/--no-reward-clip",
                                                help=REWARD_CLIP_HELP + "; default: the parent's"),
        gae_lambda: float | None = typer.Option(
            None, "--gae-lambda", help="GAE lambda (default: the parent's; paper: 0.9)"),
        fall_penalty: float | None = typer.Option(None, "--fall-penalty",
                                                  help=FALL_PENALTY_HELP + "; default: the parent's"),
        reward_command_slew: float | None = typer.Option(None, "--reward-command-slew", metavar="R",
                                                         help=REWARD_COMMAND_SLEW_HELP + "; default: the parent's"),
        randomize_only: str | None = typer.Option(None, "--randomize-only", metavar="GROUP,...",
                                                  help=RANDOMIZE_ONLY_HELP + "; default: the parent's"),
        randomize_part: str | None = typer.Option(None, "--randomize-part", metavar="PART",
                                                  help=RANDOMIZE_PART_HELP + "; default: the parent's"),
        threads: int | None = typer.Option(None, "--threads", help="physics threads (default: all cores)"),
        resume: bool = typer.Option(False, "--resume", help="continue the interrupted fine-tuning run in --run-dir"),
        max_iterations: int | None = typer.Option(None, "--max-iterations", hidden=True),
        quiet: bool = typer.Option(False, "--quiet", "-q", help="no live view; summary at the end only"),
        backend: str | None = typer.Option(None, "--backend",
                                           help="cpu (MuJoCo C engine) | mjx (MJX, whole iteration jitted) | "
                                                "auto (mjx on a GPU); default: the source run's backend"),
    ) -> None:
        # evaluate.finetune and learn.run load JAX and MuJoCo (about 3 s, measured with python -X
        # importtime): imported when the command runs, so that `urma --help` does not pay it
        from ..env.factory import resolve_backend
        from ..evaluate.finetune import default_finetune_dir, plan_finetune, resume_finetune, start_finetune
        from ..learn import run
        from ..registry import resolve_robot_set

        if backend is not None:
            resolve_backend(backend)  # an unknown name fails before anything is built
        with STOP.catching():  # Ctrl-C / SIGTERM: stop after the running iteration (learn/stop.py)
            if resume:
                if checkpoint is not None:
                    raise UrmaError("--checkpoint picks the parent of a new fine-tune; --resume continues the run "
                                    "in --run-dir from its newest checkpoint")
                if run_dir is None:
                    raise UrmaError("--resume needs --run-dir (the fine-tuning run to continue)")
                if lr_divisor is not None:
                    raise UrmaError("--lr-divisor sets a new fine-tune's learning rate; --resume keeps the run's "
                                    "(config.yaml finetune.learning_rate_divisor)")
                trainer = resume_finetune(run_dir, backend=backend)
                console.print(f"resuming fine-tuning run {run_dir} at {trainer.steps_per_robot} steps/robot",
                              highlight=False)
            else:
                if not target:
                    raise UrmaError("--target is required (the robot(s) to fine-tune on)")
                parent = resolve_run(from_, announce=lambda p: console.print(f"using the newest run: {p}",
                                                                           highlight=False), checkpoint=checkpoint)
                targets = [r.name for r in resolve_robot_set(target)]
                cfg, record = plan_finetune(parent, targets, steps, curriculum, init_std=parse_init_std(init_std),
                                            lr_scale=lr_scale, lr_divisor=lr_divisor,
                                            envs_per_robot=envs_per_robot,
                                            rollout_steps=rollout_steps, checkpoint_every=checkpoint_every, seed=seed,
                                            env_threads=threads, randomize_after=randomize_after,
                                            reward_clip=reward_clip, fall_penalty=fall_penalty,
                                            reward_command_slew=reward_command_slew, gae_lambda=gae_lambda,
                                            randomize_groups=randomize_groups_option(randomize_only),
                                            randomize_part=randomize_part)
                run_dir = run_dir or default_finetune_dir(cfg.arch)
                console.print(f"[bold]urma finetune[/] {cfg.arch} from {parent.path} ({parent.checkpoint.name}, "
                              f"{record['parent_steps_per_robot']} steps/robot on {', '.join(record['parent_robots'])})",
                              highlight=False)
                unseen = record["unseen_targets"]
                console.print(f"targets: {', '.join(cfg.robots)}" + (f" (not in the source run: {', '.join(unseen)})"
                                                                     if unseen else ""), highlight=False)
                console.print(f"learning rate: {record['parent_learning_rate']:.4g} / {record['learning_rate_divisor']:g} = "
                              f"{cfg.ppo.learning_rate:.4g} "
                              f"(annealed to 0 over {cfg.steps} steps/robot)", highlight=False)
                if cfg.ppo.adaptive_kl:
                    console.print(f"KL-adaptive factor starts at {record['lr_scale_start']:.3g} (" +
                                  ("the parent's" if record["lr_scale"] == "parent" else "fresh") +
                                  (", auto" if "lr_scale" in record["auto"] else "") + ")", highlight=False)
                trainer = start_finetune(parent, cfg, record, run_dir, backend=backend)
                why = {k: " (auto: " + ("a target is new to the source run" if unseen else
                                        "the source run trained on every target") + ")"
                       if k in record["auto"] else "" for k in ("curriculum", "init_std")}
                console.print("penalty curriculum: " + (
                    f"continues at the parent's {record['curriculum_offset']} steps/robot"
                    if record["curriculum"] == "continue" else "restarts at zero (the targets' own ramp)")
                    + why["curriculum"], highlight=False)
                console.print("action std: " + ("the parent's" if record["init_std"] is None else
                                                f"reset to {record['init_std']:g} on every joint") + why["init_std"],
                              highlight=False)
                console.print("domain randomisation: " + (  # (the MJX trainer randomises throughout)
                    "from the first step" if trainer.randomized else
                    "none" if cfg.randomize_after >= cfg.steps else f"after {cfg.randomize_after} steps/robot")
                    + (f", only {', '.join(cfg.randomize_groups)}" if cfg.randomize_groups and
                       cfg.randomize_after < cfg.steps else "")
                    + (f", the sampled values in the {cfg.randomize_part} only" if cfg.randomize_part != "both" and
                       cfg.randomize_after < cfg.steps else ""),
                    highlight=False)
                if not cfg.reward_clip or cfg.fall_penalty or cfg.reward_command_slew:
                    # not the paper's reward: say so (it may be inherited)
                    console.print("training reward: " + ("signed (not clipped at 0)" if not cfg.reward_clip else
                                                         "clipped at 0") +
                                  (f", {cfg.fall_penalty:g} off on a fall" if cfg.fall_penalty else "") +
                                  (f", tracking a command rate-limited to {cfg.reward_command_slew:g}/s"
                                   if cfg.reward_command_slew else "") +
                                  (" (the parent's)" if (reward_clip, fall_penalty, reward_command_slew) ==
                                   (None, None, None) else ""),
                                  highlight=False)
                console.print(f"run folder: {run_dir} ({'mjx' if hasattr(trainer, 'mesh') else 'cpu'} backend)",
                              highlight=False)
            with closing(trainer), live_progress(console, trainer, quiet=quiet) as progress:
                outcome = run.train(trainer, progress, max_iterations=max_iterations)
            report_end(console, outcome, run_dir, "urma finetune")
