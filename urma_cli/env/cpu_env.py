"""``MultiRobotEnv``: the CPU backend, every robot's environments in one batched object on
MuJoCo's C engine (docs/ARCHITECTURE.md; the contract is :class:`~urma_cli.env.types.BatchedEnv`).

Rows are grouped by robot (``envs_per_robot`` rows each, in the order of ``robots``); joints and
feet are padded to ``J_max`` / ``F_max``. One step:

1. actions [B, J_max] (NaN -> 0, clipped to +-10, padding ignored), optional 1-step delay;
   ``ctrl = q_nominal + sigma_a * a + joint_offset`` (seen nominal and sigma_a, unseen offset);
2. physics: consecutive ``mujoco.rollout`` calls, one per robot (4 substeps, one persistent
   thread pool), see cpu_physics;
3. joint velocity limits (randomised) are enforced by clipping the joint velocities after the
   policy step (MuJoCo has no joint velocity limit);
4. task math from :mod:`urma_cli.env.task` over the padded arrays (``actions_to_targets`` before
   the physics, ``step_outcome`` after it, ``observe``; the MJX env calls the same functions):
   rewards, terminations, tracking errors; unstable environments (NaN, huge values, MuJoCo's own reset) are
   terminated with reward 0, counted in ``info['unstable']`` and reset; nothing non-finite
   leaves the env;
5. pushes (set or add a random trunk velocity) act on the state for the next step;
6. finished rows are reset (random initial state, new command); commands and randomisation
   are resampled with their per-step probabilities; the observation is assembled (noise,
   dropout) and returned.

Every random number comes from the stream of the environment row it is for (streams.py:
counter-based, keyed by the seed, the robot's name and the environment's index among that
robot's environments), and the physics of a row depends on nothing but that row and is
independent of thread scheduling. So the same seed and actions give the same observations,
and an environment behaves the same in any batch and beside any other robots:
``first_env=k * n`` builds exactly rows ``[k * n, (k + 1) * n)`` of each robot of the env with
``P * n`` environments per robot (process ``k``'s share in a data-parallel run,
urma_cli/learn/distributed.py).
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

import descriptors
from urma_cli.errors import UrmaError
from urma_cli.registry import Robot

from . import task
from .config import MISSING, EnvConfig, check_batch
from .cpu_physics import RobotPhysics, Stepper
from .randomization import RandomizationSpec, observation_noise_rows
from .robot_table import RobotTable, batch_static, build_table, padded_sizes
from .sampling import initial_states, model_randomized, sample_environments
from .streams import EnvStreams, robot_key
from .types import Observation, StepResult, step_info


class _Slot:
    """One robot inside the batch: its rows, physics, static table and randomisation spec."""

    def __init__(self, index: int, robot: Robot, rows: slice, physics: RobotPhysics, table: RobotTable,
                 spec: RandomizationSpec):
        self.index, self.robot, self.rows, self.phys, self.table, self.spec = index, robot, rows, physics, table, spec
        self.J, self.F = table.J, table.F
        self.model_randomized = model_randomized(spec)
        if self.model_randomized:
            physics.make_per_env_models()


class MultiRobotEnv:
    """Batched multi-embodiment locomotion environment on MuJoCo's C engine."""

    def __init__(self, robots: list[Robot], cfg: EnvConfig | None = None, seed: int = 0, first_env: int = 0):
        """``first_env``: the rows of each robot are its environments ``first_env`` ..
        ``first_env + envs_per_robot - 1`` (their random streams; a process's share of a larger env)."""
        self.cfg = cfg = cfg or EnvConfig()
        check_batch(robots, cfg, first_env)
        self.robots = list(robots)
        self.dt = cfg.dt
        n = cfg.envs_per_robot
        self.num_envs = n * len(robots)
        self.first_env = int(first_env)
        # one random stream per row, keyed by (seed, robot name, environment index of that robot)
        self.streams = EnvStreams(seed, np.repeat([robot_key(r.name) for r in robots], n),
                                  first_env + np.tile(np.arange(n), len(robots)))
        self._all = self.streams.rows()
        self._stepper = Stepper(cfg.num_threads)
        self.slots: list[_Slot] = []
        for i, r in enumerate(robots):
            phys = RobotPhysics(r, n, cfg.timestep, cfg.substeps, cfg.num_threads)
            self.slots.append(_Slot(i, r, slice(i * n, (i + 1) * n), phys, build_table(r, phys),
                                    RandomizationSpec.from_robot(r, cfg)))
        tables = [s.table for s in self.slots]
        self.J_max, self.F_max, self.P_max = padded_sizes(tables)
        self.robot_index = np.repeat(np.arange(len(robots)), n).astype(np.int32)
        self.morph_group = np.repeat([t.morph_group for t in tables], n).astype(np.int32)
        self.static = st = batch_static(tables, n, cfg.curriculum_scale)
        # the static padded tables under their own names (readable contract attributes)
        self.joint_mask, self.foot_real, self.foot_mask = st.joint_mask, st.foot_real, st.foot_mask
        self.pair_left, self.pair_right, self.pair_mask = st.pair_left, st.pair_right, st.pair_mask
        self.coefficients, self.curriculum_steps = st.coefficients, st.curriculum_steps
        self.nominal_height, self.height_kind, self.min_height = st.nominal_height, st.height_kind, st.min_height
        self.global_step = np.zeros(self.num_envs)
        self._noise_rows()
        self._init_arrays()
        for s in self.slots:
            self._resample_parameters(s, np.arange(n))
        self._obs: Observation | None = None

    def _init_arrays(self) -> None:
        """The per-env sampled parameters and the dynamic state (padded, zero until sampled)."""
        B, J, F = self.num_envs, self.J_max, self.F_max
        self.q_nominal = np.zeros((B, J))
        self.sigma_a = np.zeros(B)
        self.joint_offset = np.zeros((B, J))
        self.range_lo = np.zeros((B, J))
        self.range_hi = np.zeros((B, J))
        self.velocity_limit = np.full((B, J), np.inf)
        self.delay = np.zeros(B, bool)
        self.joint_desc = np.zeros((B, J, descriptors.JOINT_DIM), np.float32)
        self.foot_desc = np.zeros((B, F, descriptors.FOOT_DIM), np.float32)
        self.general_vec = np.zeros((B, descriptors.GENERAL_DIM))
        self.q = np.zeros((B, J))
        self.qd = np.zeros((B, J))
        self.trunk_qpos = np.zeros((B, 7))     # free joint: position, quaternion (w, x, y, z)
        self.trunk_qvel = np.zeros((B, 6))     # free joint: linear velocity (world), angular (trunk)
        self.trunk_qpos[:, 3] = 1.0
        self.trunk_pos, self.trunk_quat = self.trunk_qpos[:, :3], self.trunk_qpos[:, 3:7]   # views
        self.lin_vel_world, self.ang_vel = self.trunk_qvel[:, :3], self.trunk_qvel[:, 3:6]
        self.last_action = np.zeros((B, J))
        self.command = np.zeros((B, 3))
        self.tracked_command = np.zeros((B, 3))   # what the tracking reward follows (reward_command_slew)
        self.contact = np.zeros((B, F), bool)
        self.air_time = np.zeros((B, F))
        self.episode_step = np.zeros(B, np.int64)
        self.episode_return = np.zeros(B)
        self.total_unstable = 0

    # ------------------------------------------------------------------ public API
    @property
    def robot_names(self) -> list[str]:
        return [r.name for r in self.robots]

    @property
    def stepper(self) -> Stepper:
        """The physics thread pool (benchmarks step raw batches on the same threads)."""
        return self._stepper

    def set_global_step(self, n) -> None:
        """Training steps per robot for the penalty curriculum: an int (same for all robots),
        a sequence with one value per robot, or a {robot name: steps} mapping."""
        if isinstance(n, dict):
            vals = np.array([float(n.get(r.name, 0)) for r in self.robots])
        else:
            vals = np.broadcast_to(np.asarray(n, dtype=np.float64), (len(self.robots),))
        self.global_step = vals[self.robot_index]

    def curriculum(self) -> np.ndarray:
        """Current penalty factor min(t/T, 1) per environment (1 when EnvConfig.curriculum is off)."""
        return task.curriculum(np, self.cfg.curriculum, self.global_step, self.curriculum_steps)

    def reset(self) -> Observation:
        """Reset every environment; returns the first observation."""
        self._reset_rows(np.ones(self.num_envs, bool))
        self._obs = self._observe()
        return self._obs

    def step(self, actions) -> StepResult:
        cfg, B, J = self.cfg, self.num_envs, self.J_max
        if self._obs is None:
            self.reset()
        a = np.asarray(actions, dtype=np.float64)
        if a.shape != (B, J):
            raise UrmaError(f"actions must have shape [{B}, {J}], got {list(a.shape)}")
        params = task.SampledParams(self.q_nominal, self.sigma_a, self.joint_offset, self.range_lo, self.range_hi,
                                    self.delay)
        a, target = task.actions_to_targets(np, a, self.joint_mask, params, self.last_action)
        phys = self._physics(target)
        prev = task.TaskState(self.command, self.last_action, self.air_time, self.episode_step, self.episode_return,
                              self.tracked_command)
        out = task.step_outcome(np, self.static, params, phys, prev, a, self.curriculum(), self.dt, cfg.episode_steps,
                                reward_clip=cfg.reward_clip, fall_penalty=cfg.fall_penalty,
                                reward_command_slew=cfg.reward_command_slew)
        info = step_info(weighted=out.weighted, xy_error=out.xy_error, yaw_error=out.yaw_error,
                         unstable=phys.unstable, done=out.done,
                         episode_return=out.episode_return, episode_length=out.episode_step,
                         curriculum=out.curriculum)
        self.total_unstable += info["unstable"]
        # bookkeeping for the next step
        self.last_action, self.contact, self.air_time = a, out.contact, out.air_time
        self.episode_step, self.episode_return = out.episode_step, out.episode_return
        self.tracked_command[:] = out.tracked_command   # a copy: out's may be self.command itself
        if out.truncated.any():
            # observation of the final states before the automatic reset (value bootstrapping)
            info["final_obs"] = self._observe()
        self._push()
        if out.done.any():
            self._reset_rows(out.done)
        self._resample(B)
        self._obs = self._observe()
        return StepResult(self._obs, out.reward.astype(np.float32), out.terminated, out.truncated, info)

    def set_randomization_strength(self, strength: float) -> None:
        """Move every robot's randomisation towards its nominal values (``strength`` 0) or out to
        the file's full ranges (1); randomization.py's module docs. Pushes, initial states, noise
        and dropout follow at once, the parameters of an environment when it next resamples them
        (``resample_probability`` per step)."""
        self.cfg = replace(self.cfg, randomization_strength=float(strength))
        check_batch(self.robots, self.cfg, self.first_env)
        for s in self.slots:
            s.spec = RandomizationSpec.from_robot(s.robot, self.cfg)
        self._noise_rows()

    def _noise_rows(self) -> None:
        """Observation noise scales [B, 4] (q, qdot, ang vel, gravity) and dropout probabilities [B, 2]."""
        self._noise_scale, self._drop_prob = observation_noise_rows([s.spec for s in self.slots],
                                                                    self.cfg.envs_per_robot)
        self._noise_any = bool(self._noise_scale.any())
        self._dropout_any = bool(self._drop_prob.any())

    def set_commands(self, command) -> None:
        """Overwrite the commands [B, 3] (or [3] for all rows) used from the next step on (the
        interface shared with the MJX backend; the current observation is not recomputed). With
        ``reward_command_slew`` the tracking reward's copy then follows them at the rate limit."""
        self.command[:] = np.asarray(command, dtype=np.float64)

    def set_physics_state(self, row: int, qpos=None, qvel=None) -> None:
        """Overwrite the MuJoCo qpos / qvel of one environment row (tests, scripted evaluation).
        The change takes effect at the next ``step``; observations are not recomputed."""
        s = self.slots[int(self.robot_index[row])]
        k = row - s.rows.start
        ph = s.phys
        if qpos is not None:
            ph.state[k, ph.qpos_i:ph.qpos_i + ph.nq] = qpos
        if qvel is not None:
            ph.state[k, ph.qvel_i:ph.qvel_i + ph.nv] = qvel

    def physics_state(self, row: int) -> tuple[np.ndarray, np.ndarray]:
        """(qpos, qvel) copies of one environment row."""
        s = self.slots[int(self.robot_index[row])]
        k = row - s.rows.start
        ph = s.phys
        return (ph.state[k, ph.qpos_i:ph.qpos_i + ph.nq].copy(), ph.state[k, ph.qvel_i:ph.qvel_i + ph.nv].copy())

    def close(self) -> None:
        if self._stepper is not None:
            self._stepper.close()
            self._stepper = None

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    # ------------------------------------------------------------------ internals
    def _physics(self, target: np.ndarray) -> task.PhysicsResult:
        """Step every robot's physics to the PD targets [B, J_max]; unstable rows are reset to
        the nominal state, joint velocities clipped to their (randomised) limits."""
        B = self.num_envs
        qd_prev = self.qd.copy()
        unstable = np.zeros(B, bool)
        trunk_contact = np.zeros(B, bool)
        n_col = np.zeros(B)
        tau_sq = np.zeros((B, self.J_max))
        contact = np.zeros((B, self.F_max), bool)
        for s in self.slots:
            s.phys.prepare(target[s.rows, :s.J])
        self._stepper.run([s.phys for s in self.slots], self.cfg.substeps)
        for s in self.slots:
            ph, rows = s.phys, s.rows
            ph.finish()
            bad = ph.unstable(self.cfg.unstable_threshold)
            if bad.any():
                ph.state[bad] = ph.state0
            self._read_state(s)
            foot_c, trunk_c, ncol, tsq = ph.contacts()
            if s.F:
                contact[rows, :s.F] = foot_c
            trunk_contact[rows] = trunk_c
            n_col[rows] = ncol
            tau_sq[rows, :s.J] = tsq
            unstable[rows] = bad
        # joint velocity limits
        over = np.abs(self.qd) > self.velocity_limit
        if over.any():
            self.qd = np.clip(self.qd, -self.velocity_limit, self.velocity_limit)
            for s in self.slots:
                if over[s.rows, :s.J].any():
                    s.phys.state[:, s.phys.qvel_i + s.phys.dadr] = self.qd[s.rows, :s.J]
        return task.PhysicsResult(
            q=self.q, qd=self.qd, qd_prev=qd_prev, trunk_pos=self.trunk_pos, trunk_quat=self.trunk_quat,
            lin_vel_world=self.lin_vel_world, ang_vel=self.ang_vel, contact=contact, trunk_contact=trunk_contact,
            n_collisions=n_col, tau_sq=tau_sq, unstable=unstable)

    def _resample(self, B: int) -> None:
        """Commands and (per robot, when randomised) parameters, with their per-step probabilities."""
        cfg = self.cfg
        u = self._all.random(B)
        new = self._all.random((B, 3))
        self.command[:] = task.resample_commands(np, self.command, u, new, cfg.command_resample_prob)
        for s in self.slots:
            if s.model_randomized or s.spec.on("delay"):
                u = self.streams.rows(np.arange(B)[s.rows]).random(cfg.envs_per_robot)
                rows = np.nonzero(u < s.spec.resample_probability)[0]
                if len(rows):
                    self._resample_parameters(s, rows)

    def _read_state(self, s: _Slot) -> None:
        ph, rows, st = s.phys, s.rows, s.phys.state
        self.q[rows, :s.J] = st[:, ph.q_idx]
        self.qd[rows, :s.J] = st[:, ph.qd_idx]
        self.trunk_qpos[rows] = st[:, ph.trunk_qpos_idx]   # mj_step keeps the quaternion unit
        self.trunk_qvel[rows] = st[:, ph.trunk_qvel_idx]

    def _push(self) -> None:
        B = self.num_envs
        u = self._all.random(B)
        mode = self._all.random(B)
        for s in self.slots:
            if not s.spec.on("pushes"):
                continue
            g = s.spec.ranges.pushes
            rows = np.nonzero(u[s.rows] < float(g.probability))[0]
            if not len(rows):
                continue
            lo, hi = g.velocity
            v = self.streams.rows(np.arange(B)[s.rows][rows]).uniform(lo, hi, size=(len(rows), 2))
            modes = list(g.modes)
            pick = (mode[s.rows][rows] * len(modes)).astype(int)
            add = np.array([modes[i] == "add" for i in pick])
            ph = s.phys
            idx = ph.qvel_i + ph.free_dadr
            cur = ph.state[rows, idx:idx + 2]
            ph.state[rows, idx:idx + 2] = np.where(add[:, None], cur + v, v)
            self.lin_vel_world[np.arange(B)[s.rows][rows], :2] = ph.state[rows, idx:idx + 2]

    def _resample_parameters(self, s: _Slot, rows: np.ndarray) -> None:
        """Sample new parameters for local rows of robot ``s`` and apply them."""
        g = np.arange(self.num_envs)[s.rows][rows]
        smp = sample_environments(self.streams.rows(g), rows, s.phys, s.table, s.spec)
        p, J = smp.params, s.J
        self.q_nominal[g, :J] = p["nominal"]
        self.sigma_a[g] = p["sigma_a"]
        self.joint_offset[g, :J] = p["joint_offset"]
        self.range_lo[g, :J] = p["range_lo"]
        self.range_hi[g, :J] = p["range_hi"]
        self.velocity_limit[g, :J] = p["velocity_limit"]
        self.delay[g] = p["delay"] > 0
        self.joint_desc[g, :J] = smp.joint_desc
        if smp.foot_desc is not None:
            self.foot_desc[g, :s.F] = smp.foot_desc
        self.general_vec[g] = smp.general_vec

    def _reset_rows(self, mask: np.ndarray) -> None:
        """Random initial states for the rows in ``mask`` (global bool [B])."""
        for s in self.slots:
            local = np.nonzero(mask[s.rows])[0]
            if not len(local):
                continue
            ph, J = s.phys, s.J
            g = np.arange(self.num_envs)[s.rows][local]
            qpos, qvel = initial_states(self.streams.rows(g), ph, s.table, s.spec, self.q_nominal[g, :J],
                                        self.range_lo[g, :J], self.range_hi[g, :J])
            st = ph.state
            st[local] = ph.state0
            st[local, ph.qpos_i:ph.qpos_i + ph.nq] = qpos
            st[local, ph.qvel_i:ph.qvel_i + ph.nv] = qvel
            f, d = ph.free_qadr, ph.free_dadr
            self.q[g, :J] = qpos[:, ph.qadr]
            self.qd[g, :J] = qvel[:, ph.dadr]
            self.trunk_pos[g] = qpos[:, f:f + 3]
            self.trunk_quat[g] = qpos[:, f + 3:f + 7]
            self.lin_vel_world[g] = qvel[:, d:d + 3]
            self.ang_vel[g] = qvel[:, d + 3:d + 6]
        idx = np.nonzero(mask)[0]
        self.last_action[idx] = 0.0
        self.contact[idx] = False
        self.air_time[idx] = 0.0
        self.episode_step[idx] = 0
        self.episode_return[idx] = 0.0
        self.command[idx] = 2.0 * self.streams.rows(idx).random((len(idx), 3)) - 1.0
        self.tracked_command[idx] = self.command[idx]

    def _observe(self) -> Observation:
        B, J = self.num_envs, self.J_max
        noise = dropout = None
        if self._noise_any:
            noise = task.ObservationNoise(self._all.random((B, 2 * J + 6)), self._noise_scale)
        if self._dropout_any:
            u = self._all.random((B, J + self.F_max))
            dropout = task.ObservationDropout(u[:, :J], u[:, J:], self._drop_prob[:, :1], self._drop_prob[:, 1:])
        inputs = task.ObservationInputs(
            q=self.q, qd=self.qd, trunk_pos=self.trunk_pos, trunk_quat=self.trunk_quat,
            lin_vel_world=self.lin_vel_world, ang_vel=self.ang_vel, command=self.command,
            last_action=self.last_action, contact=self.contact, air_time=self.air_time,
            q_nominal=self.q_nominal, general_vector=self.general_vec)
        joint_obs, foot_obs, general, critic = task.observe(np, inputs, self.static, noise, dropout, MISSING)
        return Observation(
            joint_obs=_finite32(joint_obs), joint_desc=self.joint_desc.copy(), joint_mask=self.joint_mask.copy(),
            foot_obs=_finite32(foot_obs), foot_desc=self.foot_desc.copy(), foot_mask=self.foot_mask.copy(),
            general=_finite32(general), critic_general=_finite32(critic),
            robot_id=self.robot_index.copy(), morph_group=self.morph_group.copy())


def _finite32(x: np.ndarray) -> np.ndarray:
    """float32 copy; non-finite values (never expected: unstable states are reset) become 0."""
    x = np.asarray(x, dtype=np.float32)
    if not np.isfinite(x).all():
        x = np.nan_to_num(x, nan=0.0, posinf=0.0, neginf=0.0)
    return x
