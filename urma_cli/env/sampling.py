"""One robot's sampled environments: parameters, their descriptions and random initial states.

Used by both backends: the CPU env (cpu_env.py) samples its rows with these functions when it
is built, when parameters are resampled and at every reset; the MJX env (mjx_env.py) samples
its bank of ``MjxConfig.bank_size`` environments per robot with them once, on the host. The
random numbers come from the rows' own streams (streams.py), so environment ``e`` of robot
``r`` at one seed gets the same parameters and first initial state on either backend.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

import descriptors

from . import task
from .config import MODEL_GROUPS
from .cpu_physics import RobotPhysics
from .randomization import RandomizationSpec, sample_parameters, split_seen
from .robot_table import RobotTable


class Sample(NamedTuple):
    """Sampled values of ``n`` environments of one robot (unpadded: J joints, F feet)."""

    params: dict[str, np.ndarray]   # randomization.sample_parameters (PARAM_KEYS)
    joint_desc: np.ndarray          # [n, J, JOINT_DIM]
    foot_desc: np.ndarray | None    # [n, F, FOOT_DIM], None without feet or foot observations
    general_vec: np.ndarray         # [n, GENERAL_DIM]


def model_randomized(spec: RandomizationSpec) -> bool:
    """Whether a group that changes MjModel parameters is on (then every env has its own model)."""
    return any(spec.on(g) for g in MODEL_GROUPS)


def sample_environments(rng, rows: np.ndarray, phys: RobotPhysics, table: RobotTable,
                        spec: RandomizationSpec) -> Sample:
    """Sample new parameters for the local ``rows`` of one robot, write the physical ones into
    ``phys``'s per-environment models and describe the seen ones (SPEC §3, §7); with
    ``spec.part`` other than "both" one side keeps the nominal robot's seen values
    (randomization.split_seen). ``Sample.params`` are the physics' values."""
    p = sample_parameters(rng, len(rows), table.nominal, spec)
    p_phys, p_desc = split_seen(p, table.nominal, spec)
    phys.apply_parameters(rows, p_phys)
    joint_desc, foot_desc, general_vec = describe(table, p_desc)
    return Sample(p_phys, joint_desc, foot_desc, general_vec)


def describe(table: RobotTable, p: dict[str, np.ndarray]):
    """(joint descriptions [n, J, 23], foot descriptions [n, F, 10] or None, general vectors
    [n, 7]) of sampled parameters ``p`` (seen values only: kp, kd, sigma_a, added mass, ...)."""
    t, J, F = table, table.J, table.F
    n = p["sigma_a"].shape[0]
    kp = p["kp"].mean(axis=1)
    kd = p["kd"].mean(axis=1)
    mass = t.nominal.mass + p["added_mass"]
    size = np.broadcast_to(t.size, (n, 3))
    bmin = np.broadcast_to(t.bbox_min, (n, 3))
    bsize = np.broadcast_to(t.bbox_size, (n, 3))
    joint = descriptors.joint_vectors(
        position=np.broadcast_to(t.joint_position, (n, J, 3)),
        axis=np.broadcast_to(t.joint_axis, (n, J, 3)),
        child_joints=np.broadcast_to(t.child_joints, (n, J)),
        nominal=p["nominal"], torque_limit=p["torque_limit"], velocity_limit=p["velocity_limit"],
        damping=p["damping"], armature=p["armature"], stiffness=p["stiffness"], friction=p["friction"],
        range_lo=p["range_lo"], range_hi=p["range_hi"], kp=kp, kd=kd, sigma_a=p["sigma_a"],
        mass=mass, size=size, bbox_min=bmin, bbox_size=bsize)
    foot = None
    if F and t.foot_observations:
        foot = descriptors.foot_vectors(
            position=np.broadcast_to(t.foot_position, (n, F, 3)), kp=kp, kd=kd, sigma_a=p["sigma_a"],
            mass=mass, size=size, bbox_min=bmin, bbox_size=bsize)
    return joint, foot, descriptors.general_vector(kp, kd, p["sigma_a"], mass, size)


def initial_states(rng, phys: RobotPhysics, table: RobotTable, spec: RandomizationSpec, q_nominal: np.ndarray,
                   range_lo: np.ndarray, range_hi: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Random initial (qpos [n, nq], qvel [n, nv]) of ``n`` environments with the sampled nominal
    poses and ranges [n, J]: the trunk at the nominal height, lifted so that no geom penetrates
    the floor; random orientation, joint positions and velocities when ``initial_state`` is on."""
    ph, J = phys, table.J
    n = q_nominal.shape[0]
    qpos = np.tile(ph.state0[ph.qpos_i:ph.qpos_i + ph.nq], (n, 1))
    qvel = np.zeros((n, ph.nv))
    f, d = ph.free_qadr, ph.free_dadr
    qpos[:, f:f + 2] = 0.0
    qpos[:, f + 2] = table.nominal_height if table.nominal_height > 0 else qpos[:, f + 2]
    if spec.on("initial_state"):
        ig = spec.ranges.initial_state
        rp = rng.uniform(*ig.roll_pitch, size=(n, 2))
        yaw = rng.uniform(*ig.yaw, size=n)
        qpos[:, f + 3:f + 7] = task.quat_from_euler(np, rp[:, 0], rp[:, 1], yaw)
        qj = q_nominal * rng.uniform(*ig.joint_position_scale, size=(n, J))
        qpos[:, ph.qadr] = np.clip(qj, range_lo, range_hi)
        qvel[:, ph.dadr] = rng.uniform(*ig.joint_velocity, size=(n, J))
        qvel[:, d:d + 3] = rng.uniform(*ig.trunk_linear_velocity, size=(n, 3))
        qvel[:, d + 3:d + 6] = rng.uniform(*ig.trunk_angular_velocity, size=(n, 3))
    else:
        qpos[:, f + 3:f + 7] = [1.0, 0.0, 0.0, 0.0]
        qpos[:, ph.qadr] = q_nominal
    ph.lift_to_floor(qpos)
    return qpos, qvel
