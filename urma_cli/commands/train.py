"""`urma train`: train URMA (or a baseline) with PPO on a set of registry robots (the run:
urma_cli/learn/run.py; the live view: training_view.py)."""

from __future__ import annotations

from contextlib import closing
from pathlib import Path

import typer
from rich.console import Console

from ..evaluate.runs import refuse_pretrained_output
from ..learn.stop import STOP
from ..robot_records import RANDOMIZATION_GROUPS, parse_groups
from .training_view import live_progress, report_end

console = Console()

HELP = """Train one locomotion policy for a set of robots with PPO (SPEC §5).

With no options besides --robots it picks the preset for the hardware (paper on a GPU, cpu when JAX runs on the CPU), writes to runs/<YYYYmmdd-HHMMSS>-<arch> and runs until the preset's step budget. Steps are counted per robot, like the paper ("100M steps per robot").

[bold]--preset paper[/]: paper table 4 exactly: 3 envs/robot x 10,880-step rollouts (522,240 samples for 16 robots), minibatch 2,040 samples/robot (16 minibatches), 10 epochs, lr 4e-4 -> 0 over 100M steps/robot, checkpoint every 5M steps/robot.

[bold]--preset cpu[/]: sized by measurement on this project's loaded 2-core machine (see urma_cli/learn/config.py): the update is the bottleneck, so 64 envs/robot x 64-step rollouts (4,096 samples/robot), 2 epochs x 4 minibatches, lr at most 4e-4 -> 0 over 20M steps/robot with a linear warm-up over the first 80 gradient steps, a KL-adaptive factor (<= 1) towards an iteration KL of 0.01 and a KL early stop at 0.02, the penalty curriculum 5x shorter than the paper's (its runs are 5x shorter: T = 2.4M steps for Go2), no randomisation for the first 3M steps/robot (randomised from the first step, a single-robot Go2 policy sank onto its knees and did not track commands within 1.5M steps; unrandomised it reached 0.53 of the xy-tracking maximum at 2.3M), checkpoint every 250k steps/robot. Why: Adam's first steps at 4e-4 moved the policy by approx KL ~195 in iteration 1 (with the warm-up: 0.003); with 1,024-sample minibatches a fixed 4e-4 kept KL at 0.04-0.15 (clip fraction 0.5-0.7) and the gait collapsed, a fixed 1e-4 still had single steps with KL > 0.1. Measured ~320-720 steps/s under load for Unitree Go2 (metrics.csv: steps_per_second, rollout_seconds, update_seconds, lr_scale, kl_stop_fraction).

Explicit options override the preset. The run folder holds config.yaml, metrics.csv, tensorboard/, checkpoints/ and curves.png. Ctrl-C (or SIGTERM) saves a checkpoint and exits; --resume continues from the newest one.
"""


REWARD_CLIP_HELP = ("the step's reward clipped at 0 from below (paper and default); --no-reward-clip trains on "
                    "the signed sum, so the penalties still count when the velocity tracking earns nothing, as on "
                    "the way to a fall (training only: `urma eval` scores with the paper's reward). Measured: the "
                    "shipped policy fine-tuned 1M steps on its four quadrupeds fell in 60 and 52 of 1,024 "
                    "evaluation episodes with it (two seeds), 85 without (docs/results, session 15)")
FALL_PENALTY_HELP = ("subtracted from the reward of the step that ends in a fall (trunk contact or height; not an "
                     "unstable reset); paper and default 0; per-step rewards are about 0.02-0.05. 10 on top of "
                     "--no-reward-clip gave 72 falls of 1,024 against 60 without it (session 15)")
REWARD_COMMAND_SLEW_HELP = (
    "R > 0: the tracking reward (T1, T2) follows a copy of the command rate-limited to R per second per "
    "component (m/s or rad/s per s), so that a step change of the command pays for a gradual change of "
    "the gait, not an abrupt one; the policy still sees the raw command and `urma eval` scores against it "
    "(its --command-slew filters what the policy sees instead); paper and default 0")
TRAIN_REWARD_COMMAND_SLEW_HELP = REWARD_COMMAND_SLEW_HELP + "; with --resume: replaces the run's"
RANDOMIZE_ONLY_HELP = (
    f"once randomisation starts, randomise only these groups (comma-separated: {', '.join(RANDOMIZATION_GROUPS)}; "
    "each still needs enabled in the robot's randomization.yaml); default: all of them (the paper); `urma eval "
    "--randomize-only` measures one group at a time")


RANDOMIZE_PART_HELP = (
    "once randomisation starts, where the sampled values the descriptions show (limits, damping, armature, "
    "stiffness, friction loss, nominal pose, range, kp, kd, sigma_a, added mass) go: both (default, the paper: "
    "the physics, and the descriptions show them), physics (the descriptions keep the nominal robot's values, "
    "as a deployed robot's model does) or descriptions; unseen parameters are randomised in all three; `urma "
    "eval --randomize-part` measures each")


def randomize_groups_option(text: str | None) -> tuple[str, ...] | None:
    """``--randomize-only`` as TrainConfig.randomize_groups: None when not given (the preset's, the
    parent's or the run's), else the named groups (an empty list: all groups; the config's
    validation refuses an unknown one)."""
    return None if text is None else parse_groups(text)


def register(app: typer.Typer) -> None:
    """Add ``urma train``; long because the command declares every option inline (typer's style)."""

    @app.command("train", help=HELP)
    def train(
        robots: str | None = typer.Option(None, "--robots", "-r",
                                          help="all | quadrupeds | humanoids | bipeds | hexapods | NAME,NAME "
                                               "(default: all)"),
        exclude: str | None = typer.Option(None, "--exclude", help="comma-separated robots to leave out"),
        arch: str | None = typer.Option(None, "--arch", help="urma | multi_head | padding | single (default: urma)"),
        preset: str | None = typer.Option(None, "--preset", help="paper | cpu (default: by jax backend)"),
        steps: int | None = typer.Option(None, "--steps",
                                         help="step budget per robot (with --resume: extends or shortens the run; lr anneals over it)"),
        envs_per_robot: int | None = typer.Option(None, "--envs-per-robot", help="parallel envs per robot"),
        rollout_steps: int | None = typer.Option(None, "--rollout-steps", help="steps per env per iteration"),
        epochs: int | None = typer.Option(None, "--epochs", help="PPO epochs per iteration"),
        minibatches: int | None = typer.Option(None, "--minibatches", help="PPO minibatches per epoch"),
        learning_rate: float | None = typer.Option(None, "--learning-rate",
                                                   help="initial learning rate (annealed linearly to 0 over --steps)"),
        entropy_coef: float | None = typer.Option(
            None, "--entropy-coef", help="entropy bonus per joint (paper: 0; default: the preset's)"),
        gae_lambda: float | None = typer.Option(
            None, "--gae-lambda", help="GAE lambda (paper: 0.9; higher values carry what happened further back "
                                       "in time into the advantage, e.g. a fall seconds after its cause)"),
        seed: int | None = typer.Option(None, "--seed", help="random seed (default: 0)"),
        run_dir: Path | None = typer.Option(None, "--run-dir",
                                            help="run folder (default: runs/<YYYYmmdd-HHMMSS>-<arch>)"),
        resume: bool = typer.Option(False, "--resume",
                                    help="continue the run in --run-dir (default: the newest under runs/) with its config.yaml; "
                                         "it takes --steps, --checkpoint-every, --threads, --command-resample-prob "
                                         "and --randomize-after, and refuses other options that differ from the "
                                         "run's"),
        checkpoint_every: int | None = typer.Option(None, "--checkpoint-every",
                                                    help="steps per robot between checkpoints"),
        no_layer_norm: bool = typer.Option(False, "--no-layer-norm", help="LayerNorm ablation (paper appendix)"),
        readout: bool | None = typer.Option(
            None, "--readout/--no-readout",
            help="URMA variant (not the paper's): each joint also reads the core latent through a vector made "
                 "from its description, plus an offset made from it (default: the preset's)"),
        std_head: str | None = typer.Option(
            None, "--std-head",
            help="URMA log-std head: 'paper' (Dense 1 on g_omega(d_j)) or 'scaled' (its input divided by "
                 "g's width, so the std learns at the baselines' pace; not the paper's)"),
        desc_contrast: bool | None = typer.Option(
            None, "--desc-contrast/--no-desc-contrast",
            help="URMA variant (not the paper's): the description encoders also see each joint's (foot's) "
                 "description relative to the robot's others, so mirrored legs are told apart"),
        actor_lin_vel: bool | None = typer.Option(
            None, "--actor-lin-vel/--no-actor-lin-vel",
            help="the actor also sees the trunk's linear velocity (trunk frame, m/s; as legged_gym's actors; "
                 "the paper's actor does not, its critic does); any arch; on a robot it is a state estimate"),
        init_temperature: float | None = typer.Option(
            None, "--init-temperature", help="URMA attention temperature at step 0 (learnable; paper 1.0; "
                                             "default: the preset's)"),
        threads: int | None = typer.Option(None, "--threads", help="physics threads (default: all cores)"),
        randomize_after: int | None = typer.Option(
            None, "--randomize-after",
            help="steps per robot before domain randomisation, observation noise and dropout start "
                 "(cpu preset: 3M; paper: 0; the mjx backend always randomises from the start; with --resume: "
                 "replaces the run's, and a run past its old value trains unrandomised again until the new one)"),
        randomize_ramp: int | None = typer.Option(
            None, "--randomize-ramp",
            help="steps per robot over which the randomisation then grows from the nominal robot to the "
                 "full ranges (parameters nominal + s * (draw - nominal), s: 0 -> 1; pushes, noise and "
                 "dropout grow with s; default 0: all at once)"),
        command_resample_prob: float | None = typer.Option(
            None, "--command-resample-prob",
            help="per env and step, the chance that the velocity command is drawn anew (paper and default: "
                 "0.002, twice per episode; `urma eval` always uses 0.002; with --resume: replaces the run's). Higher "
                 "values train on more command changes, the moments when URMA policies fall (docs/results, "
                 "session 10)"),
        reward_clip: bool | None = typer.Option(None, "--reward-clip/--no-reward-clip", help=REWARD_CLIP_HELP),
        fall_penalty: float | None = typer.Option(None, "--fall-penalty", help=FALL_PENALTY_HELP),
        reward_command_slew: float | None = typer.Option(None, "--reward-command-slew", metavar="R",
                                                         help=TRAIN_REWARD_COMMAND_SLEW_HELP),
        randomize_only: str | None = typer.Option(None, "--randomize-only", metavar="GROUP,...",
                                                  help=RANDOMIZE_ONLY_HELP + "; with --resume: replaces the run's"),
        randomize_part: str | None = typer.Option(None, "--randomize-part", metavar="PART",
                                                  help=RANDOMIZE_PART_HELP + "; with --resume: replaces the run's"),
        max_iterations: int | None = typer.Option(None, "--max-iterations", hidden=True),
        quiet: bool = typer.Option(False, "--quiet", "-q", help="no live view; summary at the end only"),
        backend: str | None = typer.Option(None, "--backend",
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
        """The command (help text: HELP); long because of its option declarations, the body is short."""
        # numpy, JAX and MuJoCo (learn.run: about 3 s, measured with python -X importtime) are
        # imported when the command runs, so that `urma --help` does not pay them
        from ..learn import distributed as dist

        dist.initialize(distributed)  # before JAX touches a device
        from ..learn import run

        writer = dist.is_writer()  # process 0 (the only one in a one-process run)
        refuse_pretrained_output(run_dir, "run (fine-tune a shipped run with `urma finetune --from pretrained`)")
        # the options a resume may change, and those only a new run takes (a resume refuses them
        # when they differ from the run's config.yaml: learn/run.py resume_run)
        changeable = dict(steps=steps, checkpoint_every=checkpoint_every, env_threads=threads,
                          command_resample_prob=command_resample_prob, randomize_after=randomize_after,
                          reward_command_slew=reward_command_slew,
                          randomize_groups=randomize_groups_option(randomize_only), randomize_part=randomize_part)
        fixed = dict(envs_per_robot=envs_per_robot, rollout_steps=rollout_steps, epochs=epochs,
                     minibatches=minibatches, learning_rate=learning_rate, entropy_coef=entropy_coef,
                     gae_lambda=gae_lambda, seed=seed, layer_norm=False if no_layer_norm else None,
                     decoder_readout=readout, std_head=std_head, desc_contrast=desc_contrast,
                     actor_lin_vel=actor_lin_vel, init_temperature=init_temperature, randomize_ramp=randomize_ramp,
                     reward_clip=reward_clip, fall_penalty=fall_penalty)
        if resume:
            plan = run.resume_run(run_dir, arch, **changeable,
                                  same=dict(robots=robots, exclude=exclude, preset=preset, **fixed))
        else:
            plan = run.new_run(robots or "all", exclude, arch, preset, run_dir, **changeable, **fixed)
        cfg, run_dir = plan.cfg, plan.run_dir
        with STOP.catching():  # Ctrl-C / SIGTERM: stop after the running iteration (learn/stop.py)
            trainer = run.make_trainer(cfg, run_dir, resume=plan.resume, backend=backend)
            with closing(trainer):
                procs = dist.process_count()
                if writer:
                    console.print(f"[bold]urma train[/] {cfg.arch} on {len(cfg.robots)} robot(s) "
                                  f"({', '.join(cfg.robots)}), preset {cfg.preset}: batch {cfg.batch_size} = "
                                  f"{cfg.num_envs} envs x {cfg.rollout_steps} steps, {cfg.ppo.epochs} epochs x "
                                  f"{cfg.ppo.minibatches} minibatches, policy {trainer.policy_params:,} params"
                                  + (f", {procs} processes" if procs > 1 else ""), highlight=False)
                    console.print(f"run folder: {run_dir}" + (f" (resumed at {trainer.steps_per_robot} steps/robot)"
                                                                if plan.resume else ""), highlight=False)
                else:
                    console.print(f"urma train: process {dist.process_index()} of {procs}, "
                                  f"{cfg.num_envs // procs} of the run's {cfg.num_envs} envs; process 0 writes "
                                  f"{run_dir}", highlight=False)
                with live_progress(console, trainer, quiet=quiet or not writer) as progress:
                    outcome = run.train(trainer, progress, max_iterations=max_iterations)
            report_end(console, outcome, run_dir, "urma train", quiet=not writer)
