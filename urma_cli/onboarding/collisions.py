"""Collision primitives of every source link (MJX collides boxes, spheres and capsules).

Chosen here (SPEC is silent): box and sphere kept, a cylinder becomes a capsule of the same
length (a sphere when it is as long as wide, a box when it is flatter than it is wide), a mesh
its oriented bounding box; an unreadable mesh a capsule from the link to its child joints (a
2 cm sphere when the link has no child offset). A source without any collision geometry (a
dynamics-only model such as simple_humanoid once its test shapes are dropped) gets a capsule
along every link to each of its child joints (radius 15 % of the length, clipped to [1, 5] cm).
"""

from __future__ import annotations

import numpy as np

from .bodies import Geom
from .geometry import MeshError, mesh_vertices, oriented_box, transform
from .source import Shape, SourceRobot

MeshPoints = dict[tuple[str, int], np.ndarray]  # (link, shape index) -> mesh points in the link frame


def _along(tip: np.ndarray) -> tuple[np.ndarray, float]:
    """Rotation whose z axis points from the link origin to ``tip``, and the distance."""
    length = float(np.linalg.norm(tip))
    z = tip / length
    x = np.cross(z, [1.0, 0, 0]) if abs(z[0]) < 0.9 else np.cross(z, [0, 1.0, 0])
    x /= np.linalg.norm(x)
    return np.stack([x, np.cross(z, x), z], 1), length


def _cylinder(s: Shape, link: str) -> Geom:
    r, h = s.size
    if h >= r:
        return Geom("capsule" if h - r > 1e-4 else "sphere", s.pose, (r, h - r) if h - r > 1e-4 else (r,), link)
    return Geom("box", s.pose, (r, r, h), link)


def _mesh(s: Shape, k: int, link: str, ends: list[np.ndarray], mesh_points: MeshPoints,
          notes: list[str]) -> Geom:
    """The oriented bounding box of a mesh (its points kept in ``mesh_points`` for the feet), or
    for an unreadable mesh a capsule towards the link's child joints."""
    try:
        pts = s.points if s.points is not None else mesh_vertices(s.file, s.scale)
    except MeshError as exc:
        tip = np.mean(ends, 0) if ends else np.zeros(3)
        notes.append(f"link '{link}': mesh {s.uri} unreadable ({exc}); capsule used instead")
        if float(np.linalg.norm(tip)) < 1e-3:
            return Geom("sphere", transform(), (0.02,), link)
        R, length = _along(tip)
        return Geom("capsule", transform(tip / 2, R), (max(0.1 * length, 0.01), length / 2), link)
    pts_link = pts @ s.pose[:3, :3].T + s.pose[:3, 3]
    mesh_points[(link, k)] = pts_link
    pose, half = oriented_box(pts_link)
    return Geom("box", pose, tuple(np.maximum(half, 1e-3)), link)


def _primitives(src: SourceRobot, link: str, ends: list[np.ndarray], mesh_points: MeshPoints,
                notes: list[str]) -> list[Geom]:
    out: list[Geom] = []
    for k, s in enumerate(src.links[link].shapes):
        if s.kind in ("box", "sphere"):
            out.append(Geom(s.kind, s.pose, tuple(s.size), link))
        elif s.kind == "cylinder":
            out.append(_cylinder(s, link))
        elif s.kind == "mesh":
            out.append(_mesh(s, k, link, ends, mesh_points, notes))
    return out


def link_primitives(src: SourceRobot, notes: list[str]) -> tuple[dict[str, list[Geom]], MeshPoints]:
    """{link: its collision primitives (link frame)} for every link, and the mesh points they
    were fitted to; notes for meshes replaced and for a source without collision geometry."""
    child_origins: dict[str, list[np.ndarray]] = {}
    for j in src.joints:
        child_origins.setdefault(j.parent, []).append(j.origin[:3, 3])
    mesh_points: MeshPoints = {}
    link_geoms = {l: _primitives(src, l, child_origins.get(l, []), mesh_points, notes) for l in src.links}
    if not any(src.links[l].shapes for l in src.links):  # a skeleton-only model: bones as capsules
        notes.append("the source has no collision geometry: capsules along the links (skeleton) used")
        for l in src.links:
            for tip in child_origins.get(l, []):
                if float(np.linalg.norm(tip)) < 0.02:
                    continue
                R, length = _along(tip)
                r = float(np.clip(0.15 * length, 0.01, 0.05))
                link_geoms[l].append(Geom("capsule", transform(tip / 2, R), (r, max(length / 2 - r, 1e-3)), l))
    return link_geoms, mesh_points
