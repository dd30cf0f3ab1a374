"""MJX physics of one robot's environments and the bank of its sampled environments.

:class:`RobotModel` holds, for one robot of an :class:`~urma_cli.env.mjx_env.MjxMultiRobotEnv`:

* the MJX model: the robot's ``model.xml`` compiled as the CPU physics compiles it (meshes
  dropped, timestep from EnvConfig) but without the contact/force sensors the CPU physics adds
  (MJX cannot run body contact sensors): contacts are read from ``mjx.Data``'s contact list
  instead (a geom touches the floor when a contact between the two has ``dist <
  includemargin``), actuator forces from ``actuator_force``. Semantics as on the CPU: foot
  contact per foot geom; a collision body (a body with a non-foot collision geom, the trunk
  first) touches when one of its non-foot geoms does. Both are collected after each substep,
  i.e. for the states 0..3 of the policy step, like the CPU sensors (OR over substeps for
  contacts, mean of tau^2). The constraint solver's warm start is zeroed at every policy step.
* the bank: ``K`` environments sampled on the host with the CPU backend's sampler
  (sampling.py: parameters from randomization.py written into ``K`` MjModel copies of
  cpu_physics.RobotPhysics after ``mj_setConst``, their descriptions, and initial states lifted
  to the floor), from the streams of environments ``0 .. K-1`` of the robot at the env's seed.
  Every MjModel field that differs between those copies becomes a batched model leaf
  (``field_bank[name]``, ``[K, ...]``); the per-environment task values are ``bank[name]``.

The static MJX flag ``dof_hasfrictionloss`` is computed from the base model; when friction loss
is randomised the base model gets the bank's largest value before ``put_model`` so the
friction-loss rows exist (rows with 0 friction loss then carry a zero-width constraint).
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import numpy as np

import descriptors
from urma_cli.errors import UrmaError
from urma_cli.registry import Robot, load_spec

from .config import EnvConfig
from .cpu_physics import RobotPhysics
from .randomization import RandomizationSpec
from .robot_table import RobotTable
from .sampling import initial_states, model_randomized, sample_environments
from .streams import EnvStreams, robot_key


@dataclass(frozen=True)
class MjxConfig:
    """Options of the MJX backend only (EnvConfig holds everything shared with the CPU)."""

    bank_size: int = 1024                 # sampled parameter sets / initial states per robot
    solver_iterations: int | None = None  # None: the model's (opt.iterations)
    ls_iterations: int | None = None      # None: the model's (opt.ls_iterations)


def mjx_module():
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


def local_device():
    """This process's first device (MJX's default, ``jax.devices()[0]``, belongs to process 0 in
    a multi-process run, learn/distributed.py)."""
    import jax

    return jax.local_devices()[0]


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


def _pad(a: np.ndarray, size: int, fill=0.0) -> np.ndarray:
    """``a`` [n, k, ...] padded along axis 1 to ``size`` with ``fill``."""
    a = np.asarray(a)
    out = np.full((a.shape[0], size) + a.shape[2:], fill, dtype=a.dtype)
    out[:, :a.shape[1]] = a
    return out


def compile_model(robot: Robot, cfg: EnvConfig, mjx_cfg: MjxConfig, phys: RobotPhysics):
    """The robot's MjModel without sensors (the MJX model), checked against the CPU physics'."""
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
    ph = phys
    if (model.nq, model.nv, model.nu, model.ngeom, model.nbody) != (ph.nq, ph.nv, ph.nu, ph.model.ngeom,
                                                                     ph.model.nbody):
        raise UrmaError("the MJX model differs in size from the CPU model", path=robot.model_path)
    return model


def varying_fields(model, phys: RobotPhysics, probe) -> dict[str, np.ndarray]:
    """MjModel fields [K, ...] that differ between the K sampled model copies of ``phys`` (or
    from ``model``), and ``opt.gravity`` when it does; empty without per-environment models."""
    base = phys.model
    models = phys.models if phys.per_env_models else [base]
    varying: dict[str, np.ndarray] = {}
    if len(models) < 2:
        return varying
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
    return varying


class RobotModel:
    """Static data of one robot inside the MJX batch (host numpy + device constants)."""

    def __init__(self, index: int, robot: Robot, phys: RobotPhysics, table: RobotTable, spec: RandomizationSpec,
                 cfg: EnvConfig, mjx_cfg: MjxConfig, seed: int, J_max: int, F_max: int):
        """``phys``: the robot's CPU physics with one environment per bank entry (K = phys.n)."""
        import jax.numpy as jnp

        self.index, self.robot = index, robot
        self.J, self.F, self.K = table.J, table.F, phys.n
        self._sample_bank(phys, table, spec, seed, J_max, F_max)
        self._build_model(robot, phys, cfg, mjx_cfg)
        # indices (robot.yaml order), as the CPU physics reads them
        self.qadr, self.dadr, self.act_ids = np.asarray(phys.qadr), np.asarray(phys.dadr), np.asarray(phys.act_ids)
        self.free_qadr, self.free_dadr = int(phys.free_qadr), int(phys.free_dadr)
        self.floor = int(phys.floor_geom)
        self.foot_geoms = np.asarray(phys.foot_geoms, np.int64)
        self.collision_geoms = np.asarray(phys.collision_geoms, np.int64)
        # collision bodies as the CPU physics defines them: bodies with a non-foot collision
        # geom, the trunk first; a body "touches" when one of its non-foot geoms does
        tb = int(phys.trunk_body)
        bodies = [tb] + sorted({int(self.model.geom_bodyid[g]) for g in self.collision_geoms} - {tb})
        self.geom_to_body = (self.model.geom_bodyid[self.collision_geoms][:, None]
                             == np.asarray(bodies)[None]).astype(np.float32)
        self.qpos0 = jnp.asarray(phys.state0[phys.qpos_i:phys.qpos_i + phys.nq], jnp.float32)
        self.resample_prob = float(spec.resample_probability)
        self.resample_params = bool(model_randomized(spec) or spec.on("delay"))
        self.pushes = spec.ranges.pushes if spec.on("pushes") else None
        self.random_init = self.K > 1
        self._substeps = int(cfg.substeps)

    def _sample_bank(self, phys: RobotPhysics, table: RobotTable, spec: RandomizationSpec, seed: int,
                     J_max: int, F_max: int) -> None:
        """``bank`` (task values [K, ...] padded to J_max / F_max) and the K initial states."""
        import jax.numpy as jnp

        K = self.K
        if model_randomized(spec):
            phys.make_per_env_models()
        rng = EnvStreams(seed, np.full(K, robot_key(self.robot.name)), np.arange(K)).rows()
        smp = sample_environments(rng, np.arange(K), phys, table, spec)
        p = smp.params
        qpos, qvel = initial_states(rng, phys, table, spec, p["nominal"], p["range_lo"], p["range_hi"])
        foot_desc = np.zeros((K, F_max, descriptors.FOOT_DIM), np.float32)
        if smp.foot_desc is not None:
            foot_desc[:, :self.F] = smp.foot_desc
        vl = p["velocity_limit"]
        bank = {
            "q_nominal": _pad(p["nominal"], J_max),
            "sigma_a": p["sigma_a"],
            "joint_offset": _pad(p["joint_offset"], J_max),
            "range_lo": _pad(p["range_lo"], J_max),
            "range_hi": _pad(p["range_hi"], J_max),
            "velocity_limit": _pad(np.where(np.isfinite(vl), vl, 1e9), J_max, 1e9),
            "delay": p["delay"] > 0,
            "joint_desc": _pad(smp.joint_desc.astype(np.float32), J_max),
            "foot_desc": foot_desc,
            "general_vec": smp.general_vec,
        }
        self.bank = {k: jnp.asarray(v) for k, v in bank.items()}
        self.init_qpos = jnp.asarray(qpos, jnp.float32)
        self.init_qvel = jnp.asarray(qvel, jnp.float32)

    def _build_model(self, robot: Robot, phys: RobotPhysics, cfg: EnvConfig, mjx_cfg: MjxConfig) -> None:
        """``model`` (MjModel), ``mx`` (mjx.Model on this process's device) and ``field_bank``."""
        import jax.numpy as jnp

        mjx = mjx_module()
        model = compile_model(robot, cfg, mjx_cfg, phys)
        self.model = model
        varying = varying_fields(model, phys, mjx.put_model(model, device=local_device()))
        if "dof_frictionloss" in varying:
            model.dof_frictionloss[:] = np.maximum(varying["dof_frictionloss"].max(axis=0), model.dof_frictionloss)
        self.mx = mjx.put_model(model, device=local_device())
        self.field_bank = {k: jnp.asarray(v, jnp.float32) for k, v in varying.items()}
        # geom bounding radii follow the (randomised) foot sizes for the broad phase
        if "geom_size" in self.field_bank and "geom_rbound" not in self.field_bank:
            scale = np.ones((self.K, model.ngeom))
            gs = varying["geom_size"]
            nz = model.geom_size[:, 0] > 0
            scale[:, nz] = gs[:, nz, 0] / model.geom_size[nz, 0]
            self.field_bank["geom_rbound"] = jnp.asarray(model.geom_rbound[None] * scale, jnp.float32)

    # ------------------------------------------------------------------ physics
    def physics(self, data, pidx, ctrl):
        """Advance the n environments by ``substeps`` steps with PD targets ``ctrl`` [n, J].
        Returns (data, foot contact [n, F], trunk contact [n], touching bodies [n], tau^2 [n, J])."""
        import jax
        import jax.numpy as jnp

        mjx = mjx_module()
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
