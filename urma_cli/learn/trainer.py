"""The training loop: rollouts from ``MultiRobotEnv``, PPO updates, logs, checkpoints, resume.

Run folder layout (``runs/<YYYYmmdd-HHMMSS>-<arch>`` by default)::

    config.yaml          resolved TrainConfig + robot list (+ env settings)
    metrics.csv          one row per iteration (runlog.py)
    tensorboard/         tensorboardX event files
    checkpoints/         ckpt_<iteration>.msgpack + .json (checkpoint.py)
    curves.png           learning curves, rewritten at every checkpoint and at the end

Choices where SPEC is silent:

- Truncation bootstrapping: when the env provides ``info["final_obs"]`` (the observation
  before the automatic reset, full batch), truncated rows get ``r += gamma * V(final_obs)``.
  Otherwise the value of the observation the action was taken in, ``V(s_t)``, stands in for
  ``V(s_{t+1})`` (the rsl_rl approximation; one control step apart).
- The environment's physical state is not checkpointed (MuJoCo states, randomised
  parameters); on resume the env is rebuilt with a seed drawn from the restored numpy RNG and
  reset, so episodes in flight at the checkpoint restart. Everything the learner owns
  (parameters, Adam moments, counters, RNG keys) continues exactly.
- Steps are counted per robot; ``env.set_global_step`` receives steps per robot.
"""

from __future__ import annotations

import functools
import math
import signal
import time
from collections import deque
from dataclasses import dataclass, field
from datetime import datetime
from pathlib import Path
from typing import Any

import numpy as np

from ..errors import UrmaError
from ..yamlio import load_yaml, write_yaml
from .checkpoint import key_from_json, key_to_json, list_checkpoints, load_checkpoint, read_meta, save_checkpoint
from .config import TrainConfig
from .runlog import MetricsCSV, TensorBoard, plot_curves

EPISODE_WINDOW = 20
TRACKING_SIGMA = 0.25


def default_run_dir(arch: str, root: Path | str = "runs") -> Path:
    return Path(root) / f"{datetime.now().strftime('%Y%m%d-%H%M%S')}-{arch}"


def newest_run_dir(root: Path | str = "runs") -> Path | None:
    """The most recently written run folder under ``root`` that holds a checkpoint."""
    root = Path(root)
    if not root.is_dir():
        return None
    runs = [d for d in root.iterdir() if d.is_dir() and list_checkpoints(d / "checkpoints")]
    return max(runs, key=lambda d: list_checkpoints(d / "checkpoints")[-1].stat().st_mtime, default=None)


@dataclass
class RobotStats:
    """Per-robot episode windows and per-iteration tracking sums."""

    returns: deque = field(default_factory=lambda: deque(maxlen=EPISODE_WINDOW))
    lengths: deque = field(default_factory=lambda: deque(maxlen=EPISODE_WINDOW))


def _mean(xs) -> float:
    return float(np.mean(xs)) if len(xs) else math.nan


class Trainer:
    """Owns the env, the network, the PPO state and the run folder."""

    def __init__(self, cfg: TrainConfig, run_dir: Path, resume: bool = False, env_factory=None):
        import jax

        from ..registry import load_robot
        from . import networks, ppo

        self.cfg = cfg
        self.run_dir = Path(run_dir)
        self.ckpt_dir = self.run_dir / "checkpoints"
        self.robot_names = list(cfg.robots)
        self.robots = [load_robot(n) for n in self.robot_names]
        self._env_factory = env_factory or _default_env_factory

        # counters and RNG (overwritten on resume)
        self.iteration = 0
        self.global_step = 0
        self.wall_time = 0.0
        self.key = jax.random.key(cfg.seed)
        self.lr_scale = 1.0  # KL-adaptive factor on the annealed lr (ppo.adaptive_kl)
        self.np_rng = np.random.default_rng(cfg.seed)

        meta = None
        latest = None
        if resume:
            ckpts = list_checkpoints(self.ckpt_dir)
            if not ckpts:
                raise UrmaError("no checkpoint to resume from", path=self.ckpt_dir)
            latest = ckpts[-1]
            meta = read_meta(latest)
            if meta.get("arch") != cfg.arch:
                raise UrmaError(f"checkpoint architecture is '{meta.get('arch')}', not '{cfg.arch}'", path=latest)
            if list(meta.get("robots", [])) != self.robot_names:
                raise UrmaError(f"checkpoint was trained on {','.join(meta.get('robots', []))}, "
                                f"not {','.join(self.robot_names)}", path=latest)
            self.np_rng.bit_generator.state = meta["numpy_rng"]

        # randomisation starts after cfg.randomize_after steps per robot (only the default env
        # factory can leave it out; custom factories, fine-tuning and MJX randomise throughout)
        self.randomized = not (env_factory is None and cfg.randomize_after > 0)
        if meta is not None and not self.randomized:
            self.randomized = int(meta["global_step"]) // len(self.robot_names) >= cfg.randomize_after
        self.env = self._make_env()
        self.j_max, self.f_max = int(self.env.J_max), int(self.env.F_max)
        self.robot_index = np.asarray(self.env.robot_index)
        self.episode_steps = int(getattr(getattr(self.env, "cfg", None), "episode_steps", 1000))

        self.obs = self.env.reset()
        sample = jax.tree_util.tree_map(lambda x: np.asarray(x)[:2], self.obs)
        self.net_cfg = networks.budget_config(networks.NetworkConfig(arch=cfg.arch, layer_norm=cfg.layer_norm,
                                                                     init_temperature=cfg.init_temperature,
                                                                     decoder_readout=cfg.decoder_readout),
                                              sample, self.j_max, len(self.robots))
        self.net = networks.ActorCritic(self.net_cfg, j_max=self.j_max, num_robots=len(self.robots))
        init_key, self.key = jax.random.split(self.key)
        params = _jitted_init(self.net)(init_key, sample)
        self.optimizer, self.act, self.value, self.update, self.gae = learner_functions(self.net, cfg.ppo,
                                                                                         len(self.robots))
        self.state = ppo.TrainState(params, self.optimizer.init(params))
        if latest is not None:
            self.state, meta = load_checkpoint(latest, self.state)
            self.iteration = int(meta["iteration"])
            self.global_step = int(meta["global_step"])
            self.wall_time = float(meta.get("wall_time", 0.0))
            self.key = key_from_json(meta["jax_key"])
            self.lr_scale = float(meta.get("lr_scale", 1.0))
        self.policy_params = networks.policy_param_count(self.state.params)
        self.stats = {n: RobotStats() for n in self.robot_names}
        self.last_checkpoint_step = self.steps_per_robot
        self.resumed_from = latest

        self.run_dir.mkdir(parents=True, exist_ok=True)
        # (re)written on resume too: a resumed run may extend --steps or change --checkpoint-every
        write_yaml(self.run_dir / "config.yaml", self.config_record())
        self.csv = MetricsCSV(self.run_dir / "metrics.csv", self.robot_names,
                              resume_iteration=self.iteration if resume else None)
        self.tb = TensorBoard(self.run_dir / "tensorboard", purge_step=self.steps_per_robot if resume else None)
        self.env.set_global_step(self.steps_per_robot)

    def _make_env(self):
        seed = int(self.np_rng.integers(2**31 - 1))
        if self.randomized:
            return self._env_factory(self.robots, self.cfg, seed)
        return self._env_factory(self.robots, self.cfg, seed, randomize=False)

    def _start_randomization(self) -> None:
        """Rebuild the env with randomisation on (episodes in flight restart)."""
        self.close()
        self.randomized = True
        self.env = self._make_env()
        self.env.set_global_step(self.steps_per_robot)
        self.obs = self.env.reset()

    # ------------------------------------------------------------------ bookkeeping
    @property
    def steps_per_robot(self) -> int:
        return self.global_step // len(self.robot_names)

    @property
    def done(self) -> bool:
        return self.steps_per_robot >= self.cfg.steps

    def config_record(self) -> dict[str, Any]:
        env_cfg = getattr(self.env, "cfg", None)
        return {
            "train": self.cfg.to_dict(),
            "robots": [{"name": r.name, "morphology": r.morphology, "joints": len(r.joints)} for r in self.robots],
            "env": env_cfg.to_dict() if hasattr(env_cfg, "to_dict") else {},
            "network": {"arch": self.cfg.arch, "j_max": self.j_max, "f_max": self.f_max,
                        "num_robots": len(self.robots), "policy_params": self.policy_params,
                        "head_width": self.net_cfg.head_width, "padding_core": list(self.net_cfg.padding_core),
                        "layer_norm": self.net_cfg.layer_norm, "decoder_readout": self.net_cfg.decoder_readout},
        }

    def save(self) -> Path:
        meta = {
            "arch": self.cfg.arch,
            "robots": self.robot_names,
            "global_step": self.global_step,
            "steps_per_robot": self.steps_per_robot,
            "wall_time": self.wall_time,
            "jax_key": key_to_json(self.key),
            "lr_scale": self.lr_scale,
            "numpy_rng": self.np_rng.bit_generator.state,
            "config": self.cfg.to_dict(),
            "j_max": self.j_max,
            "f_max": self.f_max,
            "policy_params": self.policy_params,
            "saved_at": datetime.now().isoformat(timespec="seconds"),
        }
        path = save_checkpoint(self.ckpt_dir, self.iteration, self.state, meta, keep=self.cfg.keep_checkpoints)
        self.last_checkpoint_step = self.steps_per_robot
        self.write_curves()
        return path

    def write_curves(self) -> None:
        try:
            plot_curves(self.run_dir / "metrics.csv", self.run_dir / "curves.png", self.robot_names,
                        self.episode_steps)
        except Exception as exc:  # plotting must never kill a training run
            print(f"urma: warning: curves.png not written ({exc})")

    # ------------------------------------------------------------------ one iteration
    def collect(self):
        """T steps of all envs with the current policy. Returns the flat PPO batch + rollout stats."""
        import jax
        import jax.numpy as jnp

        from .descriptions import tabled_batch
        from .ppo import Batch

        T, B, gamma = self.cfg.rollout_steps, self.env.num_envs, self.cfg.ppo.gamma
        params = self.state.params
        obs_buf = jax.tree_util.tree_map(lambda x: np.empty((T,) + np.shape(x), np.asarray(x).dtype), self.obs)
        act_buf = np.empty((T, B, self.j_max), np.float32)
        logp_buf = np.empty((T, B), np.float32)
        val_buf = np.empty((T, B), np.float32)
        rew_buf = np.empty((T, B), np.float32)
        done_buf = np.empty((T, B), np.bool_)
        xy_frac = np.zeros(B)
        xy_term = np.zeros(B)
        term_sums: dict[str, float] = {}
        yaw_frac = np.zeros(B)
        episodes = 0
        obs = self.obs
        for t in range(T):
            self.key, k = jax.random.split(self.key)
            a, logp, v = self.act(params, obs, k)  # (tables do not pay off for one step's batch: measured)
            a, logp, v = np.asarray(a), np.asarray(logp), np.asarray(v)
            for buf, x in zip(obs_buf, obs):
                buf[t] = x
            res = self.env.step(a)
            info = res.info
            reward = np.asarray(res.reward, np.float32).copy()
            trunc = np.asarray(res.truncated, bool)
            term = np.asarray(res.terminated, bool)
            if trunc.any():
                final = info.get("final_obs")
                v_final = np.asarray(self.value(params, final)) if final is not None else v
                reward += gamma * np.where(trunc & ~term, v_final, 0.0).astype(np.float32)
            act_buf[t], logp_buf[t], val_buf[t], rew_buf[t], done_buf[t] = a, logp, v, reward, trunc | term
            if "xy_error" in info:
                xy_frac += np.exp(-np.asarray(info["xy_error"]) ** 2 / TRACKING_SIGMA)
            if "yaw_error" in info:
                yaw_frac += np.exp(-np.asarray(info["yaw_error"]) ** 2 / TRACKING_SIGMA)
            for name, val in info.get("reward_terms", {}).items():
                term_sums[name] = term_sums.get(name, 0.0) + float(np.mean(val))
                if name == "xy_velocity":
                    xy_term += np.asarray(val)
            if "done" in info:
                finished = np.flatnonzero(np.asarray(info["done"]))
                episodes += len(finished)
                ret, length = np.asarray(info["episode_return"]), np.asarray(info["episode_length"])
                for i in finished:
                    s = self.stats[self.robot_names[self.robot_index[i]]]
                    s.returns.append(float(ret[i]))
                    s.lengths.append(float(length[i]))
            obs = res.obs
        self.obs = obs
        last_value = self.value(params, obs)
        adv, ret = self.gae(jnp.asarray(rew_buf), jnp.asarray(val_buf), jnp.asarray(done_buf), last_value,
                            float(gamma), float(self.cfg.ppo.gae_lambda))
        flat = lambda x: x.reshape((T * B,) + x.shape[2:])  # noqa: E731
        batch = Batch(obs=jax.tree_util.tree_map(flat, obs_buf), actions=flat(act_buf), logp=flat(logp_buf),
                      advantages=flat(adv), returns=flat(ret), values=flat(val_buf))
        # the update sees each distinct description once (learn/descriptions.py)
        batch = jax.tree_util.tree_map(jnp.asarray, tabled_batch(batch))
        roll = {"xy_frac": xy_frac / T, "yaw_frac": yaw_frac / T, "xy_term": xy_term / T, "episodes": episodes,
                "terms": {k: v / T for k, v in term_sums.items()}, "reward": float(rew_buf.mean())}
        return batch, roll

    def iterate(self) -> dict[str, Any]:
        import jax

        from .ppo import learning_rate_at

        t0 = time.perf_counter()
        batch, roll = self.collect()
        t1 = time.perf_counter()
        lr = learning_rate_at(self.cfg.ppo, self.steps_per_robot, self.cfg.steps) * self.lr_scale
        self.key, k = jax.random.split(self.key)
        state, m = self.update(self.state, batch, lr, k)
        m = {name: float(v) for name, v in jax.device_get(m).items()}
        self.lr_scale = adapt_lr_scale(self.lr_scale, m.get("approx_kl", math.nan), self.cfg.ppo.adaptive_kl)
        m["lr_scale"] = self.lr_scale
        self.state = state
        t2 = time.perf_counter()
        self.iteration += 1
        self.global_step += self.cfg.batch_size
        self.wall_time += t2 - t0
        self.env.set_global_step(self.steps_per_robot)
        row = self._row(m, roll, t1 - t0, t2 - t1)
        if not self.randomized and self.steps_per_robot >= self.cfg.randomize_after:
            self._start_randomization()
        return row

    def _row(self, m, roll, t_roll, t_upd) -> dict[str, Any]:
        import jax

        row: dict[str, Any] = {
            "iteration": self.iteration, "global_step": self.global_step, "steps_per_robot": self.steps_per_robot,
            "wall_time": round(self.wall_time, 2), "steps_per_second": self.cfg.batch_size / max(t_roll + t_upd, 1e-9),
            "rollout_seconds": t_roll, "update_seconds": t_upd, "episodes": roll["episodes"],
            "randomized": int(self.randomized), **m,
        }
        temps = []
        for enc in ("joint_encoder", "foot_encoder"):
            p = self.state.params["params"]["actor"].get(enc) if self.cfg.arch == "urma" else None
            temps.append(float(np.exp(jax.device_get(p["log_temperature"]))) + 0.015 if p is not None else math.nan)
        row["temperature_joints"], row["temperature_feet"] = temps
        rets, lens, xys = [], [], []
        for r_i, name in enumerate(self.robot_names):
            s = self.stats[name]
            rows = self.robot_index == r_i
            row[f"return/{name}"] = _mean(s.returns)
            row[f"episode_length/{name}"] = _mean(s.lengths)
            row[f"xy_tracking_fraction/{name}"] = float(roll["xy_frac"][rows].mean())
            rets.append(row[f"return/{name}"])
            lens.append(row[f"episode_length/{name}"])
            xys.append(row[f"xy_tracking_fraction/{name}"])
        row["mean_return"] = float(np.nanmean(rets)) if not all(map(math.isnan, rets)) else math.nan
        row["mean_episode_length"] = float(np.nanmean(lens)) if not all(map(math.isnan, lens)) else math.nan
        row["episode_length_fraction"] = row["mean_episode_length"] / self.episode_steps
        row["xy_tracking_fraction"] = float(np.mean(xys))
        row["yaw_tracking"] = float(roll["yaw_frac"].mean())
        row["xy_tracking"] = float(roll["xy_term"].mean())
        row["step_reward"] = roll["reward"]
        for name, v in roll["terms"].items():
            row[f"reward/{name}"] = v
        return row

    # ------------------------------------------------------------------ the loop
    def train(self, progress=None, max_iterations: int | None = None) -> str:
        """Run until the step budget; returns "finished" or "interrupted" (a checkpoint is saved
        either way). ``progress(trainer, row)`` is called after every iteration."""
        previous = signal.getsignal(signal.SIGTERM)

        def on_term(signum, frame):
            raise KeyboardInterrupt

        try:
            signal.signal(signal.SIGTERM, on_term)
        except ValueError:  # not in the main thread
            previous = None
        status = "finished"
        n = 0
        try:
            while not self.done and (max_iterations is None or n < max_iterations):
                row = self.iterate()
                n += 1
                self.csv.append(row)
                self.tb.log(row, self.steps_per_robot)
                if progress is not None:
                    progress(self, row)
                if self.steps_per_robot - self.last_checkpoint_step >= self.cfg.checkpoint_every and not self.done:
                    self.save()
        except KeyboardInterrupt:
            status = "interrupted"
        finally:
            if previous is not None:
                signal.signal(signal.SIGTERM, previous)
        if status == "interrupted" or self.done or max_iterations is not None:
            self.save()
        self.tb.close()
        return status

    def close(self) -> None:
        close = getattr(self.env, "close", None)
        if close is not None:
            close()


LR_SCALE_MIN = 1e-2


def adapt_lr_scale(scale: float, kl: float, target: float) -> float:
    """KL-adaptive step size (as rsl_rl's "adaptive" schedule, but as a factor <= 1 on the annealed
    rate): divide by 1.5 when the iteration's approx KL exceeded 2 x ``target``, multiply by 1.5
    (up to 1) when it stayed below ``target`` / 2. ``target`` <= 0 keeps the factor at 1."""
    if target <= 0 or not math.isfinite(kl):
        return scale if target > 0 else 1.0
    if kl > 2.0 * target:
        return max(scale / 1.5, LR_SCALE_MIN)
    if kl < 0.5 * target:
        return min(scale * 1.5, 1.0)
    return scale


@functools.lru_cache(maxsize=8)
def learner_functions(net, ppo_cfg, num_robots: int | None = None):
    """(optimizer, act, value, update, gae) for a network and PPO config, built once per process
    so that a resumed or repeated run in the same process reuses the compiled functions.
    ``num_robots``: robots of the env (per-robot advantage normalisation; default the net's)."""
    import jax

    from . import ppo

    optimizer = ppo.make_optimizer(ppo_cfg)
    return (optimizer, ppo.make_act_fn(net), ppo.make_value_fn(net),
            ppo.make_update_fn(net, optimizer, ppo_cfg, num_robots), jax.jit(ppo.compute_gae, static_argnums=(4, 5)))


@functools.lru_cache(maxsize=8)
def _jitted_init(net):
    import jax

    return jax.jit(net.init)


def _default_env_factory(robots, cfg: TrainConfig, seed: int, randomize: bool = True):
    """The training env; ``randomize=False`` switches every randomisation group off
    (``TrainConfig.randomize_after``)."""
    try:
        from ..env import EnvConfig, MultiRobotEnv
    except ImportError as exc:
        raise UrmaError(f"the environment is not available ({exc})") from None
    make = EnvConfig if randomize else EnvConfig.unrandomized
    return MultiRobotEnv(robots, make(envs_per_robot=cfg.envs_per_robot, threads=cfg.env_threads,
                                      curriculum_scale=cfg.curriculum_scale), seed=seed)


def load_run_config(run_dir: Path) -> TrainConfig:
    path = Path(run_dir) / "config.yaml"
    data = load_yaml(path)
    if not isinstance(data, dict) or "train" not in data:
        raise UrmaError("not a run configuration (no 'train' section)", path=path)
    return TrainConfig.from_dict(data["train"])
