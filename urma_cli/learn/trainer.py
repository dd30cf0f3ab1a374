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
- Data parallelism over processes (``urma train --distributed``, learn/distributed.py):
  ``cfg.envs_per_robot`` is the global count; process ``k`` of ``P`` simulates its share of
  every robot's environments (``MultiRobotEnv(first_env=...)``), the update is one
  ``shard_map`` with averaged gradients and statistics, the rollout statistics are gathered
  into the one-process row order, and only process 0 writes the run folder. Minibatches are
  drawn per environment (ppo.py: ``T // minibatches`` steps of every environment), with one
  process or many.
"""

from __future__ import annotations

import functools
import math
import time
from collections import deque
from dataclasses import dataclass, field
from datetime import datetime
from pathlib import Path
from typing import Any

import jax
import jax.numpy as jnp
import numpy as np

from ..env import EnvConfig, MultiRobotEnv
from ..errors import UrmaError
from ..registry import load_robot
from ..yamlio import load_yaml, write_yaml
from . import distributed, networks, ppo
from .checkpoint import (
    key_from_json,
    key_to_json,
    list_checkpoints,
    load_checkpoint,
    newest_valid_checkpoint,
    read_meta,
    save_checkpoint,
)
from .config import TrainConfig
from .descriptions import tabled_batch
from .ppo import Batch, learning_rate_at
from .runlock import RunLock
from .runlog import MetricsCSV, TensorBoard, plot_curves
from .stop import STOP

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

    def __init__(self, cfg: TrainConfig, run_dir: Path, resume: bool = False, env_factory=None, env_wrapper=None):
        self.cfg = cfg
        self.run_dir = Path(run_dir)
        self.ckpt_dir = self.run_dir / "checkpoints"
        self.writer = jax.process_index() == 0
        # one writer per run folder (runlock.py); only process 0 writes in a multi-process run
        self.lock = RunLock(self.run_dir) if jax.process_index() == 0 else None
        try:
            self._setup(cfg, resume, env_factory, env_wrapper)
        except BaseException:
            self.close()
            raise

    def _setup(self, cfg: TrainConfig, resume: bool, env_factory, env_wrapper) -> None:
        """Everything ``__init__`` builds, in order (the order fixes the RNG draws and process agreement).
        ``env_factory`` replaces the default env (it then randomises throughout); ``env_wrapper``
        (env -> env, e.g. fine-tuning's FinetuneEnv) wraps every env the default factory builds,
        which keeps the randomize_after / randomize_ramp schedule."""
        self._check_options(cfg, resume)
        self.robot_names = list(cfg.robots)
        self.robots = [load_robot(n) for n in self.robot_names]
        self._env_factory = env_factory or _default_env_factory
        self._env_wrapper = env_wrapper
        self._reset_counters(cfg)
        latest, meta = self._find_resume_checkpoint(cfg) if resume else (None, None)
        # this process's share of every robot's environments (all of them in a one-process run;
        # a global env, sharded on devices, for subclasses with GLOBAL_ENV)
        sharded = jax.process_count() > 1 and not self.GLOBAL_ENV
        self._build_env(cfg, env_factory, meta, sharded)
        meta = self._build_learner(cfg, latest, meta, sharded)
        if latest is not None:
            self._restore_counters(meta)
        self.policy_params = networks.policy_param_count(self.state.params)
        self.stats = {n: RobotStats() for n in self.robot_names}
        self.last_checkpoint_step = self.steps_per_robot
        self.resumed_from = latest
        self._open_run_folder(resume)
        self.env.set_global_step(self.steps_per_robot)

    def _check_options(self, cfg: TrainConfig, resume: bool) -> None:
        """Refuse inconsistent options, options that differ between processes, and a new run in a used folder."""
        if cfg.rollout_steps < cfg.ppo.minibatches:
            raise UrmaError(f"--rollout-steps ({cfg.rollout_steps}) must be at least --minibatches "
                            f"({cfg.ppo.minibatches}): every minibatch holds steps of every environment")

        def check_new_run():
            if list_checkpoints(self.ckpt_dir) or (self.run_dir / "metrics.csv").is_file():
                raise UrmaError("run folder holds a run already; use --resume to continue it or choose another "
                                "--run-dir", path=self.run_dir)

        # the same command everywhere (physics threads may follow each machine's cores)
        distributed.check_same({**cfg.to_dict(), "env_threads": 0}, "training options")
        if not resume:
            distributed.agree(check_new_run)  # process 0 reads the folder, every process gets its answer

    def _reset_counters(self, cfg: TrainConfig) -> None:
        """Counters and RNG of a new run (overwritten on resume)."""
        self.iteration = 0
        self.global_step = 0
        self.wall_time = 0.0
        self.key = jax.random.key(cfg.seed)
        self.lr_scale = 1.0  # KL-adaptive factor on the annealed lr (ppo.adaptive_kl)
        self.np_rng = np.random.default_rng(cfg.seed)

    def _find_resume_checkpoint(self, cfg: TrainConfig) -> tuple[Path, dict]:
        """The newest readable checkpoint of the run and its metadata; restores the numpy RNG from it."""
        def find_checkpoint():
            if not list_checkpoints(self.ckpt_dir):
                raise UrmaError("no checkpoint to resume from", path=self.ckpt_dir)
            path = newest_valid_checkpoint(self.ckpt_dir, warn=lambda m: print(f"urma: warning: {m}"))
            if path is None:
                raise UrmaError("no checkpoint of the run is readable (every one is corrupt or incomplete)",
                                path=self.ckpt_dir)
            found = read_meta(path)
            if found.get("arch") != cfg.arch:
                raise UrmaError(f"checkpoint architecture is '{found.get('arch')}', not '{cfg.arch}'", path=path)
            if list(found.get("robots", [])) != self.robot_names:
                raise UrmaError(f"checkpoint was trained on {','.join(found.get('robots', []))}, "
                                f"not {','.join(self.robot_names)}", path=path)
            return {"path": str(path), "meta": found}

        # process 0 reads the folder; the others get the checkpoint's metadata (and later its state)
        found = distributed.agree(find_checkpoint)
        latest, meta = Path(found["path"]), found["meta"]
        self.np_rng.bit_generator.state = meta["numpy_rng"]
        return latest, meta

    def _build_env(self, cfg: TrainConfig, env_factory, meta: dict | None, sharded: bool) -> None:
        """This process's shard, the environment and its row bookkeeping."""
        procs = jax.process_count()
        self.shard = distributed.Shard(cfg.envs_per_robot, len(self.robot_names),
                                       jax.process_index() if sharded else 0, procs if sharded else 1)

        # randomisation starts after cfg.randomize_after steps per robot (only the default env
        # factory, wrapped or not, can leave it out; custom factories and MJX randomise throughout)
        start = int(meta["global_step"]) // len(self.robot_names) if meta is not None else 0  # steps per robot
        self.randomized = not (env_factory is None and cfg.randomize_after > 0) or start >= cfg.randomize_after
        # ... and, with --randomize-ramp, at strength 0 growing to 1 (the default env factory only)
        self.ramps = env_factory is None and cfg.randomize_ramp > 0
        self.strength = self.ramp_strength(start)
        self.env = self._make_env()
        self.j_max, self.f_max = int(self.env.J_max), int(self.env.F_max)
        self.local_robot_index = np.asarray(self.env.robot_index)
        # robot of each row of the whole run's env (what metrics.csv reports on)
        self.robot_index = self.shard.global_robot_index if sharded else self.local_robot_index
        self.env_ids = self.shard.env_ids() if sharded else np.arange(len(self.local_robot_index), dtype=np.int32)
        self._env_ids_dev = jax.numpy.asarray(self.env_ids)
        self._stop_all = False  # a stop request of any process (gathered every iteration)
        self.stop_signal = 0  # its signal number (distributed runs)
        self.episode_steps = int(getattr(getattr(self.env, "cfg", None), "episode_steps", 1000))

    def _build_learner(self, cfg: TrainConfig, latest: Path | None, meta: dict | None, sharded: bool) -> dict | None:
        """First observation, network, PPO functions and train state (resumed, broadcast); returns the metadata."""
        self.obs = self.env.reset()
        sample = jax.tree_util.tree_map(lambda x: np.asarray(x)[:2], self.obs)
        self.net_cfg = networks.budget_config(networks.NetworkConfig(arch=cfg.arch, layer_norm=cfg.layer_norm,
                                                                     init_temperature=cfg.init_temperature,
                                                                     decoder_readout=cfg.decoder_readout,
                                                                     std_head=cfg.std_head,
                                                                     desc_contrast=cfg.desc_contrast,
                                                                     actor_lin_vel=cfg.actor_lin_vel),
                                              sample, self.j_max, len(self.robots))
        self.net = networks.ActorCritic(self.net_cfg, j_max=self.j_max, num_robots=len(self.robots))
        init_key, self.key = jax.random.split(self.key)
        params = _jitted_init(self.net)(init_key, sample)
        self.optimizer, act, self.value, self.update, self.gae = learner_functions(self.net, cfg.ppo,
                                                                                    len(self.robots))
        # each environment's action noise from fold_in(key, its id in the whole run): a process's
        # share of the envs samples what the one-process run samples for them (ppo.action_noise)
        self.act = functools.partial(act, env_ids=self._env_ids_dev)
        self.state = ppo.TrainState(params, self.optimizer.init(params))
        if latest is not None and self.writer:
            self.state, meta = load_checkpoint(latest, self.state)
        if jax.process_count() > 1:  # process 0's parameters (initial or resumed) on every process
            self.state = jax.tree_util.tree_map(jax.numpy.asarray, distributed.broadcast_tree(self.state))
        self.dp = None
        if sharded:
            mesh = distributed.make_mesh()
            distributed.check_divisible(cfg.envs_per_robot, mesh)
            self.dp = _data_parallel(self.net, cfg.ppo, len(self.robots), mesh)
        return meta

    def _restore_counters(self, meta: dict) -> None:
        """Counters and the JAX key of the checkpoint resumed from."""
        self.iteration = int(meta["iteration"])
        self.global_step = int(meta["global_step"])
        self.wall_time = float(meta.get("wall_time", 0.0))
        self.key = key_from_json(meta["jax_key"])
        self.lr_scale = float(meta.get("lr_scale", 1.0))

    def _open_run_folder(self, resume: bool) -> None:
        """config.yaml, metrics.csv and TensorBoard on process 0; discarding sinks on the others."""
        if self.writer:
            self.run_dir.mkdir(parents=True, exist_ok=True)
            # (re)written on resume too: a resumed run may extend --steps or change --checkpoint-every
            write_yaml(self.run_dir / "config.yaml", self.config_record())
            self.csv = MetricsCSV(self.run_dir / "metrics.csv", self.robot_names,
                                  resume_iteration=self.iteration if resume else None)
            self.tb = TensorBoard(self.run_dir / "tensorboard", purge_step=self.steps_per_robot if resume else None)
        else:  # the other processes of a distributed run never write the run folder
            self.csv = self.tb = _Discard()

    GLOBAL_ENV = False  # True: the env is the whole run's on every process (MJX: sharded over devices)

    def _make_env(self):
        seed = int(self.np_rng.integers(2**31 - 1))  # the same on every process
        kw = {} if self.shard.count == 1 else {"shard": self.shard}
        if self.randomized:
            if self.ramps:
                kw["strength"] = self.strength
        else:
            kw["randomize"] = False
        env = self._env_factory(self.robots, self.cfg, seed, **kw)
        return env if self._env_wrapper is None else self._env_wrapper(env)

    def ramp_strength(self, steps_per_robot: int) -> float:
        """The randomisation strength at ``steps_per_robot`` (``randomize_ramp``: 0 at
        ``randomize_after``, 1 after ``randomize_ramp`` more steps; 1 without a ramp)."""
        if not self.ramps:
            return 1.0
        return float(np.clip((steps_per_robot - self.cfg.randomize_after) / self.cfg.randomize_ramp, 0.0, 1.0))

    def _start_randomization(self) -> None:
        """Rebuild the env with randomisation on (episodes in flight restart)."""
        self._close_env()
        self.randomized = True
        self.env = self._make_env()
        self.env.set_global_step(self.steps_per_robot)
        self.obs = self.env.reset()

    # ------------------------------------------------------------------ bookkeeping
    @property
    def steps_per_robot(self) -> int:
        return self.global_step // len(self.robot_names)

    @property
    def budget(self) -> int:
        """Steps per robot at which :meth:`train` stops."""
        return self.cfg.steps

    @property
    def done(self) -> bool:
        return self.steps_per_robot >= self.budget

    def config_record(self) -> dict[str, Any]:
        env_cfg = getattr(self.env, "cfg", None)
        return {
            "train": self.cfg.to_dict(),
            "robots": [{"name": r.name, "morphology": r.morphology, "joints": len(r.joints)} for r in self.robots],
            "env": env_cfg.to_dict() if hasattr(env_cfg, "to_dict") else {},
            "parallel": {"processes": distributed.process_count(), "envs_per_robot": self.cfg.envs_per_robot,
                         "envs_per_robot_per_process": self.shard.local_envs},
            "network": {"arch": self.cfg.arch, "j_max": self.j_max, "f_max": self.f_max,
                        "num_robots": len(self.robots), "policy_params": self.policy_params,
                        "head_width": self.net_cfg.head_width, "padding_core": list(self.net_cfg.padding_core),
                        "layer_norm": self.net_cfg.layer_norm, "decoder_readout": self.net_cfg.decoder_readout,
                        "std_head": self.net_cfg.std_head, "desc_contrast": self.net_cfg.desc_contrast,
                        "actor_lin_vel": self.net_cfg.actor_lin_vel},
        }

    def save(self) -> Path | None:
        if not self.writer:  # process 0 writes every checkpoint of a distributed run
            self.last_checkpoint_step = self.steps_per_robot
            return None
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
        """T steps of this process's envs with the current policy. Returns the flat PPO batch
        ([T, B] time-major) + rollout stats of the whole run's envs."""
        T, B, gamma = self.cfg.rollout_steps, self.env.num_envs, self.cfg.ppo.gamma
        params = self.state.params
        obs_buf = jax.tree_util.tree_map(lambda x: np.empty((T,) + np.shape(x), np.asarray(x).dtype), self.obs)
        act_buf = np.empty((T, B, self.j_max), np.float32)
        logp_buf = np.empty((T, B), np.float32)
        val_buf = np.empty((T, B), np.float32)
        rew_buf = np.empty((T, B), np.float32)
        done_buf = np.empty((T, B), np.bool_)
        ends = np.zeros((3, T, B))  # episode ends: done, return, length
        xy_frac = np.zeros(B)
        xy_term = np.zeros(B)
        term_sums: dict[str, float] = {}
        yaw_frac = np.zeros(B)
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
                ends[0, t] = np.asarray(info["done"])
                ends[1, t], ends[2, t] = np.asarray(info["episode_return"]), np.asarray(info["episode_length"])
            obs = res.obs
        self.obs = obs
        last_value = self.value(params, obs)
        adv, ret = self.gae(jnp.asarray(rew_buf), jnp.asarray(val_buf), jnp.asarray(done_buf), last_value,
                            float(gamma), float(self.cfg.ppo.gae_lambda))
        flat = rollout_rows
        batch = Batch(obs=jax.tree_util.tree_map(flat, obs_buf), actions=flat(act_buf), logp=flat(logp_buf),
                      advantages=flat(adv), returns=flat(ret), values=flat(val_buf))
        # the update sees each distinct description once (learn/descriptions.py)
        batch = tabled_batch(batch)
        names = sorted(term_sums)
        per_env = np.concatenate([ends.transpose(2, 0, 1).reshape(B, 3 * T), np.stack([xy_frac, yaw_frac, xy_term], 1)],
                                 axis=1)
        scalars = np.array([float(rew_buf.mean()), float(len(batch.joint_desc_table)), float(STOP.signum or 0)]
                           + [term_sums[n] for n in names])
        if self.shard.count > 1:  # every process's statistics, in the one-process row order
            per_env, gathered = distributed.allgather_rows(per_env, scalars, self.shard)
            scalars = gathered.mean(axis=0)
            self._stop_all = bool(gathered[:, 2].any())
            self.stop_signal = int(gathered[:, 2].max())  # the exit code of a process that got none
            batch = distributed.pad_tables(batch, int(gathered[:, 1].max()))
        else:
            self._stop_all = STOP.requested
        ends = per_env[:, :3 * T].reshape(-1, 3, T).transpose(1, 2, 0)  # [3, T, B of the run]
        for t, i in zip(*np.nonzero(ends[0])):  # in time, then row order
            s = self.stats[self.robot_names[self.robot_index[i]]]
            s.returns.append(float(ends[1, t, i]))
            s.lengths.append(float(ends[2, t, i]))
        roll = {"xy_frac": per_env[:, 3 * T] / T, "yaw_frac": per_env[:, 3 * T + 1] / T,
                "xy_term": per_env[:, 3 * T + 2] / T, "episodes": int(ends[0].sum()),
                "terms": {n: float(v) / T for n, v in zip(names, scalars[3:])}, "reward": float(scalars[0])}
        return batch, roll

    def iterate(self) -> dict[str, Any]:
        t0 = time.perf_counter()
        batch, roll = self.collect()
        t1 = time.perf_counter()
        lr = learning_rate_at(self.cfg.ppo, self.steps_per_robot, self.cfg.steps) * self.lr_scale
        self.key, k = jax.random.split(self.key)
        if self.dp is not None:  # one shard_map over every process's devices (distributed.py)
            state, m = self.dp.update(self.state, batch, lr, k, self.env_ids)
        else:
            state, m = self.update(self.state, jax.tree_util.tree_map(jnp.asarray, batch), lr, k, self._env_ids_dev)
            m = {name: float(v) for name, v in jax.device_get(m).items()}
        t2 = self._keep_update(state, m, batch, t0)
        self.lr_scale = adapt_lr_scale(self.lr_scale, m.get("approx_kl", math.nan), self.cfg.ppo.adaptive_kl)
        m["lr_scale"] = self.lr_scale
        row = self._row(m, roll, t1 - t0, t2 - t1)
        strength = self.ramp_strength(self.steps_per_robot)
        if not self.randomized and self.steps_per_robot >= self.cfg.randomize_after:
            self.strength = strength
            self._start_randomization()
        elif self.randomized and strength != self.strength:  # only with a ramp
            self.strength = strength
            self.env.set_randomization_strength(strength)
        return row

    def _keep_update(self, state, m: dict[str, float], batch, t0: float) -> float:
        """Keep an iteration's updated state (after :meth:`_check_finite`) and count its samples
        and time; returns the iteration's end time."""
        self._check_finite(m, state, batch)
        self.state = state
        t2 = time.perf_counter()
        self.iteration += 1
        self.global_step += self.cfg.batch_size
        self.wall_time += t2 - t0
        self.env.set_global_step(self.steps_per_robot)
        return t2

    def _check_finite(self, m: dict[str, float], state, batch) -> None:
        """Stop at the first non-finite loss, gradient or parameter, before it is kept: the run
        folder keeps its last finite checkpoint. Names the robots whose rollout data (rewards,
        observations) was non-finite, if any."""
        bad = [k for k in ("loss", "grad_norm") if not math.isfinite(m.get(k, 0.0))]
        if not bool(_all_finite(state.params)):
            bad.append("parameters")
        if not bad:
            return
        robots = self._robots_with_nonfinite_data(batch)
        where = (f"non-finite rollout data from {', '.join(robots)}" if robots else
                 "the rollout data was finite: the update itself diverged (try a lower --learning-rate)")
        ckpts = list_checkpoints(self.ckpt_dir)
        kept = f"the last finite checkpoint is {ckpts[-1]}" if ckpts else "no checkpoint was written"
        raise UrmaError(f"training stopped: non-finite {', '.join(bad)} in iteration {self.iteration + 1} "
                        f"({where}); {kept}", path=self.run_dir)

    def _robots_with_nonfinite_data(self, batch) -> list[str]:
        if batch is None:  # the fused MJX iteration keeps its rollout on the device
            return []
        rows_ok = np.isfinite(np.asarray(batch.advantages)) & np.isfinite(np.asarray(batch.returns))
        for x in jax.tree_util.tree_leaves(batch.obs):
            x = np.asarray(x)
            if x.ndim >= 1 and x.shape[0] == rows_ok.shape[0] and np.issubdtype(x.dtype, np.floating):
                rows_ok &= np.isfinite(x.reshape(x.shape[0], -1)).all(axis=1)
        env_of_row = np.arange(rows_ok.shape[0]) % len(self.local_robot_index)  # rows are [T, B] flattened
        bad_envs = np.unique(env_of_row[~rows_ok])
        return sorted({self.robot_names[self.local_robot_index[e]] for e in bad_envs})

    def _row(self, m, roll, t_roll, t_upd) -> dict[str, Any]:
        row: dict[str, Any] = {
            "iteration": self.iteration, "global_step": self.global_step, "steps_per_robot": self.steps_per_robot,
            "wall_time": round(self.wall_time, 2), "steps_per_second": self.cfg.batch_size / max(t_roll + t_upd, 1e-9),
            "rollout_seconds": t_roll, "update_seconds": t_upd, "episodes": roll["episodes"],
            "randomized": self.strength if self.randomized else 0.0, **m,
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
        either way). ``progress(trainer, row)`` is called after every iteration. Ctrl-C and
        SIGTERM stop after the running iteration (stop.py); ``STOP.exit_code`` says which."""
        status = "finished"
        n = 0
        start_iteration = self.iteration
        with STOP.catching():
            try:
                # a distributed run stops when any process was asked to, after the same iteration
                while not self.done and (max_iterations is None or n < max_iterations) and not self._stop_requested():
                    row = self.iterate()
                    n += 1
                    self.csv.append(row)
                    self.tb.log(row, self.steps_per_robot)
                    if progress is not None:
                        progress(self, row)
                    if self.steps_per_robot - self.last_checkpoint_step >= self.cfg.checkpoint_every and not self.done:
                        self.save()
                if self._stop_requested():
                    status = "interrupted"
            except KeyboardInterrupt:  # a second Ctrl-C, or a caller without STOP.catching
                status = "interrupted"
            except distributed.PeerFailure as exc:  # keep what the run learnt until the last full iteration
                saved = self.save() if self.writer and self.iteration > start_iteration else None
                self.tb.close()
                kept = (f"saved {saved}" if saved is not None else
                        "the run folder keeps its last checkpoint" if self.writer else "process 0 keeps the run")
                raise distributed.PeerFailure(f"{exc}; {kept}; resume with --resume") from None
            if self.writer and (self.iteration > start_iteration or not list_checkpoints(self.ckpt_dir)):
                self.save()
        self.tb.close()
        return status

    def _stop_requested(self) -> bool:
        """Ctrl-C / SIGTERM here, or (distributed) on any process as of the last iteration's gather."""
        return STOP.requested if distributed.process_count() == 1 else self._stop_all

    def close(self) -> None:
        """Close the env and give the run folder's lock back."""
        self._close_env()
        self.release()

    def _close_env(self) -> None:
        close = getattr(getattr(self, "env", None), "close", None)
        if close is not None:
            close()

    def release(self) -> None:
        if self.lock is not None:
            self.lock.release()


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
    optimizer = ppo.make_optimizer(ppo_cfg)
    return (optimizer, ppo.make_act_fn(net), ppo.make_value_fn(net),
            ppo.make_update_fn(net, optimizer, ppo_cfg, num_robots), jax.jit(ppo.compute_gae, static_argnums=(4, 5)))


@functools.lru_cache(maxsize=8)
def _data_parallel(net, ppo_cfg, num_robots: int, mesh):
    """The update as one ``shard_map`` over ``mesh`` (learn/distributed.py), built once per process."""
    body = ppo.make_update_fn(net, ppo.make_optimizer(ppo_cfg), ppo_cfg, num_robots, axis_name=distributed.ENV_AXIS)
    return distributed.DataParallel(body, mesh)


class _Discard:
    """metrics.csv / tensorboard of the processes that do not write (distributed runs)."""

    def append(self, *args, **kw) -> None:
        pass

    def log(self, *args, **kw) -> None:
        pass

    def close(self) -> None:
        pass


def rollout_rows(x):
    """``[T, B, ...]`` rollout buffer -> ``[T * B, ...]`` PPO batch rows (time-major), the row order
    of :meth:`Trainer.collect`'s batch."""
    return np.asarray(x).reshape((-1,) + np.shape(x)[2:])


def _all_finite(tree) -> bool:
    return _jitted_all_finite()(tree)


@functools.lru_cache(maxsize=1)
def _jitted_all_finite():
    return jax.jit(lambda tree: jnp.all(jnp.stack([jnp.all(jnp.isfinite(x)) for x in jax.tree_util.tree_leaves(tree)])))


# XLA options for compiling the network's initialisation: it runs once, and its compile is
# mostly the random-number generation of each parameter (one threefry per layer); without the
# backend's optimisations that compile takes about half as long (55 normal draws of URMA's
# layer shapes on 2 cores: 10.2 s -> 5.6 s; the run itself 0.05 -> 0.3 s).
INIT_COMPILER_OPTIONS = {"xla_backend_optimization_level": 0}


@functools.lru_cache(maxsize=8)
def _jitted_init(net):
    return jax.jit(net.init, compiler_options=INIT_COMPILER_OPTIONS)


def _default_env_factory(robots, cfg: TrainConfig, seed: int, randomize: bool = True, shard=None,
                         strength: float = 1.0):
    """The training env; ``randomize=False`` switches every randomisation group off
    (``TrainConfig.randomize_after``), else the run's ``randomize_groups`` are on (all by
    default); ``strength`` narrows the ranges (``randomize_ramp``); ``shard``
    (distributed.Shard): this process's share."""
    make = EnvConfig if randomize else EnvConfig.unrandomized
    n, first = (cfg.envs_per_robot, 0) if shard is None else (shard.local_envs, shard.first_env)
    options = {**cfg.env_options(), **(cfg.randomized_env_options() if randomize else {}), "envs_per_robot": n}
    return MultiRobotEnv(robots, make(threads=cfg.env_threads, randomization_strength=strength, **options),
                         seed=seed, first_env=first)


def load_run_config(run_dir: Path) -> TrainConfig:
    path = Path(run_dir) / "config.yaml"
    data = load_yaml(path)
    if not isinstance(data, dict) or "train" not in data:
        raise UrmaError("not a run configuration (no 'train' section)", path=path)
    return TrainConfig.from_dict(data["train"], path=path)
