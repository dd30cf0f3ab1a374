"""From the source tree to simulation bodies: merging, primitives, feet, morphology.

Choices made here (SPEC is silent):

* Fixed joints and joints locked with ``--fix`` (at their nominal value) merge the child
  link into its parent body; a body is named after its first link with mass (else its top link).
* The trunk is the body of the URDF root (the floating base); its frame is the root link frame.
* Collision primitives: box and sphere kept, a cylinder becomes a capsule of the same length
  (a box when it is flatter than it is wide), a mesh its oriented bounding box; an unreadable
  mesh a capsule from the link to its child joints.
* Feet: for every branch leaving the trunk, its lowest leaf link in the nominal pose; a branch
  is a leg when that leaf is within ``max(0.03 m, 15 % of the leg length)`` of the lowest one.
  A branch that is itself part of the trunk (a spine or waist joint: a body in the upper half
  of the stance height with two or more floor-reaching child chains) is split into those
  chains, so the legs it carries are found one by one (silver_badger's front legs).
  Foot geometry: for two-legged robots a box sole (2 cm thick, bottom at the foot's lowest
  point) covering the footprint of the bottom slab of the foot link's collision, when that
  footprint is at least 3 cm wide (a sphere cannot stand); otherwise a sphere whose radius is
  the foot collision's smallest half extent, at its centre (at its lowest point when the
  geometry is elongated). Without geometry: a sphere of 4 % of the leg length, clipped to
  [1, 4] cm, at the leaf. A source without any collision geometry (a dynamics-only model such
  as simple_humanoid once its test shapes are dropped) gets a capsule along every link to each
  of its child joints (radius 15 % of the length, clipped to [1, 5] cm). The foot is named after the leaf, or after a link of the foot's
  rigid cluster called *sole* / *foot* when the leaf is not (``left_sole_link``, ``l_sole``).
* Morphology: 4 feet quadruped, 6 hexapod, 2 humanoid when the other branches carry at
  least 3 controlled joints (arms), else biped; anything else "other".
* Inertia repairs: body mass below 0.01 kg → 0.01 kg; principal moments below 1e-6 kg m² →
  1e-6; triangle inequality restored by raising the two smaller moments.
* Defaults for missing data: torque limit ``clip(2.5 N·m/kg × total mass, 5, 300)``,
  velocity limit 20 rad/s (or m/s), armature 0.01, range ±π (hinge) / ±0.5 m (slide); a
  continuous joint keeps ±π in the description only (no range in model.xml).
* Passive joints (mimic, closed-chain and ball joints of the source) get a body like any joint
  but are not controlled (``Structure.passive``, the source's own limits and dynamics); the
  source's equality constraints move to the bodies' frames (``Structure.equalities``). A body
  of virtual links only (between two joints of one MJCF body) weighs ``VIRTUAL_MASS`` with
  inertia ``VIRTUAL_INERTIA`` (MuJoCo refuses a massless moving body), not repaired.
* Every walk over the tree is iterative (any depth).
"""

from __future__ import annotations

import fnmatch
from dataclasses import dataclass, field

import numpy as np

from ..errors import UrmaError
from .geometry import (MeshError, joint_motion, lowest_point, mesh_vertices, oriented_box,
                       shape_points, transform)
from .source import Equality, Joint, SourceRobot, Visual

MIN_MASS = 0.01
MIN_INERTIA = 1e-6
DEFAULT_ARMATURE = 0.01
DEFAULT_VELOCITY = 20.0
VIRTUAL_MASS = 1e-4  # kg: a massless link between two joints of one MJCF body (MuJoCo needs mass > 0)
VIRTUAL_INERTIA = 1e-8  # kg m^2


@dataclass
class Geom:
    kind: str  # box | sphere | capsule (MJX-collidable)
    pose: np.ndarray  # body frame <- geom frame
    size: tuple[float, ...]
    link: str
    name: str | None = None


@dataclass
class Body:
    name: str
    top_link: str
    parent: int | None
    joint: Joint | None
    T_parent: np.ndarray  # parent body frame <- body frame at q = 0
    link_T: dict[str, np.ndarray]  # body frame <- link frame
    geoms: list[Geom] = field(default_factory=list)
    visuals: list[tuple[Visual, np.ndarray]] = field(default_factory=list)
    mass: float = 0.0
    com: np.ndarray = field(default_factory=lambda: np.zeros(3))
    inertia: np.ndarray = field(default_factory=lambda: np.zeros((3, 3)))
    children: list[int] = field(default_factory=list)
    virtual: bool = False  # only virtual links (between two joints of one MJCF body): VIRTUAL_MASS


@dataclass
class Foot:
    name: str  # the leaf link
    link: str  # the link whose geometry made the foot
    body: int
    geom: Geom


@dataclass
class ControlledJoint:
    name: str
    kind: str
    body: int
    axis: np.ndarray
    lower: float
    upper: float
    nominal: float
    torque_limit: float
    velocity_limit: float
    damping: float
    friction: float
    armature: float
    stiffness: float
    continuous: bool = False  # no range in model.xml (lower/upper are the description's +-pi)


@dataclass
class Structure:
    bodies: list[Body]
    joints: list[ControlledJoint]
    feet: list[Foot]
    trunk: str
    morphology: str
    nominal_height: float
    world: list[np.ndarray]  # body world poses in the nominal pose, trunk at the origin
    locked: dict[str, float]
    total_mass: float
    repairs: list[str]
    notes: list[str]
    passive: list[ControlledJoint] = field(default_factory=list)  # simulated, not controlled
    equalities: list[Equality] = field(default_factory=list)  # names are model.xml joints / bodies

    def hinge_chain(self, foot: "Foot") -> list[ControlledJoint]:
        """The controlled hinge joints on the path from the trunk down to ``foot``."""
        by_body = {j.body: j for j in self.joints}
        chain, i = [], foot.body
        while self.bodies[i].parent is not None:
            if i in by_body:
                chain.append(by_body[i])
            i = self.bodies[i].parent
        return [cj for cj in reversed(chain) if cj.kind == "hinge"]


def _glob_any(name: str, patterns: list[str]) -> bool:
    return any(fnmatch.fnmatchcase(name, p) for p in patterns)


def _joint_range(j: Joint) -> tuple[float, float]:
    if j.lower is not None and j.upper is not None:
        return j.lower, j.upper
    return (-np.pi, np.pi) if j.kind == "hinge" else (-0.5, 0.5)


def _cluster(body: Body, children_of: dict[str, list[Joint]], locked: dict[str, float]) -> list[tuple[str, Joint]]:
    """Collect the rigid cluster of ``body`` (fixed and locked joints) in file order; returns
    the movable joints leaving it, with the link they leave from."""
    stack = [body.top_link]
    pending: list[tuple[str, Joint]] = []
    while stack:
        link = stack.pop(0)
        for cj in children_of.get(link, []):
            if cj.kind == "fixed" or cj.name in locked:
                body.link_T[cj.child] = body.link_T[link] @ cj.origin @ joint_motion(cj.kind, cj.axis, locked.get(cj.name, 0.0))
                stack.append(cj.child)
            else:
                pending.append((link, cj))
    return pending


def _bodies(src: SourceRobot, locked: dict[str, float]) -> list[Body]:
    """One body per rigid cluster, depth first in file order (iterative: any depth)."""
    children_of: dict[str, list[Joint]] = {}
    for j in src.joints:
        children_of.setdefault(j.parent, []).append(j)
    bodies: list[Body] = []
    todo: list[tuple[str, int | None, Joint | None, np.ndarray]] = [(src.root, None, None, np.eye(4))]
    while todo:
        top, parent, joint, T_parent = todo.pop()
        body = Body(name=top, top_link=top, parent=parent, joint=joint, T_parent=T_parent, link_T={top: np.eye(4)})
        if parent is not None:
            bodies[parent].children.append(len(bodies))
        bodies.append(body)
        pending = _cluster(body, children_of, locked)
        body.virtual = all(src.links[l].virtual for l in body.link_T)
        idx = len(bodies) - 1
        todo.extend((cj.child, idx, cj, body.link_T[link] @ cj.origin) for link, cj in reversed(pending))
    return bodies


def subtree_of(bodies: list[Body], i: int) -> list[int]:
    """Body ``i`` and its descendants, depth first (iterative)."""
    out, stack = [], [i]
    while stack:
        k = stack.pop()
        out.append(k)
        stack.extend(reversed(bodies[k].children))
    return out


def build(src: SourceRobot, nominal: dict[str, float], fix: list[str], feet_override: list[str] | None,
          trunk_override: str | None, morphology_override: str | None) -> Structure:
    notes: list[str] = list(src.notes)
    repairs: list[str] = []
    movable = src.movable()
    if not src.actuated():
        raise UrmaError("no movable joints (nothing to control)" if not movable else
                        "no actuated joints (every movable joint is passive: nothing to control)", path=src.path)
    if not sum(l.inertial.mass for l in src.links.values() if l.inertial is not None) > 0:
        raise UrmaError("no link has a positive mass", path=src.path)
    for p in fix:
        if not any(fnmatch.fnmatchcase(j.name, p) for j in movable):
            raise UrmaError(f"--fix pattern '{p}' matches no movable joint", path=src.path)
    locked = {j.name: nominal.get(j.name, 0.0) for j in movable if _glob_any(j.name, fix)}
    if all(j.name in locked for j in src.actuated()):
        raise UrmaError("--fix locks every joint (nothing left to control)", path=src.path)

    # ---- bodies (depth first, file order) -------------------------------------------------
    bodies = _bodies(src, locked)
    used_names: set[str] = set()
    for b in bodies:
        massive = [l for l in b.link_T if src.links[l].inertial is not None and src.links[l].inertial.mass > 0]
        name = massive[0] if massive else b.top_link
        b.name = name if name not in used_names else b.top_link
        used_names.add(b.name)
    trunk_body = bodies[0]
    if trunk_override is not None:
        if trunk_override not in trunk_body.link_T:
            raise UrmaError(
                f"--trunk '{trunk_override}' is not a link of the floating base "
                f"({', '.join(trunk_body.link_T)}); re-rooting the tree is not supported", path=src.path)
        trunk_body.name = trunk_override

    # ---- world poses in the nominal pose ----------------------------------------------------
    world: list[np.ndarray] = []
    for b in bodies:
        if b.parent is None:
            world.append(np.eye(4))
        else:
            q = nominal.get(b.joint.name, 0.0)
            world.append(world[b.parent] @ b.T_parent @ joint_motion(b.joint.kind, b.joint.axis, q))
    link_body = {l: i for i, b in enumerate(bodies) for l in b.link_T}

    def link_world(l: str) -> np.ndarray:
        return world[link_body[l]] @ bodies[link_body[l]].link_T[l]

    # ---- collision primitives --------------------------------------------------------------
    child_origins: dict[str, list[np.ndarray]] = {}
    for j in src.joints:
        child_origins.setdefault(j.parent, []).append(j.origin[:3, 3])
    mesh_points: dict[tuple[str, int], np.ndarray] = {}  # (link, shape index) -> points in link frame

    def primitives(link: str) -> list[Geom]:
        out: list[Geom] = []
        for k, s in enumerate(src.links[link].shapes):
            if s.kind in ("box", "sphere"):
                out.append(Geom(s.kind, s.pose, tuple(s.size), link))
            elif s.kind == "cylinder":
                r, h = s.size
                if h >= r:
                    out.append(Geom("capsule" if h - r > 1e-4 else "sphere", s.pose,
                                    (r, h - r) if h - r > 1e-4 else (r,), link))
                else:
                    out.append(Geom("box", s.pose, (r, r, h), link))
            elif s.kind == "mesh":
                try:
                    pts = s.points if s.points is not None else mesh_vertices(s.file, s.scale)
                except MeshError as exc:
                    ends = child_origins.get(link, [])
                    tip = np.mean(ends, 0) if ends else np.zeros(3)
                    length = float(np.linalg.norm(tip))
                    notes.append(f"link '{link}': mesh {s.uri} unreadable ({exc}); capsule used instead")
                    if length < 1e-3:
                        out.append(Geom("sphere", transform(), (0.02,), link))
                    else:
                        z = tip / length
                        x = np.cross(z, [1.0, 0, 0]) if abs(z[0]) < 0.9 else np.cross(z, [0, 1.0, 0])
                        x /= np.linalg.norm(x)
                        R = np.stack([x, np.cross(z, x), z], 1)
                        out.append(Geom("capsule", transform(tip / 2, R), (max(0.1 * length, 0.01), length / 2), link))
                    continue
                pts_link = pts @ s.pose[:3, :3].T + s.pose[:3, 3]
                mesh_points[(link, k)] = pts_link
                pose, half = oriented_box(pts_link)
                out.append(Geom("box", pose, tuple(np.maximum(half, 1e-3)), link))
        return out

    link_geoms = {l: primitives(l) for l in src.links}
    if not any(src.links[l].shapes for l in src.links):  # a skeleton-only model: bones as capsules
        notes.append("the source has no collision geometry: capsules along the links (skeleton) used")
        for l in src.links:
            for tip in child_origins.get(l, []):
                length = float(np.linalg.norm(tip))
                if length < 0.02:
                    continue
                z = tip / length
                x = np.cross(z, [1.0, 0, 0]) if abs(z[0]) < 0.9 else np.cross(z, [0, 1.0, 0])
                x /= np.linalg.norm(x)
                R = np.stack([x, np.cross(z, x), z], 1)
                r = float(np.clip(0.15 * length, 0.01, 0.05))
                link_geoms[l].append(Geom("capsule", transform(tip / 2, R), (r, max(length / 2 - r, 1e-3)), l))

    # ---- feet --------------------------------------------------------------------------------
    def subtree(i: int) -> list[int]:
        return subtree_of(bodies, i)

    has_child = {j.parent for j in src.joints}

    def geometry_link(leaf: str) -> str | None:
        l = leaf
        parent_of = {j.child: j for j in src.joints}
        while True:
            if link_geoms[l]:
                return l
            pj = parent_of.get(l)
            if pj is None or link_body[pj.parent] != link_body[leaf]:
                return None
            l = pj.parent

    def leaf_low(leaf: str) -> float:
        gl = geometry_link(leaf)
        if gl is None:
            return float(link_world(leaf)[2, 3])
        Tw = link_world(gl)
        return min(lowest_point(g.kind, Tw @ g.pose, g.size) for g in link_geoms[gl])

    branches = trunk_body.children
    if feet_override:
        for f in feet_override:
            if f not in src.links:
                raise UrmaError(f"--feet names an unknown link '{f}'", path=src.path)
        foot_leaves = list(feet_override)
    else:
        def lowest_leaf(c: int) -> str | None:
            leaves = [l for i in subtree(c) for l in bodies[i].link_T if l not in has_child]
            return min(leaves, key=lambda l: (leaf_low(l), l)) if leaves else None

        branch_low = {c: lowest_leaf(c) for c in branches}
        lows = [(l, leaf_low(l), c) for c, l in branch_low.items() if l is not None]
        if not lows:
            raise UrmaError("no floating base: nothing hangs below the base (a fixed-base robot?)", path=src.path)
        floor = min(z for _, z, _ in lows)
        tol = max(0.03, 0.15 * -floor)

        def reaches(c: int) -> bool:
            leaf = lowest_leaf(c)
            return leaf is not None and leaf_low(leaf) <= floor + tol

        def leg_feet(c: int) -> list[str]:
            """Feet of a branch that reaches the floor: its lowest leaf, unless the branch is a
            part of the trunk carrying several legs (a spine joint, a waist): a body in the upper
            half of the stance height with two or more floor-reaching child chains."""
            kids = [k for k in bodies[c].children if reaches(k)]
            if len(kids) >= 2 and world[c][2, 3] > floor / 2:
                return [f for k in kids for f in leg_feet(k)]
            return [branch_low[c] if c in branch_low else lowest_leaf(c)]

        foot_leaves = [f for c in branches if reaches(c) for f in leg_feet(c)]
        if floor > -0.05 or len(foot_leaves) < 2:
            raise UrmaError(
                f"no floating base with legs: found {len(foot_leaves)} leg(s) reaching "
                f"{-floor:.2f} m below the base (a fixed-base arm? use --feet to name the feet)",
                path=src.path)

    leg_length = max(-min(leaf_low(l) for l in foot_leaves), 0.05)
    two_legged = len(foot_leaves) == 2
    fixed_children = {}
    for j in src.joints:
        if j.kind == "fixed" or j.name in locked:
            fixed_children.setdefault(j.parent, []).append(j.child)

    def foot_name(leaf: str, gl: str | None) -> str:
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

    feet: list[Foot] = []
    for leaf in foot_leaves:
        gl = geometry_link(leaf)
        bi = link_body[leaf]
        fname = foot_name(leaf, gl)
        if gl is None:
            r = float(np.clip(0.04 * leg_length, 0.01, 0.04))
            geom = Geom("sphere", bodies[bi].link_T[leaf], (r,), leaf, name=fname)
            feet.append(Foot(name=fname, link=leaf, body=bi, geom=geom))
            continue
        pts = [shape_points(g.kind, g.pose, g.size) for g in link_geoms[gl]]
        pts += [v for (ln, _), v in mesh_points.items() if ln == gl]
        pts = np.concatenate(pts)  # foot link frame
        Tw = link_world(gl)
        wp = pts @ Tw[:3, :3].T + Tw[:3, 3]
        geom = None
        if two_legged:  # a sole: the footprint of the bottom slab of the foot geometry
            zmin = wp[:, 2].min()
            slab = wp[wp[:, 2] < zmin + max(0.01, 0.05 * np.ptp(wp[:, 2]))]
            flo, fhi = slab[:, :2].min(0), slab[:, :2].max(0)
            half_xy = (fhi - flo) / 2
            if half_xy.min() >= 0.015:
                t = 0.01
                Tsole = transform([*(flo + fhi) / 2, zmin + t])
                T_body_world = np.linalg.inv(world[bi])
                geom = Geom("box", T_body_world @ Tsole, (float(half_xy[0]), float(half_xy[1]), t), gl, name=fname)
        if geom is None:
            lo, hi = pts.min(0), pts.max(0)
            srt = np.sort((hi - lo) / 2)
            r = float(np.clip(srt[0], 0.005, 0.08))
            if srt[2] < 1.5 * srt[0]:
                center = (lo + hi) / 2
            else:  # elongated: the sphere sits at the lowest point of the geometry
                lowest = wp[np.argmin(wp[:, 2])] + np.array([0, 0, r])
                center = np.linalg.solve(Tw[:3, :3], lowest - Tw[:3, 3])
            geom = Geom("sphere", bodies[bi].link_T[gl] @ transform(center), (r,), gl, name=fname)
        link_geoms[gl] = []  # the foot geom replaces the foot link's collision
        feet.append(Foot(name=fname, link=gl, body=bi, geom=geom))
    if len({f.name for f in feet}) != len(feet):
        raise UrmaError(f"two feet share a link ({', '.join(f.name for f in feet)}); name them with --feet", path=src.path)

    for i, b in enumerate(bodies):
        for l, T in b.link_T.items():
            for g in link_geoms[l]:
                b.geoms.append(Geom(g.kind, T @ g.pose, g.size, l))
            for v in src.links[l].visuals:
                b.visuals.append((v, T @ v.pose))
    for f in feet:
        bodies[f.body].geoms.append(f.geom)

    # ---- drop height ---------------------------------------------------------------------------
    foot_low = min(lowest_point(f.geom.kind, world[f.body] @ f.geom.pose, f.geom.size) for f in feet)
    nominal_height = -foot_low
    below = [g.link for i, b in enumerate(bodies) for g in b.geoms if g.name is None
             and lowest_point(g.kind, world[i] @ g.pose, g.size) < foot_low - 0.005]
    if below:
        notes.append(f"collision geometry of {', '.join(sorted(set(below))[:3])} is below the feet in the nominal pose")

    # ---- inertials -------------------------------------------------------------------------------
    for b in bodies:
        if b.virtual:
            b.mass, b.com, b.inertia = VIRTUAL_MASS, np.zeros(3), VIRTUAL_INERTIA * np.eye(3)
            continue
        m_tot = 0.0
        parts = []
        for l, T in b.link_T.items():
            ine = src.links[l].inertial
            if ine is None or ine.mass <= 0:
                continue
            R = T[:3, :3]
            c = R @ ine.com + T[:3, 3]
            parts.append((ine.mass, c, R @ ine.inertia @ R.T))
            m_tot += ine.mass
        if m_tot > 0:
            com = sum(m * c for m, c, _ in parts) / m_tot
            I = np.zeros((3, 3))
            for m, c, Ic in parts:
                d = c - com
                I += Ic + m * (np.dot(d, d) * np.eye(3) - np.outer(d, d))
        else:
            com, I = np.zeros(3), np.zeros((3, 3))
        if m_tot < MIN_MASS:
            repairs.append(f"{b.name}: mass {m_tot:.3g} kg raised to {MIN_MASS} kg")
            m_tot = MIN_MASS
        b.mass, b.com, b.inertia = m_tot, com, (I + I.T) / 2

    # ---- controlled joints ---------------------------------------------------------------------
    total_mass = float(sum(b.mass for b in bodies))
    default_tau = float(np.clip(2.5 * total_mass, 5.0, 300.0))
    joints: list[ControlledJoint] = []
    defaulted_tau, defaulted_vel = [], []
    passive = [_passive(b.joint, i, nominal) for i, b in enumerate(bodies) if b.joint is not None and not b.joint.actuated]
    for i, b in enumerate(bodies):
        j = b.joint
        if j is None or not j.actuated:
            continue
        lo, hi = _joint_range(j)
        q0 = nominal.get(j.name, 0.0)
        tau = j.effort if j.effort > 0 else default_tau
        vel = j.velocity if j.velocity > 0 else DEFAULT_VELOCITY
        if j.effort <= 0:
            defaulted_tau.append(j.name)
        if j.velocity <= 0:
            defaulted_vel.append(j.name)
        joints.append(ControlledJoint(
            name=j.name, kind=j.kind, body=i, axis=j.axis, lower=lo, upper=hi, nominal=q0,
            torque_limit=tau, velocity_limit=vel, damping=j.damping, friction=j.friction,
            armature=j.armature if j.armature > 0 else DEFAULT_ARMATURE, stiffness=j.stiffness,
            continuous=j.continuous))
    wheels = [j.name for j in joints if j.continuous]
    if wheels:
        notes.append(f"continuous joint(s) {', '.join(wheels[:4])}: no range in model.xml (the description "
                     "keeps +-pi to scale it); a wheel is not a foot")
    if defaulted_tau:
        notes.append(f"{len(defaulted_tau)} joint(s) without an effort limit get {default_tau:.3g} N·m")
    if defaulted_vel:
        notes.append(f"{len(defaulted_vel)} joint(s) without a velocity limit get {DEFAULT_VELOCITY:g}")

    # ---- morphology ------------------------------------------------------------------------------
    foot_branches = set()
    for f in feet:
        i = f.body
        while bodies[i].parent not in (None, 0):
            i = bodies[i].parent
        foot_branches.add(i)
    other_joints = sum(1 for c in branches if c not in foot_branches for i in subtree(c)
                       if bodies[i].joint is not None and bodies[i].joint.actuated)
    n = len(feet)
    detected = {4: "quadruped", 6: "hexapod"}.get(n, "other")
    if n == 2:
        detected = "humanoid" if other_joints >= 3 else "biped"
    morphology = morphology_override or detected
    equalities = [e for e in (_equality(eq, bodies, locked, notes, src) for eq in src.equalities) if e is not None]
    return Structure(bodies=bodies, joints=joints, feet=feet, trunk=trunk_body.name, morphology=morphology,
                     nominal_height=nominal_height, world=world, locked=locked, total_mass=total_mass,
                     repairs=repairs, notes=notes, passive=passive, equalities=equalities)


def _passive(j: Joint, body: int, nominal: dict[str, float]) -> ControlledJoint:
    """A joint kept in the simulation without actuator (limits only when the source has them)."""
    lo, hi = (j.lower, j.upper) if j.lower is not None and j.upper is not None else (0.0, 0.0)
    return ControlledJoint(name=j.name, kind=j.kind, body=body, axis=j.axis, lower=lo, upper=hi,
                           nominal=nominal.get(j.name, 0.0) if j.kind != "ball" else 0.0, torque_limit=0.0,
                           velocity_limit=0.0, damping=j.damping, friction=j.friction, armature=j.armature,
                           stiffness=j.stiffness, continuous=j.lower is None or j.upper is None)


def _equality(eq: Equality, bodies: list[Body], locked: dict[str, float], notes: list[str],
              src: SourceRobot) -> Equality | None:
    """``eq`` with the names and frames of the simulation bodies (connect anchors moved from the
    link frames into the body frames); refuses a coupled joint that ``--fix`` locks."""
    if eq.kind == "joint":
        ends = [n for n in eq.names if n]
        held = [n for n in ends if n in locked]
        if held and len(held) == len(ends):
            return None  # both locked at their (coupled) nominal values: nothing left to couple
        if held:
            raise UrmaError(f"--fix locks joint '{held[0]}', which {eq.source} couples to a joint that moves",
                            path=src.path)
        return eq
    ends = []
    for link, a in zip(eq.names, (eq.data[:3], eq.data[3:6])):
        i = next(k for k, b in enumerate(bodies) if link in b.link_T)
        T = bodies[i].link_T[link]
        ends.append((i, T[:3, :3] @ np.asarray(a) + T[:3, 3]))
    (i1, a1), (i2, a2) = ends
    if i1 == i2:
        notes.append(f"{eq.source}: both ends are in the rigid body '{bodies[i1].name}': left out")
        return None
    return Equality("connect", (bodies[i1].name, bodies[i2].name), (*a1, *a2), eq.source, eq.solref, eq.solimp)


def principal_inertia(I: np.ndarray, body: str, repairs: list[str]) -> tuple[np.ndarray, np.ndarray]:
    """(diagonal moments [3], rotation [3, 3] body <- principal) with the documented repairs."""
    w, V = np.linalg.eigh((I + I.T) / 2)
    for k in range(3):  # deterministic eigenvector signs
        if V[np.argmax(np.abs(V[:, k])), k] < 0:
            V[:, k] *= -1
    if np.linalg.det(V) < 0:
        V[:, 2] *= -1
    fixed = []
    if np.any(w < MIN_INERTIA):
        fixed.append(f"moments {', '.join(f'{x:.3g}' for x in w)} floored at {MIN_INERTIA:g}")
        w = np.maximum(w, MIN_INERTIA)
    order = np.argsort(w)
    a, b, c = w[order]
    if a + b < c * (1 - 1e-9):
        fixed.append("triangle inequality restored")
        add = (c - a - b) / 2 * (1 + 1e-6)
        w[order[0]] += add
        w[order[1]] += add
    if fixed:
        repairs.append(f"{body}: inertia {'; '.join(fixed)}")
    return w, V
