"""Rigid bodies of the simulation: source links merged across fixed and locked joints.

* Fixed joints and joints locked with ``--fix`` (at their nominal value) merge the child link
  into its parent body; a body is named after its first link with mass (else its top link).
* The bodies' poses in the nominal pose (:class:`PosedTree`), trunk at the origin.
* Inertials: a body's links combined (parallel-axis theorem). Repairs: body mass below 0.01 kg
  → 0.01 kg; principal moments below 1e-6 kg m² → 1e-6; triangle inequality restored by raising
  the two smaller moments (:func:`principal_inertia`). A body of virtual links only (between two
  joints of one MJCF body) weighs ``VIRTUAL_MASS`` with inertia ``VIRTUAL_INERTIA`` (MuJoCo
  refuses a massless moving body), not repaired.
* Every walk over the tree is iterative (any depth).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .geometry import joint_motion
from .source import Joint, SourceRobot, Visual

MIN_MASS = 0.01
MIN_INERTIA = 1e-6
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


def _cluster(body: Body, children_of: dict[str, list[Joint]], locked: dict[str, float]) -> list[tuple[str, Joint]]:
    """Collect the rigid cluster of ``body`` (fixed and locked joints) in file order; returns
    the movable joints leaving it, with the link they leave from."""
    stack = [body.top_link]
    pending: list[tuple[str, Joint]] = []
    while stack:
        link = stack.pop(0)
        for cj in children_of.get(link, []):
            if cj.kind == "fixed" or cj.name in locked:
                body.link_T[cj.child] = (body.link_T[link] @ cj.origin
                                         @ joint_motion(cj.kind, cj.axis, locked.get(cj.name, 0.0)))
                stack.append(cj.child)
            else:
                pending.append((link, cj))
    return pending


def rigid_bodies(src: SourceRobot, locked: dict[str, float]) -> list[Body]:
    """One body per rigid cluster, depth first in file order (iterative: any depth), each named
    after its first link with mass (else its top link; the top link when the name is taken)."""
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
    used_names: set[str] = set()
    for b in bodies:
        massive = [l for l in b.link_T if src.links[l].inertial is not None and src.links[l].inertial.mass > 0]
        name = massive[0] if massive else b.top_link
        b.name = name if name not in used_names else b.top_link
        used_names.add(b.name)
    return bodies


def subtree_of(bodies: list[Body], i: int) -> list[int]:
    """Body ``i`` and its descendants, depth first (iterative)."""
    out, stack = [], [i]
    while stack:
        k = stack.pop()
        out.append(k)
        stack.extend(reversed(bodies[k].children))
    return out


@dataclass
class PosedTree:
    """The bodies in the nominal pose: world poses (trunk at the origin) and which body holds
    each link."""

    bodies: list[Body]
    world: list[np.ndarray]
    link_body: dict[str, int]

    @classmethod
    def at(cls, bodies: list[Body], nominal: dict[str, float]) -> PosedTree:
        world: list[np.ndarray] = []
        for b in bodies:
            if b.parent is None:
                world.append(np.eye(4))
            else:
                q = nominal.get(b.joint.name, 0.0)
                world.append(world[b.parent] @ b.T_parent @ joint_motion(b.joint.kind, b.joint.axis, q))
        return cls(bodies, world, {l: i for i, b in enumerate(bodies) for l in b.link_T})

    def link_world(self, link: str) -> np.ndarray:
        i = self.link_body[link]
        return self.world[i] @ self.bodies[i].link_T[link]

    def subtree(self, i: int) -> list[int]:
        return subtree_of(self.bodies, i)


def merge_inertials(bodies: list[Body], src: SourceRobot, repairs: list[str]) -> None:
    """Every body's mass, centre of mass and inertia (about the CoM, body frame) from its links;
    a body lighter than ``MIN_MASS`` is raised to it (a repair)."""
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
