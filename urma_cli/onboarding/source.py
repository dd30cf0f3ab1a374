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
    kind: str  # hinge | slide | fixed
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


@dataclass
class Link:
    name: str
    inertial: Inertial | None = None
    shapes: list[Shape] = field(default_factory=list)
    visuals: list[Visual] = field(default_factory=list)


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

    def children(self, link: str) -> list[Joint]:
        return [j for j in self.joints if j.parent == link]

    def movable(self) -> list[Joint]:
        return [j for j in self.joints if j.kind != "fixed"]
