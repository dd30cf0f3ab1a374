"""Typed training configuration and the two presets.

Steps are counted **per robot** (as the paper does: "100M steps per robot"): the budget
``steps`` and ``checkpoint_every`` are environment steps of one robot, the total number of
samples is ``steps * len(robots)``.

``paper`` is SPEC §5 / paper table 4 exactly: 3 envs per robot x 10,880 rollout steps
(522,240 samples with 16 robots), minibatch 2,040 samples per robot (32,640 with 16 robots,
i.e. 16 minibatches), 10 epochs, 100M steps per robot.

``cpu`` was sized by measurement on this project's 2-core CPU machine, shared with other jobs
(load average 6-9 during the measurements; benchmarks/bench_learner.py and the
``rollout_seconds``/``update_seconds``/``approx_kl``/``clip_fraction`` columns of metrics.csv
of short Unitree Go2 runs):

- Throughput. The update is the bottleneck: the earlier 32 envs x 64 steps with 4 epochs x 4
  minibatches spent ~0.6 s in the rollout and 3.5-4.5 s in the update (~450 steps/s). No jit
  recompiles happen after the first iteration (update_seconds is flat), the cost is the
  per-joint decoder (computed per sample and joint); its first layer no longer multiplies the
  shared core latent once per joint (networks.ConcatDense). Now 64 envs x 64 steps = 4,096
  samples, 2 epochs x 4 minibatches of 1,024: the same 8k sample-gradients per iteration for
  twice the samples; measured 2.3-4.6 s rollout + 3.2-8.5 s update per iteration under load,
  ~360-720 steps/s (vs ~450 before with the machine less loaded).
- Step size. Adam's first steps are ``lr * sign(g)`` per parameter; at 4e-4 one step moved
  the policy mean by 0.76 (approx KL 4.2) and iteration 1 reached KL ~195. A linear warm-up
  over the first 80 gradient steps (10 iterations) gives KL 0.003 in iteration 1. After the
  warm-up, a fixed lr of 4e-4 with 1,024-sample minibatches still gave KL 0.04-0.15 and clip
  fractions 0.5-0.7 per iteration (the paper's minibatches are 32x larger) and the episode
  length collapsed (265 -> 31); a fixed 1e-4 still had iterations where one gradient step
  gave KL > 0.1 (KL grows ~lr^2: first-step KL 4.2 at 4e-4, 0.29 at 1e-4). So the cpu preset
  keeps the paper's 4e-4 as the *maximum* rate and lets the trainer scale it by a factor <= 1
  towards an iteration KL of 0.01 (``adaptive_kl``; it settled at x0.09-0.3 on Go2), and
  skips an iteration's remaining gradient steps once a minibatch's KL exceeds 0.02
  (``target_kl``). With this the Go2 episode length reached 917/1000 within ~200k steps.
- Budget 20M steps per robot (far more than an hour here); the lr anneals over it.
- Penalty curriculum. The paper ramps the penalties T3-T14 in over T steps per robot (table 3,
  12M for Go2) of a 100M-step run; the cpu preset's runs are 5x shorter, so it ramps 5x
  faster (``curriculum_scale`` 0.2 = 20M / 100M: T = 2.4M for Go2), and the penalties reach
  their final weights within the run.
- Randomisation after 3M steps per robot (``randomize_after``): the first 3M steps run without
  SPEC §7's domain randomisation, observation noise and dropout, then the env is rebuilt with
  all of it. Measured on Go2, single-robot MLP, this preset otherwise (metrics.csv;
  docs/results/go2_mlp_randomisation.png): randomised from the first step, the return fell
  from ~6 to ~2.5 within 1.5M steps while the robot sank onto its knees (1-2 thigh/calf floor
  contacts per step: under the initial-state randomisation and the pushes a low, statically
  held stance survives better than a tall one) and xy tracking stayed at 0.18-0.29 of its
  maximum (standing still earns ~0.19); unrandomised, the return held at ~12, xy tracking was
  about the same at 1.5M and then rose to 0.39 at 2.0M and 0.53 at 2.3M (sampled actions:
  -1 m/s commanded gave -0.74 m/s, yaw +-1 rad/s gave +-0.8-0.9). URMA on Go2 knelt with
  either T and with or without randomisation (all 12 mean actions drifted to about -1.8
  together; docs/results/README.md).
- ``randomize_ramp`` (``--randomize-ramp``) stays 0 in both presets: randomisation switches on
  at once. Measured on the four quadrupeds from an unrandomised URMA at 3.73M steps per robot
  (docs/results/README.md, seventh session): with a 2M-step ramp the training episodes stayed
  at 800-950 of 1,000 and xy tracking at 0.69-0.80 of its maximum up to strength 0.35 (the
  switch at 3M: ~410 and 0.30 at once), then fell again to ~410 and 0.34 at strength 1, and
  the randomised evaluation falls did not drop (62-94 % at the end; 61-95 % for the
  unrandomised 3.45M checkpoint).
- Attention temperature at step 0: 0.1 instead of the paper's 1.0 (URMA only). tau is
  learnable, but Adam moves log tau by about lr per gradient step, so on a CPU budget
  (~2,000 gradient steps per million samples) it stays where it starts: measured 0.115 ->
  0.116 over 1.4M Go2 steps. At tau = 1 the softmax of tanh outputs in [-1, 1] is nearly
  uniform, and z_joints is close to the plain sum of the joints' embeddings. Measured on a
  supervised probe (real Go2 observations, a random joint-specific function of the whole
  state to regress, Adam 4e-4, minibatch 1,024; /tmp experiment described in
  docs/results/README.md): R^2 after 150/600 steps 0.29/0.70 at tau 1.0, 0.40/0.82 at 0.1,
  0.42/0.83 at 0.03; the single MLP 0.87/0.96.
- Since the authors' initialisation (networks.py), the first full-lr Adam step of URMA on
  real Go2 data gives approx KL 0.018 (4.2 with Flax's default init); the warm-up is kept, as
  it costs nothing once it is over, and the KL controls stay as a guard (in the Go2 runs of
  issue 10 the lr scale stayed at 1.0 until the policy started to walk).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import asdict, dataclass, field, fields, replace
from pathlib import Path
from typing import Any

import jax

from ..env.config import GROUPS, check_randomized_part
from ..errors import UrmaError
from ..registry import robot_names
from ..robot_records import check_groups
from ..robot_schema import finite_number
from .networks import ARCHS, STD_HEADS
from .ppo import PPOConfig

PRESETS = ("paper", "cpu")
CPU_ENVS_PER_ROBOT = 64
CPU_ROLLOUT_STEPS = 64
CPU_EPOCHS = 2
CPU_MINIBATCHES = 4
CPU_WARMUP_UPDATES = 80
CPU_LEARNING_RATE = 4e-4
CPU_ADAPTIVE_KL = 0.01
CPU_TARGET_KL = 0.02
CPU_CURRICULUM_SCALE = 0.2
CPU_RANDOMIZE_AFTER = 3_000_000
CPU_INIT_TEMPERATURE = 0.1


@dataclass(frozen=True)
class TrainConfig:
    robots: tuple[str, ...]
    arch: str = "urma"
    preset: str = "cpu"
    steps: int = 20_000_000  # env steps per robot (budget; lr anneals to 0 over it)
    envs_per_robot: int = 32
    rollout_steps: int = 64
    seed: int = 0
    checkpoint_every: int = 250_000  # env steps per robot between checkpoints
    keep_checkpoints: int = 3
    layer_norm: bool = True
    init_temperature: float = 1.0  # URMA's attention temperature at step 0 (learnable; SPEC §4: 1.0)
    decoder_readout: bool = False  # opt-in URMA variant: per-joint readout of the core latent (networks.py)
    std_head: str = "paper"  # URMA's log-std head: "paper" or the opt-in "scaled" (networks.NetworkConfig)
    desc_contrast: bool = False  # opt-in URMA variant: contrasted description inputs (networks.NetworkConfig)
    actor_lin_vel: bool = False  # opt-in, any arch: the actor also sees the trunk velocity (networks.actor_general)
    curriculum_scale: float = 1.0  # multiplies each robot's penalty-ramp length T (rewards.yaml)
    randomize_after: int = 0  # steps per robot without domain randomisation, noise and dropout first
    randomize_ramp: int = 0  # then steps per robot over which the ranges widen from 0 to 1 (0 = at once)
    # once randomised, only these groups (env.config GROUPS) are on; () = all of them, as the paper
    randomize_groups: tuple[str, ...] = ()
    # once randomised, where the sampled seen parameters go (env.config RANDOMIZED_PARTS): "both"
    # (the paper: the physics, and the descriptions show them), "physics" (the descriptions keep
    # the nominal robot's values, as a deployed robot's model does) or "descriptions"
    randomize_part: str = "both"
    # per env and step, the chance that the command is drawn anew (SPEC §2: twice per 1,000-step
    # episode on average); `urma eval` keeps the paper's 0.002 whatever a run trained with
    command_resample_prob: float = 0.002
    # the step's reward: clipped at 0 from below (SPEC §6; False: signed, as legged_gym's
    # only_positive_rewards=False), and this much subtracted on the step that falls (paper: 0).
    # Training only: `urma eval` scores every run with the paper's reward
    reward_clip: bool = True
    fall_penalty: float = 0.0
    # > 0: the tracking reward follows a copy of the command rate-limited to this much per second
    # (the observation keeps the raw command; EnvConfig.reward_command_slew); training only too
    reward_command_slew: float = 0.0
    env_threads: int = 0  # 0 = all cores
    ppo: PPOConfig = field(default_factory=PPOConfig)

    @property
    def num_envs(self) -> int:
        return self.envs_per_robot * len(self.robots)

    @property
    def batch_size(self) -> int:
        return self.num_envs * self.rollout_steps

    @property
    def minibatch_size(self) -> int:
        return self.batch_size // self.ppo.minibatches

    @property
    def total_steps(self) -> int:
        """Budget in samples (all robots)."""
        return self.steps * len(self.robots)

    def env_options(self) -> dict[str, Any]:
        """The EnvConfig fields a training run sets (the rest are the env's own defaults):
        what every backend's env factory passes on, in one place; a randomised env's factory
        adds :meth:`randomized_env_options` (an unrandomised one keeps every group off)."""
        return {"envs_per_robot": self.envs_per_robot, "curriculum_scale": self.curriculum_scale,
                "command_resample_prob": self.command_resample_prob, "reward_clip": self.reward_clip,
                "fall_penalty": self.fall_penalty, "reward_command_slew": self.reward_command_slew}

    def randomized_env_options(self) -> dict[str, Any]:
        """The EnvConfig fields of a randomised env: the group switches (only ``randomize_groups``
        on when it names some, every group as EnvConfig has it when it is empty) and where the
        sampled values go (``randomize_part``)."""
        groups = {g: g in self.randomize_groups for g in GROUPS} if self.randomize_groups else {}
        return {**groups, "randomized_part": self.randomize_part}

    def to_dict(self) -> dict[str, Any]:
        d = asdict(self)
        d["robots"] = list(self.robots)
        d["randomize_groups"] = list(self.randomize_groups)
        d["batch_size"] = self.batch_size
        d["minibatch_size"] = self.minibatch_size
        return d

    @classmethod
    def from_dict(cls, d: Any, path: str | Path = "config.yaml") -> TrainConfig:
        """The ``train`` section of a run's config.yaml, checked: every key known, every value of
        its field's type, the robots registered, then :func:`validate`; each refusal is one line
        naming ``path`` and the field."""
        kw = _typed_fields(cls, d, path, "train", ignore=DERIVED_KEYS)
        robots = kw.get("robots")
        if not (isinstance(robots, (list, tuple)) and robots and all(isinstance(r, str) for r in robots)):
            raise UrmaError(f"train.robots: must be a non-empty list of robot names (got {robots!r})", path=path)
        known = robot_names()
        unknown = [r for r in robots if r not in known]
        if unknown:
            raise UrmaError(f"train.robots: unknown robot '{unknown[0]}' (registered: {', '.join(known)})", path=path)
        kw["robots"] = tuple(robots)
        groups = kw.get("randomize_groups", ())
        if not (isinstance(groups, (list, tuple)) and all(isinstance(g, str) for g in groups)):
            raise UrmaError(f"train.randomize_groups: must be a list of group names (got {groups!r})", path=path)
        kw["randomize_groups"] = tuple(groups)
        kw["ppo"] = PPOConfig(**_typed_fields(PPOConfig, d.get("ppo") or {}, path, "train.ppo"))
        for key, choices in (("arch", ARCHS), ("preset", PRESETS), ("std_head", STD_HEADS)):
            if key in kw and kw[key] not in choices:
                raise UrmaError(f"train.{key}: must be one of {', '.join(choices)} (got {kw[key]!r})", path=path)
        cfg = cls(**kw)
        try:
            validate(cfg)
        except UrmaError as exc:
            raise UrmaError(f"train: {exc}", path=path) from None
        return cfg


DERIVED_KEYS = ("batch_size", "minibatch_size")  # written by to_dict, recomputed on reading
POSITIVE = ("steps", "envs_per_robot", "rollout_steps", "checkpoint_every", "epochs", "minibatches")


_KINDS: dict[str, tuple[Callable[[Any], bool], str]] = {
    "int": (lambda v: isinstance(v, int) and not isinstance(v, bool), "an integer"),
    "float": (finite_number, "a finite number"),
    "bool": (lambda v: isinstance(v, bool), "true or false"),
    "str": (lambda v: isinstance(v, str), "a string"),
}


def _typed_fields(cls: type, d: Any, path: str | Path, section: str, ignore: tuple[str, ...] = ()) -> dict[str, Any]:
    """The keys of mapping ``d`` that are fields of dataclass ``cls``, each checked against its
    annotation (``_KINDS``; bool is not an int here, an int is a float); an unknown key is refused."""
    if not isinstance(d, dict):
        raise UrmaError(f"{section}: must be a mapping (got {d!r})", path=path)
    known = {f.name: f for f in fields(cls)}
    kw: dict[str, Any] = {}
    for key, value in d.items():
        if key in ignore:
            continue
        if key not in known:
            raise UrmaError(f"{section}.{key}: unknown key (known: {', '.join(known)})", path=path)
        kind = known[key].type if isinstance(known[key].type, str) else known[key].type.__name__
        ok, want = _KINDS.get(kind, (lambda v: True, ""))
        if not ok(value) or (key in POSITIVE and not value > 0):
            want = "a positive integer" if key in POSITIVE else want
            raise UrmaError(f"{section}.{key}: must be {want} (got {value!r})", path=path)
        kw[key] = float(value) if kind == "float" else value
    return kw


def preset_config(preset: str, robots: list[str] | tuple[str, ...], arch: str = "urma") -> TrainConfig:
    if preset not in PRESETS:
        raise UrmaError(f"unknown preset '{preset}' (choose from {', '.join(PRESETS)})")
    if arch not in ARCHS:
        raise UrmaError(f"unknown architecture '{arch}' (choose from {', '.join(ARCHS)})")
    robots = tuple(robots)
    if preset == "paper":
        return TrainConfig(robots=robots, arch=arch, preset=preset, steps=100_000_000, envs_per_robot=3,
                           rollout_steps=10_880, checkpoint_every=5_000_000,
                           ppo=PPOConfig(epochs=10, minibatches=16))
    return TrainConfig(robots=robots, arch=arch, preset=preset, steps=20_000_000, envs_per_robot=CPU_ENVS_PER_ROBOT,
                       rollout_steps=CPU_ROLLOUT_STEPS, checkpoint_every=250_000,
                       curriculum_scale=CPU_CURRICULUM_SCALE, randomize_after=CPU_RANDOMIZE_AFTER,
                       init_temperature=CPU_INIT_TEMPERATURE,
                       ppo=PPOConfig(epochs=CPU_EPOCHS, minibatches=CPU_MINIBATCHES, warmup_updates=CPU_WARMUP_UPDATES,
                                     learning_rate=CPU_LEARNING_RATE, target_kl=CPU_TARGET_KL,
                                     adaptive_kl=CPU_ADAPTIVE_KL))


def default_preset() -> str:
    """``paper`` on an accelerator, ``cpu`` when JAX runs on the CPU."""
    return "cpu" if jax.default_backend() == "cpu" else "paper"


PPO_OPTIONS = ("epochs", "minibatches", "learning_rate", "entropy_coef", "gae_lambda")  # options of TrainConfig.ppo


def with_overrides(cfg: TrainConfig, **kw) -> TrainConfig:
    """Explicit options (not None) override the preset; :data:`PPO_OPTIONS` go to PPO."""
    ppo_kw = {k: kw.pop(k) for k in PPO_OPTIONS if k in kw}
    ppo_kw = {k: v for k, v in ppo_kw.items() if v is not None}
    kw = {k: v for k, v in kw.items() if v is not None}
    cfg = replace(cfg, **kw)
    if ppo_kw:
        cfg = replace(cfg, ppo=replace(cfg.ppo, **ppo_kw))
    validate(cfg)
    return cfg


def validate(cfg: TrainConfig) -> None:
    if cfg.randomize_after < 0:
        raise UrmaError(f"--randomize-after must be >= 0 (got {cfg.randomize_after})")
    if cfg.randomize_ramp < 0:
        raise UrmaError(f"--randomize-ramp must be >= 0 (got {cfg.randomize_ramp})")
    check_groups(cfg.randomize_groups)
    check_randomized_part(cfg.randomize_part)
    for name in ("steps", "envs_per_robot", "rollout_steps", "checkpoint_every"):
        if getattr(cfg, name) <= 0:
            raise UrmaError(f"--{name.replace('_', '-')} must be positive (got {getattr(cfg, name)})")
    if not cfg.init_temperature > 0:
        raise UrmaError(f"--init-temperature must be positive (got {cfg.init_temperature})")
    if cfg.std_head not in STD_HEADS:
        raise UrmaError(f"unknown --std-head '{cfg.std_head}' (choose from {', '.join(STD_HEADS)})")
    if cfg.std_head != "paper" and cfg.arch != "urma":
        raise UrmaError("--std-head is an option of the urma architecture")
    if cfg.desc_contrast and cfg.arch != "urma":
        raise UrmaError("--desc-contrast is an option of the urma architecture")
    if cfg.decoder_readout and cfg.arch != "urma":
        raise UrmaError("--readout is an option of the urma architecture")
    if not 0.0 <= cfg.command_resample_prob <= 1.0:
        raise UrmaError(f"--command-resample-prob must be in [0, 1] (got {cfg.command_resample_prob})")
    if not (finite_number(cfg.fall_penalty) and cfg.fall_penalty >= 0):
        raise UrmaError(f"--fall-penalty must be a finite number >= 0 (got {cfg.fall_penalty})")
    if not (finite_number(cfg.reward_command_slew) and cfg.reward_command_slew >= 0):
        raise UrmaError(f"--reward-command-slew must be a finite number >= 0 (got {cfg.reward_command_slew})")
    if not cfg.curriculum_scale > 0:
        raise UrmaError(f"curriculum_scale must be positive (got {cfg.curriculum_scale})")
    if cfg.ppo.epochs <= 0 or cfg.ppo.minibatches <= 0:
        raise UrmaError("epochs and minibatches must be positive")
    if not cfg.ppo.entropy_coef >= 0:
        raise UrmaError(f"--entropy-coef must be >= 0 (got {cfg.ppo.entropy_coef})")
    if not 0.0 <= cfg.ppo.gae_lambda <= 1.0:
        raise UrmaError(f"--gae-lambda must be in [0, 1] (got {cfg.ppo.gae_lambda})")
    if not cfg.ppo.learning_rate >= 0:
        raise UrmaError(f"--learning-rate must be >= 0 (got {cfg.ppo.learning_rate})")
    if cfg.batch_size < cfg.ppo.minibatches:
        raise UrmaError(f"batch of {cfg.batch_size} samples is smaller than {cfg.ppo.minibatches} minibatches")
    if cfg.arch == "single" and len(cfg.robots) != 1:
        raise UrmaError(f"--arch single trains one robot; the robot set has {len(cfg.robots)}")
