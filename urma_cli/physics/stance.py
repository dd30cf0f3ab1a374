"""A robot at rest as the physics sees it: the names of a robot record resolved in a MuJoCo model.

A :class:`Stance` is what the statics and the hold test need besides the compiled model: the
controlled joints (actuator order), their nominal values, the trunk height of the nominal pose,
the feet (name and geom) and the trunk body. It is read from a robot's records of
``robot.yaml`` and ``description.yaml`` (:mod:`urma_cli.robot_records`; of a registry robot, or
of a folder being onboarded, in memory). The functions below look the names up in a model and
refuse a missing one with a one-line :class:`~urma_cli.errors.UrmaError` naming the file.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import mujoco
import numpy as np

from ..errors import UrmaError
from ..robot_records import Description, RobotInfo


@dataclass(frozen=True)
class Stance:
    """The nominal stance of one robot, by name (see the module docstring)."""

    joints: tuple[str, ...]          # controlled joints, robot.yaml order (= actuator order)
    nominal: tuple[float, ...]       # nominal value of each joint
    height: float | None             # trunk height of the nominal pose (robot.yaml nominal_height)
    feet: tuple[str, ...]            # foot names
    foot_geoms: tuple[str, ...]      # the geom of each foot ("" when the record names none)
    trunk: str | None                # trunk body; None: the free-joint body
    model_file: Path                 # the files the names come from (for error messages)
    record_file: Path
    torque_limits: Mapping[str, float] = field(default_factory=dict)  # description.yaml, per joint

    @classmethod
    def from_record(cls, info: RobotInfo | Mapping[str, Any], description: Description | Mapping[str, Any],
                    folder: Path) -> Stance:
        """From robot.yaml (``info``) and description.yaml of the robot folder ``folder``: their
        records, or (a folder being onboarded) the mappings their files will hold, read into
        records by the same schema."""
        folder = Path(folder)
        if isinstance(info, Mapping):
            info = RobotInfo.read(dict(info), folder / "robot.yaml")
        if isinstance(description, Mapping):
            description = Description.read(dict(description), folder / "description.yaml")
        joints = tuple(info.joints)
        return cls(joints=joints, nominal=tuple(float(info.nominal_pose[j]) for j in joints),
                   height=float(info.nominal_height),
                   feet=tuple(f.name for f in info.feet), foot_geoms=tuple(f.geom for f in info.feet),
                   trunk=info.trunk, model_file=folder / "model.xml", record_file=folder / "robot.yaml",
                   torque_limits={j.name: float(j.torque_limit) for j in description.joints})

    @property
    def nominal_array(self) -> np.ndarray:
        return np.array(self.nominal, dtype=float)


def free_joint(model, stance: Stance) -> int:
    """Id of the first free joint (the floating base)."""
    free = np.flatnonzero(model.jnt_type == mujoco.mjtJoint.mjJNT_FREE)
    if not free.size:
        raise UrmaError("model.xml has no free joint", path=stance.model_file)
    return int(free[0])


def trunk_body_id(model, stance: Stance) -> int:
    """The body whose height and tilt are judged: the stance's trunk or the free-joint body."""
    if stance.trunk:
        bid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, stance.trunk)
        if bid >= 0:
            return bid
        raise UrmaError(f"trunk body '{stance.trunk}' is not in model.xml", path=stance.record_file)
    return int(model.jnt_bodyid[free_joint(model, stance)])


def actuator_joints(model, stance: Stance) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """For each controlled joint: actuator id, qpos address, dof address (checked by name)."""
    act, qadr, dadr = [], [], []
    for name in stance.joints:
        jid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, name)
        if jid < 0:
            raise UrmaError(f"joint '{name}' of robot.yaml is not in model.xml", path=stance.model_file)
        aids = [a for a in range(model.nu)
                if model.actuator_trntype[a] == mujoco.mjtTrn.mjTRN_JOINT and model.actuator_trnid[a, 0] == jid]
        if not aids:
            raise UrmaError(f"joint '{name}' has no actuator in model.xml", path=stance.model_file)
        act.append(aids[0])
        qadr.append(int(model.jnt_qposadr[jid]))
        dadr.append(int(model.jnt_dofadr[jid]))
    return np.array(act), np.array(qadr), np.array(dadr)


def nominal_qpos(model, stance: Stance) -> np.ndarray:
    """qpos of the nominal pose: trunk free joint at (0, 0, nominal height), upright."""
    q = model.qpos0.copy()
    a = int(model.jnt_qposadr[free_joint(model, stance)])
    if stance.height is None:
        raise UrmaError("robot.yaml has no nominal_height", path=stance.record_file)
    q[a:a + 7] = [0.0, 0.0, stance.height, 1.0, 0.0, 0.0, 0.0]
    _, qadr, _ = actuator_joints(model, stance)
    q[qadr] = stance.nominal_array
    return q


def foot_geom_ids(model, stance: Stance) -> list[int]:
    """The geom id of every foot, in the stance's order."""
    ids = []
    for foot, gname in zip(stance.feet, stance.foot_geoms):
        gid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, gname) if gname else -1
        if gid < 0:
            raise UrmaError(f"foot geom '{gname or None}' (foot {foot}) is not in model.xml",
                            path=stance.model_file)
        ids.append(gid)
    return ids


def nominal_ctrl(model, stance: Stance, offset: np.ndarray | None = None) -> np.ndarray:
    """``ctrl`` with every controlled joint's actuator at its nominal value (+ ``offset``)."""
    act, _, _ = actuator_joints(model, stance)
    ctrl = np.zeros(model.nu)
    ctrl[act] = stance.nominal_array if offset is None else stance.nominal_array + offset
    return ctrl
