"""The intermediate robot description every input format is read into.

A tree of links joined by joints, each link in its own frame (URDF convention: the child
link frame is the joint frame, the axis is expressed in it). Transforms are 4×4 numpy arrays.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np


@dataclass
class Inertial:
    mass: float
    com: np.ndarray  # [3] in the link frame
    inertia: np.ndarray  # [3, 3] about the CoM, in the link frame


@dataclass
class Shape:
    """A collision shape in its link frame: box (size = half extents), sphere (radius),
    cylinder/capsule (radius, half length along local z), or mesh (file, scale)."""

    kind: str
    pose: np.ndarray  # [4, 4] link frame <- shape frame
    size: tuple[float, ...] = ()
    file: Path | None = None
    uri: str = ""
    scale: tuple[float, float, float] = (1.0, 1.0, 1.0)
    points: np.ndarray | None = None  # mesh vertices in the shape frame, when already loaded


@dataclass
class Visual:
    """A visual mesh, kept for rendering only."""

    pose: np.ndarray
    uri: str  # package://... or a relative path, never absolute
    file: Path
    scale: tuple[float, float, float] = (1.0, 1.0, 1.0)


@dataclass
class Joint:
    name: str
    kind: str  # hinge | slide | ball | fixed
    parent: str
    child: str
    origin: np.ndarray  # [4, 4] parent link frame <- child link frame at q = 0
    axis: np.ndarray  # [3] unit, child frame
    lower: float | None = None
    upper: float | None = None
    effort: float = 0.0
    velocity: float = 0.0
    damping: float = 0.0
    friction: float = 0.0
    armature: float = 0.0
    stiffness: float = 0.0
    actuated: bool = True  # False: a passive joint (kept in the simulation, not controlled)
    continuous: bool = False  # an unlimited hinge (URDF continuous, MJCF limited="false")
    ref: float = 0.0  # the source's reference value (MJCF ref): the nominal value when no pose names it


@dataclass
class Equality:
    """A constraint of the source kept in the simulation model.

    ``joint``: ``names = (joint1, joint2 or "")`` and ``data`` the polynomial coefficients
    ``q1 = c0 + c1 q2 + ... + c4 q2^4`` (joint coordinates of :class:`Joint`: 0 at the link pose).
    ``connect``: ``names = (link1, link2)`` and ``data`` the anchor point in link1's frame and
    the same point in link2's frame (6 numbers).
    """

    kind: str  # joint | connect
    names: tuple[str, str]
    data: tuple[float, ...]
    source: str  # how the source file names the element (for messages)
    solref: tuple[float, ...] = ()
    solimp: tuple[float, ...] = ()


@dataclass
class Link:
    name: str
    inertial: Inertial | None = None
    shapes: list[Shape] = field(default_factory=list)
    visuals: list[Visual] = field(default_factory=list)
    virtual: bool = False  # a massless link between two joints of one MJCF body


@dataclass
class SourceRobot:
    name: str
    path: Path
    format: str  # urdf | mjcf
    root: str
    links: dict[str, Link]
    joints: list[Joint]  # in file order
    notes: list[str] = field(default_factory=list)
    # MJCF: link frame = body frame moved to the joint anchor by this offset (body frame)
    link_offsets: dict[str, np.ndarray] = field(default_factory=dict)
    keyframes: dict[str, dict[str, float]] = field(default_factory=dict)  # MJCF <key> name -> joint values
    equalities: list[Equality] = field(default_factory=list)
    sites: dict[str, tuple[str, np.ndarray, float]] = field(default_factory=dict)  # MJCF site -> (link, pose, radius)
    files: list[tuple[str, Path]] = field(default_factory=list)  # other files read: (as the source names it, path)

    def children(self, link: str) -> list[Joint]:
        return [j for j in self.joints if j.parent == link]

    def movable(self) -> list[Joint]:
        return [j for j in self.joints if j.kind != "fixed"]

    def actuated(self) -> list[Joint]:
        return [j for j in self.movable() if j.actuated]
