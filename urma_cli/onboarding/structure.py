"""From the source tree to simulation bodies: merging, primitives, feet, morphology.

:func:`build` runs the steps, each in the module named for it: rigid bodies, their nominal poses
and inertials (:mod:`.bodies`), collision primitives (:mod:`.collisions`), feet (:mod:`.feet`);
the controlled joints, the drop height and the morphology are here. Choices made here (SPEC is
silent):

* The trunk is the body of the URDF root (the floating base); its frame is the root link frame.
* Nominal height: the trunk height at which the lowest foot touches the floor.
* Morphology: 4 feet quadruped, 6 hexapod, 2 humanoid when the other branches carry at
  least 3 controlled joints (arms), else biped; anything else "other".
* Defaults for missing data: torque limit ``clip(2.5 N·m/kg × total mass, 5, 300)``,
  velocity limit 20 rad/s (or m/s), armature 0.01, range ±π (hinge) / ±0.5 m (slide); a
  continuous joint keeps ±π in the description only (no range in model.xml).
* Passive joints (mimic, closed-chain and ball joints of the source) get a body like any joint
  but are not controlled (``Structure.passive``, the source's own limits and dynamics); the
  source's equality constraints move to the bodies' frames (``Structure.equalities``).
"""

from __future__ import annotations

import fnmatch
from dataclasses import dataclass, field

import numpy as np

from ..errors import UrmaError
from .bodies import (
    VIRTUAL_INERTIA,
    VIRTUAL_MASS,
    Body,
    Foot,
    Geom,
    PosedTree,
    merge_inertials,
    principal_inertia,
    rigid_bodies,
    subtree_of,
)
from .collisions import link_primitives
from .feet import find_feet
from .geometry import lowest_point
from .source import Equality, Joint, SourceRobot

DEFAULT_ARMATURE = 0.01
DEFAULT_VELOCITY = 20.0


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

    def hinge_chain(self, foot: Foot) -> list[ControlledJoint]:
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


def _locked(src: SourceRobot, nominal: dict[str, float], fix: list[str]) -> dict[str, float]:
    """The joints ``--fix`` locks, at their nominal value; refuses a robot with nothing to control."""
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
    return locked


def _attach_geometry(src: SourceRobot, bodies: list[Body], link_geoms: dict[str, list[Geom]],
                     feet: list[Foot]) -> None:
    """Every link's collision primitives and visuals into its body's frame, then the foot geoms."""
    for b in bodies:
        for l, T in b.link_T.items():
            for g in link_geoms[l]:
                b.geoms.append(Geom(g.kind, T @ g.pose, g.size, l))
            for v in src.links[l].visuals:
                b.visuals.append((v, T @ v.pose))
    for f in feet:
        bodies[f.body].geoms.append(f.geom)


def _drop_height(tree: PosedTree, feet: list[Foot], notes: list[str]) -> float:
    """Trunk height at which the lowest foot touches the floor; a note for other collision
    geometry below the feet."""
    world = tree.world
    foot_low = min(lowest_point(f.geom.kind, world[f.body] @ f.geom.pose, f.geom.size) for f in feet)
    below = [g.link for i, b in enumerate(tree.bodies) for g in b.geoms if g.name is None
             and lowest_point(g.kind, world[i] @ g.pose, g.size) < foot_low - 0.005]
    if below:
        notes.append(f"collision geometry of {', '.join(sorted(set(below))[:3])} is below the feet in the nominal pose")
    return -foot_low


def _controlled_joints(bodies: list[Body], nominal: dict[str, float], total_mass: float,
                       notes: list[str]) -> list[ControlledJoint]:
    """The actuated joints in body order, with the documented defaults (and notes for them)."""
    default_tau = float(np.clip(2.5 * total_mass, 5.0, 300.0))
    joints: list[ControlledJoint] = []
    defaulted_tau, defaulted_vel = [], []
    for i, b in enumerate(bodies):
        j = b.joint
        if j is None or not j.actuated:
            continue
        lo, hi = _joint_range(j)
        tau = j.effort if j.effort > 0 else default_tau
        vel = j.velocity if j.velocity > 0 else DEFAULT_VELOCITY
        if j.effort <= 0:
            defaulted_tau.append(j.name)
        if j.velocity <= 0:
            defaulted_vel.append(j.name)
        joints.append(ControlledJoint(
            name=j.name, kind=j.kind, body=i, axis=j.axis, lower=lo, upper=hi, nominal=nominal.get(j.name, 0.0),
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
    return joints


def _morphology(bodies: list[Body], feet: list[Foot]) -> str:
    """Detected morphology (module docstring) from the feet and the joints of the other branches."""
    foot_branches = set()
    for f in feet:
        i = f.body
        while bodies[i].parent not in (None, 0):
            i = bodies[i].parent
        foot_branches.add(i)
    other_joints = sum(1 for c in bodies[0].children if c not in foot_branches for i in subtree_of(bodies, c)
                       if bodies[i].joint is not None and bodies[i].joint.actuated)
    n = len(feet)
    if n == 2:
        return "humanoid" if other_joints >= 3 else "biped"
    return {4: "quadruped", 6: "hexapod"}.get(n, "other")


def build(src: SourceRobot, nominal: dict[str, float], fix: list[str], feet_override: list[str] | None,
          trunk_override: str | None, morphology_override: str | None) -> Structure:
    """The simulation structure of ``src`` in the nominal pose ``nominal`` (module docstring)."""
    notes: list[str] = list(src.notes)
    repairs: list[str] = []
    locked = _locked(src, nominal, fix)
    bodies = rigid_bodies(src, locked)
    trunk_body = bodies[0]
    if trunk_override is not None:
        if trunk_override not in trunk_body.link_T:
            raise UrmaError(
                f"--trunk '{trunk_override}' is not a link of the floating base "
                f"({', '.join(trunk_body.link_T)}); re-rooting the tree is not supported", path=src.path)
        trunk_body.name = trunk_override
    tree = PosedTree.at(bodies, nominal)
    link_geoms, mesh_points = link_primitives(src, notes)
    feet = find_feet(src, tree, link_geoms, mesh_points, locked, feet_override)
    _attach_geometry(src, bodies, link_geoms, feet)
    nominal_height = _drop_height(tree, feet, notes)
    if not nominal_height > 0:  # the trunk would stand on or below the floor: not a legged stance
        raise UrmaError(
            f"the feet ({', '.join(f.name for f in feet)}) are not below the trunk '{trunk_body.name}' in the "
            f"nominal pose (lowest foot point {-nominal_height:.3g} m above the trunk origin): name other --feet "
            f"or --trunk, or give a standing pose (--pose, a keyframe)", path=src.path)
    merge_inertials(bodies, src, repairs)
    total_mass = float(sum(b.mass for b in bodies))
    passive = [_passive(b.joint, i, nominal) for i, b in enumerate(bodies)
               if b.joint is not None and not b.joint.actuated]
    joints = _controlled_joints(bodies, nominal, total_mass, notes)
    morphology = morphology_override or _morphology(bodies, feet)
    equalities = [e for e in (_equality(eq, bodies, locked, notes, src) for eq in src.equalities) if e is not None]
    return Structure(bodies=bodies, joints=joints, feet=feet, trunk=trunk_body.name, morphology=morphology,
                     nominal_height=nominal_height, world=tree.world, locked=locked, total_mass=total_mass,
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


__all__ = ["VIRTUAL_INERTIA", "VIRTUAL_MASS", "Body", "ControlledJoint", "Foot", "Geom", "Structure", "build",
           "principal_inertia"]
