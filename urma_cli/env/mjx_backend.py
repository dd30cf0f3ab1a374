"""The MJX backend: the same multi-robot environment as :mod:`urma_cli.env.env`, as pure JAX.

``MjxMultiRobotEnv(robots, EnvConfig, seed)`` follows the environment contract of
docs/ARCHITECTURE.md on the host (``reset()``, ``step(actions)`` with numpy in and out), and
also exposes the pure, jittable pieces the fully jitted trainer (``urma_cli.learn.jax_trainer``)
scans over: :meth:`MjxMultiRobotEnv.initial_state` and :meth:`MjxMultiRobotEnv.step_fn`.

Physics. Each robot is one ``mujoco.mjx`` model; its ``envs_per_robot`` environments are one
``jax.vmap`` batch of ``mjx.step`` with ``EnvConfig.substeps`` (4) steps in a ``lax.scan``.
Models differ in structure, so a step is a Python loop over robots at trace time (one vmapped
batch per robot inside one jitted function). The MJX model is compiled from the robot's
``model.xml`` exactly like the CPU backend's (meshes dropped, timestep from EnvConfig), but
without the contact/force sensors the CPU backend adds (MJX cannot run body contact sensors):
contacts are read from ``mjx.Data``'s contact list instead (a geom touches the floor when a
contact between the two has ``dist < includemargin``), actuator forces from
``actuator_force``. Semantics as on the CPU: foot contact per foot geom; a collision body
(a body with a non-foot collision geom, the trunk first) touches when one of its non-foot
geoms does; the trunk's touch terminates, T12 counts the touching bodies. Both are collected after each substep, i.e. for the states 0..3 of the
policy step, like the CPU sensors (OR over substeps for contacts, mean of tau^2). The
constraint solver's warm start is zeroed at every policy step, like the CPU backend.

Task math. Observations, rewards, terminations and command resampling are the functions of
:mod:`urma_cli.env.task` called with ``xp=jax.numpy``; nothing of it is copied here. The
step order is the CPU env's: actions -> (delay) -> ctrl -> physics -> velocity-limit clip ->
rewards/terminations -> pushes -> resets -> command and parameter resampling -> observation.

Randomisation (choices where SPEC is silent, and the one deliberate difference from the CPU
backend). The ranges and the sampler are the CPU backend's (:mod:`urma_cli.env.randomization`
via a template ``MultiRobotEnv``): at construction, ``MjxConfig.bank_size`` environments per
robot are sampled on the host (parameters, the per-environment MjModel copies after
``mj_setConst``, descriptions, and initial states lifted to the floor). Every MjModel field
that differs between those copies becomes a batched model leaf (``[K, ...]``); the device
keeps, per environment, an index into this bank. "Resample the parameters" (probability from
randomization.yaml per step) and "reset to a random initial state" pick a uniformly random
bank entry on the device (independently for parameters and initial state). So the MJX
backend draws from K parameter sets and K initial states per robot rather than from the
continuous ranges; K = 1024 by default. With every randomisation group off, K = 1 and the
physics model is not batched at all.

The static MJX flag ``dof_hasfrictionloss`` is computed from the base model; when friction
loss is randomised the base model gets the bank's largest value before ``put_model`` so the
friction-loss rows exist (rows with 0 friction loss then carry a zero-width constraint).

Unstable environments (NaN/inf or |qpos|, |qvel| above ``EnvConfig.unstable_threshold``) are
reset to the model's nominal state, terminated with reward 0 and counted, like on the CPU.
MuJoCo's own divergence reset has no MJX counterpart (MJX never resets by itself).

Truncated episodes: like the CPU env, the observation of the final state before the
automatic reset is returned (``StepOut.final_obs``, every row; ``info["final_obs"]`` on the
host when a row was truncated) for value bootstrapping.

Precision: JAX's default float32 (MuJoCo's C engine runs in float64); see
tests/test_mjx_parity.py for the measured agreement.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from typing import Any, NamedTuple

import numpy as np

from urma_cli.errors import UrmaError
from urma_cli.registry import REWARD_TERMS, Robot, load_spec

from . import task
from .config import MISSING, EnvConfig
from .env import ACTION_CLIP, MODEL_GROUPS, Observation, StepResult

BACKENDS = ("cpu", "mjx")


def default_backend() -> str:
    """``mjx`` when JAX runs on a GPU, else ``cpu``."""
    import jax

    return "mjx" if jax.default_backend() == "gpu" else "cpu"


def resolve_backend(name: str | None) -> str:
    if name is None or name == "auto":
        return default_backend()
    if name not in BACKENDS:
        raise UrmaError(f"unknown backend '{name}' (choose from {', '.join(BACKENDS)})")
    return name


def make_env(robots: list[Robot], cfg: EnvConfig | None = None, seed: int = 0, backend: str | None = None,
             mjx_cfg: "MjxConfig | None" = None):
    """The environment of the chosen backend (``cpu``: MultiRobotEnv, ``mjx``: MjxMultiRobotEnv)."""
    backend = resolve_backend(backend)
    if backend == "cpu":
        from .env import MultiRobotEnv

        return MultiRobotEnv(robots, cfg, seed)
    return MjxMultiRobotEnv(robots, cfg, seed, mjx_cfg=mjx_cfg)


@dataclass(frozen=True)
class MjxConfig:
    """Options of the MJX backend only (EnvConfig holds everything shared with the CPU)."""

    bank_size: int = 1024                 # sampled parameter sets / initial states per robot
    solver_iterations: int | None = None  # None: the model's (opt.iterations)
    ls_iterations: int | None = None      # None: the model's (opt.ls_iterations)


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


def _mjx():
    """``mujoco.mjx``, imported with stdout silenced (it prints a notice when the optional
    ``warp`` package is missing, which would corrupt ``--json`` output)."""
    import contextlib
    import io
    import sys

    if "mujoco.mjx" not in sys.modules:
        with contextlib.redirect_stdout(io.StringIO()):
            from mujoco import mjx  # noqa: F401
    from mujoco import mjx

    return mjx


def _model_fields(mjx_model) -> list[str]:
    """Array fields of an mjx.Model that may be batched (float arrays that exist in MjModel)."""
    names = []
    for f in dataclasses.fields(mjx_model):
        if f.name.startswith("_") or f.name in ("opt", "stat"):
            continue
        v = getattr(mjx_model, f.name)
        if hasattr(v, "dtype") and hasattr(v, "shape") and np.issubdtype(np.dtype(v.dtype), np.floating):
            names.append(f.name)
    return names


class _Robot:
    """Static data of one robot inside the MJX batch (host numpy + device constants)."""

    def __init__(self, index: int, robot: Robot, n: int, template, slot, cfg: EnvConfig, mjx_cfg: MjxConfig,
                 J_max: int, F_max: int):
        import jax.numpy as jnp
        mjx = _mjx()
        self.index, self.robot, self.n = index, robot, n
        ph, t, spec = slot.phys, slot.table, slot.spec
        self.J, self.F = t.J, t.F
        K = ph.n
        self.K = K
        # --- the MJX model: the robot's model.xml as the CPU compiles it, without sensors
        mspec = load_spec(robot.model_path, visual=False)
        for s in list(mspec.sensors):
            mspec.delete(s)
        mspec.option.timestep = cfg.timestep
        if mjx_cfg.solver_iterations is not None:
            mspec.option.iterations = int(mjx_cfg.solver_iterations)
        if mjx_cfg.ls_iterations is not None:
            mspec.option.ls_iterations = int(mjx_cfg.ls_iterations)
        try:
            model = mspec.compile()
        except Exception as exc:
            raise UrmaError(f"MuJoCo cannot compile the model: {str(exc).splitlines()[0]}",
                            path=robot.model_path) from None
        if (model.nq, model.nv, model.nu, model.ngeom, model.nbody) != (ph.nq, ph.nv, ph.nu, ph.model.ngeom,
                                                                         ph.model.nbody):
            raise UrmaError("the MJX model differs in size from the CPU model", path=robot.model_path)
        self.model = model
        # --- which model fields the randomisation changes (compared over the K template copies)
        base = ph.model
        models = ph.models if ph.per_env_models else [base]
        probe = mjx.put_model(model, device=_local_device())
        varying: dict[str, np.ndarray] = {}
        if len(models) > 1:
            for name in _model_fields(probe):
                ref = getattr(base, name, None)
                if not isinstance(ref, np.ndarray) or ref.shape != getattr(model, name).shape:
                    continue
                stack = np.stack([getattr(m, name) for m in models])
                if not np.array_equal(stack, np.broadcast_to(ref, stack.shape)) or \
                        not np.array_equal(ref, getattr(model, name)):
                    varying[name] = stack
            g = np.stack([m.opt.gravity for m in models])
            if not np.array_equal(g, np.broadcast_to(base.opt.gravity, g.shape)):
                varying["opt.gravity"] = g
        if "dof_frictionloss" in varying:
            model.dof_frictionloss[:] = np.maximum(varying["dof_frictionloss"].max(axis=0), model.dof_frictionloss)
        self.mx = mjx.put_model(model, device=_local_device())
        self.field_bank = {k: jnp.asarray(v, jnp.float32) for k, v in varying.items()}
        if self.field_bank:
            # geom bounding radii follow the (randomised) foot sizes for the broad phase
            if "geom_size" in self.field_bank and "geom_rbound" not in self.field_bank:
                scale = np.ones((K, model.ngeom))
                gs = varying["geom_size"]
                nz = model.geom_size[:, 0] > 0
                scale[:, nz] = gs[:, nz, 0] / model.geom_size[nz, 0]
                self.field_bank["geom_rbound"] = jnp.asarray(model.geom_rbound[None] * scale, jnp.float32)
        # --- indices (robot.yaml order), as the CPU backend reads them
        self.qadr = np.asarray(ph.qadr)
        self.dadr = np.asarray(ph.dadr)
        self.act_ids = np.asarray(ph.act_ids)
        self.free_qadr, self.free_dadr = int(ph.free_qadr), int(ph.free_dadr)
        self.floor = int(ph.floor_geom)
        # collision bodies as the CPU backend defines them: bodies with a non-foot collision
        # geom, the trunk first; a body "touches" when one of its non-foot geoms does
        coll = np.asarray(ph.collision_geoms, np.int64)
        tb = int(ph.trunk_body)
        bodies = [tb] + sorted({int(model.geom_bodyid[g]) for g in coll} - {tb})
        self.geom_to_body = (model.geom_bodyid[coll][:, None] == np.asarray(bodies)[None]).astype(np.float32)
        self.foot_geoms = np.asarray(ph.foot_geoms, np.int64)
        self.collision_geoms = np.asarray(ph.collision_geoms, np.int64)
        # --- per-environment bank (rows of the template env, padded to J_max / F_max)
        rows = slot.rows
        pad_j = lambda a, fill=0.0: _pad(np.asarray(a)[rows], J_max, fill)  # noqa: E731
        self.bank = {
            "q_nominal": pad_j(template.q_nominal),
            "sigma_a": np.asarray(template.sigma_a)[rows],
            "joint_offset": pad_j(template.joint_offset),
            "range_lo": pad_j(template.range_lo),
            "range_hi": pad_j(template.range_hi),
            "velocity_limit": pad_j(np.where(np.isfinite(template.velocity_limit), template.velocity_limit, 1e9)),
            "delay": np.asarray(template.delay)[rows],
            "joint_desc": _pad(template.joint_desc[rows], J_max),
            "foot_desc": _pad(template.foot_desc[rows], F_max),
            "general_vec": np.asarray(template.general_vec)[rows],
        }
        self.bank = {k: jnp.asarray(v) for k, v in self.bank.items()}
        st = ph.state  # after the template's reset: K initial states
        self.init_qpos = jnp.asarray(st[:, ph.qpos_i:ph.qpos_i + ph.nq], jnp.float32)
        self.init_qvel = jnp.asarray(st[:, ph.qvel_i:ph.qvel_i + ph.nv], jnp.float32)
        self.qpos0 = jnp.asarray(ph.state0[ph.qpos_i:ph.qpos_i + ph.nq], jnp.float32)
        # --- static per-robot scalars
        i0 = rows.start
        self.static = {
            "joint_mask": template.joint_mask[i0, :J_max],
            "foot_real": template.foot_real[i0],
            "foot_mask": template.foot_mask[i0],
            "pair_left": template.pair_left[i0],
            "pair_right": template.pair_right[i0],
            "pair_mask": template.pair_mask[i0],
            "coefficients": template.coefficients[i0],
            "curriculum_steps": template.curriculum_steps[i0],
            "nominal_height": template.nominal_height[i0],
            "height_kind": template.height_kind[i0],
            "min_height": template.min_height[i0],
            "morph_group": template.morph_group[i0],
        }
        self.resample_prob = float(spec.resample_probability)
        self.resample_params = bool(slot.model_randomized or spec.on("delay"))
        self.pushes = spec.groups["pushes"] if spec.on("pushes") else None
        self.noise = spec.groups["observation_noise"] if spec.on("observation_noise") else None
        self.dropout = spec.groups["observation_dropout"] if spec.on("observation_dropout") else None
        self.random_init = K > 1
        self._substeps = int(cfg.substeps)

    # ------------------------------------------------------------------ physics
    def physics(self, data, pidx, ctrl):
        """Advance the n environments by ``substeps`` steps. Returns (data, contacts, tau_sq)."""
        import jax
        import jax.numpy as jnp

        mjx = _mjx()
        mx = self.mx
        substeps = self._substeps
        foot, coll, floor = self.foot_geoms, self.collision_geoms, self.floor
        g2b = jnp.asarray(self.geom_to_body)
        act = self.act_ids

        def touching(d, geoms):
            if len(geoms) == 0:
                return jnp.zeros((0,), bool)
            c = d._impl.contact
            g1, g2 = c.geom[:, 0], c.geom[:, 1]
            active = c.dist < c.includemargin
            gs = jnp.asarray(geoms)
            hit = ((g1[:, None] == gs[None]) & (g2[:, None] == floor)) | \
                  ((g2[:, None] == gs[None]) & (g1[:, None] == floor))
            return jnp.any(hit & active[:, None], axis=0)

        def one_env(fields, d, u):
            m = mx.tree_replace(fields) if fields else mx
            d = d.replace(ctrl=u, qacc_warmstart=jnp.zeros_like(d.qacc_warmstart))

            def sub(carry, _):
                d, cf, cc, tau = carry
                d = mjx.step(m, d)
                cf = cf | touching(d, foot)
                cc = cc | touching(d, coll)
                tau = tau + d.actuator_force[act] ** 2
                return (d, cf, cc, tau), None

            init = (d, jnp.zeros(len(foot), bool), jnp.zeros(len(coll), bool),
                    jnp.zeros(len(act), d.qpos.dtype))
            (d, cf, cc, tau), _ = jax.lax.scan(sub, init, None, length=substeps)
            bodies = (cc.astype(jnp.float32) @ g2b) > 0.5 if len(coll) else jnp.zeros(g2b.shape[1], bool)
            return d, cf, bodies[0], jnp.sum(bodies).astype(jnp.float32), tau / substeps

        fields = {k: v[pidx] for k, v in self.field_bank.items()}
        return jax.vmap(one_env)(fields, data, ctrl)


def _local_device():
    """This process's first device (MJX's default, ``jax.devices()[0]``, belongs to process 0 in
    a multi-process run, learn/distributed.py)."""
    import jax

    return jax.local_devices()[0]


def _pad(a: np.ndarray, size: int, fill=0.0) -> np.ndarray:
    a = np.asarray(a)
    if a.shape[1] == size:
        return a.copy()
    out = np.full((a.shape[0], size) + a.shape[2:], fill, dtype=a.dtype)
    out[:, :a.shape[1]] = a
    return out


class MjxMultiRobotEnv:
    """Batched multi-embodiment locomotion environment on MuJoCo MJX (see module docs)."""

    def __init__(self, robots: list[Robot], cfg: EnvConfig | None = None, seed: int = 0,
                 mjx_cfg: MjxConfig | None = None):
        import jax
        import jax.numpy as jnp

        from .env import MultiRobotEnv

        self.cfg = cfg = cfg or EnvConfig()
        self.mjx_cfg = mjx_cfg = mjx_cfg or MjxConfig()
        if mjx_cfg.bank_size < 1:
            raise UrmaError("MjxConfig.bank_size must be >= 1")
        self.robots = list(robots)
        n = cfg.envs_per_robot
        randomised = any(cfg.group_on(g) for g in MODEL_GROUPS + ("delay", "initial_state"))
        K = mjx_cfg.bank_size if randomised else 1
        # the CPU env sampling K environments per robot is the bank (parameters, models, initial states)
        template = MultiRobotEnv(self.robots, EnvConfig(**{**cfg.to_dict(), "envs_per_robot": K, "threads": 1}),
                                 seed=seed)
        try:
            template.reset()
            self.J_max, self.F_max, self.P_max = template.J_max, template.F_max, template.P_max
            self.num_envs = B = n * len(self.robots)
            self.dt = cfg.dt
            self.parts = [_Robot(i, r, n, template, s, cfg, mjx_cfg, self.J_max, self.F_max)
                          for i, (r, s) in enumerate(zip(self.robots, template.slots))]
        finally:
            template.close()
        self.robot_index = np.repeat(np.arange(len(self.robots)), n).astype(np.int32)
        rep = lambda key: np.repeat(np.stack([np.asarray(p.static[key]) for p in self.parts]), n, axis=0)  # noqa: E731
        st = {k: rep(k) for k in self.parts[0].static}
        self.static = {
            "joint_mask": jnp.asarray(st["joint_mask"], bool),
            "foot_real": jnp.asarray(st["foot_real"], bool),
            "foot_mask": jnp.asarray(st["foot_mask"], bool),
            "pair_left": jnp.asarray(st["pair_left"], jnp.int32),
            "pair_right": jnp.asarray(st["pair_right"], jnp.int32),
            "pair_mask": jnp.asarray(st["pair_mask"], bool),
            "coefficients": jnp.asarray(st["coefficients"], jnp.float32),
            "curriculum_steps": jnp.asarray(st["curriculum_steps"], jnp.float32),
            "nominal_height": jnp.asarray(st["nominal_height"], jnp.float32),
            "height_kind": jnp.asarray(st["height_kind"], bool),
            "min_height": jnp.asarray(st["min_height"], jnp.float32),
            "morph_group": jnp.asarray(st["morph_group"], jnp.int32),
            "robot_id": jnp.asarray(self.robot_index, jnp.int32),
        }
        self.global_step = np.zeros(B, np.float32)
        self._key = jax.random.key(seed)
        self._step_jit = jax.jit(self.step_fn)
        self._init_jit = jax.jit(self.initial_state)
        self.state: EnvState | None = None
        self.total_unstable = 0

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
        unstable = np.asarray(out.unstable)
        self.total_unstable += int(unstable.sum())
        info = {
            "reward_terms": {k: np.asarray(out.reward_terms[:, i], np.float32) for i, k in enumerate(REWARD_TERMS)},
            "xy_error": np.asarray(out.xy_error, np.float32),
            "yaw_error": np.asarray(out.yaw_error, np.float32),
            "unstable": int(unstable.sum()),
            "unstable_mask": unstable,
            "done": np.asarray(out.done),
            "episode_return": np.asarray(out.episode_return, np.float32),
            "episode_length": np.asarray(out.episode_length, np.int64),
        }
        if np.asarray(out.truncated).any():
            info["final_obs"] = _to_numpy(out.final_obs)
        return StepResult(_to_numpy(self.state.obs), np.asarray(out.reward, np.float32),
                          np.asarray(out.terminated), np.asarray(out.truncated), info)

    def set_commands(self, command) -> None:
        """Overwrite the commands [B, 3] of the current state (tests, evaluation scripts)."""
        import jax.numpy as jnp

        c = jnp.asarray(np.asarray(command, np.float32))
        n = self.cfg.envs_per_robot
        parts = tuple(rs._replace(command=c[i * n:(i + 1) * n]) for i, rs in enumerate(self.state.robots))
        self.state = self._refresh_obs(self.state._replace(robots=parts))

    @property
    def joint_mask(self) -> np.ndarray:
        """[B, J_max] real joints (numpy; the CPU env's attribute of the same name)."""
        return np.asarray(self.static["joint_mask"])

    @property
    def command(self) -> np.ndarray:
        """[B, 3] commands of the current state: a read-only copy (write them with
        :meth:`set_commands`; an in-place write raises instead of being lost)."""
        c = np.concatenate([np.asarray(rs.command) for rs in self.state.robots]) if self.state is not None \
            else np.zeros((self.num_envs, 3), np.float32)
        c.flags.writeable = False
        return c

    @property
    def episode_return(self) -> np.ndarray:
        """[B] return so far of every environment's current episode (read-only copy)."""
        r = np.concatenate([np.asarray(rs.episode_return) for rs in self.state.robots]) \
            if self.state is not None else np.zeros(self.num_envs, np.float32)
        r.flags.writeable = False
        return r

    def set_physics_state(self, qpos_per_robot, qvel_per_robot) -> None:
        """Overwrite qpos/qvel ([n, nq] / [n, nv] per robot) of the current state (tests)."""
        import jax.numpy as jnp

        parts = []
        for rs, qp, qv in zip(self.state.robots, qpos_per_robot, qvel_per_robot):
            d = rs.data.replace(qpos=jnp.asarray(qp, jnp.float32), qvel=jnp.asarray(qv, jnp.float32))
            parts.append(rs._replace(data=d))
        self.state = self._refresh_obs(self.state._replace(robots=tuple(parts)))

    def physics_state(self) -> list[tuple[np.ndarray, np.ndarray]]:
        """(qpos [n, nq], qvel [n, nv]) per robot of the current state."""
        return [(np.asarray(rs.data.qpos), np.asarray(rs.data.qvel)) for rs in self.state.robots]

    def close(self) -> None:
        self.state = None

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    # ------------------------------------------------------------------ pure functions
    def initial_state(self, key) -> EnvState:
        """All environments reset (random bank entries when randomised). Jittable."""
        import jax
        import jax.numpy as jnp

        mjx = _mjx()
        n, J, F = self.cfg.envs_per_robot, self.J_max, self.F_max
        parts = []
        keys = jax.random.split(key, 3 * len(self.parts) + 1)
        for i, p in enumerate(self.parts):
            kp, ki, kc = keys[3 * i:3 * i + 3]
            pidx = jax.random.randint(kp, (n,), 0, p.K, dtype=jnp.int32) if p.K > 1 else jnp.zeros(n, jnp.int32)
            d0 = mjx.make_data(p.mx, device=_local_device())
            data = jax.tree_util.tree_map(lambda x: jnp.broadcast_to(x, (n,) + x.shape), d0)
            idx = jax.random.randint(ki, (n,), 0, p.K) if p.random_init else jnp.zeros(n, jnp.int32)
            data = data.replace(qpos=p.init_qpos[idx], qvel=p.init_qvel[idx])
            parts.append(RobotState(
                data=data, pidx=pidx, last_action=jnp.zeros((n, J)),
                command=2.0 * jax.random.uniform(kc, (n, 3)) - 1.0,
                contact=jnp.zeros((n, F), bool), air_time=jnp.zeros((n, F)),
                episode_step=jnp.zeros(n, jnp.int32), episode_return=jnp.zeros(n)))
        state = EnvState(robots=tuple(parts), obs=None)
        return self._refresh_obs(state, keys[-1])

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

    def _per_robot(self, values: list):
        import jax.numpy as jnp

        n = self.cfg.envs_per_robot
        return jnp.repeat(jnp.asarray(values, jnp.float32), n)

    def _observe(self, robots, tr, key) -> Observation:
        import jax
        import jax.numpy as jnp

        B, J, F = self.num_envs, self.J_max, self.F_max
        prm = self._params(robots)
        st = self.static
        q, qd, ang = tr["q"], tr["qd"], tr["ang"]
        grav = task.projected_gravity(jnp, tr["quat"])
        lin = task.quat_rotate_inverse(jnp, tr["quat"], tr["linw"])
        command = self._cat(rs.command for rs in robots)
        last_action = self._cat(rs.last_action for rs in robots)
        contact = self._cat(rs.contact for rs in robots)
        air_time = self._cat(rs.air_time for rs in robots)
        k_noise, k_dj, k_df = jax.random.split(key, 3)
        if any(p.noise for p in self.parts):
            sc = [[g["joint_position"], g["joint_velocity"], g["angular_velocity"], g["gravity"]] if g else [0.0] * 4
                  for g in (p.noise for p in self.parts)]
            sc = jnp.repeat(jnp.asarray(sc, jnp.float32), self.cfg.envs_per_robot, axis=0)
            u = jax.random.uniform(k_noise, (B, 2 * J + 6))
            q = task.add_uniform_noise(jnp, q, u[:, :J], sc[:, :1])
            qd = task.add_uniform_noise(jnp, qd, u[:, J:2 * J], sc[:, 1:2])
            ang = task.add_uniform_noise(jnp, ang, u[:, 2 * J:2 * J + 3], sc[:, 2:3])
            grav = task.add_uniform_noise(jnp, grav, u[:, 2 * J + 3:], sc[:, 3:4])
        joint_obs = task.joint_observation(jnp, q, qd, prm["q_nominal"], last_action, st["joint_mask"])
        foot_obs = task.foot_observation(jnp, contact, air_time, st["foot_mask"])
        if any(p.dropout for p in self.parts):
            pj = self._per_robot([float(p.dropout["joint_probability"]) if p.dropout else 0.0 for p in self.parts])
            pf = self._per_robot([float(p.dropout["foot_probability"]) if p.dropout else 0.0 for p in self.parts])
            joint_obs = task.dropout(jnp, joint_obs, jax.random.uniform(k_dj, (B, J)), pj[:, None], MISSING)
            foot_obs = task.dropout(jnp, foot_obs, jax.random.uniform(k_df, (B, F)), pf[:, None], MISSING)
        general = task.general_observation(jnp, ang, command, grav, prm["general_vec"])
        critic = task.critic_observation(jnp, lin, general, tr["pos"][:, 2], st["nominal_height"])
        fin = lambda x: jnp.nan_to_num(x.astype(jnp.float32), nan=0.0, posinf=0.0, neginf=0.0)  # noqa: E731
        return Observation(
            joint_obs=fin(joint_obs), joint_desc=prm["joint_desc"].astype(jnp.float32),
            joint_mask=st["joint_mask"], foot_obs=fin(foot_obs), foot_desc=prm["foot_desc"].astype(jnp.float32),
            foot_mask=st["foot_mask"], general=fin(general), critic_general=fin(critic),
            robot_id=st["robot_id"], morph_group=st["morph_group"])

    def step_fn(self, state: EnvState, actions, key, global_step):
        """One policy step of every environment: ``(state, actions [B, J_max], key, global_step [B])
        -> (state, StepOut)``. Pure and jittable; finished rows are reset in the returned state."""
        import jax
        import jax.numpy as jnp

        cfg, B, J, F = self.cfg, self.num_envs, self.J_max, self.F_max
        n = cfg.envs_per_robot
        st = self.static
        robots = state.robots
        prm = self._params(robots)
        k_push, k_reset, k_cmd, k_par, k_obs, k_final = jax.random.split(key, 6)
        a = jnp.clip(jnp.nan_to_num(actions.astype(jnp.float32), nan=0.0, posinf=ACTION_CLIP, neginf=-ACTION_CLIP),
                     -ACTION_CLIP, ACTION_CLIP)
        a = jnp.where(st["joint_mask"], a, 0.0)
        last_action = self._cat(rs.last_action for rs in robots)
        applied = jnp.where(prm["delay"][:, None] > 0, last_action, a)
        target = prm["q_nominal"] + prm["sigma_a"][:, None] * applied + prm["joint_offset"]
        qd_prev = self._trunk(robots)["qd"]
        # physics per robot
        new_data, unstable, trunk_contact, n_col, tau_sq, contact = [], [], [], [], [], []
        thr = cfg.unstable_threshold
        for i, (p, rs) in enumerate(zip(self.parts, robots)):
            d, cf, ct, cc, tau = p.physics(rs.data, rs.pidx, target[i * n:(i + 1) * n, :p.J])
            bad = ~(jnp.all(jnp.isfinite(d.qpos), axis=1) & jnp.all(jnp.isfinite(d.qvel), axis=1))
            bad = bad | (jnp.max(jnp.abs(jnp.nan_to_num(d.qpos, nan=0.0)), axis=1) > thr) | \
                (jnp.max(jnp.abs(jnp.nan_to_num(d.qvel, nan=0.0)), axis=1) > thr)
            # velocity limits (randomised): clip the joint velocities after the policy step
            vl = prm["velocity_limit"][i * n:(i + 1) * n, :p.J]
            qv = d.qvel.at[:, p.dadr].set(jnp.clip(d.qvel[:, p.dadr], -vl, vl))
            qpos = jnp.where(bad[:, None], p.qpos0[None], d.qpos)
            qv = jnp.where(bad[:, None], 0.0, qv)
            d = d.replace(qpos=qpos, qvel=qv)
            new_data.append(d)
            unstable.append(bad)
            trunk_contact.append(ct & ~bad)
            n_col.append(jnp.where(bad, 0.0, cc))
            tau_sq.append(jnp.pad(jnp.where(bad[:, None], 0.0, tau), ((0, 0), (0, J - p.J))))
            contact.append(jnp.pad(cf & ~bad[:, None], ((0, 0), (0, F - cf.shape[1]))))
        unstable = self._cat(unstable)
        trunk_contact = self._cat(trunk_contact)
        n_col = self._cat(n_col)
        tau_sq = self._cat(tau_sq)
        contact = self._cat(contact) & st["foot_real"]
        qd_prev = jnp.where(unstable[:, None], 0.0, qd_prev)
        robots = tuple(rs._replace(data=d) for rs, d in zip(robots, new_data))
        tr = self._trunk(robots)
        # task math (urma_cli.env.task with jax.numpy)
        lin_vel = task.quat_rotate_inverse(jnp, tr["quat"], tr["linw"])
        rp = task.roll_pitch(jnp, tr["quat"])
        height = tr["pos"][:, 2]
        command = self._cat(rs.command for rs in robots)
        air_time = self._cat(rs.air_time for rs in robots)
        new_air, air_prev = task.update_air_time(jnp, contact, air_time, self.dt)
        terms = task.reward_terms(
            jnp, lin_vel=lin_vel, ang_vel=tr["ang"], command=command, rp=rp,
            q=tr["q"], q_nominal=prm["q_nominal"], range_lo=prm["range_lo"], range_hi=prm["range_hi"],
            qd=tr["qd"], qd_prev=qd_prev, tau_sq=tau_sq, action=a, last_action=last_action,
            joint_mask=st["joint_mask"], height=height, nominal_height=st["nominal_height"],
            n_collisions=n_col, contact=contact, air_time_prev=air_prev, foot_mask=st["foot_real"],
            pair_left=st["pair_left"], pair_right=st["pair_right"], pair_mask=st["pair_mask"], dt=self.dt)
        if cfg.curriculum:
            curriculum = task.curriculum_factor(jnp, global_step, st["curriculum_steps"])
        else:
            curriculum = jnp.ones(B)
        reward, weighted = task.combine_rewards(jnp, terms, st["coefficients"], curriculum, self.dt)
        xy_err, yaw_err = task.tracking_errors(jnp, lin_vel, tr["ang"], command)
        terminated = task.terminations(jnp, height_kind=st["height_kind"], trunk_contact=trunk_contact,
                                       height=height, min_height=st["min_height"]) | unstable
        reward = jnp.where(unstable, 0.0, reward)
        weighted = jnp.where(unstable[:, None], 0.0, weighted)
        xy_err = jnp.where(unstable, 0.0, xy_err)
        yaw_err = jnp.where(unstable, 0.0, yaw_err)
        episode_step = self._cat(rs.episode_step for rs in robots) + 1
        truncated = task.truncations(jnp, episode_step, cfg.episode_steps) & ~terminated
        episode_return = self._cat(rs.episode_return for rs in robots) + reward
        done = terminated | truncated
        pre = tuple(rs._replace(last_action=a[i * n:(i + 1) * n], contact=contact[i * n:(i + 1) * n],
                                air_time=new_air[i * n:(i + 1) * n]) for i, rs in enumerate(robots))
        final_obs = self._observe(pre, tr, k_final)
        out = StepOut(reward=reward, terminated=terminated, truncated=truncated, done=done,
                      episode_return=jnp.where(done, episode_return, 0.0),
                      episode_length=jnp.where(done, episode_step, 0).astype(jnp.int32),
                      xy_error=xy_err, yaw_error=yaw_err, unstable=unstable, reward_terms=weighted,
                      final_obs=final_obs)
        # bookkeeping, pushes, resets, resampling (per robot)
        u_cmd = jax.random.uniform(k_cmd, (B,))
        new_cmd = jax.random.uniform(jax.random.fold_in(k_cmd, 1), (B, 3))
        reset_cmd = 2.0 * jax.random.uniform(jax.random.fold_in(k_cmd, 2), (B, 3)) - 1.0
        command = jnp.where(done[:, None], reset_cmd, command)
        command = task.resample_commands(jnp, command, u_cmd, new_cmd, cfg.command_resample_prob)
        last_action = jnp.where(done[:, None], 0.0, a)
        contact = jnp.where(done[:, None], False, contact)
        new_air = jnp.where(done[:, None], 0.0, new_air)
        episode_step = jnp.where(done, 0, episode_step).astype(jnp.int32)
        episode_return = jnp.where(done, 0.0, episode_return)
        parts = []
        for i, (p, rs) in enumerate(zip(self.parts, robots)):
            sl = slice(i * n, (i + 1) * n)
            d = rs.data
            kp_, kr_, ks_ = jax.random.fold_in(k_push, i), jax.random.fold_in(k_reset, i), jax.random.fold_in(k_par, i)
            if p.pushes is not None:
                g = p.pushes
                k1, k2, k3 = jax.random.split(kp_, 3)
                push = jax.random.uniform(k1, (n,)) < float(g["probability"])
                lo, hi = g["velocity"]
                v = jax.random.uniform(k2, (n, 2), minval=lo, maxval=hi)
                modes = list(g.get("modes", ["set", "add"]))
                pick = jnp.floor(jax.random.uniform(k3, (n,)) * len(modes)).astype(jnp.int32)
                is_add = jnp.asarray([m == "add" for m in modes])[jnp.clip(pick, 0, len(modes) - 1)]
                idx = p.free_dadr
                cur = d.qvel[:, idx:idx + 2]
                new = jnp.where(is_add[:, None], cur + v, v)
                d = d.replace(qvel=d.qvel.at[:, idx:idx + 2].set(jnp.where(push[:, None], new, cur)))
            dn = done[sl]
            if p.random_init:
                ridx = jax.random.randint(kr_, (n,), 0, p.K)
            else:
                ridx = jnp.zeros(n, jnp.int32)
            d = d.replace(qpos=jnp.where(dn[:, None], p.init_qpos[ridx], d.qpos),
                          qvel=jnp.where(dn[:, None], p.init_qvel[ridx], d.qvel))
            pidx = rs.pidx
            if p.resample_params and p.K > 1:
                k1, k2 = jax.random.split(ks_)
                change = jax.random.uniform(k1, (n,)) < p.resample_prob
                pidx = jnp.where(change, jax.random.randint(k2, (n,), 0, p.K, dtype=jnp.int32), pidx)
            parts.append(RobotState(data=d, pidx=pidx, last_action=last_action[sl], command=command[sl],
                                    contact=contact[sl], air_time=new_air[sl], episode_step=episode_step[sl],
                                    episode_return=episode_return[sl]))
        parts = tuple(parts)
        obs = self._observe(parts, self._trunk(parts), k_obs)
        return EnvState(robots=parts, obs=obs), out


def _to_numpy(obs: Observation) -> Observation:
    import jax

    return Observation(*[np.asarray(x) for x in jax.device_get(tuple(obs))])

