"""A robot folder's YAML files as typed, frozen records (layout: the docstring of :mod:`urma_cli.registry`).

One dataclass per file and per nested mapping; every field declares its rule and default with
:func:`urma_cli.robot_schema.entry`, so this module *is* the schema: ``<Record>.read(data, path)``
checks a loaded mapping and builds the record (one-line :class:`~urma_cli.errors.UrmaError`
naming the file and field, unknown keys refused), ``to_dict()`` gives the mapping back (equal to
the file for every file that states each field, as ``urma add-robot`` writes them). Values are
stored as loaded (numbers are not converted, lists become tuples, mappings read-only), except
randomisation ranges, which are ``(float lo, float hi)``. Optional fields have the defaults the
code assumed of a missing key; a None field is "not given" (left out by ``to_dict``).

``registry.load_robot`` reads the five records once; every consumer reads attributes. To alter
a robot (a test, an evaluation variant) use ``dataclasses.replace``.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, fields
from pathlib import Path
from types import MappingProxyType
from typing import Any

from .errors import UrmaError
from .robot_schema import (
    check_bbox,
    check_robot_info,
    choices,
    entry,
    fail,
    flag,
    float_pair,
    integer,
    items,
    mapping,
    nested,
    number,
    one_of,
    ordered_pair,
    per_joint_gain,
    plain,
    read_record,
    sequence,
    string,
    strings,
    symmetry_pairs,
    text,
    unique_names,
    vector,
)

MORPHOLOGIES = ("quadruped", "biped", "humanoid", "hexapod", "other")
TERMINATIONS = ("trunk_contact", "height")

# Reward terms T1..T14 (paper table 2), in order; rewards.yaml names its coefficients so.
REWARD_TERMS = (
    "xy_velocity", "yaw_rate", "z_velocity", "ang_vel_rp", "orientation", "nominal_pose",
    "joint_limits", "joint_acc", "torque", "action_rate", "height", "collisions", "air_time",
    "symmetry",
)

Vec3 = tuple[float, float, float]
Range = tuple[float, float]
EMPTY: Mapping[str, Any] = MappingProxyType({})
POSITION = vector(3)
RANGE = ordered_pair(strict=False)
PROBABILITY = number(ge=0, le=1)


class Record:
    """``read()`` and ``to_dict()`` for the records below."""

    @classmethod
    def read(cls, data: Any, path: Path) -> Any:
        """The record of the YAML mapping ``data`` (file ``path``): every field by its rule, then
        :meth:`check` across fields; one-line UrmaError naming the file and field."""
        record = read_record(cls, data, path)
        record.check(path)
        return record

    def check(self, path: Path) -> None:
        """Checks across fields, once each field passed its own rule (none by default)."""

    def to_dict(self) -> dict[str, Any]:
        """The record as the plain mapping its YAML file holds (None fields left out)."""
        return plain(self)


def _range(default: Range) -> Any:
    return entry(RANGE, default, read=float_pair)


def _group(cls: type) -> Any:
    return entry(lambda v: None if isinstance(v, dict) else "must be a mapping of ranges", factory=cls,
                 read=nested(cls))


# ---- robot.yaml -----------------------------------------------------------------------------

@dataclass(frozen=True, kw_only=True)
class Source(Record):
    """Where the robot came from and how it was onboarded (robot.yaml ``source``)."""

    file: str = entry(string, "")      # the model file, a package:// URI where there is one
    format: str = entry(string, "")    # urdf | mjcf
    pose: str = entry(string, "")      # where the nominal pose came from
    command: str = entry(string, "")   # the `urma add-robot` command line


@dataclass(frozen=True, kw_only=True)
class Foot(Record):
    """A foot: its name, the body it is on and its contact geom in model.xml."""

    name: str = entry(text)
    body: str = entry(text)
    geom: str = entry(text)


@dataclass(frozen=True, kw_only=True)
class Termination(Record):
    """When an episode ends early: the trunk touches the ground, or the trunk is too low."""

    kind: str = entry(one_of(TERMINATIONS), "trunk_contact")
    min_height: float | None = entry(number(gt=0), None)              # m (kind height)
    min_height_ratio: float | None = entry(number(gt=0, le=1), None)  # x nominal_height, else 0.5

    def height_limit(self, nominal_height: float) -> float:
        """The trunk height below which a ``height`` episode ends (0 for ``trunk_contact``)."""
        if self.kind != "height":
            return 0.0
        if self.min_height is not None:
            return float(self.min_height)
        return float(0.5 if self.min_height_ratio is None else self.min_height_ratio) * nominal_height


@dataclass(frozen=True, kw_only=True)
class RobotInfo(Record):
    """robot.yaml: the robot's names, structure, nominal stance and verdict."""

    name: str | None = entry(text, None)                 # None: the folder's name
    display_name: str | None = entry(string, None)       # None: the name
    morphology: str = entry(one_of(MORPHOLOGIES))
    held_out: bool = entry(flag, False)                  # left out of "all" and the groups
    source: Source | None = entry(mapping, None, read=nested(Source))
    trunk: str | None = entry(text, None)                # None: the free-joint body
    joints: tuple[str, ...] = entry(unique_names)        # controlled joints = actuator order
    feet: tuple[Foot, ...] = entry(sequence, (), read=items(Foot))
    foot_observations: bool = entry(flag, True)
    symmetry_pairs: tuple[tuple[Any, Any], ...] = entry(sequence, (), read=symmetry_pairs)  # (left, right) feet
    nominal_pose: Mapping[str, float] = entry(mapping)   # joint -> nominal value (rad or m)
    nominal_height: float = entry(number(gt=0))          # trunk height of the nominal pose (m)
    locked: Mapping[str, float] = entry(mapping, factory=lambda: EMPTY)  # joints welded by --fix
    termination: Termination = entry(mapping, factory=Termination, read=nested(Termination))
    can_stand: bool = entry(flag, True)                  # urma check's hold passes
    stand_note: str = entry(string, "")
    repairs: tuple[str, ...] = entry(strings, ())        # what onboarding repaired in the source
    notes: tuple[str, ...] = entry(strings, ())

    def check(self, path: Path) -> None:
        check_robot_info(self, path)


# ---- description.yaml -----------------------------------------------------------------------

@dataclass(frozen=True, kw_only=True)
class BBox(Record):
    """Axis-aligned bounding box of the robot in the nominal pose, trunk frame (m)."""

    min: Vec3 = entry(POSITION)
    max: Vec3 = entry(POSITION)


@dataclass(frozen=True, kw_only=True)
class JointDescription(Record):
    """The raw description data of one controlled joint (nominal pose, trunk frame)."""

    name: str = entry(text)
    position: Vec3 = entry(POSITION)
    axis: Vec3 = entry(vector(3, nonzero=True))
    child_joints: int = entry(integer(ge=0))
    nominal: float = entry(number())
    torque_limit: float = entry(number(gt=0))
    velocity_limit: float = entry(number(gt=0))
    damping: float = entry(number(ge=0))
    armature: float = entry(number(ge=0))
    stiffness: float = entry(number(ge=0))
    friction: float = entry(number(ge=0))
    range: Range = entry(ordered_pair(strict=True))


@dataclass(frozen=True, kw_only=True)
class FootDescription(Record):
    name: str = entry(text)
    position: Vec3 = entry(POSITION)


@dataclass(frozen=True, kw_only=True)
class Description(Record):
    """description.yaml: what the joint and foot description vectors are computed from."""

    bbox: BBox = entry(mapping, read=nested(BBox))
    mass: float = entry(number(gt=0))                          # kg, total
    size: Vec3 = entry(vector(3, number(gt=0)))                # L, W, H (m)
    joints: tuple[JointDescription, ...] = entry(sequence, read=items(JointDescription))  # robot.yaml order
    feet: tuple[FootDescription, ...] = entry(sequence, (), read=items(FootDescription))  # robot.yaml order

    def check(self, path: Path) -> None:
        check_bbox(self, path)


# ---- control.yaml, rewards.yaml -------------------------------------------------------------

@dataclass(frozen=True, kw_only=True)
class Control(Record):
    """control.yaml: PD gains (one number, or one per joint) and the action scale."""

    kp: float | tuple[float, ...] = entry(per_joint_gain)
    kd: float | tuple[float, ...] = entry(per_joint_gain)
    sigma_a: float = entry(number(gt=0))


def _coefficients(v: dict, path: Path, label: str) -> Mapping[str, float]:
    """Every reward term a finite number, no other key (kept in the file's order)."""
    for term in REWARD_TERMS:
        value = v.get(term)
        if value is None:
            raise UrmaError(f"{label}.{term}: missing", path=path)
        problem = number()(value)
        if problem:
            raise fail(f"{label}.{term}", problem, value, path)
    unknown = [k for k in v if k not in REWARD_TERMS]
    if unknown:
        raise fail(f"{label}.{unknown[0]}", f"unknown reward term (known: {', '.join(REWARD_TERMS)})",
                   v[unknown[0]], path)
    return MappingProxyType(dict(v))


@dataclass(frozen=True, kw_only=True)
class Rewards(Record):
    """rewards.yaml: the coefficients of T1..T14 (by REWARD_TERMS name) and the curriculum."""

    coefficients: Mapping[str, float] = entry(mapping, read=_coefficients)
    curriculum_steps: float = entry(number(ge=0))        # ramp length T of the penalty factor
    scaffolded_from: str | None = entry(string, None)


# ---- randomization.yaml (SPEC §7; a missing key is the SPEC value below) ---------------------

@dataclass(frozen=True, kw_only=True)
class TerrainRanges(Record):
    enabled: bool = entry(flag, True)
    friction: Range = _range((0.001, 2.0))
    contact_stiffness: Range = _range((500.0, 1500.0))
    contact_damping: Range = _range((30.0, 130.0))
    gravity: Range = _range((8.81, 10.81))


@dataclass(frozen=True, kw_only=True)
class TrunkRanges(Record):
    enabled: bool = entry(flag, True)
    added_mass: Range = _range((-0.8, 0.8))        # kg
    com_shift: Range = _range((-0.0025, 0.0025))   # m, per axis


@dataclass(frozen=True, kw_only=True)
class FeetRanges(Record):
    enabled: bool = entry(flag, True)
    size_scale: Range = _range((0.97, 1.03))


@dataclass(frozen=True, kw_only=True)
class JointRanges(Record):
    enabled: bool = entry(flag, True)
    torque_limit_scale: Range = _range((0.5, 1.5))
    velocity_limit_scale: Range = _range((0.85, 1.15))
    nominal_offset: Range = _range((-0.01, 0.01))
    range_offset: Range = _range((-0.05, 0.05))
    damping: Range = _range((0.0, 0.2))
    armature: Range = _range((0.009, 0.02))
    stiffness: Range = _range((0.0, 0.5))
    friction_loss: Range = _range((0.0, 0.65))


@dataclass(frozen=True, kw_only=True)
class ControlRanges(Record):
    enabled: bool = entry(flag, True)
    kp_offset: Range = _range((-3.0, 3.0))
    kd_offset: Range = _range((-0.1, 0.1))
    sigma_a_offset: Range = _range((-0.03, 0.03))


@dataclass(frozen=True, kw_only=True)
class UnseenControlRanges(Record):
    enabled: bool = entry(flag, True)
    trunk_mass_scale: Range = _range((0.75, 1.25))
    kp_scale: Range = _range((0.75, 1.25))
    kd_scale: Range = _range((0.75, 1.25))
    motor_strength_scale: Range = _range((0.75, 1.25))
    joint_position_offset: Range = _range((-0.05, 0.05))


@dataclass(frozen=True, kw_only=True)
class DelayRanges(Record):
    enabled: bool = entry(flag, True)
    action_delay_steps: tuple[int, int] = entry(RANGE, (0, 1))  # policy steps, as written


@dataclass(frozen=True, kw_only=True)
class PushRanges(Record):
    enabled: bool = entry(flag, True)
    probability: float = entry(PROBABILITY, 0.002)      # per policy step
    modes: tuple[str, ...] = entry(choices(("set", "add")), ("set", "add"))
    velocity: Range = _range((-1.0, 1.0))               # m/s, horizontal, world frame


@dataclass(frozen=True, kw_only=True)
class InitialStateRanges(Record):
    enabled: bool = entry(flag, True)
    roll_pitch: Range = _range((-math.pi / 16, math.pi / 16))
    yaw: Range = _range((-math.pi, math.pi))
    joint_position_scale: Range = _range((0.5, 1.5))
    joint_velocity: Range = _range((-0.5, 0.5))
    trunk_linear_velocity: Range = _range((-0.5, 0.5))
    trunk_angular_velocity: Range = _range((-0.5, 0.5))


@dataclass(frozen=True, kw_only=True)
class ObservationNoise(Record):
    enabled: bool = entry(flag, True)
    joint_position: float = entry(number(), 0.01)
    joint_velocity: float = entry(number(), 1.5)
    angular_velocity: float = entry(number(), 0.2)
    gravity: float = entry(number(), 0.05)


@dataclass(frozen=True, kw_only=True)
class ObservationDropout(Record):
    enabled: bool = entry(flag, True)
    joint_probability: float = entry(PROBABILITY, 0.05)
    foot_probability: float = entry(PROBABILITY, 0.05)


@dataclass(frozen=True, kw_only=True)
class Randomization(Record):
    """randomization.yaml: the groups, named like EnvConfig's switches (``group(name)``)."""

    resample_probability: float | None = entry(PROBABILITY, None)  # None: EnvConfig's
    terrain: TerrainRanges = _group(TerrainRanges)
    trunk: TrunkRanges = _group(TrunkRanges)
    feet: FeetRanges = _group(FeetRanges)
    joints: JointRanges = _group(JointRanges)
    control: ControlRanges = _group(ControlRanges)
    control_unseen: UnseenControlRanges = _group(UnseenControlRanges)
    delay: DelayRanges = _group(DelayRanges)
    pushes: PushRanges = _group(PushRanges)
    initial_state: InitialStateRanges = _group(InitialStateRanges)
    observation_noise: ObservationNoise = _group(ObservationNoise)
    observation_dropout: ObservationDropout = _group(ObservationDropout)

    @classmethod
    def read(cls, data: Any, path: Path) -> Randomization:
        if isinstance(data, dict) and isinstance(data.get("randomization"), dict):
            data = data["randomization"]  # a template's layout: {randomization: {...}}
        return super().read(data, path)

    def group(self, name: str) -> Any:
        """The group ``name`` (one of :data:`RANDOMIZATION_GROUPS`)."""
        if name not in RANDOMIZATION_GROUPS:
            raise KeyError(name)
        return getattr(self, name)


RANDOMIZATION_GROUPS = tuple(f.name for f in fields(Randomization) if f.name != "resample_probability")


def parse_groups(text: str | None) -> tuple[str, ...]:
    """The groups of a comma-separated ``--randomize-only`` list, in its order, each once
    (names are checked by :func:`check_groups`)."""
    return tuple(dict.fromkeys(g.strip() for g in (text or "").split(",") if g.strip()))


def check_groups(groups, option: str = "--randomize-only") -> None:
    """Refuse a name that is not one of :data:`RANDOMIZATION_GROUPS`, naming ``option`` and the groups."""
    unknown = [g for g in groups if g not in RANDOMIZATION_GROUPS]
    if unknown:
        raise UrmaError(f"{option}: unknown group '{unknown[0]}' (groups: {', '.join(RANDOMIZATION_GROUPS)})")
