"""Fine-tuning (paper §4.3, SPEC §5): continue a run on target robots with the learning rate
divided by 3, reusing the trainer (same PPO, logs and checkpoints) in a new run folder.

Choices where the paper is silent (documented in ``urma finetune --help``):

- The new run starts from the parent's newest checkpoint **parameters**; the Adam moments are
  fresh (they were estimated on the parent's batch of robots) and the step counter of the new
  run starts at 0, so its learning rate anneals linearly from ``lr_parent / 3`` to 0 over the
  fine-tuning budget (the paper's "learning rate divided by 3"; ``--lr-divisor D`` divides by
  ``D`` instead, recorded so that a resume keeps it).
- Two choices depend on whether the source run saw the targets (``"auto"``, the default of
  both): on robots it trained on, the paper's fine-tuning (only the learning rate changes);
  when a target is new to it, the recipe measured to walk on the two held-out quadrupeds
  (``--curriculum restart --init-std 1``; docs/results, sessions 12-13: silver_badger and
  honey_badger walk within 1M steps, 0 falls in 16 episodes, where the parent's std falls and
  training from scratch with the same budget stands still). Either can be given explicitly.
- The reward curriculum continues where the parent stopped (``curriculum="continue"``): the
  env is told ``parent steps per robot + fine-tuning steps``, so a converged policy keeps its
  final penalty coefficients instead of restarting the penalty ramp at zero.
  ``curriculum="restart"`` ramps the penalties in again from zero over the targets' own ramp,
  as a run from scratch does: for a target the parent never saw, on which the parent falls at
  once, the tracking reward then is not buried under full penalties while the policy adapts
  (docs/results, session 9, measures both).
- So does the randomisation schedule: a parent trained with randomisation is fine-tuned with
  it from the first step; a parent that was not yet randomised (its ``randomize_after`` not
  reached, e.g. the shipped quadruped policy) is fine-tuned without it for what is left of its
  ``randomize_after`` (``urma finetune --randomize-after N`` says otherwise). Comparing a
  randomised fine-tune with an unrandomised run from scratch (the cpu preset's first 3M steps)
  is unfair to the fine-tune: session 8 measured it (docs/results).
- The action std is the parent's (``init_std=None``; a converged parent's is small: 0.22 for
  the shipped quadruped policy), or ``init_std`` (``urma finetune --init-std S``) resets every
  joint's std to ``S`` with the mean untouched. With the KL-adaptive learning rate of the cpu
  preset a small std also means small steps (the KL of a mean change grows as 1/std^2). On the
  parent's own robots the reset costs falls (0.5 on the four shipped quadrupeds: 63 falls in
  512 episodes against 41 without, session 12), hence only for new targets by default.
- The KL-adaptive factor on the learning rate (the cpu preset's ``adaptive_kl``; the paper
  preset's schedule is fixed and the factor stays 1) starts at the parent's (``lr_scale=
  "parent"``, recorded in its checkpoint) or at 1 (``"fresh"``). ``"auto"``: the parent's on
  robots it trained on, 1 when a target is new to it. The shipped quadruped policy ended at
  x0.039, so a fresh factor starts its continuation at 9x its last effective learning rate
  (the controller brings it down within ~10 iterations): 800k steps on its four robots then
  fell in 77 of 2,048 episodes, against 50 with the parent's factor (the parent: 30;
  docs/results, twenty-first session). A new target keeps 1, as in the recipe measured on
  silver_badger and honey_badger.
- Default budget: the paper's 20M steps per robot for the ``paper`` preset; 1M steps per robot
  for the ``cpu`` preset (about 500 iterations, a few tens of minutes for one robot on two
  cores), so a CPU fine-tune finishes in a sitting.
- Robots outside the parent's training set: URMA has no robot-count or joint-count dependent
  parameter and just works. ``multi_head`` and ``single`` are fine-tuned with observations
  zero-padded to the parent's ``J_max``/``F_max`` (a target with more joints or feet is
  refused). ``padding``'s one-hot id is defined over the parent's robots, so it is refused
  unless the target set is exactly the parent's set (then it is a plain lr/3 continuation).
- Backend (``--backend``): ``cpu`` uses the CPU :class:`~urma_cli.learn.trainer.Trainer` with
  :class:`FinetuneEnv`; ``mjx`` the :class:`~urma_cli.learn.jax_trainer.MjxTrainer` (the whole
  iteration jitted), whose env gets the same curriculum offset through :class:`FinetuneEnv`
  (set after the trainer is built: the jitted iteration reads the wrapped env's
  ``global_step``). The MJX backend cannot pad observations inside the jitted step, so a
  ``multi_head``/``single`` parent is fine-tuned on mjx only when the targets have exactly its
  joint and foot counts (else: use ``--backend cpu``). Default: the parent run's backend
  (config.yaml ``backend``; runs without it were trained on the CPU); a resumed fine-tuning
  run keeps its own.
"""

from __future__ import annotations

import math
from dataclasses import replace
from datetime import datetime
from pathlib import Path
from typing import Any

import numpy as np

from ..env.factory import resolve_backend
from ..errors import UrmaError
from ..learn import distributed, networks, ppo
from ..learn.checkpoint import load_checkpoint, read_meta
from ..learn.config import PPO_OPTIONS, TrainConfig, validate
from ..learn.jax_trainer import MjxTrainer
from ..learn.trainer import Trainer, load_run_config
from ..yamlio import load_yaml, write_yaml
from .policy import pad_observation
from .runs import RunInfo, curriculum_position, refuse_pretrained_output

LR_DIVISOR = 3.0
CURRICULA = ("continue", "restart")
AUTO = "auto"  # curriculum / init_std / lr_scale: decided by whether the source run saw the targets
LR_SCALES = ("parent", "fresh")  # where the KL-adaptive lr factor starts: the parent's, or 1
UNSEEN_CURRICULUM = "restart"  # the measured recipe for targets new to the source run
UNSEEN_INIT_STD = 1.0
DEFAULT_STEPS = {"paper": 20_000_000, "cpu": 1_000_000}
INIT_STD_RANGE = (0.01, 2.0)  # networks.LOG_STD_MAX is log 2


def default_finetune_dir(arch: str, root: Path | str = "runs") -> Path:
    return Path(root) / f"{datetime.now().strftime('%Y%m%d-%H%M%S')}-{arch}-finetune"


class FinetuneEnv:
    """A ``MultiRobotEnv`` seen through the parent network's layout: observations padded to
    the parent's ``J_max``/``F_max`` (baselines only) and the curriculum offset by the parent's
    steps per robot. Everything else is the wrapped env's."""

    def __init__(self, env, j_max: int, f_max: int, step_offset: int):
        self.inner = env
        self.J_max, self.F_max = max(j_max, env.J_max), max(f_max, env.F_max)
        self.step_offset = int(step_offset)

    def __getattr__(self, name):
        return getattr(self.inner, name)

    def _pad(self, obs):
        if obs is None or (obs.joint_obs.shape[1] == self.J_max and obs.foot_obs.shape[1] == self.F_max):
            return obs
        return pad_observation(obs, self.J_max, self.F_max)

    def set_global_step(self, n) -> None:
        if isinstance(n, dict):
            self.inner.set_global_step({k: v + self.step_offset for k, v in n.items()})
        else:
            self.inner.set_global_step(np.asarray(n) + self.step_offset)

    def reset(self):
        return self._pad(self.inner.reset())

    def step(self, actions):
        res = self.inner.step(np.asarray(actions)[:, : self.inner.J_max])
        info = res.info
        if info.get("final_obs") is not None:
            info = dict(info, final_obs=self._pad(info["final_obs"]))
        return res._replace(obs=self._pad(res.obs), info=info)

    def close(self) -> None:
        self.inner.close()


def plan_finetune(parent: RunInfo, targets: list[str], steps: int | None = None, curriculum: str = AUTO,
                  init_std: float | str | None = AUTO, lr_scale: str = AUTO, lr_divisor: float | None = None,
                  **overrides):
    """The fine-tuning ``TrainConfig`` and its ``finetune`` record (for config.yaml).
    ``curriculum``: ``continue`` the parent's penalty ramp or ``restart`` it at zero;
    ``init_std``: the action std every joint starts with (None: the parent's). ``"auto"`` (both
    defaults): ``restart`` and ``UNSEEN_INIT_STD`` when a target is new to the source run, else
    ``continue`` and the parent's std; ``lr_scale``: the KL-adaptive learning-rate factor
    starts at the ``parent``'s or ``fresh`` at 1 (auto: fresh for a new target, else the
    parent's); ``lr_divisor``: the learning rate is the parent's divided by it (None: the paper's 3);
    the record's ``auto`` lists what was so decided."""
    pcfg = TrainConfig.from_dict(parent.train)
    meta = read_meta(parent.checkpoint)
    arch = str(meta.get("arch", pcfg.arch))
    parent_robots = list(meta.get("robots", pcfg.robots))
    if not targets:
        raise UrmaError("--target names no robot")
    unseen = [t for t in targets if t not in parent_robots]
    auto = []  # what followed from unseen
    if curriculum == AUTO:
        curriculum = UNSEEN_CURRICULUM if unseen else "continue"
        auto.append("curriculum")
    if init_std == AUTO:
        init_std = UNSEEN_INIT_STD if unseen else None
        auto.append("init_std")
    elif isinstance(init_std, str):
        raise UrmaError(f"--init-std {init_std!r}: give a number, {AUTO} or parent")
    if lr_scale == AUTO:
        lr_scale = "fresh" if unseen else "parent"
        auto.append("lr_scale")
    if lr_scale not in LR_SCALES:
        raise UrmaError(f"unknown --lr-scale {lr_scale!r} (choose {AUTO}, {' or '.join(LR_SCALES)})")
    parent_lr_scale = float(meta.get("lr_scale", 1.0))
    if curriculum not in CURRICULA:
        raise UrmaError(f"unknown --curriculum {curriculum!r} (choose {AUTO}, {' or '.join(CURRICULA)})")
    if init_std is not None and not (INIT_STD_RANGE[0] <= init_std <= INIT_STD_RANGE[1]):
        raise UrmaError(f"--init-std {init_std:g} is outside [{INIT_STD_RANGE[0]:g}, {INIT_STD_RANGE[1]:g}] "
                        "(the action std in action units; a run from scratch starts at 1)")
    if arch == "padding":
        if sorted(targets) != sorted(parent_robots):
            raise UrmaError(f"the padding baseline's one-hot robot id covers its {len(parent_robots)} training robots "
                            f"({', '.join(parent_robots)}); it cannot be fine-tuned on {', '.join(targets)} "
                            "(fine-tune URMA or multi_head instead, or give exactly its training robots)",
                            path=parent.path)
        targets = parent_robots  # the one-hot order of the parent
    if arch == "single" and len(targets) != 1:
        raise UrmaError("a single-robot run is fine-tuned on one target robot", path=parent.path)
    lr_divisor = LR_DIVISOR if lr_divisor is None else lr_divisor
    if not (math.isfinite(lr_divisor) and lr_divisor > 0):
        raise UrmaError(f"--lr-divisor must be a finite number > 0 (got {lr_divisor:g}; the paper divides by "
                        f"{LR_DIVISOR:g})")
    lr = pcfg.ppo.learning_rate / lr_divisor
    if steps is None:
        steps = DEFAULT_STEPS.get(pcfg.preset, DEFAULT_STEPS["cpu"])
    kw = {k: v for k, v in overrides.items() if v is not None}
    # PPO options given (e.g. gae_lambda; the parent's otherwise); the learning rate is always the parent's / 3
    ppo_kw = {k: kw.pop(k) for k in PPO_OPTIONS if k in kw and k != "learning_rate"}
    parent_steps = int(meta.get("steps_per_robot", 0))
    # where the parent's penalty curriculum stands (a parent that is itself a fine-tune
    # continued its own parent's; `urma eval` reads it the same way)
    parent_curriculum = curriculum_position(parent.config, parent_steps)
    # randomisation continues the parent's schedule: from the first step for a parent that was
    # randomised, after what is left of its randomize_after otherwise (overrides may say)
    kw.setdefault("randomize_after", max(0, pcfg.randomize_after - parent_steps))
    cfg = replace(pcfg, robots=tuple(targets), steps=int(steps), ppo=replace(pcfg.ppo, **ppo_kw, learning_rate=lr),
                  randomize_ramp=0, **kw)
    validate(cfg)
    record = {
        "parent_run": str(parent.path.resolve()),
        "parent_checkpoint": parent.checkpoint.name,
        "parent_robots": parent_robots,
        "parent_steps_per_robot": int(meta.get("steps_per_robot", 0)),
        "parent_learning_rate": pcfg.ppo.learning_rate,
        "learning_rate_divisor": float(lr_divisor),
        "learning_rate": lr,
        "targets": list(targets),
        "unseen_targets": unseen,
        "j_max": int(meta.get("j_max", 0)),
        "f_max": int(meta.get("f_max", 1)),
        "arch": arch,
        "optimizer": "fresh Adam moments; lr annealed linearly from lr_parent/3 to 0 over the budget",
        "curriculum": curriculum,
        "curriculum_offset": parent_curriculum if curriculum == "continue" else 0,
        "randomize_after": int(cfg.randomize_after),
        "init_std": None if init_std is None else float(init_std),
        "lr_scale": lr_scale,
        "parent_lr_scale": parent_lr_scale,
        "lr_scale_start": parent_lr_scale if lr_scale == "parent" else 1.0,
        "auto": auto,  # which of curriculum / init_std / lr_scale followed from unseen_targets
    }
    if parent.pretrained:  # a shipped run: its folder depends on the installation, its name does not
        record["parent_pretrained"] = parent.pretrained
    return cfg, record


def _env_wrapper(record: dict[str, Any]):
    """env -> FinetuneEnv: the trainer's env seen through the parent's layout (and curriculum)."""
    pad = record["arch"] != "urma"

    def wrap(env):
        j, f = (record["j_max"], record["f_max"]) if pad else (0, 0)
        if pad and (env.J_max > j or env.F_max > f):
            env.close()
            raise UrmaError(f"the {record['arch']} parent was built for at most {j} joints and {f} feet; "
                            f"the targets need {env.J_max} and {env.F_max} (only URMA handles any robot)")
        return FinetuneEnv(env, j, f, record["curriculum_offset"])

    return wrap


def run_backend(config: dict[str, Any] | None) -> str:
    """The backend a run was trained with (config.yaml ``backend``; absent: ``cpu``)."""
    b = (config or {}).get("backend", "cpu") if isinstance(config, dict) else "cpu"
    return str(b or "cpu")


def _make_trainer(cfg, run_dir: Path, record: dict[str, Any], resume: bool, backend: str):
    """The trainer of ``backend`` whose env continues the parent's curriculum (and pads, on cpu)."""
    if resolve_backend(backend) == "cpu":
        return Trainer(cfg, run_dir, resume=resume, env_wrapper=_env_wrapper(record))

    trainer = MjxTrainer(cfg, run_dir, resume=resume)
    env = trainer.env
    if record["arch"] != "urma" and (env.J_max != record["j_max"] or env.F_max != record["f_max"]):
        trainer.close()
        raise UrmaError(f"the {record['arch']} parent was built for {record['j_max']} joints and {record['f_max']} "
                        f"feet; the targets have {env.J_max} and {env.F_max}, and the mjx backend cannot pad "
                        "observations (use --backend cpu)")
    trainer.env = FinetuneEnv(env, 0, 0, record["curriculum_offset"])
    trainer.env.set_global_step(trainer.steps_per_robot)
    return trainer


def start_finetune(parent: RunInfo, cfg, record: dict[str, Any], run_dir: Path, backend: str | None = None):
    """A trainer for the new run (``backend``: cpu | mjx | auto; None: the parent's),
    initialised with the parent's parameters."""
    run_dir = Path(run_dir)
    refuse_pretrained_output(run_dir, "fine-tuning run")
    if run_dir.resolve().is_relative_to(parent.path.resolve()):
        raise UrmaError(f"the new run folder lies inside its source run {parent.path}; the source is only read "
                        "(choose another --run-dir)", path=run_dir)
    if run_dir.exists() and any(run_dir.iterdir()):
        raise UrmaError("run folder exists; choose another --run-dir (or --resume it)", path=run_dir)
    trainer = _make_trainer(cfg, run_dir, record, False, backend or run_backend(parent.config))
    try:
        state, _ = load_checkpoint(parent.checkpoint, trainer.state, optimizer=False)  # a fresh Adam below
        params = state.params
        if record.get("init_std") is not None:  # exploration reset: the mean stays the parent's
            params = networks.reset_action_std(params, record["init_std"])
        trainer.state = ppo.TrainState(params, trainer.optimizer.init(params))
        trainer.lr_scale = float(record.get("lr_scale_start", 1.0))  # the KL-adaptive factor's start
        if getattr(trainer, "mesh", None) is not None:  # MjxTrainer: parameters replicated over its devices

            trainer.state = distributed.put_replicated(trainer.state, trainer.mesh)
        _record(run_dir, record)
    except BaseException:
        trainer.close()
        raise
    return trainer


def resume_finetune(run_dir: Path, backend: str | None = None):
    """A trainer continuing an interrupted fine-tuning run (its own newest checkpoint) on
    ``backend`` (None: the run's own)."""
    run_dir = Path(run_dir)
    refuse_pretrained_output(run_dir, "fine-tuning run")
    conf = load_yaml(run_dir / "config.yaml")
    if not isinstance(conf, dict) or "finetune" not in conf:
        raise UrmaError("not a fine-tuning run (no 'finetune' section in config.yaml)", path=run_dir)
    rec = conf["finetune"]
    cfg = load_run_config(run_dir)
    # config.yaml rounds floats to 6 digits; the exact lr is the parent's divided by 3
    lr = float(rec["parent_learning_rate"]) / float(rec.get("learning_rate_divisor", LR_DIVISOR))
    cfg = replace(cfg, ppo=replace(cfg.ppo, learning_rate=lr))
    trainer = _make_trainer(cfg, run_dir, rec, True, backend or run_backend(conf))
    _record(run_dir, rec)  # the trainer rewrites config.yaml on resume
    return trainer


def _record(run_dir: Path, record: dict[str, Any]) -> None:
    conf = load_yaml(Path(run_dir) / "config.yaml")
    conf["finetune"] = record
    write_yaml(Path(run_dir) / "config.yaml", conf)
