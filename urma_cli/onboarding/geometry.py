"""Rigid transforms and fitting MJX-friendly primitives to meshes.

Chosen where SPEC is silent: a collision mesh becomes its oriented bounding box (trimesh,
from the convex hull of the scaled vertices); a mesh that cannot be decoded is replaced by
a capsule along the link towards its child joints (done by the caller).
"""

from __future__ import annotations

from functools import lru_cache
from pathlib import Path

import numpy as np


def transform(pos=(0.0, 0.0, 0.0), rot=None) -> np.ndarray:
    T = np.eye(4)
    if rot is not None:
        T[:3, :3] = rot
    T[:3, 3] = pos
    return T


def rpy_matrix(r: float, p: float, y: float) -> np.ndarray:
    cr, sr, cp, sp, cy, sy = np.cos(r), np.sin(r), np.cos(p), np.sin(p), np.cos(y), np.sin(y)
    return np.array([
        [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
        [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
        [-sp, cp * sr, cp * cr],
    ])


def axis_angle(axis, angle: float) -> np.ndarray:
    a = np.asarray(axis, dtype=float)
    a = a / np.linalg.norm(a)
    K = np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])
    return np.eye(3) + np.sin(angle) * K + (1 - np.cos(angle)) * K @ K


def joint_motion(kind: str, axis, q: float) -> np.ndarray:
    """Child frame displacement for joint value q (hinge: rotation, slide: translation)."""
    if kind == "hinge":
        return transform(rot=axis_angle(axis, q))
    if kind == "slide":
        return transform(pos=np.asarray(axis, dtype=float) * q)
    return np.eye(4)


def mat_to_quat(R: np.ndarray) -> np.ndarray:
    """Rotation matrix to a unit quaternion (w, x, y, z) with w >= 0 (deterministic sign)."""
    R = np.asarray(R, dtype=float)
    t = np.trace(R)
    if t > 0:
        s = np.sqrt(t + 1.0) * 2
        q = [0.25 * s, (R[2, 1] - R[1, 2]) / s, (R[0, 2] - R[2, 0]) / s, (R[1, 0] - R[0, 1]) / s]
    elif R[0, 0] > R[1, 1] and R[0, 0] > R[2, 2]:
        s = np.sqrt(1.0 + R[0, 0] - R[1, 1] - R[2, 2]) * 2
        q = [(R[2, 1] - R[1, 2]) / s, 0.25 * s, (R[0, 1] + R[1, 0]) / s, (R[0, 2] + R[2, 0]) / s]
    elif R[1, 1] > R[2, 2]:
        s = np.sqrt(1.0 + R[1, 1] - R[0, 0] - R[2, 2]) * 2
        q = [(R[0, 2] - R[2, 0]) / s, (R[0, 1] + R[1, 0]) / s, 0.25 * s, (R[1, 2] + R[2, 1]) / s]
    else:
        s = np.sqrt(1.0 + R[2, 2] - R[0, 0] - R[1, 1]) * 2
        q = [(R[1, 0] - R[0, 1]) / s, (R[0, 2] + R[2, 0]) / s, (R[1, 2] + R[2, 1]) / s, 0.25 * s]
    q = np.array(q)
    q /= np.linalg.norm(q)
    if q[0] < 0:
        q = -q
    return q


def quat_to_mat(q) -> np.ndarray:
    w, x, y, z = np.asarray(q, dtype=float) / np.linalg.norm(q)
    return np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
        [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
        [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
    ])


class MeshError(Exception):
    """A mesh file exists but cannot be decoded."""


def collada_frame(path: str | Path) -> np.ndarray:
    """3x3 map from a COLLADA file's coordinates to metres, Z up: its ``<unit meter>`` scale
    and ``<up_axis>`` rotation (trimesh applies neither; ROS viewers apply both: iCub's Y_UP
    foot meshes only line up with their ankles once rotated)."""
    import re

    with open(path, "rb") as fh:
        head = fh.read(8192).decode("utf-8", errors="ignore")
    m = re.search(r"<up_axis>\s*([XYZ])_UP\s*</up_axis>", head)
    axis = m.group(1) if m else "Z"
    if axis == "Y":  # (x, y, z) -> (x, -z, y)
        R = np.array([[1.0, 0, 0], [0, 0, -1.0], [0, 1.0, 0]])
    elif axis == "X":  # (x, y, z) -> (-y, x, z)
        R = np.array([[0, -1.0, 0], [1.0, 0, 0], [0, 0, 1.0]])
    else:
        R = np.eye(3)
    u = re.search(r"<unit\b[^>]*\bmeter\s*=\s*[\"']([^\"']+)[\"']", head)
    try:
        meter = float(u.group(1)) if u else 1.0
    except ValueError:
        meter = 1.0
    if not (np.isfinite(meter) and meter > 0):
        meter = 1.0
    return R * meter


@lru_cache(maxsize=256)
def _hull_vertices(path: str) -> np.ndarray:
    import trimesh

    try:
        mesh = trimesh.load(path, force="mesh", process=False, skip_materials=True)
    except Exception as exc:
        raise MeshError(str(exc).splitlines()[0] if str(exc) else type(exc).__name__) from None
    verts = np.asarray(getattr(mesh, "vertices", np.zeros((0, 3))), dtype=float)
    if verts.shape[0] < 4 or not np.all(np.isfinite(verts)):
        raise MeshError("no usable vertices")
    if path.lower().endswith(".dae"):
        verts = verts @ collada_frame(path).T
    try:
        hull = trimesh.convex.convex_hull(verts)
        verts = np.asarray(hull.vertices, dtype=float)
    except Exception:
        pass
    return verts


def mesh_vertices(path: Path, scale=(1.0, 1.0, 1.0)) -> np.ndarray:
    """Convex-hull vertices of a mesh file, scaled (cached per file)."""
    return _hull_vertices(str(path)) * np.asarray(scale, dtype=float)


def oriented_box(points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Minimum-volume-ish oriented bounding box: (pose [4,4], half extents [3]).

    Axis-aligned box in the local frame when it is within 10 % of the volume of trimesh's
    oriented box (links are usually modelled aligned with their frame; this keeps boxes tidy
    and deterministic).
    """
    import trimesh

    lo, hi = points.min(0), points.max(0)
    aabb_half = (hi - lo) / 2
    aabb_pose = transform(pos=(lo + hi) / 2)
    aabb_vol = float(np.prod(np.maximum(aabb_half, 1e-9)))
    try:
        T, extents = trimesh.bounds.oriented_bounds(points)
    except Exception:
        return aabb_pose, aabb_half
    half = np.asarray(extents, dtype=float) / 2
    if float(np.prod(np.maximum(half, 1e-9))) > 0.9 * aabb_vol:
        return aabb_pose, aabb_half
    pose = np.linalg.inv(T)  # trimesh returns the transform that moves points to the box frame
    R = pose[:3, :3]
    if np.linalg.det(R) < 0:
        pose[:3, 0] *= -1
    return pose, half


def shape_points(kind: str, pose: np.ndarray, size) -> np.ndarray:
    """Points whose bounding box is the exact axis-aligned bounding box of a primitive posed
    with ``pose`` (in the frame ``pose`` maps into)."""
    R, p = pose[:3, :3], pose[:3, 3]
    if kind == "box":
        hx, hy, hz = size
        c = np.array([[sx * hx, sy * hy, sz * hz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)])
        return c @ R.T + p
    offsets = np.concatenate([np.eye(3), -np.eye(3)])
    if kind == "sphere":
        return p + size[0] * offsets
    if kind == "capsule":
        r, h = size
        ends = np.stack([p + R[:, 2] * h, p - R[:, 2] * h])
        return (ends[:, None, :] + r * offsets[None]).reshape(-1, 3)
    raise ValueError(kind)


def lowest_point(kind: str, pose: np.ndarray, size) -> float:
    """Exact lowest z of a primitive posed in the world."""
    R, p = pose[:3, :3], pose[:3, 3]
    if kind == "sphere":
        return float(p[2] - size[0])
    if kind == "capsule":
        r, h = size
        return float(p[2] - abs(R[2, 2]) * h - r)
    if kind == "box":
        return float(p[2] - np.abs(R[2, :]) @ np.asarray(size))
    raise ValueError(kind)


def package_uri(path: Path) -> str | None:
    """``package://<pkg>/<rel>`` for a file of the installed example-robot-data, else None."""
    from ..paths import package_share_dir

    root = package_share_dir("example-robot-data")
    if root is None:
        return None
    robots = (root / "example-robot-data" / "robots").resolve()
    try:
        rel = Path(path).resolve().relative_to(robots)
    except ValueError:
        return None
    parts = rel.parts
    if len(parts) < 2:
        return None
    return f"package://{parts[0]}/{'/'.join(parts[1:])}"
