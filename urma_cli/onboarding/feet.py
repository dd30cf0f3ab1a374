"""Feet: which leaf links touch the floor, and the collision geom each foot gets.

Chosen here (SPEC is silent):

* Feet: for every branch leaving the trunk, its lowest leaf link in the nominal pose; a branch
  is a leg when that leaf is within ``max(0.03 m, 15 % of the leg length)`` of the lowest one.
  A branch that is itself part of the trunk (a spine or waist joint: a body in the upper half
  of the stance height with two or more floor-reaching child chains) is split into those
  chains, so the legs it carries are found one by one (silver_badger's front legs). ``--feet``
  names the foot links instead.
* Foot geometry: for two-legged robots a box sole (2 cm thick, bottom at the foot's lowest
  point) covering the footprint of the bottom slab of the foot link's collision, when that
  footprint is at least 3 cm wide (a sphere cannot stand); otherwise a sphere whose radius is
  the foot collision's smallest half extent, at its centre (at its lowest point when the
  geometry is elongated). Without geometry: a sphere of 4 % of the leg length, clipped to
  [1, 4] cm, at the leaf. The foot geom replaces the foot link's collision.
* The foot is named after the leaf, or after a link of the foot's rigid cluster called *sole* /
  *foot* when the leaf is not (``left_sole_link``, ``l_sole``).
"""

from __future__ import annotations

import numpy as np

from ..errors import UrmaError
from .bodies import Foot, Geom, PosedTree
from .collisions import MeshPoints
from .geometry import lowest_point, shape_points, transform
from .source import SourceRobot


class _Leaves:
    """The tree's leaf links and how low they reach in the nominal pose. ``link_geoms`` is the
    live map of collision primitives: a foot link emptied by an earlier foot no longer counts."""

    def __init__(self, src: SourceRobot, tree: PosedTree, link_geoms: dict[str, list[Geom]]):
        self.src, self.tree, self.link_geoms = src, tree, link_geoms
        self.has_child = {j.parent for j in src.joints}
        self.parent_of = {j.child: j for j in src.joints}

    def geometry_link(self, leaf: str) -> str | None:
        """The link nearest to ``leaf`` (itself or up its rigid cluster) with collision geometry."""
        l, body = leaf, self.tree.link_body[leaf]
        while True:
            if self.link_geoms[l]:
                return l
            pj = self.parent_of.get(l)
            if pj is None or self.tree.link_body[pj.parent] != body:
                return None
            l = pj.parent

    def low(self, leaf: str) -> float:
        """Lowest world z of the leaf's geometry (its frame origin without geometry)."""
        gl = self.geometry_link(leaf)
        if gl is None:
            return float(self.tree.link_world(leaf)[2, 3])
        Tw = self.tree.link_world(gl)
        return min(lowest_point(g.kind, Tw @ g.pose, g.size) for g in self.link_geoms[gl])

    def lowest(self, c: int) -> str | None:
        """The lowest leaf link of the subtree of body ``c`` (ties: by name)."""
        bodies = self.tree.bodies
        leaves = [l for i in self.tree.subtree(c) for l in bodies[i].link_T if l not in self.has_child]
        return min(leaves, key=lambda l: (self.low(l), l)) if leaves else None


def _detected_leaves(leaves: _Leaves) -> list[str]:
    """The foot leaf of every leg (module docstring); refuses a robot without legs."""
    tree, src = leaves.tree, leaves.src
    branches = tree.bodies[0].children
    branch_low = {c: leaves.lowest(c) for c in branches}
    lows = [(l, leaves.low(l), c) for c, l in branch_low.items() if l is not None]
    if not lows:
        raise UrmaError("no floating base: nothing hangs below the base (a fixed-base robot?)", path=src.path)
    floor = min(z for _, z, _ in lows)
    tol = max(0.03, 0.15 * -floor)

    def reaches(c: int) -> bool:
        leaf = leaves.lowest(c)
        return leaf is not None and leaves.low(leaf) <= floor + tol

    def leg_feet(c: int) -> list[str]:
        """Feet of a branch that reaches the floor: its lowest leaf, unless the branch is a
        part of the trunk carrying several legs (a spine joint, a waist): a body in the upper
        half of the stance height with two or more floor-reaching child chains."""
        kids = [k for k in tree.bodies[c].children if reaches(k)]
        if len(kids) >= 2 and tree.world[c][2, 3] > floor / 2:
            return [f for k in kids for f in leg_feet(k)]
        return [branch_low[c] if c in branch_low else leaves.lowest(c)]

    found = [f for c in branches if reaches(c) for f in leg_feet(c)]
    if floor > -0.05 or len(found) < 2:
        raise UrmaError(
            f"no floating base with legs: found {len(found)} leg(s) reaching "
            f"{-floor:.2f} m below the base (a fixed-base arm? use --feet to name the feet)",
            path=src.path)
    return found


def _foot_name(leaf: str, gl: str | None, fixed_children: dict[str, list[str]]) -> str:
    """The leaf, unless a link of the foot's rigid cluster is called *sole* or *foot*."""
    cluster, stack = [], [gl or leaf]
    while stack:
        l = stack.pop(0)
        cluster.append(l)
        stack.extend(fixed_children.get(l, []))
    for word in ("sole", "foot"):
        hits = [l for l in cluster if word in l.lower()]
        if word in leaf.lower():
            return leaf
        if hits:
            return hits[0]
    return leaf


def _sole(wp: np.ndarray, world_body: np.ndarray, gl: str, name: str) -> Geom | None:
    """A box sole under the world points ``wp`` of the foot geometry (bottom slab footprint),
    posed in the body frame; None when the footprint is narrower than 3 cm."""
    zmin = wp[:, 2].min()
    slab = wp[wp[:, 2] < zmin + max(0.01, 0.05 * np.ptp(wp[:, 2]))]
    flo, fhi = slab[:, :2].min(0), slab[:, :2].max(0)
    half_xy = (fhi - flo) / 2
    if not half_xy.min() >= 0.015:
        return None
    t = 0.01
    Tsole = transform([*(flo + fhi) / 2, zmin + t])
    return Geom("box", np.linalg.inv(world_body) @ Tsole, (float(half_xy[0]), float(half_xy[1]), t), gl, name=name)


def _sphere(pts: np.ndarray, wp: np.ndarray, Tw: np.ndarray, link_T: np.ndarray, gl: str, name: str) -> Geom:
    """A sphere of the foot geometry's smallest half extent, at its centre, or at its lowest
    point when the geometry is elongated (``pts`` in the link frame, ``wp`` in the world)."""
    lo, hi = pts.min(0), pts.max(0)
    srt = np.sort((hi - lo) / 2)
    r = float(np.clip(srt[0], 0.005, 0.08))
    if srt[2] < 1.5 * srt[0]:
        center = (lo + hi) / 2
    else:  # elongated: the sphere sits at the lowest point of the geometry
        lowest = wp[np.argmin(wp[:, 2])] + np.array([0, 0, r])
        center = np.linalg.solve(Tw[:3, :3], lowest - Tw[:3, 3])
    return Geom("sphere", link_T @ transform(center), (r,), gl, name=name)


def find_feet(src: SourceRobot, tree: PosedTree, link_geoms: dict[str, list[Geom]], mesh_points: MeshPoints,
              locked: dict[str, float], feet_override: list[str] | None) -> list[Foot]:
    """The feet (module docstring), in leg order; each foot link's primitives in ``link_geoms``
    are replaced by the foot geom (emptied here; the caller attaches ``Foot.geom``)."""
    leaves = _Leaves(src, tree, link_geoms)
    if feet_override:
        for f in feet_override:
            if f not in src.links:
                raise UrmaError(f"--feet names an unknown link '{f}'", path=src.path)
        foot_leaves = list(feet_override)
    else:
        foot_leaves = _detected_leaves(leaves)
    leg_length = max(-min(leaves.low(l) for l in foot_leaves), 0.05)
    two_legged = len(foot_leaves) == 2
    fixed_children: dict[str, list[str]] = {}
    for j in src.joints:
        if j.kind == "fixed" or j.name in locked:
            fixed_children.setdefault(j.parent, []).append(j.child)
    feet: list[Foot] = []
    for leaf in foot_leaves:
        gl = leaves.geometry_link(leaf)
        bi = tree.link_body[leaf]
        fname = _foot_name(leaf, gl, fixed_children)
        if gl is None:
            r = float(np.clip(0.04 * leg_length, 0.01, 0.04))
            feet.append(Foot(name=fname, link=leaf, body=bi, geom=Geom("sphere", tree.bodies[bi].link_T[leaf], (r,),
                                                                         leaf, name=fname)))
            continue
        pts = [shape_points(g.kind, g.pose, g.size) for g in link_geoms[gl]]
        pts += [v for (ln, _), v in mesh_points.items() if ln == gl]
        pts = np.concatenate(pts)  # foot link frame
        Tw = tree.link_world(gl)
        wp = pts @ Tw[:3, :3].T + Tw[:3, 3]
        geom = _sole(wp, tree.world[bi], gl, fname) if two_legged else None
        if geom is None:
            geom = _sphere(pts, wp, Tw, tree.bodies[bi].link_T[gl], gl, fname)
        link_geoms[gl] = []  # the foot geom replaces the foot link's collision
        feet.append(Foot(name=fname, link=gl, body=bi, geom=geom))
    if len({f.name for f in feet}) != len(feet):
        raise UrmaError(f"two feet share a link ({', '.join(f.name for f in feet)}); name them with --feet",
                        path=src.path)
    return feet
