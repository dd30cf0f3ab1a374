"""The MJX backend: the multi-robot environment of cpu_env.py on MuJoCo MJX, as pure JAX.

``MjxMultiRobotEnv(robots, EnvConfig, seed)`` keeps the environment contract
(:class:`~urma_cli.env.types.BatchedEnv`, docs/ARCHITECTURE.md) on the host (``reset()``,
``step(actions)`` with numpy in and out), and also exposes the pure, jittable pieces the fully
jitted trainer (``urma_cli.learn.jax_trainer``) scans over: :meth:`MjxMultiRobotEnv.initial_state`
and :meth:`MjxMultiRobotEnv.step_fn`.

Physics (mjx_physics.py). Each robot is one ``mujoco.mjx`` model; its ``envs_per_robot``
environments are one ``jax.vmap`` batch of ``mjx.step`` with ``EnvConfig.substeps`` (4) steps in
a ``lax.scan``. Models differ in structure, so a step is a Python loop over robots at trace time
(one vmapped batch per robot inside one jitted function).

Task math. Observations, rewards, terminations, the composition of a step
(``task.actions_to_targets``, ``task.step_outcome``, ``task.observe``) and command resampling
are the functions of :mod:`urma_cli.env.task` called with ``xp=jax.numpy``, exactly as the CPU
env calls them with numpy. The step order is the CPU env's: actions -> (delay) -> ctrl ->
physics -> velocity-limit clip -> rewards/terminations -> pushes -> resets -> command and
parameter resampling -> observation.

Randomisation (choices where SPEC is silent, and the one deliberate difference from the CPU
backend). The ranges and the sampler are the CPU backend's (sampling.py, randomization.py): at
construction, ``MjxConfig.bank_size`` environments per robot are sampled on the host
(parameters, the per-environment MjModel copies after ``mj_setConst``, descriptions, and
initial states lifted to the floor; mjx_physics.RobotModel). The device keeps, per environment,
an index into this bank. "Resample the parameters" (probability from randomization.yaml per
step) and "reset to a random initial state" pick a uniformly random bank entry on the device
(independently for parameters and initial state). So the MJX backend draws from K parameter
sets and K initial states per robot rather than from the continuous ranges; K = 1024 by
default. With every randomisation group off, K = 1 and the physics model is not batched at all.

Unstable environments (NaN/inf or |qpos|, |qvel| above ``EnvConfig.unstable_threshold``) are
reset to the model's nominal state, terminated with reward 0 and counted, like on the CPU.
MuJoCo's own divergence reset has no MJX counterpart (MJX never resets by itself).

Truncated episodes: like the CPU env, the observation of the final state before the
automatic reset is returned (``StepOut.final_obs``, every row; ``info["final_obs"]`` on the
host when a row was truncated) for value bootstrapping.

Precision: JAX's default float32 (MuJoCo's C engine runs in float64); see
tests/env/test_mjx_parity.py for the measured agreement.
"""

from __future__ import annotations

from typing import Any, NamedTuple

import numpy as np

from urma_cli.errors import UrmaError
from urma_cli.registry import Robot

from . import task
from .config import MISSING, MODEL_GROUPS, EnvConfig, check_batch
from .cpu_physics import RobotPhysics
from .mjx_physics import MjxConfig, RobotModel, local_device, mjx_module
from .randomization import RandomizationSpec, observation_noise_rows
from .robot_table import batch_static, build_table, padded_sizes
from .types import Observation, StepResult, step_info

__all__ = ["EnvState", "MjxConfig", "MjxMultiRobotEnv", "RobotState", "StepOut"]


class RobotState(NamedTuple):
    """Dynamic state of one robot's ``n`` environments (every leaf has leading axis n)."""

    data: Any                 # mjx.Data batch
    pidx: Any                 # [n] int32 bank index of the parameters
    last_action: Any          # [n, J_max]
    command: Any              # [n, 3]
    contact: Any              # [n, F_max] bool
    air_time: Any             # [n, F_max]
    episode_step: Any         # [n] int32
    episode_return: Any       # [n]
    tracked_command: Any      # [n, 3] what the tracking reward follows (EnvConfig.reward_command_slew)


class EnvState(NamedTuple):
    robots: tuple             # RobotState per robot
    obs: Observation          # [B, ...] current observation


class StepOut(NamedTuple):
    reward: Any               # [B]
    terminated: Any           # [B] bool
    truncated: Any            # [B] bool
    done: Any                 # [B] bool
    episode_return: Any       # [B] (0 where not done)
    episode_length: Any       # [B] int32 (0 where not done)
    xy_error: Any
    yaw_error: Any
    unstable: Any             # [B] bool
    final_obs: Any            # Observation of the states before the automatic reset
    reward_terms: Any         # [B, 14] weighted terms in REWARD_TERMS order
    curriculum: Any           # [B] penalty factor used


def _bank_size(cfg: EnvConfig, mjx_cfg: MjxConfig) -> int:
    """K: ``bank_size`` when a group that changes parameters or initial states is on, else 1."""
    if mjx_cfg.bank_size < 1:
        raise UrmaError("MjxConfig.bank_size must be >= 1")
    randomised = any(cfg.group_on(g) for g in MODEL_GROUPS + ("delay", "initial_state"))
    return mjx_cfg.bank_size if randomised else 1


class MjxMultiRobotEnv:
    """Batched multi-embodiment locomotion environment on MuJoCo MJX (see module docs)."""

    def __init__(self, robots: list[Robot], cfg: EnvConfig | None = None, seed: int = 0,
                 mjx_cfg: MjxConfig | None = None):
        import jax

        self.cfg = cfg = cfg or EnvConfig()
        self.mjx_cfg = mjx_cfg = mjx_cfg or MjxConfig()
        check_batch(robots, cfg)
        K = _bank_size(cfg, mjx_cfg)
        self.robots = list(robots)
        n = cfg.envs_per_robot
        self.num_envs = B = n * len(self.robots)
        self.dt = cfg.dt
        # the robots' records and the randomisation sampler give the bank (K environments per robot)
        phys = [RobotPhysics(r, K, cfg.timestep, cfg.substeps, 1) for r in self.robots]
        tables = [build_table(r, ph) for r, ph in zip(self.robots, phys)]
        specs = [RandomizationSpec.from_robot(r, cfg) for r in self.robots]
        self.J_max, self.F_max, self.P_max = padded_sizes(tables)
        self.parts = [RobotModel(i, r, ph, t, sp, cfg, mjx_cfg, seed, self.J_max, self.F_max)
                      for i, (r, ph, t, sp) in enumerate(zip(self.robots, phys, tables, specs))]
        self.robot_index = np.repeat(np.arange(len(self.robots)), n).astype(np.int32)
        self._device_constants(tables, specs)
        self.global_step = np.zeros(B, np.float32)
        self._key = jax.random.key(seed)
        self._step_jit = jax.jit(self.step_fn)
        self._init_jit = jax.jit(self.initial_state)
        self.state: EnvState | None = None
        self.total_unstable = 0

    def _device_constants(self, tables, specs) -> None:
        """The padded per-row constants (task.TaskStatic), ids and noise/dropout rates as jnp arrays."""
        import jax.numpy as jnp

        n = self.cfg.envs_per_robot
        st = batch_static(tables, n, self.cfg.curriculum_scale)
        self.static = task.TaskStatic(
            joint_mask=jnp.asarray(st.joint_mask, bool), foot_real=jnp.asarray(st.foot_real, bool),
            foot_mask=jnp.asarray(st.foot_mask, bool), pair_left=jnp.asarray(st.pair_left, jnp.int32),
            pair_right=jnp.asarray(st.pair_right, jnp.int32), pair_mask=jnp.asarray(st.pair_mask, bool),
            coefficients=jnp.asarray(st.coefficients, jnp.float32),
            curriculum_steps=jnp.asarray(st.curriculum_steps, jnp.float32),
            nominal_height=jnp.asarray(st.nominal_height, jnp.float32),
            height_kind=jnp.asarray(st.height_kind, bool), min_height=jnp.asarray(st.min_height, jnp.float32))
        self._robot_id = jnp.asarray(self.robot_index, jnp.int32)
        self._morph_group = jnp.asarray(np.repeat([t.morph_group for t in tables], n), jnp.int32)
        scale, prob = observation_noise_rows(specs, n)
        self._noise_on = any(s.on("observation_noise") for s in specs)
        self._dropout_on = any(s.on("observation_dropout") for s in specs)
        self._noise_scale = jnp.asarray(scale, jnp.float32)
        self._drop_prob = jnp.asarray(prob, jnp.float32)

    # ------------------------------------------------------------------ contract API (host)
    @property
    def robot_names(self) -> list[str]:
        return [r.name for r in self.robots]

    def set_global_step(self, n) -> None:
        """Training steps per robot for the penalty curriculum (int, per-robot list or {name: steps})."""
        if isinstance(n, dict):
            vals = np.array([float(n.get(r.name, 0)) for r in self.robots])
        else:
            vals = np.broadcast_to(np.asarray(n, dtype=np.float64), (len(self.robots),))
        self.global_step = vals[self.robot_index].astype(np.float32)

    def curriculum(self) -> np.ndarray:
        """Current penalty factor min(t/T, 1) per environment (1 when EnvConfig.curriculum is off)."""
        return np.asarray(task.curriculum(np, self.cfg.curriculum, self.global_step,
                                          np.asarray(self.static.curriculum_steps)))

    def reset(self) -> Observation:
        import jax

        self._key, k = jax.random.split(self._key)
        self.state = self._init_jit(k)
        return _to_numpy(self.state.obs)

    def step(self, actions) -> StepResult:
        import jax

        if self.state is None:
            self.reset()
        a = np.asarray(actions, dtype=np.float32)
        if a.shape != (self.num_envs, self.J_max):
            raise UrmaError(f"actions must have shape [{self.num_envs}, {self.J_max}], got {list(a.shape)}")
        self._key, k = jax.random.split(self._key)
        self.state, out = self._step_jit(self.state, a, k, self.global_step)
        out = jax.device_get(out)
        info = step_info(weighted=out.reward_terms, xy_error=out.xy_error, yaw_error=out.yaw_error,
                         unstable=out.unstable, done=out.done, episode_return=out.episode_return,
                         episode_length=out.episode_length, curriculum=out.curriculum)
        self.total_unstable += info["unstable"]
        if np.asarray(out.truncated).any():
            info["final_obs"] = _to_numpy(out.final_obs)
        return StepResult(_to_numpy(self.state.obs), np.asarray(out.reward, np.float32),
                          np.asarray(out.terminated), np.asarray(out.truncated), info)

    def set_commands(self, command) -> None:
        """Overwrite the commands [B, 3] (or [3] for all rows) of the current state (tests,
        evaluation scripts); the current observation is recomputed with them. With
        ``reward_command_slew`` the tracking reward's copy then follows them at the rate limit."""
        import jax.numpy as jnp

        c = jnp.broadcast_to(jnp.asarray(np.asarray(command, np.float32)), (self.num_envs, 3))
        n = self.cfg.envs_per_robot
        parts = tuple(rs._replace(command=c[i * n:(i + 1) * n]) for i, rs in enumerate(self.state.robots))
        self.state = self._refresh_obs(self.state._replace(robots=parts))

    @property
    def joint_mask(self) -> np.ndarray:
        """[B, J_max] real joints (numpy; the CPU env's attribute of the same name)."""
        return np.asarray(self.static.joint_mask)

    @property
    def command(self) -> np.ndarray:
        """[B, 3] commands of the current state: a read-only copy (write them with
        :meth:`set_commands`; an in-place write raises instead of being lost)."""
        c = np.concatenate([np.asarray(rs.command) for rs in self.state.robots]) if self.state is not None \
            else np.zeros((self.num_envs, 3), np.float32)
        c.flags.writeable = False
        return c

    @property
    def tracked_command(self) -> np.ndarray:
        """[B, 3] the rate-limited copy of the commands the tracking reward follows
        (EnvConfig.reward_command_slew; the CPU env's attribute of the same name): a read-only copy."""
        c = np.concatenate([np.asarray(rs.tracked_command) for rs in self.state.robots])
        c.flags.writeable = False
        return c

    @property
    def episode_return(self) -> np.ndarray:
        """[B] return so far of every environment's current episode (read-only copy)."""
        r = np.concatenate([np.asarray(rs.episode_return) for rs in self.state.robots]) \
            if self.state is not None else np.zeros(self.num_envs, np.float32)
        r.flags.writeable = False
        return r

    def set_physics_state(self, row: int, qpos=None, qvel=None) -> None:
        """Overwrite the MuJoCo qpos / qvel of one environment row (tests, scripted evaluation);
        it is stepped from there at the next ``step`` (the observation is recomputed now)."""
        import jax.numpy as jnp

        if self.state is None:
            self.reset()
        i, k = self._row(row)
        d = self.state.robots[i].data
        if qpos is not None:
            d = d.replace(qpos=d.qpos.at[k].set(jnp.asarray(qpos, jnp.float32)))
        if qvel is not None:
            d = d.replace(qvel=d.qvel.at[k].set(jnp.asarray(qvel, jnp.float32)))
        parts = list(self.state.robots)
        parts[i] = parts[i]._replace(data=d)
        self.state = self._refresh_obs(self.state._replace(robots=tuple(parts)))

    def physics_state(self, row: int) -> tuple[np.ndarray, np.ndarray]:
        """(qpos, qvel) copies of one environment row."""
        if self.state is None:
            self.reset()
        i, k = self._row(row)
        d = self.state.robots[i].data
        return np.array(d.qpos[k]), np.array(d.qvel[k])

    def close(self) -> None:
        self.state = None

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def _row(self, row: int) -> tuple[int, int]:
        if not 0 <= int(row) < self.num_envs:
            raise UrmaError(f"row {row} is outside the {self.num_envs} environments")
        return int(self.robot_index[row]), int(row) - int(self.robot_index[row]) * self.cfg.envs_per_robot

    # ------------------------------------------------------------------ pure functions
    def initial_state(self, key) -> EnvState:
        """All environments reset (random bank entries when randomised). Jittable."""
        import jax
        import jax.numpy as jnp

        mjx = mjx_module()
        n, J, F = self.cfg.envs_per_robot, self.J_max, self.F_max
        parts = []
        keys = jax.random.split(key, 3 * len(self.parts) + 1)
        for i, p in enumerate(self.parts):
            kp, ki, kc = keys[3 * i:3 * i + 3]
            pidx = jax.random.randint(kp, (n,), 0, p.K, dtype=jnp.int32) if p.K > 1 else jnp.zeros(n, jnp.int32)
            d0 = mjx.make_data(p.mx, device=local_device())
            data = jax.tree_util.tree_map(lambda x: jnp.broadcast_to(x, (n,) + x.shape), d0)
            idx = jax.random.randint(ki, (n,), 0, p.K) if p.random_init else jnp.zeros(n, jnp.int32)
            data = data.replace(qpos=p.init_qpos[idx], qvel=p.init_qvel[idx])
            command = 2.0 * jax.random.uniform(kc, (n, 3)) - 1.0
            parts.append(RobotState(
                data=data, pidx=pidx, last_action=jnp.zeros((n, J)), command=command,
                contact=jnp.zeros((n, F), bool), air_time=jnp.zeros((n, F)),
                episode_step=jnp.zeros(n, jnp.int32), episode_return=jnp.zeros(n), tracked_command=command))
        state = EnvState(robots=tuple(parts), obs=None)
        return self._refresh_obs(state, keys[-1])

    def step_fn(self, state: EnvState, actions, key, global_step):
        """One policy step of every environment: ``(state, actions [B, J_max], key, global_step [B])
        -> (state, StepOut)``. Pure and jittable; finished rows are reset in the returned state."""
        import jax
        import jax.numpy as jnp

        cfg = self.cfg
        robots = state.robots
        prm = self._params(robots)
        params = task.SampledParams(*(prm[k] for k in task.SampledParams._fields))
        k_push, k_reset, k_cmd, k_par, k_obs, k_final = jax.random.split(key, 6)
        prev = task.TaskState(*(self._cat(getattr(rs, k) for rs in robots) for k in task.TaskState._fields))
        a, target = task.actions_to_targets(jnp, actions.astype(jnp.float32), self.static.joint_mask, params,
                                            prev.last_action)
        robots, phys, tr = self._physics(robots, prm, target)
        curriculum = task.curriculum(jnp, cfg.curriculum, global_step, self.static.curriculum_steps)
        out = task.step_outcome(jnp, self.static, params, phys, prev, a, curriculum, self.dt, cfg.episode_steps,
                                reward_clip=cfg.reward_clip, fall_penalty=cfg.fall_penalty,
                                reward_command_slew=cfg.reward_command_slew)
        done = out.done
        pre = self._split(robots, last_action=a, contact=out.contact, air_time=out.air_time)
        result = StepOut(reward=out.reward, terminated=out.terminated, truncated=out.truncated, done=done,
                         episode_return=jnp.where(done, out.episode_return, 0.0),
                         episode_length=jnp.where(done, out.episode_step, 0).astype(jnp.int32),
                         xy_error=out.xy_error, yaw_error=out.yaw_error, unstable=phys.unstable,
                         reward_terms=out.weighted, final_obs=self._observe(pre, tr, k_final),
                         curriculum=curriculum)
        # bookkeeping, pushes, resets, resampling (per robot)
        u_cmd = jax.random.uniform(k_cmd, (self.num_envs,))
        new_cmd = jax.random.uniform(jax.random.fold_in(k_cmd, 1), (self.num_envs, 3))
        reset_cmd = 2.0 * jax.random.uniform(jax.random.fold_in(k_cmd, 2), (self.num_envs, 3)) - 1.0
        command = jnp.where(done[:, None], reset_cmd, prev.command)
        nxt = task.TaskState(
            command=task.resample_commands(jnp, command, u_cmd, new_cmd, cfg.command_resample_prob),
            last_action=jnp.where(done[:, None], 0.0, a), air_time=jnp.where(done[:, None], 0.0, out.air_time),
            episode_step=jnp.where(done, 0, out.episode_step).astype(jnp.int32),
            episode_return=jnp.where(done, 0.0, out.episode_return),
            tracked_command=jnp.where(done[:, None], reset_cmd, out.tracked_command))
        contact = jnp.where(done[:, None], False, out.contact)
        robots = tuple(self._next_physics(i, p, rs, done, k_push, k_reset, k_par)
                       for i, (p, rs) in enumerate(zip(self.parts, robots)))
        parts = self._split(robots, contact=contact, **nxt._asdict())
        obs = self._observe(parts, self._trunk(parts), k_obs)
        return EnvState(robots=parts, obs=obs), result

    # ------------------------------------------------------------------ step pieces (traced)
    def _physics(self, robots, prm, target):
        """Physics of every robot to the PD targets [B, J_max]: (robots with the new data,
        task.PhysicsResult, the padded trunk/joint quantities of the new states)."""
        import jax.numpy as jnp

        J, F, n = self.J_max, self.F_max, self.cfg.envs_per_robot
        thr = self.cfg.unstable_threshold
        qd_prev = self._trunk(robots)["qd"]
        new, unstable, trunk_contact, n_col, tau_sq, contact = [], [], [], [], [], []
        for i, (p, rs) in enumerate(zip(self.parts, robots)):
            sl = slice(i * n, (i + 1) * n)
            d, cf, ct, cc, tau = p.physics(rs.data, rs.pidx, target[sl, :p.J])
            bad = ~(jnp.all(jnp.isfinite(d.qpos), axis=1) & jnp.all(jnp.isfinite(d.qvel), axis=1))
            bad = bad | (jnp.max(jnp.abs(jnp.nan_to_num(d.qpos, nan=0.0)), axis=1) > thr) | \
                (jnp.max(jnp.abs(jnp.nan_to_num(d.qvel, nan=0.0)), axis=1) > thr)
            # velocity limits (randomised): clip the joint velocities after the policy step
            vl = prm["velocity_limit"][sl, :p.J]
            qv = d.qvel.at[:, p.dadr].set(jnp.clip(d.qvel[:, p.dadr], -vl, vl))
            qpos = jnp.where(bad[:, None], p.qpos0[None], d.qpos)
            new.append(rs._replace(data=d.replace(qpos=qpos, qvel=jnp.where(bad[:, None], 0.0, qv))))
            unstable.append(bad)
            trunk_contact.append(ct)
            n_col.append(cc)
            tau_sq.append(jnp.pad(tau, ((0, 0), (0, J - p.J))))
            contact.append(jnp.pad(cf, ((0, 0), (0, F - cf.shape[1]))))
        robots = tuple(new)
        tr = self._trunk(robots)
        phys = task.PhysicsResult(
            q=tr["q"], qd=tr["qd"], qd_prev=qd_prev, trunk_pos=tr["pos"], trunk_quat=tr["quat"],
            lin_vel_world=tr["linw"], ang_vel=tr["ang"], contact=self._cat(contact),
            trunk_contact=self._cat(trunk_contact), n_collisions=self._cat(n_col), tau_sq=self._cat(tau_sq),
            unstable=self._cat(unstable))
        return robots, phys, tr

    def _next_physics(self, i: int, p: RobotModel, rs: RobotState, done, k_push, k_reset, k_par) -> RobotState:
        """Robot ``i`` after the step: a push, the reset of its finished rows (a random bank
        initial state) and the resampling of its parameters (a random bank entry)."""
        import jax
        import jax.numpy as jnp

        n = self.cfg.envs_per_robot
        d = rs.data
        kp_, kr_, ks_ = jax.random.fold_in(k_push, i), jax.random.fold_in(k_reset, i), jax.random.fold_in(k_par, i)
        if p.pushes is not None:
            d = _push(p, d, kp_, n)
        dn = done[i * n:(i + 1) * n]
        ridx = jax.random.randint(kr_, (n,), 0, p.K) if p.random_init else jnp.zeros(n, jnp.int32)
        d = d.replace(qpos=jnp.where(dn[:, None], p.init_qpos[ridx], d.qpos),
                      qvel=jnp.where(dn[:, None], p.init_qvel[ridx], d.qvel))
        pidx = rs.pidx
        if p.resample_params and p.K > 1:
            k1, k2 = jax.random.split(ks_)
            change = jax.random.uniform(k1, (n,)) < p.resample_prob
            pidx = jnp.where(change, jax.random.randint(k2, (n,), 0, p.K, dtype=jnp.int32), pidx)
        return rs._replace(data=d, pidx=pidx)

    def _split(self, robots, **fields) -> tuple:
        """``robots`` with the given [B, ...] fields cut into each robot's rows."""
        n = self.cfg.envs_per_robot
        return tuple(rs._replace(**{k: v[i * n:(i + 1) * n] for k, v in fields.items()})
                     for i, rs in enumerate(robots))

    def _refresh_obs(self, state: EnvState, key=None) -> EnvState:
        import jax

        if key is None:
            key = jax.random.key(0)
        return state._replace(obs=self._observe(state.robots, self._trunk(state.robots), key))

    def _cat(self, xs):
        import jax.numpy as jnp

        return jnp.concatenate(list(xs), axis=0)

    def _params(self, robots) -> dict:
        """Per-env parameters [B, ...] gathered from each robot's bank."""
        keys = self.parts[0].bank.keys()
        return {k: self._cat(p.bank[k][rs.pidx] for p, rs in zip(self.parts, robots)) for k in keys}

    def _trunk(self, robots) -> dict:
        """Padded joint and trunk quantities [B, ...] read from the mjx.Data of every robot."""
        import jax.numpy as jnp

        J = self.J_max
        out = {k: [] for k in ("q", "qd", "pos", "quat", "linw", "ang")}
        for p, rs in zip(self.parts, robots):
            qp, qv = rs.data.qpos, rs.data.qvel
            pad = ((0, 0), (0, J - p.J))
            out["q"].append(jnp.pad(qp[:, p.qadr], pad))
            out["qd"].append(jnp.pad(qv[:, p.dadr], pad))
            f, d = p.free_qadr, p.free_dadr
            out["pos"].append(qp[:, f:f + 3])
            quat = qp[:, f + 3:f + 7]
            out["quat"].append(quat / jnp.maximum(jnp.linalg.norm(quat, axis=1, keepdims=True), 1e-9))
            out["linw"].append(qv[:, d:d + 3])
            out["ang"].append(qv[:, d + 3:d + 6])
        return {k: self._cat(v) for k, v in out.items()}

    def _observe(self, robots, tr, key) -> Observation:
        import jax
        import jax.numpy as jnp

        B, J, F = self.num_envs, self.J_max, self.F_max
        prm = self._params(robots)
        k_noise, k_dj, k_df = jax.random.split(key, 3)
        noise = dropout = None
        if self._noise_on:
            noise = task.ObservationNoise(jax.random.uniform(k_noise, (B, 2 * J + 6)), self._noise_scale)
        if self._dropout_on:
            dropout = task.ObservationDropout(jax.random.uniform(k_dj, (B, J)), jax.random.uniform(k_df, (B, F)),
                                              self._drop_prob[:, :1], self._drop_prob[:, 1:])
        inputs = task.ObservationInputs(
            q=tr["q"], qd=tr["qd"], trunk_pos=tr["pos"], trunk_quat=tr["quat"], lin_vel_world=tr["linw"],
            ang_vel=tr["ang"], command=self._cat(rs.command for rs in robots),
            last_action=self._cat(rs.last_action for rs in robots), contact=self._cat(rs.contact for rs in robots),
            air_time=self._cat(rs.air_time for rs in robots), q_nominal=prm["q_nominal"],
            general_vector=prm["general_vec"])
        joint_obs, foot_obs, general, critic = task.observe(jnp, inputs, self.static, noise, dropout, MISSING)
        fin = lambda x: jnp.nan_to_num(x.astype(jnp.float32), nan=0.0, posinf=0.0, neginf=0.0)  # noqa: E731
        return Observation(
            joint_obs=fin(joint_obs), joint_desc=prm["joint_desc"].astype(jnp.float32),
            joint_mask=self.static.joint_mask, foot_obs=fin(foot_obs), foot_desc=prm["foot_desc"].astype(jnp.float32),
            foot_mask=self.static.foot_mask, general=fin(general), critic_general=fin(critic),
            robot_id=self._robot_id, morph_group=self._morph_group)


def _push(p: RobotModel, d, key, n: int):
    """Set or add a random horizontal trunk velocity (world frame) with the push probability."""
    import jax
    import jax.numpy as jnp

    g = p.pushes
    k1, k2, k3 = jax.random.split(key, 3)
    push = jax.random.uniform(k1, (n,)) < float(g.probability)
    lo, hi = g.velocity
    v = jax.random.uniform(k2, (n, 2), minval=lo, maxval=hi)
    modes = list(g.modes)
    pick = jnp.floor(jax.random.uniform(k3, (n,)) * len(modes)).astype(jnp.int32)
    is_add = jnp.asarray([m == "add" for m in modes])[jnp.clip(pick, 0, len(modes) - 1)]
    idx = p.free_dadr
    cur = d.qvel[:, idx:idx + 2]
    new = jnp.where(is_add[:, None], cur + v, v)
    return d.replace(qvel=d.qvel.at[:, idx:idx + 2].set(jnp.where(push[:, None], new, cur)))


def _to_numpy(obs: Observation) -> Observation:
    import jax

    return Observation(*[np.asarray(x) for x in jax.device_get(tuple(obs))])
