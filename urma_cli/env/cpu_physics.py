"""MuJoCo C-engine physics of one robot's environments, stepped in batches by ``mujoco.rollout``
(the physics of the CPU env, cpu_env.py; the MJX bank, mjx_env.py, samples its models here too).

Per robot: the model of ``model.xml`` (meshes dropped) plus sensors this module adds to the
MjSpec, so that everything the task needs per substep is computed in C inside the rollout:

* one ``contact`` sensor per foot geom against the floor (``found`` = number of contacts),
* one ``contact`` sensor per robot body that has a non-foot collision geom, the trunk first,
  against the floor; a body's own foot contacts are subtracted, so "body touches the floor"
  means a non-foot geom of it does (trunk: termination; all: T12 counts such bodies, as the
  reference implementation counts collision groups such as trunk, thigh, calf),
* one ``actuatorfrc`` sensor per actuator (T9).
(Per-body rather than per-geom sensors: measured 10-15 % less physics time on humanoids with
50 collision geoms; sensors on just the feet and the trunk cost next to nothing.)

Sensor values of a substep are computed in ``mj_forward`` *before* that substep's integration,
so over the 4 substeps of a policy step they cover the states 0..3 of that step; contacts are
OR-ed over the substeps ("touched during the policy step"), torques averaged (tau^2). A contact
is any contact MuJoCo finds (penetration within the margin); the templates'
``feet.contact_force_threshold`` is not used.

The PD law runs inside the physics step: actuators are MuJoCo position actuators with
``gainprm[0] = kp``, ``biasprm[1:3] = (-kp, -kd)``, ``forcerange = +-torque limit``; the env
writes ``ctrl = q_target``. A :class:`Stepper` (one persistent ``mujoco.rollout.Rollout``
thread pool) runs all robots of a policy step in consecutive calls, one per robot (models in
one call must have the same sizes), ``nstep = substeps``. Models are shared by all
environments of a robot unless a randomisation
group changes model parameters; then each environment has its own MjModel copy (the list form
of ``rollout``). Warm starts are zero at each policy step, which keeps results independent of
which thread ran an environment (deterministic).

Instability: MuJoCo resets a diverging MjData inside ``mj_step`` (time goes back to 0), so an
environment is flagged unstable when its final time is not the expected one, or when its state
holds NaN/inf or values above ``EnvConfig.unstable_threshold``.
"""

from __future__ import annotations

import copy
from dataclasses import dataclass

import mujoco
import mujoco.rollout
import numpy as np

from urma_cli.errors import UrmaError
from urma_cli.registry import Robot, load_spec

_FOUND = 1 << int(mujoco.mjtConDataField.mjCONDATA_FOUND)


def _floor_geoms(model: mujoco.MjModel) -> list[int]:
    return [g for g in range(model.ngeom)
            if model.geom_bodyid[g] == 0 and model.geom_type[g] == mujoco.mjtGeom.mjGEOM_PLANE]


@dataclass
class SensorLayout:
    foot: np.ndarray        # [F] sensordata addresses
    body: np.ndarray        # [K] collision bodies, the trunk first
    actuator: np.ndarray    # [nu]


class RobotPhysics:
    """Compiled model(s), thread data and rollout buffers of one robot's N environments."""

    def __init__(self, robot: Robot, n_envs: int, timestep: float, substeps: int, nthread: int):
        self.robot = robot
        self.n = n_envs
        self.substeps = substeps
        path = robot.model_path
        spec = load_spec(path, visual=False)
        spec.option.timestep = timestep
        try:
            base = spec.compile()
        except Exception as exc:
            raise UrmaError(f"MuJoCo cannot compile the model: {str(exc).splitlines()[0]}", path=path) from None
        floor_name = self._find_floor(base)
        self._find_joints(base)
        self._find_trunk_and_feet(base)
        self.model = model = self._compile_with_sensors(spec, base, floor_name)
        self._state_layout(model)
        # buffers
        self.models: list[mujoco.MjModel] = [model] * n_envs  # rollout wants one per env
        self.per_env_models = False
        self.nthread = max(int(nthread), 1)
        self.datas = [mujoco.MjData(model) for _ in range(self.nthread)]
        self.state = np.tile(self.state0, (n_envs, 1))
        self.control = np.zeros((n_envs, substeps, self.nu))
        self.out_state = np.zeros((n_envs, substeps, self.nstate))
        self.out_sens = np.zeros((n_envs, substeps, self.nsens))
        self.warmstart = np.zeros((n_envs, self.nv))
        # nominal values read from the model (for randomisation)
        self.trunk_mass0 = float(model.body_mass[self.trunk_body])
        self.trunk_inertia0 = model.body_inertia[self.trunk_body].copy()
        self.trunk_ipos0 = model.body_ipos[self.trunk_body].copy()
        self.foot_size0 = model.geom_size[self.foot_geoms].copy()
        self.geom_friction0 = model.geom_friction.copy()
        self.geom_solref0 = model.geom_solref.copy()
        self.total_mass0 = float(model.body_mass[1:].sum())

    def _find_floor(self, base: mujoco.MjModel) -> str:
        """``floor_geom`` (the first plane of the worldbody); returns its name."""
        path = self.robot.model_path
        floors = _floor_geoms(base)
        if not floors:
            raise UrmaError("the model has no floor (a plane geom in the worldbody)", path=path)
        floor_name = mujoco.mj_id2name(base, mujoco.mjtObj.mjOBJ_GEOM, floors[0])
        if not floor_name:
            raise UrmaError("the floor geom must be named", path=path)
        self.floor_geom = floors[0]
        return floor_name

    def _find_joints(self, base: mujoco.MjModel) -> None:
        """Joint ids, qpos/dof addresses and actuators in robot.yaml order."""
        robot, path = self.robot, self.robot.model_path
        self.joint_ids = np.array([self._id(base, mujoco.mjtObj.mjOBJ_JOINT, j) for j in robot.joints])
        self.qadr = base.jnt_qposadr[self.joint_ids].astype(np.int64)
        self.dadr = base.jnt_dofadr[self.joint_ids].astype(np.int64)
        act = []
        for j, jid in zip(robot.joints, self.joint_ids):
            a = mujoco.mj_name2id(base, mujoco.mjtObj.mjOBJ_ACTUATOR, j)
            if a < 0:
                hits = [i for i in range(base.nu) if base.actuator_trnid[i, 0] == jid]
                if not hits:
                    raise UrmaError(f"no actuator drives joint '{j}'", path=path)
                a = hits[0]
            act.append(a)
        self.act_ids = np.array(act, dtype=np.int64)
        if base.nu != len(act):
            raise UrmaError(f"model has {base.nu} actuators but robot.yaml lists {len(act)} joints", path=path)

    def _find_trunk_and_feet(self, base: mujoco.MjModel) -> None:
        """The trunk body and its free joint, foot geoms, collision geoms and collision bodies."""
        robot = self.robot
        trunk_name = robot.info.trunk or mujoco.mj_id2name(base, mujoco.mjtObj.mjOBJ_BODY, 1)
        self.trunk_body = self._id(base, mujoco.mjtObj.mjOBJ_BODY, trunk_name)
        free = [j for j in range(base.njnt) if base.jnt_type[j] == mujoco.mjtJoint.mjJNT_FREE]
        if not free or base.jnt_bodyid[free[0]] != self.trunk_body:
            raise UrmaError(f"the trunk body '{trunk_name}' must carry the free joint", path=robot.model_path)
        self.free_qadr = int(base.jnt_qposadr[free[0]])
        self.free_dadr = int(base.jnt_dofadr[free[0]])
        self.foot_geoms = np.array([self._id(base, mujoco.mjtObj.mjOBJ_GEOM, f.geom) for f in robot.feet],
                                   dtype=np.int64)
        robot_geoms = [g for g in range(base.ngeom)
                       if base.geom_bodyid[g] != 0 and (base.geom_contype[g] or base.geom_conaffinity[g])]
        foot_set = set(self.foot_geoms.tolist())
        self.collision_geoms = np.array([g for g in robot_geoms if g not in foot_set], dtype=np.int64)
        # collision bodies: bodies with a non-foot collision geom, the trunk first
        bodies = [self.trunk_body] + sorted({int(base.geom_bodyid[g]) for g in self.collision_geoms}
                                            - {self.trunk_body})
        self.collision_bodies = np.array(bodies, dtype=np.int64)
        # feet_on_body[k, f] = 1 if foot geom f belongs to collision body k (its contacts are subtracted)
        self.feet_on_body = np.array([[1.0 if int(base.geom_bodyid[g]) == b else 0.0 for g in self.foot_geoms]
                                      for b in bodies]).reshape(len(bodies), len(self.foot_geoms))

    def _compile_with_sensors(self, spec, base: mujoco.MjModel, floor_name: str) -> mujoco.MjModel:
        """The model with the env's sensors (module docs) instead of the file's; sets ``sensors``."""
        path = self.robot.model_path
        bodies = [int(b) for b in self.collision_bodies]
        for sen in list(spec.sensors):
            spec.delete(sen)
        names = [mujoco.mj_id2name(base, mujoco.mjtObj.mjOBJ_GEOM, int(g)) for g in self.foot_geoms]
        for i, g in enumerate(names):
            spec.add_sensor(name=f"_urma_foot{i}", type=mujoco.mjtSensor.mjSENS_CONTACT,
                            objtype=mujoco.mjtObj.mjOBJ_GEOM, objname=g,
                            reftype=mujoco.mjtObj.mjOBJ_GEOM, refname=floor_name, intprm=[_FOUND, 0, 1])
        for i, b in enumerate(bodies):
            bname = mujoco.mj_id2name(base, mujoco.mjtObj.mjOBJ_BODY, int(b))
            if not bname:
                bname = f"_urma_body{b}"
                spec.bodies[int(b)].name = bname
            spec.add_sensor(name=f"_urma_body{i}", type=mujoco.mjtSensor.mjSENS_CONTACT,
                            objtype=mujoco.mjtObj.mjOBJ_BODY, objname=bname,
                            reftype=mujoco.mjtObj.mjOBJ_GEOM, refname=floor_name, intprm=[_FOUND, 0, 1])
        for i, a in enumerate(self.act_ids):
            aname = mujoco.mj_id2name(base, mujoco.mjtObj.mjOBJ_ACTUATOR, int(a))
            if not aname:
                aname = f"_urma_act{a}"
                spec.actuators[int(a)].name = aname
            spec.add_sensor(name=f"_urma_frc{i}", type=mujoco.mjtSensor.mjSENS_ACTUATORFRC,
                            objtype=mujoco.mjtObj.mjOBJ_ACTUATOR, objname=aname)
        try:
            model = spec.compile()
        except Exception as exc:
            raise UrmaError(f"MuJoCo cannot compile the model with the env's sensors: {str(exc).splitlines()[0]}",
                            path=path) from None
        sid = lambda name: mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SENSOR, name)  # noqa: E731
        adr = lambda name: int(model.sensor_adr[sid(name)])  # noqa: E731
        for i, b in enumerate(bodies):  # the sensors watch the bodies meant
            if int(model.sensor_objid[sid(f"_urma_body{i}")]) != int(b):
                raise UrmaError("internal: collision sensor bound to the wrong body", path=path)
        self.sensors = SensorLayout(
            foot=np.array([adr(f"_urma_foot{i}") for i in range(len(self.foot_geoms))], dtype=np.int64),
            body=np.array([adr(f"_urma_body{i}") for i in range(len(bodies))], dtype=np.int64),
            actuator=np.array([adr(f"_urma_frc{i}") for i in range(len(self.act_ids))], dtype=np.int64),
        )
        return model

    def _state_layout(self, model: mujoco.MjModel) -> None:
        """Indices into the mjSTATE_FULLPHYSICS vector (time, qpos, qvel, act, ...) and the
        nominal state ``state0`` (qpos0: the nominal pose)."""
        spec_full = mujoco.mjtState.mjSTATE_FULLPHYSICS.value
        self.nstate = mujoco.mj_stateSize(model, spec_full)
        self.time_i = 0
        self.qpos_i = 1
        self.qvel_i = 1 + model.nq
        self.nq, self.nv, self.nu = model.nq, model.nv, model.nu
        self.nsens = model.nsensordata
        # state indices of the joints and of the free joint (qpos 7, qvel 6)
        self.q_idx = self.qpos_i + self.qadr
        self.qd_idx = self.qvel_i + self.dadr
        self.trunk_qpos_idx = slice(self.qpos_i + self.free_qadr, self.qpos_i + self.free_qadr + 7)
        self.trunk_qvel_idx = slice(self.qvel_i + self.free_dadr, self.qvel_i + self.free_dadr + 6)
        self.data0 = mujoco.MjData(model)
        self.state0 = np.empty(self.nstate)
        mujoco.mj_getState(model, self.data0, self.state0, spec_full)

    def _id(self, model, objtype, name) -> int:
        i = mujoco.mj_name2id(model, objtype, name)
        if i < 0:
            raise UrmaError(f"model has no {objtype.name[6:].lower()} named '{name}' (named in robot.yaml)",
                            path=self.robot.model_path)
        return i

    # ------------------------------------------------------------------ models
    def make_per_env_models(self) -> None:
        """One MjModel copy per environment (needed once any model parameter is randomised)."""
        if not self.per_env_models:
            self.models = [copy.copy(self.model) for _ in range(self.n)]
            self.per_env_models = True

    def apply_parameters(self, rows: np.ndarray, p: dict[str, np.ndarray]) -> None:
        """Write sampled parameters (row k of each array belongs to env rows[k]) into the models."""
        if not self.per_env_models:
            return
        a, jid, dadr = self.act_ids, self.joint_ids, self.dadr
        for k, i in enumerate(rows):
            m = self.models[int(i)]
            kp = p["kp"][k] * p["kp_scale"][k] * p["strength"][k]
            kd = p["kd"][k] * p["kd_scale"][k] * p["strength"][k]
            m.actuator_gainprm[a, 0] = kp
            m.actuator_biasprm[a, 1] = -kp
            m.actuator_biasprm[a, 2] = -kd
            tl = p["torque_limit"][k] * p["strength"][k]
            m.actuator_forcerange[a, 0] = -tl
            m.actuator_forcerange[a, 1] = tl
            m.actuator_ctrlrange[a, 0] = p["range_lo"][k]
            m.actuator_ctrlrange[a, 1] = p["range_hi"][k]
            m.jnt_range[jid, 0] = p["range_lo"][k]
            m.jnt_range[jid, 1] = p["range_hi"][k]
            m.dof_damping[dadr] = p["damping"][k]
            m.dof_armature[dadr] = p["armature"][k]
            m.dof_frictionloss[dadr] = p["friction"][k]
            m.jnt_stiffness[jid] = p["stiffness"][k]
            tm = (self.trunk_mass0 + p["added_mass"][k]) * p["trunk_mass_scale"][k]
            m.body_mass[self.trunk_body] = tm
            m.body_inertia[self.trunk_body] = self.trunk_inertia0 * (tm / self.trunk_mass0)
            m.body_ipos[self.trunk_body] = self.trunk_ipos0 + p["com_shift"][k]
            m.geom_size[self.foot_geoms] = self.foot_size0 * p["foot_scale"][k][:, None]
            m.geom_friction[:, 0] = p["ground_friction"][k]
            if np.isfinite(p["contact_stiffness"][k]):
                m.geom_solref[:, 0] = -p["contact_stiffness"][k]
                m.geom_solref[:, 1] = -p["contact_damping"][k]
            else:
                m.geom_solref[:] = self.geom_solref0
            m.opt.gravity[2] = -p["gravity"][k]
            mujoco.mj_setConst(m, self.datas[0])

    # ------------------------------------------------------------------ stepping
    def prepare(self, ctrl: np.ndarray) -> None:
        """Set the controls [N, nu] (held over the substeps), time 0 and zero warm starts."""
        self.control[:] = ctrl[:, None, :]
        self.state[:, self.time_i] = 0.0
        self.warmstart[:] = 0.0

    def finish(self) -> None:
        """Take the final substep's state as the new state."""
        self.state[:] = self.out_state[:, -1]

    def step(self, stepper: Stepper, ctrl: np.ndarray) -> None:
        """Advance all N environments by ``substeps`` physics steps with ``ctrl`` [N, nu]."""
        self.prepare(ctrl)
        stepper.run([self], self.substeps)
        self.finish()

    def contacts(self) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """From the last step's sensors: foot contact [N, F] and trunk contact [N] during the
        policy step (any substep), the number of non-foot bodies that touched the floor [N] and
        the mean squared actuator force [N, nu]."""
        sens = self.out_sens
        feet = sens[:, :, self.sensors.foot]                       # [N, S, F] contact counts
        body = sens[:, :, self.sensors.body]                       # [N, S, K]
        if feet.shape[-1]:
            body = body - feet @ self.feet_on_body.T
        touched = (body > 0.5).any(axis=1)                         # [N, K]
        tau = sens[:, :, self.sensors.actuator]
        tau_sq = np.einsum("nsj,nsj->nj", tau, tau) * (1.0 / self.substeps)
        return (feet > 0.5).any(axis=1), touched[:, 0], touched.sum(axis=1), tau_sq

    def unstable(self, threshold: float) -> np.ndarray:
        """[N] bool: NaN/inf/huge state or a reset inside mj_step (time not as expected)."""
        s = self.state
        expected = self.substeps * self.model.opt.timestep
        with np.errstate(invalid="ignore"):
            # NaN and inf fail the comparison, so one reduction catches them all
            ok = np.abs(s[:, 1:self.qvel_i + self.nv]).max(axis=1) <= threshold
            ok &= np.abs(s[:, self.time_i] - expected) <= 0.5 * self.model.opt.timestep
        return ~ok

    # ------------------------------------------------------------------ resets
    def lift_to_floor(self, qpos: np.ndarray) -> np.ndarray:
        """Shift each row's trunk up so that no geom penetrates the floor ([n, nq] in place)."""
        m, d = self.model, self.data0
        zi = self.free_qadr + 2
        for k in range(qpos.shape[0]):
            d.qpos[:] = qpos[k]
            mujoco.mj_kinematics(m, d)
            mujoco.mj_collision(m, d)
            pen = 0.0
            for c in range(d.ncon):
                con = d.contact[c]
                if con.geom1 == self.floor_geom or con.geom2 == self.floor_geom:
                    pen = max(pen, -float(con.dist))
            qpos[k, zi] += pen + 0.002 if pen > 0 else 0.0
        return qpos


class Stepper:
    """Persistent physics threads: ``run(batches)`` steps every batch, back to back.

    A batch has ``models`` (one per environment), ``datas`` (one per thread), ``state``,
    ``control``, ``warmstart``, ``out_state`` and ``out_sens`` arrays with the environments on
    the first axis. All batches of a policy step go to one ``mujoco.rollout.Rollout`` thread
    pool in consecutive calls, with no numpy work in between (measured on the 2-core machine:
    interleaving the env's numpy work between the per-robot calls cost 30-50 % more physics
    time for 13 robots x 3 envs, and a Python-thread split of the batches was slower still
    because the workers contend for the GIL between calls). Every environment is stepped
    independently (zero warm start), so the result does not depend on the number of threads.
    """

    def __init__(self, nthread: int):
        import mujoco.rollout

        self.nthread = max(1, int(nthread))
        self._pool = mujoco.rollout.Rollout(nthread=self.nthread if self.nthread > 1 else 0)

    def run(self, batches, nstep: int) -> None:
        pool = self._pool
        for b in batches:
            pool.rollout(b.models, b.datas, b.state, b.control, skip_checks=True, nstep=nstep,
                         initial_warmstart=b.warmstart, state=b.out_state, sensordata=b.out_sens)

    def close(self) -> None:
        if self._pool is not None:
            self._pool.close()
            self._pool = None
