"""The robot registry: robots are data, a folder each.

A robot folder ``robots/<name>/`` holds (all written by ``urma add-robot``):

``model.xml``
    MJCF that compiles in MuJoCo and MJX: a floor, the trunk body with a free joint, one
    position actuator per controlled joint (named like the joint, in the order of
    ``robot.yaml: joints``, which is also the qpos order), primitive collision geoms only,
    named foot geoms, self-collisions off. Visual meshes are referenced as
    ``package://<pkg>/<path>`` and resolved when loading (never absolute paths). It may also
    hold the source's passive joints (no actuator: mimic joints, closed-chain and ball joints;
    qpos then interleaves them, so joints are found by name) and its ``<equality>`` joint
    couplings and ``connect`` constraints (between sites named ``connect<k>_a`` / ``_b``).
``robot.yaml`` (record :class:`~.robot_records.RobotInfo`)
    name, display_name, morphology, held_out, source {file, format, pose, command}, trunk,
    joints, feet [{name, body, geom}], foot_observations, symmetry_pairs, nominal_pose,
    nominal_height, locked, termination {kind: trunk_contact|height, min_height,
    min_height_ratio}, can_stand, stand_note, repairs, notes.
``description.yaml`` (:class:`~.robot_records.Description`)
    the raw (un-normalised) description data in the nominal pose, trunk frame: bbox {min, max},
    mass, size [L, W, H], joints [{name, position, axis, child_joints, nominal, torque_limit,
    velocity_limit, damping, armature, stiffness, friction, range}], feet [{name, position}].
``control.yaml`` (:class:`~.robot_records.Control`)   kp, kd, sigma_a.
``rewards.yaml`` (:class:`~.robot_records.Rewards`)   coefficients {T1..T14 by name}, curriculum_steps,
    scaffolded_from.
``randomization.yaml`` (:class:`~.robot_records.Randomization`)   SPEC §7 ranges, grouped.

:func:`load_robot` reads the five YAML files into the typed, frozen records of
:mod:`.robot_records` (the schema: every field's type, range and default) and checks them
across files and against model.xml (:mod:`.robot_schema`: names, per-joint gains, mesh files
present); an invalid folder is refused with one line naming the file and field.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property
from pathlib import Path
from typing import Any

import numpy as np

from .errors import UrmaError
from .paths import robot_search_path
from .robot_records import (
    MORPHOLOGIES,
    REWARD_TERMS,
    Control,
    Description,
    Foot,
    Randomization,
    Rewards,
    RobotInfo,
)
from .robot_schema import check_across_files
from .yamlio import load_yaml

__all__ = ["MORPHOLOGIES", "REWARD_TERMS", "ROBOT_FILES", "Robot", "load_robot", "robot_names", "robot_path",
           "resolve_robot_set", "load_spec", "load_model"]

ROBOT_FILES = ("model.xml", "robot.yaml", "description.yaml", "control.yaml", "rewards.yaml",
               "randomization.yaml")


@dataclass(frozen=True)
class Robot:
    """One onboarded robot: its folder and the records of its files (alter with dataclasses.replace)."""

    name: str
    path: Path
    info: RobotInfo                # robot.yaml
    description: Description      # description.yaml
    control: Control              # control.yaml
    rewards: Rewards              # rewards.yaml
    randomization: Randomization  # randomization.yaml

    @property
    def model_path(self) -> Path:
        return self.path / "model.xml"

    @property
    def display_name(self) -> str:
        return self.name if self.info.display_name is None else self.info.display_name

    @property
    def morphology(self) -> str:
        return self.info.morphology

    @property
    def joints(self) -> list[str]:
        return list(self.info.joints)

    @property
    def feet(self) -> list[Foot]:
        return list(self.info.feet)

    @property
    def held_out(self) -> bool:
        return self.info.held_out

    @property
    def mass(self) -> float:
        return float(self.description.mass)

    @property
    def size(self) -> list[float]:
        return [float(x) for x in self.description.size]

    @cached_property
    def nominal_qpos(self) -> np.ndarray:
        pose = self.info.nominal_pose
        return np.array([float(pose[j]) for j in self.joints])

    def load_model(self, visual: bool = False):
        return load_model(self.model_path, visual=visual)

    def summary(self) -> dict[str, Any]:
        return {
            "name": self.name,
            "display_name": self.display_name,
            "morphology": self.morphology,
            "joints": len(self.joints),
            "feet": len(self.feet),
            "foot_observations": self.info.foot_observations,
            "mass": round(self.mass, 3),
            "size": [round(x, 3) for x in self.size],
            "source": self.info.source.file if self.info.source else "",
            "held_out": self.held_out,
            "path": str(self.path),
        }


def _robot_dirs() -> dict[str, Path]:
    found: dict[str, Path] = {}
    for root in robot_search_path():
        if not root.is_dir():
            continue
        for d in sorted(root.iterdir()):
            if d.is_dir() and (d / "robot.yaml").is_file() and d.name not in found:
                found[d.name] = d
    return found


def robot_names() -> list[str]:
    return sorted(_robot_dirs())


def robot_path(name: str) -> Path | None:
    return _robot_dirs().get(name)


def load_robot(name_or_path: str | Path) -> Robot:
    """The robot of a registry name or a folder: its files read, checked and typed once."""
    p = Path(name_or_path)
    path = p if (p / "robot.yaml").is_file() else robot_path(str(name_or_path))
    if path is None:
        known = ", ".join(robot_names()) or "none"
        raise UrmaError(f"unknown robot '{name_or_path}' (registered: {known})")
    for f in ROBOT_FILES:
        if not (path / f).is_file():
            raise UrmaError(f"robot folder is missing {f}", path=path)
    info = RobotInfo.read(load_yaml(path / "robot.yaml"), path / "robot.yaml")
    description = Description.read(load_yaml(path / "description.yaml"), path / "description.yaml")
    control = Control.read(load_yaml(path / "control.yaml"), path / "control.yaml")
    rewards = Rewards.read(load_yaml(path / "rewards.yaml"), path / "rewards.yaml")
    randomization = Randomization.read(load_yaml(path / "randomization.yaml"), path / "randomization.yaml")
    check_across_files(path, info, description, control)
    return Robot(name=info.name or path.name, path=path, info=info, description=description, control=control,
                 rewards=rewards, randomization=randomization)


GROUPS = {
    "quadrupeds": ("quadruped",),
    "bipeds": ("biped",),
    "humanoids": ("humanoid",),
    "hexapods": ("hexapod",),
    "legged": ("quadruped", "biped", "humanoid", "hexapod", "other"),
}


def resolve_robot_set(spec: str, exclude: str | list[str] | None = None) -> list[Robot]:
    """``all`` (every robot not tagged held_out), a group (``quadrupeds``, ``humanoids`` ...) or
    a comma-separated list of names; held-out robots enter only when named."""
    if isinstance(exclude, str):
        exclude = [e.strip() for e in exclude.split(",") if e.strip()]
    exclude = list(exclude or [])
    names = robot_names()
    for e in exclude:
        if e not in names:
            raise UrmaError(f"--exclude names an unknown robot '{e}'")
    spec = spec.strip()
    if spec == "all" or spec in GROUPS:
        robots = [load_robot(n) for n in names]
        robots = [r for r in robots if not r.held_out]
        if spec != "all":
            robots = [r for r in robots if r.morphology in GROUPS[spec]]
    else:
        wanted = [s.strip() for s in spec.split(",") if s.strip()]
        robots = [load_robot(n) for n in dict.fromkeys(wanted)]
    robots = [r for r in robots if r.name not in exclude]
    if not robots:
        raise UrmaError(f"the robot set '{spec}' is empty"
                        + (f" after --exclude {','.join(exclude)}" if exclude else ""))
    return robots


def load_spec(model_path: str | Path, visual: bool = False):
    """MjSpec of a robot's model.xml (or a source MJCF) with ``package://`` meshes resolved.

    Mesh and skin files are resolved against ``<compiler meshdir>`` (or ``assetdir``) relative
    to the file's folder, as MuJoCo does; ``<include>`` and textures are MuJoCo's own.

    ``visual=True`` also turns every mesh file MuJoCo cannot read (COLLADA ``.dae`` visuals of
    A1, Go1, Go2, B1, ANYmal, HyQ, Romeo, iCub) into cached STL parts, one geom per material
    colour (:mod:`.meshes`: converted once per source file, a one-line error naming a file that
    cannot be decoded).

    ``visual=False`` drops every mesh geom and mesh asset (collisions are primitives anyway),
    which makes compiling fast and is what training uses.
    """
    import mujoco

    model_path = Path(model_path)
    try:
        spec = mujoco.MjSpec.from_file(str(model_path))
    except Exception as exc:  # mujoco raises ValueError with its own message
        raise UrmaError(f"MuJoCo cannot read the model: {str(exc).splitlines()[0]}", path=model_path) from None
    if visual:
        from .meshes import expand_spec
        from .robot_schema import mesh_file

        base = model_path.parent / spec.meshdir  # <compiler meshdir/assetdir>; absolute stays absolute
        for asset in [*spec.meshes, *spec.skins]:
            if asset.file:
                asset.file = str(mesh_file(asset.file, base))
        spec.meshdir = ""  # every file is resolved now
        expand_spec(spec)
    else:
        strip_meshes(spec)
    return spec


def strip_meshes(spec) -> None:
    """Delete every mesh geom and mesh asset of ``spec`` in place: collisions are primitives, so
    this is the model training, the statics and the hold test simulate (and compiles fast)."""
    import mujoco

    for geom in list(spec.geoms):
        if geom.type == mujoco.mjtGeom.mjGEOM_MESH:
            spec.delete(geom)
    for mesh in list(spec.meshes):
        spec.delete(mesh)


def load_model(model_path: str | Path, visual: bool = False):
    """Compiled MjModel of a robot's model.xml (see :func:`load_spec`)."""
    spec = load_spec(model_path, visual=visual)
    try:
        return spec.compile()
    except Exception as exc:
        raise UrmaError(f"MuJoCo cannot compile the model: {str(exc).splitlines()[0]}", path=model_path) from None
