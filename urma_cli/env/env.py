"""``MultiRobotEnv``: every robot's environments in one batched object (docs/ARCHITECTURE.md).

Rows are grouped by robot (``envs_per_robot`` rows each, in the order of ``robots``); joints and
feet are padded to ``J_max`` / ``F_max``. One step:

1. actions [B, J_max] (NaN -> 0, clipped to +-10, padding ignored), optional 1-step delay;
   ``ctrl = q_nominal + sigma_a * a + joint_offset`` (seen nominal and sigma_a, unseen offset);
2. physics: consecutive ``mujoco.rollout`` calls, one per robot (4 substeps, one persistent
   thread pool), see cpu_backend;
3. joint velocity limits (randomised) are enforced by clipping the joint velocities after the
   policy step (MuJoCo has no joint velocity limit);
4. task math from :mod:`urma_cli.env.task` over the padded arrays: rewards, terminations,
   tracking errors; unstable environments (NaN, huge values, MuJoCo's own reset) are
   terminated with reward 0, counted in ``info['unstable']`` and reset; nothing non-finite
   leaves the env;
5. pushes (set or add a random trunk velocity) act on the state for the next step;
6. finished rows are reset (random initial state, new command); commands and randomisation
   are resampled with their per-step probabilities; the observation is assembled (noise,
   dropout) and returned.

Every random number comes from the stream of the environment row it is for (streams.py:
counter-based, keyed by the seed, the robot's position in ``robots`` and the environment's
index among that robot's environments), and the physics of a row depends on nothing but that
row and is independent of thread scheduling. So the same seed and actions give the same
observations, and an environment behaves the same in any batch: ``first_env=k * n`` builds
exactly rows ``[k * n, (k + 1) * n)`` of each robot of the env with ``P * n`` environments per
robot (process ``k``'s share in a data-parallel run, urma_cli/learn/distributed.py).
"""

from __future__ import annotations

from typing import Any, NamedTuple

import numpy as np

import descriptors
from urma_cli.errors import UrmaError
from urma_cli.registry import REWARD_TERMS, Robot

from . import task
from .config import MISSING, EnvConfig
from .cpu_backend import RobotPhysics, Stepper
from .randomization import RandomizationSpec, sample_parameters
from .robot_table import RobotTable, build_table
from .streams import EnvStreams

MODEL_GROUPS = ("terrain", "trunk", "feet", "joints", "control", "control_unseen")
ACTION_CLIP = 10.0


class Observation(NamedTuple):
    """Padded observations of all environments (numpy float32 / bool / int32; a JAX pytree)."""

    joint_obs: np.ndarray       # [B, J_max, 3]
    joint_desc: np.ndarray      # [B, J_max, 23]
    joint_mask: np.ndarray      # [B, J_max] bool
    foot_obs: np.ndarray        # [B, F_max, 2]
    foot_desc: np.ndarray       # [B, F_max, 10]
    foot_mask: np.ndarray       # [B, F_max] bool
    general: np.ndarray         # [B, 16]
    critic_general: np.ndarray  # [B, 20]
    robot_id: np.ndarray        # [B] int32
    morph_group: np.ndarray     # [B] int32


class StepResult(NamedTuple):
    obs: Observation
    reward: np.ndarray          # [B] float32
    terminated: np.ndarray      # [B] bool
    truncated: np.ndarray       # [B] bool
    info: dict[str, Any]


class _Slot:
    """One robot inside the batch: its rows, physics, static table and randomisation spec."""

    def __init__(self, index: int, robot: Robot, rows: slice, physics: RobotPhysics, table: RobotTable,
                 spec: RandomizationSpec):
        self.index, self.robot, self.rows, self.phys, self.table, self.spec = index, robot, rows, physics, table, spec
        self.J, self.F = table.J, table.F
        self.model_randomized = any(spec.on(g) for g in MODEL_GROUPS)
        if self.model_randomized:
            physics.make_per_env_models()


class MultiRobotEnv:
    """Batched multi-embodiment locomotion environment on MuJoCo's C engine."""

    def __init__(self, robots: list[Robot], cfg: EnvConfig | None = None, seed: int = 0, first_env: int = 0):
        """``first_env``: the rows of each robot are its environments ``first_env`` ..
        ``first_env + envs_per_robot - 1`` (their random streams; a process's share of a larger env)."""
        if not robots:
            raise UrmaError("MultiRobotEnv needs at least one robot")
        names = [r.name for r in robots]
        if len(set(names)) != len(names):
            raise UrmaError(f"robot listed twice: {', '.join(sorted(n for n in set(names) if names.count(n) > 1))}")
        self.cfg = cfg = cfg or EnvConfig()
        if cfg.envs_per_robot < 1:
            raise UrmaError("envs_per_robot must be >= 1")
        if first_env < 0:
            raise UrmaError("first_env must be >= 0")
        self.robots = list(robots)
        self.dt = cfg.dt
        n = cfg.envs_per_robot
        self.num_envs = B = n * len(robots)
        self.first_env = int(first_env)
        # one random stream per row, keyed by (seed, robot, environment index of that robot)
        self.streams = EnvStreams(seed, np.repeat(np.arange(len(robots)), n),
                                  first_env + np.tile(np.arange(n), len(robots)))
        self._all = self.streams.rows()
        nthread = cfg.num_threads
        self._stepper = Stepper(nthread)
        self.slots: list[_Slot] = []
        for i, r in enumerate(robots):
            phys = RobotPhysics(r, n, cfg.timestep, cfg.substeps, nthread)
            table = build_table(r, phys)
            spec = RandomizationSpec.from_robot(r, cfg)
            self.slots.append(_Slot(i, r, slice(i * n, (i + 1) * n), phys, table, spec))
        self.J_max = max(s.J for s in self.slots)
        self.F_max = max(max(s.F for s in self.slots), 1)
        self.P_max = max(max(len(s.table.pairs) for s in self.slots), 1)
        J, F, P = self.J_max, self.F_max, self.P_max
        self.robot_index = np.repeat(np.arange(len(robots)), n).astype(np.int32)
        self.morph_group = np.repeat([s.table.morph_group for s in self.slots], n).astype(np.int32)
        # static padded tables
        self.joint_mask = np.zeros((B, J), bool)
        self.foot_real = np.zeros((B, F), bool)      # feet that exist (rewards)
        self.foot_mask = np.zeros((B, F), bool)      # feet that are observed
        self.pair_left = np.zeros((B, P), np.int64)
        self.pair_right = np.zeros((B, P), np.int64)
        self.pair_mask = np.zeros((B, P), bool)
        self.coefficients = np.zeros((B, len(REWARD_TERMS)))
        self.curriculum_steps = np.zeros(B)
        self.nominal_height = np.zeros(B)
        self.height_kind = np.zeros(B, bool)
        self.min_height = np.zeros(B)
        for s in self.slots:
            t, rows = s.table, s.rows
            self.joint_mask[rows, :t.J] = True
            self.foot_real[rows, :t.F] = True
            self.foot_mask[rows, :t.F] = t.foot_observations
            p = len(t.pairs)
            if p:
                self.pair_left[rows, :p] = t.pairs[:, 0]
                self.pair_right[rows, :p] = t.pairs[:, 1]
                self.pair_mask[rows, :p] = True
            self.coefficients[rows] = t.coefficients
            self.curriculum_steps[rows] = t.curriculum_steps * cfg.curriculum_scale
            self.nominal_height[rows] = t.nominal_height
            self.height_kind[rows] = t.height_termination
            self.min_height[rows] = t.min_height
        self.global_step = np.zeros(B)
        # observation noise scales [B, 4] (q, qdot, ang vel, gravity) and dropout probabilities [B, 2]
        self._noise_scale = np.zeros((B, 4))
        self._drop_prob = np.zeros((B, 2))
        for s in self.slots:
            if s.spec.on("observation_noise"):
                g = s.spec.groups["observation_noise"]
                self._noise_scale[s.rows] = [float(g["joint_position"]), float(g["joint_velocity"]),
                                             float(g["angular_velocity"]), float(g["gravity"])]
            if s.spec.on("observation_dropout"):
                g = s.spec.groups["observation_dropout"]
                self._drop_prob[s.rows] = [float(g["joint_probability"]), float(g["foot_probability"])]
        self._noise_any = bool(self._noise_scale.any())
        self._dropout_any = bool(self._drop_prob.any())
        # per-env sampled parameters (padded)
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
        # dynamic state (padded)
        self.q = np.zeros((B, J))
        self.qd = np.zeros((B, J))
        self.trunk_qpos = np.zeros((B, 7))     # free joint: position, quaternion (w, x, y, z)
        self.trunk_qvel = np.zeros((B, 6))     # free joint: linear velocity (world), angular (trunk)
        self.trunk_qpos[:, 3] = 1.0
        self.trunk_pos, self.trunk_quat = self.trunk_qpos[:, :3], self.trunk_qpos[:, 3:7]   # views
        self.lin_vel_world, self.ang_vel = self.trunk_qvel[:, :3], self.trunk_qvel[:, 3:6]
        self.last_action = np.zeros((B, J))
        self.command = np.zeros((B, 3))
        self.contact = np.zeros((B, F), bool)
        self.air_time = np.zeros((B, F))
        self.episode_step = np.zeros(B, np.int64)
        self.episode_return = np.zeros(B)
        self.total_unstable = 0
        for s in self.slots:
            self._resample_parameters(s, np.arange(n))
        self._obs: Observation | None = None

    # ------------------------------------------------------------------ public API
    @property
    def robot_names(self) -> list[str]:
        return [r.name for r in self.robots]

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
        if not self.cfg.curriculum:
            return np.ones(self.num_envs)
        return task.curriculum_factor(np, self.global_step, self.curriculum_steps)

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
        a = np.clip(np.nan_to_num(a, nan=0.0, posinf=ACTION_CLIP, neginf=-ACTION_CLIP), -ACTION_CLIP, ACTION_CLIP)
        a = np.where(self.joint_mask, a, 0.0)
        applied = np.where(self.delay[:, None], self.last_action, a)
        target = self.q_nominal + self.sigma_a[:, None] * applied + self.joint_offset
        qd_prev = self.qd.copy()
        unstable = np.zeros(B, bool)
        trunk_contact = np.zeros(B, bool)
        n_col = np.zeros(B)
        tau_sq = np.zeros((B, J))
        contact = np.zeros((B, self.F_max), bool)
        for s in self.slots:
            s.phys.prepare(target[s.rows, :s.J])
        self._stepper.run([s.phys for s in self.slots], cfg.substeps)
        for s in self.slots:
            ph, rows = s.phys, s.rows
            ph.finish()
            bad = ph.unstable(cfg.unstable_threshold)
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
        if unstable.any():
            tau_sq[unstable] = 0.0
            qd_prev[unstable] = 0.0
            contact[unstable] = False
        # joint velocity limits
        over = np.abs(self.qd) > self.velocity_limit
        if over.any():
            self.qd = np.clip(self.qd, -self.velocity_limit, self.velocity_limit)
            for s in self.slots:
                o = over[s.rows, :s.J]
                if o.any():
                    s.phys.state[:, s.phys.qvel_i + s.phys.dadr] = self.qd[s.rows, :s.J]
        # task math
        lin_vel = task.quat_rotate_inverse(np, self.trunk_quat, self.lin_vel_world)
        rp = task.roll_pitch(np, self.trunk_quat)
        height = self.trunk_pos[:, 2]
        contact &= self.foot_real
        new_air, air_prev = task.update_air_time(np, contact, self.air_time, self.dt)
        terms = task.reward_terms(
            np, lin_vel=lin_vel, ang_vel=self.ang_vel, command=self.command, rp=rp,
            q=self.q, q_nominal=self.q_nominal, range_lo=self.range_lo, range_hi=self.range_hi,
            qd=self.qd, qd_prev=qd_prev, tau_sq=tau_sq, action=a, last_action=self.last_action,
            joint_mask=self.joint_mask, height=height, nominal_height=self.nominal_height,
            n_collisions=n_col, contact=contact, air_time_prev=air_prev, foot_mask=self.foot_real,
            pair_left=self.pair_left, pair_right=self.pair_right, pair_mask=self.pair_mask, dt=self.dt)
        curriculum = self.curriculum()
        reward, weighted = task.combine_rewards(np, terms, self.coefficients, curriculum, self.dt)
        xy_err, yaw_err = task.tracking_errors(np, lin_vel, self.ang_vel, self.command)
        terminated = task.terminations(np, height_kind=self.height_kind, trunk_contact=trunk_contact,
                                       height=height, min_height=self.min_height)
        terminated |= unstable
        if unstable.any():
            reward = np.where(unstable, 0.0, reward)
            weighted = np.where(unstable[:, None], 0.0, weighted)
            xy_err = np.where(unstable, 0.0, xy_err)
            yaw_err = np.where(unstable, 0.0, yaw_err)
        self.episode_step += 1
        truncated = task.truncations(np, self.episode_step, cfg.episode_steps) & ~terminated
        self.episode_return += reward
        done = terminated | truncated
        w32 = weighted.astype(np.float32)
        info: dict[str, Any] = {
            "reward_terms": {k: w32[:, i] for i, k in enumerate(REWARD_TERMS)},
            "xy_error": xy_err.astype(np.float32),
            "yaw_error": yaw_err.astype(np.float32),
            "unstable": int(unstable.sum()),
            "unstable_mask": unstable,
            "done": done.copy(),
            "episode_return": np.where(done, self.episode_return, 0.0).astype(np.float32),
            "episode_length": np.where(done, self.episode_step, 0).astype(np.int64),
            "curriculum": curriculum.astype(np.float32),
        }
        self.total_unstable += info["unstable"]
        # bookkeeping for the next step
        self.last_action = a
        self.contact = contact
        self.air_time = new_air
        if truncated.any():
            # observation of the final states before the automatic reset (value bootstrapping)
            info["final_obs"] = self._observe()
        self._push()
        if done.any():
            self._reset_rows(done)
        u = self._all.random(B)
        new = self._all.random((B, 3))
        self.command[:] = task.resample_commands(np, self.command, u, new, cfg.command_resample_prob)
        for s in self.slots:
            if s.model_randomized or s.spec.on("delay"):
                u = self.streams.rows(np.arange(B)[s.rows]).random(cfg.envs_per_robot)
                rows = np.nonzero(u < s.spec.resample_probability)[0]
                if len(rows):
                    self._resample_parameters(s, rows)
        self._obs = self._observe()
        return StepResult(self._obs, reward.astype(np.float32), terminated, truncated, info)

    def set_commands(self, command) -> None:
        """Overwrite the commands [B, 3] (or [3] for all rows) used from the next step on (the
        interface shared with the MJX backend; the current observation is not recomputed)."""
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
            g = s.spec.groups["pushes"]
            rows = np.nonzero(u[s.rows] < float(g["probability"]))[0]
            if not len(rows):
                continue
            lo, hi = g["velocity"]
            v = self.streams.rows(np.arange(B)[s.rows][rows]).uniform(lo, hi, size=(len(rows), 2))
            modes = list(g.get("modes", ["set", "add"]))
            pick = (mode[s.rows][rows] * len(modes)).astype(int)
            add = np.array([modes[i] == "add" for i in pick])
            ph = s.phys
            idx = ph.qvel_i + ph.free_dadr
            cur = ph.state[rows, idx:idx + 2]
            ph.state[rows, idx:idx + 2] = np.where(add[:, None], cur + v, v)
            self.lin_vel_world[np.arange(B)[s.rows][rows], :2] = ph.state[rows, idx:idx + 2]

    def _resample_parameters(self, s: _Slot, rows: np.ndarray) -> None:
        """Sample new parameters for local rows of robot ``s`` and apply them."""
        t, ph = s.table, s.phys
        g = np.arange(self.num_envs)[s.rows][rows]
        p = sample_parameters(self.streams.rows(g), len(rows), t.nominal, s.spec)
        ph.apply_parameters(rows, p)
        J, F = s.J, s.F
        self.q_nominal[g, :J] = p["nominal"]
        self.sigma_a[g] = p["sigma_a"]
        self.joint_offset[g, :J] = p["joint_offset"]
        self.range_lo[g, :J] = p["range_lo"]
        self.range_hi[g, :J] = p["range_hi"]
        self.velocity_limit[g, :J] = p["velocity_limit"]
        self.delay[g] = p["delay"] > 0
        kp = p["kp"].mean(axis=1)
        kd = p["kd"].mean(axis=1)
        mass = t.nominal.mass + p["added_mass"]
        n = len(rows)
        size = np.broadcast_to(t.size, (n, 3))
        bmin = np.broadcast_to(t.bbox_min, (n, 3))
        bsize = np.broadcast_to(t.bbox_size, (n, 3))
        self.joint_desc[g, :J] = descriptors.joint_vectors(
            position=np.broadcast_to(t.joint_position, (n, J, 3)),
            axis=np.broadcast_to(t.joint_axis, (n, J, 3)),
            child_joints=np.broadcast_to(t.child_joints, (n, J)),
            nominal=p["nominal"], torque_limit=p["torque_limit"], velocity_limit=p["velocity_limit"],
            damping=p["damping"], armature=p["armature"], stiffness=p["stiffness"], friction=p["friction"],
            range_lo=p["range_lo"], range_hi=p["range_hi"], kp=kp, kd=kd, sigma_a=p["sigma_a"],
            mass=mass, size=size, bbox_min=bmin, bbox_size=bsize)
        if F and t.foot_observations:
            self.foot_desc[g, :F] = descriptors.foot_vectors(
                position=np.broadcast_to(t.foot_position, (n, F, 3)), kp=kp, kd=kd, sigma_a=p["sigma_a"],
                mass=mass, size=size, bbox_min=bmin, bbox_size=bsize)
        self.general_vec[g] = descriptors.general_vector(kp, kd, p["sigma_a"], mass, size)

    def _reset_rows(self, mask: np.ndarray) -> None:
        """Random initial states for the rows in ``mask`` (global bool [B])."""
        for s in self.slots:
            local = np.nonzero(mask[s.rows])[0]
            if not len(local):
                continue
            ph, t = s.phys, s.table
            g = np.arange(self.num_envs)[s.rows][local]
            n = len(local)
            spec = s.spec
            rng = self.streams.rows(g)
            qpos = np.tile(ph.state0[ph.qpos_i:ph.qpos_i + ph.nq], (n, 1))
            qvel = np.zeros((n, ph.nv))
            f, d = ph.free_qadr, ph.free_dadr
            qpos[:, f:f + 2] = 0.0
            qpos[:, f + 2] = t.nominal_height if t.nominal_height > 0 else qpos[:, f + 2]
            q_nom = self.q_nominal[g, :s.J]
            if spec.on("initial_state"):
                ig = spec.groups["initial_state"]
                rp = rng.uniform(*ig["roll_pitch"], size=(n, 2))
                yaw = rng.uniform(*ig["yaw"], size=n)
                qpos[:, f + 3:f + 7] = task.quat_from_euler(np, rp[:, 0], rp[:, 1], yaw)
                qj = q_nom * rng.uniform(*ig["joint_position_scale"], size=(n, s.J))
                qj = np.clip(qj, self.range_lo[g, :s.J], self.range_hi[g, :s.J])
                qpos[:, ph.qadr] = qj
                qvel[:, ph.dadr] = rng.uniform(*ig["joint_velocity"], size=(n, s.J))
                qvel[:, d:d + 3] = rng.uniform(*ig["trunk_linear_velocity"], size=(n, 3))
                qvel[:, d + 3:d + 6] = rng.uniform(*ig["trunk_angular_velocity"], size=(n, 3))
            else:
                qpos[:, f + 3:f + 7] = [1.0, 0.0, 0.0, 0.0]
                qpos[:, ph.qadr] = q_nom
            ph.lift_to_floor(qpos)
            st = ph.state
            st[local] = ph.state0
            st[local, ph.qpos_i:ph.qpos_i + ph.nq] = qpos
            st[local, ph.qvel_i:ph.qvel_i + ph.nv] = qvel
            self.q[g, :s.J] = qpos[:, ph.qadr]
            self.qd[g, :s.J] = qvel[:, ph.dadr]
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

    def _observe(self) -> Observation:
        B, J = self.num_envs, self.J_max
        q, qd, ang, grav = self.q, self.qd, self.ang_vel, task.projected_gravity(np, self.trunk_quat)
        lin = task.quat_rotate_inverse(np, self.trunk_quat, self.lin_vel_world)
        if self._noise_any:
            sc = self._noise_scale
            u = self._all.random((B, 2 * J + 6))
            q = task.add_uniform_noise(np, q, u[:, :J], sc[:, :1])
            qd = task.add_uniform_noise(np, qd, u[:, J:2 * J], sc[:, 1:2])
            ang = task.add_uniform_noise(np, ang, u[:, 2 * J:2 * J + 3], sc[:, 2:3])
            grav = task.add_uniform_noise(np, grav, u[:, 2 * J + 3:], sc[:, 3:4])
        joint_obs = task.joint_observation(np, q, qd, self.q_nominal, self.last_action, self.joint_mask)
        foot_obs = task.foot_observation(np, self.contact, self.air_time, self.foot_mask)
        if self._dropout_any:
            u = self._all.random((B, J + self.F_max))
            joint_obs = task.dropout(np, joint_obs, u[:, :J], self._drop_prob[:, :1], MISSING)
            foot_obs = task.dropout(np, foot_obs, u[:, J:], self._drop_prob[:, 1:], MISSING)
        general = task.general_observation(np, ang, self.command, grav, self.general_vec)
        critic = task.critic_observation(np, lin, general, self.trunk_pos[:, 2], self.nominal_height)
        obs = Observation(
            joint_obs=_finite32(joint_obs), joint_desc=self.joint_desc.copy(), joint_mask=self.joint_mask.copy(),
            foot_obs=_finite32(foot_obs), foot_desc=self.foot_desc.copy(), foot_mask=self.foot_mask.copy(),
            general=_finite32(general), critic_general=_finite32(critic),
            robot_id=self.robot_index.copy(), morph_group=self.morph_group.copy())
        return obs


def _finite32(x: np.ndarray) -> np.ndarray:
    """float32 copy; non-finite values (never expected: unstable states are reset) become 0."""
    x = np.asarray(x, dtype=np.float32)
    if not np.isfinite(x).all():
        x = np.nan_to_num(x, nan=0.0, posinf=0.0, neginf=0.0)
    return x
