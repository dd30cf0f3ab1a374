"""``urma eval``: deterministic evaluation of a run on any robots, with the paper's transfer
experiments as observation transformations (:mod:`.transforms`).

Protocol (choices where SPEC is silent):

- Actions are the policy mean (no sampling); randomisation, observation noise and dropout are
  off (``EnvConfig.evaluation()``), unless ``randomize=True`` (then the robots' randomisation
  files apply; with ``randomize_groups`` only those groups, to find which one makes a policy
  fall).
- Reward: the penalty curriculum stands where the (first) evaluated run's training left it
  (``curriculum_steps``: its steps per robot, plus the parent's for a fine-tuning run), so the
  return is the one the run was optimising; every compared run is scored with that same
  reward. A run past the curriculum length T (12M steps for most robots) gets the final
  coefficients, as does ``curriculum_steps=None`` (``--final-penalties``). Without this a short
  CPU run scores 0 everywhere: the sum of rewards is clipped at 0 per step and the final
  penalties outweigh the tracking terms of an early policy.
- ``episodes`` environments per robot each run exactly one episode of at most
  ``seconds * 50`` policy steps (default 20 s = 1000 steps, the training episode length);
  rows that end early (a fall) are reset by the env and ignored from then on.
- Commands come from a schedule fixed by the seed, not from the env: episode ``e`` of every
  robot (and of every run compared) gets the same sequence: an initial command uniform in
  [-1, 1]^3, resampled with probability 0.002 per step (SPEC §1). The schedule is written
  into the env before each step and into the observation, so two runs (or two robots) are
  compared on exactly the same commands.
- Backend (``EvalConfig.backend``): ``cpu`` (MuJoCo's C engine, float64) or ``mjx``
  (:class:`~urma_cli.env.mjx_env.MjxMultiRobotEnv`, float32, one jitted step; the first
  step compiles, 30-120 s on a CPU); ``auto``: mjx when JAX sees a GPU. The library default is
  ``cpu`` (``urma eval``'s is ``auto``). The loop is the same for both: commands are written
  with the envs' shared ``set_commands`` and the episode statistics come from the step info.
  With randomisation on, the MJX env draws from its bank of sampled parameter sets (see
  mjx_env), so ``--randomize`` numbers are comparable within one backend only.
- The policy acts on each robot's rows separately, with the padding stripped to that robot's
  own joints and feet: exactly the observation (and so the action, to the bit) it gets when the
  robot is evaluated alone. ``urma eval --robots go2`` gives the go2 row of ``--robots all``
  (one batched call for all robots rounds differently with the batch's size and padding, and a
  policy near the edge of a fall then falls in one and not the other).
- Metrics per robot, means over its episodes: return (sum of the env's clipped reward),
  episode length (steps), fall rate (fraction of episodes that terminated before the cap) with
  its 95 % Wilson interval (``fall_rate_ci95``: 0 falls in 16 episodes still allows a true rate
  of up to 19 %) and, for each fall (``fall_episodes``), the episode, the step, the command then,
  and the steps since the last mid-episode command change with that change's size
  (``falls_after_command_change`` counts the falls within 4 s of one: the shipped policy's
  come 1-1.5 s after a change, more often the larger its lateral part), xy and yaw tracking
  errors (per-step ``|v_xy - c_xy|`` and ``|w_z - c_z|`` from the env, averaged over the
  episode's steps), mean absolute action (over real joints and steps).
- ``command_slew`` (``urma eval --command-slew``): the policy sees the schedule's command
  rate-limited per component; the env, and so the return and the errors, keep the schedule's.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from scipy.stats import binomtest

from ..env import EnvConfig
from ..env.config import GROUPS, check_randomized_part
from ..env.factory import make_env as make_backend_env
from ..env.factory import resolve_backend
from ..env.task import OBS_SCALES
from ..env.types import critic_columns, general_columns
from ..errors import UrmaError
from ..robot_records import check_groups
from .command_rate import CONTROL_HZ, check_command_slew, slew_limited
from .transforms import ObservationTransform, TransformConfig

METRICS = ("mean_return", "std_return", "mean_episode_length", "fall_rate", "xy_error", "yaw_error",
           "mean_abs_action")


@dataclass(frozen=True)
class EvalConfig:
    episodes: int = 4
    seconds: float = 20.0
    seed: int = 0
    randomize: bool = False
    randomize_groups: tuple[str, ...] = ()  # with randomize: only these groups (EnvConfig GROUPS); () = all
    # with randomize: EnvConfig.randomization_strength, every randomised value moved toward the
    # nominal robot (env/randomization.py's module docs; 1: the files' full ranges, 0: nominal)
    randomize_strength: float = 1.0
    # with randomize: EnvConfig.randomized_part, where the sampled seen parameters go ("both":
    # physics and descriptions, the paper; "physics" or "descriptions" only)
    randomize_part: str = "both"
    transform: TransformConfig = field(default_factory=TransformConfig)
    threads: int = 0
    command_resample_prob: float = 0.002
    curriculum_steps: int | None = None   # None: final penalty coefficients
    curriculum_scale: float = 1.0         # the run's TrainConfig.curriculum_scale
    backend: str = "cpu"                  # cpu | mjx | auto (mjx when JAX sees a GPU)
    # > 0: the command the policy sees moves toward the schedule's at most this fast per
    # component (m/s^2, rad/s^2), as a joystick filter on a robot would; errors and returns are
    # still measured against the schedule's command (slew_limited). 0: the paper's step changes
    command_slew: float = 0.0

    @property
    def max_steps(self) -> int:
        return max(1, int(round(self.seconds * CONTROL_HZ)))

    def validate(self) -> None:
        if self.episodes < 1:
            raise UrmaError("--episodes must be at least 1")
        if self.seconds <= 0:
            raise UrmaError("--seconds must be positive")
        check_command_slew(self.command_slew)
        check_groups(self.randomize_groups)
        if not 0.0 <= self.randomize_strength <= 1.0:  # also false for nan
            raise UrmaError(f"--randomize-strength must be in [0, 1] (got {self.randomize_strength:g})")
        if self.randomize_strength != 1.0 and not self.randomize:
            raise UrmaError("--randomize-strength needs --randomize or --randomize-only (nothing is randomised)")
        check_randomized_part(self.randomize_part)
        if self.randomize_part != "both" and not self.randomize:
            raise UrmaError("--randomize-part needs --randomize or --randomize-only (nothing is randomised)")

        resolve_backend(self.backend)  # an unknown name is the user's error


def command_schedule(seed: int, episodes: int, steps: int, resample_prob: float = 0.002) -> np.ndarray:
    """Commands ``[episodes, steps, 3]``: the same for every robot and every run at one seed."""
    out = np.empty((episodes, steps, 3))
    for e in range(episodes):
        rng = np.random.default_rng([seed, e])
        new = rng.uniform(-1.0, 1.0, size=(steps, 3))
        resample = rng.random(steps) < resample_prob
        resample[0] = True
        idx = np.maximum.accumulate(np.where(resample, np.arange(steps), 0))
        out[e] = new[idx]
    return out


def with_command(obs, command: np.ndarray):
    """``obs`` with the command columns of the actor and critic general observations replaced."""
    c = (np.asarray(command) * OBS_SCALES["command"]).astype(np.float32)
    general = np.array(obs.general, copy=True)
    general[:, general_columns("command")] = c
    critic = np.array(obs.critic_general, copy=True)
    critic[:, critic_columns("command")] = c
    return obs._replace(general=general, critic_general=critic)


CHANGE_WINDOW = 200  # steps (4 s): "after a command change" in RobotResult.falls_after_command_change
CHANGE_WINDOW_S = CHANGE_WINDOW / CONTROL_HZ  # the same window in seconds, as the reports print it


def wilson_interval(falls: int, episodes: int, confidence: float = 0.95) -> tuple[float, float]:
    """Wilson score interval of a fall rate of ``falls`` in ``episodes``."""
    ci = binomtest(int(falls), int(episodes)).proportion_ci(confidence, method="wilson")
    return float(ci.low), float(ci.high)


@dataclass
class RobotResult:
    robot: str
    run: str
    episodes: int
    returns: np.ndarray
    lengths: np.ndarray
    falls: np.ndarray
    xy_error: np.ndarray
    yaw_error: np.ndarray
    abs_action: np.ndarray
    settings: dict
    end_commands: np.ndarray | None = None  # [episodes, 3] the command at each episode's last step
    # [episodes] steps from the last mid-episode command change to the episode's last step (-1:
    # the episode still followed its first command), and that change's size |delta c_xy| in m/s
    since_change: np.ndarray | None = None
    change_xy: np.ndarray | None = None

    def fall_interval(self, confidence: float = 0.95) -> tuple[float, float]:
        """Wilson score interval of the fall rate (``confidence``, over the episodes run)."""
        return wilson_interval(int(self.falls.sum()), int(self.episodes), confidence)

    def fall_episodes(self) -> list[dict]:
        """One entry per fall: episode index, the step it fell at, the command it was following."""
        out = []
        for e in np.nonzero(self.falls)[0]:
            entry = {"episode": int(e), "step": int(self.lengths[e])}
            if self.end_commands is not None:
                entry["command"] = [round(float(c), 3) for c in self.end_commands[e]]
            if self.since_change is not None:
                changed = self.since_change[e] >= 0
                entry["steps_since_command_change"] = int(self.since_change[e]) if changed else None
                entry["command_change_xy"] = round(float(self.change_xy[e]), 3) if changed else None
            out.append(entry)
        return out

    def falls_after_command_change(self, window: int = CHANGE_WINDOW) -> int | None:
        """Falls within ``window`` steps after a mid-episode command change (None: not recorded)."""
        if self.since_change is None:
            return None
        return int(np.sum(self.falls & (self.since_change >= 0) & (self.since_change < window)))

    def summary(self) -> dict:
        return {
            "robot": self.robot,
            "run": self.run,
            "episodes": int(self.episodes),
            "mean_return": float(self.returns.mean()),
            "std_return": float(self.returns.std()),
            "mean_episode_length": float(self.lengths.mean()),
            "fall_rate": float(self.falls.mean()),
            "falls": int(self.falls.sum()),
            "fall_rate_ci95": [round(x, 4) for x in self.fall_interval()],
            "fall_episodes": self.fall_episodes(),
            "falls_after_command_change": self.falls_after_command_change(),
            "xy_error": float(self.xy_error.mean()),
            "yaw_error": float(self.yaw_error.mean()),
            "mean_abs_action": float(self.abs_action.mean()),
            **self.settings,
        }


def changed_at(sched: np.ndarray) -> np.ndarray:
    """Schedules ``sched`` [..., T, 3] -> [..., T] bool: the command differs from the step before
    (a mid-episode change; never at step 0)."""
    changed = np.zeros(sched.shape[:-1], bool)
    changed[..., 1:] = np.any(sched[..., 1:, :] != sched[..., :-1, :], axis=-1)
    return changed


def last_change(sched: np.ndarray) -> np.ndarray:
    """Schedules ``sched`` [..., T, 3] -> [..., T]: the step of the last mid-episode change at or
    before each step (-1 while the command is still the first one)."""
    T = sched.shape[-2]
    return np.maximum.accumulate(np.where(changed_at(sched), np.arange(T), -1), axis=-1)


def command_changes(sched: np.ndarray, last: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """For command schedules ``sched`` [B, T, 3] and a step ``last`` [B] of each: the steps since
    the last change at or before it (-1 where the command is still the first one) and the size
    of that change, |delta c_xy| (0 where there was none)."""
    B = sched.shape[0]
    at = last_change(sched)[np.arange(B), last]  # [B]
    since = np.where(at >= 0, last - at, -1)
    i = np.maximum(at, 1)
    size = np.linalg.norm(sched[np.arange(B), i, :2] - sched[np.arange(B), i - 1, :2], axis=-1)
    return since, np.where(at >= 0, size, 0.0)


def make_env(robots, cfg: EvalConfig):
    """The evaluation env of ``cfg.backend`` (CPU ``MultiRobotEnv`` or ``MjxMultiRobotEnv``)."""
    # the strength is 1 and the part "both" unless randomised (EvalConfig.validate)
    kw = dict(envs_per_robot=cfg.episodes, episode_steps=cfg.max_steps, threads=cfg.threads,
              command_resample_prob=0.0, curriculum_scale=cfg.curriculum_scale,
              randomization_strength=float(cfg.randomize_strength), randomized_part=cfg.randomize_part)
    ramp = cfg.curriculum_steps is not None
    groups = (cfg.randomize_groups or GROUPS) if cfg.randomize else ()
    env_cfg = EnvConfig.evaluation(curriculum=ramp, **dict.fromkeys(groups, True), **kw)
    env = make_backend_env(list(robots), env_cfg, seed=cfg.seed, backend=cfg.backend)
    if ramp:
        env.set_global_step(int(cfg.curriculum_steps))
    return env


def evaluate(policy, robots: Sequence, cfg: EvalConfig, progress: Callable[[int, int], None] | None = None,
             on_step: Callable[[int, Any, np.ndarray], None] | None = None) -> list[RobotResult]:
    """Evaluate ``policy`` (a :class:`~.policy.Policy`) on ``robots`` (registry ``Robot``s).
    ``on_step(t, result, active)``, when given, sees every step's ``StepResult`` and the rows
    still in their first episode before it (scripts/reward_clip_share.py reads the reward terms)."""
    cfg.validate()
    env = make_env(robots, cfg)
    try:
        return _run(policy, env, robots, cfg, progress, on_step)
    finally:
        env.close()


def robot_by_robot(policy, env, robots) -> Callable:
    """``obs -> actions [B, J_max]``: ``policy`` called once per robot on its rows, cut to its
    own J joints and max(F, 1) feet (the padding of an env of that robot alone)."""
    parts = [(np.nonzero(np.asarray(env.robot_index) == r_i)[0], len(r.joints), max(len(r.feet), 1))
             for r_i, r in enumerate(robots)]
    joint_fields, foot_fields = ("joint_obs", "joint_desc", "joint_mask"), ("foot_obs", "foot_desc", "foot_mask")

    def act(obs) -> np.ndarray:
        a = np.zeros((env.num_envs, env.J_max), np.float32)
        for rows, J, F in parts:
            cut = {name: np.asarray(x)[rows, :J] if name in joint_fields else
                   np.asarray(x)[rows, :F] if name in foot_fields else np.asarray(x)[rows]
                   for name, x in obs._asdict().items()}
            a[rows, :J] = policy(type(obs)(**cut))
        return a

    return act


def _run(policy, env, robots, cfg: EvalConfig, progress, on_step=None) -> list[RobotResult]:
    names = [r.name for r in robots]
    policy.bind(names, env.J_max, env.F_max)
    transform = ObservationTransform(robots, env.robot_index, env.J_max, env.F_max, cfg.transform)
    B, T, n = env.num_envs, cfg.max_steps, cfg.episodes
    episode_of_row = np.tile(np.arange(n), len(robots))
    sched = command_schedule(cfg.seed, n, T, cfg.command_resample_prob)[episode_of_row]  # [B, T, 3]
    # what the policy sees; the env (reward, tracking errors) keeps the schedule's command
    seen = slew_limited(sched, cfg.command_slew)
    mask = np.asarray(env.joint_mask)
    n_joints = np.maximum(mask.sum(axis=1), 1)
    active = np.ones(B, bool)
    ret = np.zeros(B)
    length = np.zeros(B)
    fell = np.zeros(B, bool)
    xy = np.zeros(B)
    yaw = np.zeros(B)
    act_abs = np.zeros(B)
    steps = np.zeros(B)
    obs = env.reset()
    env.set_commands(sched[:, 0])
    obs = with_command(obs, seen[:, 0])
    act = robot_by_robot(policy, env, robots)
    for t in range(T):
        a = act(transform(obs))
        res = env.step(a)
        if on_step is not None:
            on_step(t, res, active.copy())
        info = res.info
        act_abs += np.where(active, np.abs(a).sum(axis=1) / n_joints, 0.0)
        xy += np.where(active, info["xy_error"], 0.0)
        yaw += np.where(active, info["yaw_error"], 0.0)
        steps += active
        done = np.asarray(info["done"]) & active
        if done.any():
            ret[done] = info["episode_return"][done]
            length[done] = info["episode_length"][done]
            fell[done] = np.asarray(res.terminated)[done]
            active &= ~done
        if progress is not None:
            progress(t + 1, T)
        if not active.any():
            break
        nxt = min(t + 1, T - 1)
        env.set_commands(sched[:, nxt])
        obs = with_command(res.obs, seen[:, nxt])
    if active.any():  # cannot happen with truncation at T; kept for safety
        ret[active] = env.episode_return[active]
        length[active] = steps[active]
    steps = np.maximum(steps, 1)
    last = np.clip(length.astype(int) - 1, 0, T - 1)
    end_commands = sched[np.arange(B), last]  # [B, 3]
    since_change, change_xy = command_changes(sched, last)
    settings = {"seed": cfg.seed, "seconds": cfg.seconds, "command_resample_prob": cfg.command_resample_prob,
                "command_slew": cfg.command_slew, "randomize": cfg.randomize,
                "randomize_groups": list(cfg.randomize_groups if cfg.randomize else ()),
                "randomize_strength": float(cfg.randomize_strength) if cfg.randomize else None,
                "randomize_part": cfg.randomize_part if cfg.randomize else None,
                "curriculum_steps": cfg.curriculum_steps, "backend": resolve_backend(cfg.backend),
                **cfg.transform.describe()}
    out = []
    for r_i, name in enumerate(names):
        rows = env.robot_index == r_i
        out.append(RobotResult(robot=name, run=policy.run.label, episodes=n, returns=ret[rows],
                               lengths=length[rows], falls=fell[rows], xy_error=(xy / steps)[rows],
                               yaw_error=(yaw / steps)[rows], abs_action=(act_abs / steps)[rows],
                               settings=dict(settings), end_commands=end_commands[rows],
                               since_change=since_change[rows], change_xy=change_xy[rows]))
    return out


__all__ = ["EvalConfig", "RobotResult", "command_schedule", "evaluate", "with_command", "METRICS"]
