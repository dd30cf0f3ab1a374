"""A training run as the commands start it: a new run folder or a resumed one, the trainer of
its backend, and how it ended (the exit status after Ctrl-C / SIGTERM).

``urma train``, ``urma distill`` and ``urma finetune`` are this module plus presentation; a
script trains the same way::

    from urma_cli.learn import run
    from urma_cli.learn.stop import STOP

    plan = run.new_run("unitree_go2", arch="single", steps=1_000_000)   # or run.resume_run(path)
    with STOP.catching():                                  # Ctrl-C: stop after the running iteration
        trainer = run.make_trainer(plan.cfg, plan.run_dir, resume=plan.resume, backend="cpu")
        outcome = run.train(trainer)                       # to the budget or the stop; closes trainer
    outcome.status, outcome.exit_code                      # "finished", 0 / "interrupted", 130

In a distributed run (learn/distributed.py; ``distributed.initialize`` first, before JAX
touches a device) process 0 reads or names the run folder and the other processes get its
answer, so every process builds the same plan.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

from ..env.factory import resolve_backend
from ..errors import UrmaError
from ..registry import resolve_robot_set
from . import distributed
from .config import PPO_OPTIONS, TrainConfig, default_preset, preset_config, with_overrides
from .jax_trainer import MjxTrainer
from .runlock import LOCK_NAME
from .stop import STOP
from .trainer import Trainer, default_run_dir, load_run_config, newest_run_dir


@dataclass(frozen=True)
class RunPlan:
    """What a trainer is built from: the resolved configuration, the run folder, and whether
    the folder's newest checkpoint is continued."""

    cfg: TrainConfig
    run_dir: Path
    resume: bool = False


@dataclass(frozen=True)
class Outcome:
    """How :func:`train` ended. ``exit_code``: 0 when finished; after a stop 128 + the signal
    (130 Ctrl-C, 143 SIGTERM), in a distributed run the signal of the process that got one."""

    status: str  # "finished" | "interrupted"
    exit_code: int
    steps_per_robot: int
    iteration: int


def new_run(robots: str, exclude: str | None = None, arch: str | None = None, preset: str | None = None,
            run_dir: Path | None = None, **options) -> RunPlan:
    """A new run on the robot set ``robots`` (all | group | NAME,NAME, less ``exclude``): the
    preset (default: by JAX backend, config.default_preset) with ``options`` over it (TrainConfig
    fields and config.PPO_OPTIONS; None keeps the preset's),
    in ``run_dir`` (default runs/<YYYYmmdd-HHMMSS>-<arch>), which must not hold a run."""
    names = [r.name for r in resolve_robot_set(robots, exclude)]
    arch = arch or "urma"
    cfg = with_overrides(preset_config(preset or default_preset(), names, arch), **options)

    def name_folder() -> str:  # process 0 names (date-time) and checks the folder
        chosen = Path(run_dir) if run_dir is not None else default_run_dir(arch)
        # (a .lock alone is what a run that failed to start leaves; runlock.py)
        if chosen.exists() and any(p.name != LOCK_NAME for p in chosen.iterdir()):
            raise UrmaError("run folder exists; use --resume to continue it or choose another --run-dir",
                            path=chosen)
        return str(chosen)

    return RunPlan(cfg, Path(distributed.agree(name_folder)), resume=False)


def resume_run(run_dir: Path | None = None, arch: str | None = None, *, steps: int | None = None,
               checkpoint_every: int | None = None, env_threads: int | None = None,
               command_resample_prob: float | None = None, randomize_after: int | None = None,
               reward_command_slew: float | None = None, randomize_groups: tuple[str, ...] | None = None,
               randomize_part: str | None = None, same: dict | None = None) -> RunPlan:
    """Continue the run in ``run_dir`` (default: the newest under runs/ with a checkpoint) with
    its config.yaml; ``steps`` extends or shortens the budget (the lr anneals over it),
    ``checkpoint_every``, ``env_threads``, ``command_resample_prob``, ``randomize_after``,
    ``reward_command_slew``, ``randomize_groups`` and ``randomize_part`` replace the run's (None keeps them;
    config.yaml then records the new value; a run already past its old ``randomize_after``
    trains unrandomised again until the new one). ``arch``, when given, must be the run's, and
    so must the options in ``same`` (``robots``/``exclude`` as :func:`new_run` takes them,
    TrainConfig fields and PPO_OPTIONS; None: not given): a resume does not change them, so one
    that differs is refused rather than ignored."""

    def find_run() -> dict:  # process 0 reads the run folder; a distributed run's others get its answer
        found = Path(run_dir) if run_dir is not None else newest_run_dir()
        if found is None:
            raise UrmaError("--resume: no run with a checkpoint under runs/ (give --run-dir)")
        if not (found / "config.yaml").is_file():
            raise UrmaError("--resume: not a run folder (no config.yaml)", path=found)
        return {"run_dir": str(found), "train": load_run_config(found).to_dict()}

    found = distributed.agree(find_run)
    folder = Path(found["run_dir"])
    cfg = TrainConfig.from_dict(found["train"], path=folder / "config.yaml")
    if arch is not None and arch != cfg.arch:
        raise UrmaError(f"--arch {arch} does not match the run's architecture '{cfg.arch}'", path=folder)
    differing = settings_differing(cfg, **(same or {}))
    if differing:
        raise UrmaError(f"--resume keeps the run's settings: {'; '.join(differing)}", path=folder / "config.yaml")
    cfg = with_overrides(cfg, steps=steps, checkpoint_every=checkpoint_every, env_threads=env_threads,
                         command_resample_prob=command_resample_prob, randomize_after=randomize_after,
                         reward_command_slew=reward_command_slew, randomize_groups=randomize_groups,
                         randomize_part=randomize_part)
    return RunPlan(cfg, folder, resume=True)


BOOL_FLAGS = {"layer_norm": ("layer norm on", "--no-layer-norm"), "decoder_readout": ("--readout", "--no-readout"),
              "desc_contrast": ("--desc-contrast", "--no-desc-contrast"),
              "actor_lin_vel": ("--actor-lin-vel", "--no-actor-lin-vel"),
              "reward_clip": ("--reward-clip", "--no-reward-clip")}  # (when on, when off) on the command line


def _as_option(name: str, value, run: bool = False) -> str:
    """``value`` of the setting ``name`` as the command line gives it ("--gae-lambda 0.9",
    "--no-reward-clip"); the run's (``run``): "0.95", "--no-reward-clip"."""
    if name in BOOL_FLAGS:
        return BOOL_FLAGS[name][0 if value else 1]
    return f"{value}" if run else f"--{name.replace('_', '-')} {value}"


def settings_differing(cfg: TrainConfig, robots: str | None = None, exclude: str | None = None,
                       **options) -> list[str]:
    """The given options (not None) whose value is not ``cfg``'s, as "--name VALUE (the run's:
    VALUE)"; ``robots`` and ``exclude`` are compared as the robot set they name."""
    out = []
    if robots is not None or exclude is not None:
        names = [r.name for r in resolve_robot_set(robots or "all", exclude)]
        if names != list(cfg.robots):
            out.append(f"--robots {','.join(names)} (the run's: {','.join(cfg.robots)})")
    wanted = with_overrides(cfg, **options)
    for name, value in options.items():
        if value is None:
            continue
        have, want = ((cfg.ppo, wanted.ppo) if name in PPO_OPTIONS else (cfg, wanted))
        if getattr(want, name) != getattr(have, name):
            out.append(f"{_as_option(name, getattr(want, name))} "
                       f"(the run's: {_as_option(name, getattr(have, name), run=True)})")
    return out


def new_distill_run(robots: list[str], steps: int, ppo_steps: int, preset: str | None = None,
                    run_dir: Path | None = None, **options) -> RunPlan:
    """The run folder of ``urma distill``: URMA on the teachers' ``robots``; its config.yaml
    records the budget of the PPO that continues it (``max(ppo_steps, steps)``), ``options``
    go over the preset as in :func:`new_run`; ``run_dir`` (default
    runs/<YYYYmmdd-HHMMSS>-urma-distill) must be new or empty."""
    cfg = preset_config(preset or default_preset(), list(robots), "urma")
    cfg = with_overrides(cfg, steps=max(ppo_steps, steps), **options)
    folder = Path(run_dir) if run_dir is not None else default_run_dir("urma-distill")
    if folder.exists() and any(folder.iterdir()):
        raise UrmaError("run folder exists; choose another --run-dir", path=folder)
    return RunPlan(cfg, folder, resume=False)


def make_trainer(cfg: TrainConfig, run_dir: Path, resume: bool = False, backend: str | None = "auto") -> Trainer:
    """The trainer of ``backend`` (cpu: MuJoCo C engine; mjx: the jitted MJX iteration; auto or
    None: mjx when JAX sees a GPU) on the run folder."""
    if resolve_backend(backend) == "mjx":
        return MjxTrainer(cfg, run_dir, resume=resume)
    return Trainer(cfg, run_dir, resume=resume)


def train(trainer: Trainer, progress: Callable | None = None, max_iterations: int | None = None) -> Outcome:
    """Run ``trainer`` to its budget, a stop request or ``max_iterations`` (Trainer.train:
    ``progress(trainer, row)`` after every iteration, a checkpoint saved at the end), then close
    it (env and run-folder lock) whatever happened."""
    try:
        status = trainer.train(progress, max_iterations=max_iterations)
    finally:
        trainer.close()
    return Outcome(status, exit_code(trainer, status), trainer.steps_per_robot, trainer.iteration)


def exit_code(trainer: Trainer, status: str) -> int:
    """0 for a finished run; after a stop 128 + the signal this process got, else (a process of
    a distributed run stopped by another's signal) the other's, else 130."""
    if status != "interrupted":
        return 0
    if STOP.requested:
        return STOP.exit_code
    other = int(getattr(trainer, "stop_signal", 0) or 0)
    return 128 + other if other else 130
