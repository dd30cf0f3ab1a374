"""Write the MJCF sources of the robots no package ships: silver_badger, honey_badger, hexapod.

Run from the repository root: ``python sources/build_models.py`` (rewrites ``sources/*.xml`` and
``sources/*.srdf``; deterministic, the committed files are its output,
``tests/test_custom_robots.py`` checks that). The SRDF holds the nominal pose (group_state
``standing``, the same as the XML's keyframe ``home``) for ``urma add-robot --srdf``.

Each model is built from a handful of dimensions (documented in each file's header comment and
in ``sources/README.md``), with explicit inertials from the primitive shapes (solid box, solid
capsule approximated as a rod of the same length plus caps' radius terms, solid sphere). The
trunk height of the ``home`` keyframe is found by forward kinematics so that the feet touch the
ground (z = 0) in the nominal pose.

Conventions (all three robots): body frames are parallel to their parent at q = 0 (the hexapod's
coxa frames are turned about z towards the leg), links hang along -z (quadruped) or point outwards
along +x (hexapod coxa/femur), knees of the quadrupeds bend backwards (knee angle < 0), hinge
joints carry ``range``, ``actuatorfrcrange``, ``damping``, ``armature`` and ``frictionloss``, and
the ``<actuator>`` section has one ``motor`` per joint (ctrlrange = force range, gear 1).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path

HERE = Path(__file__).resolve().parent


def fmt(*xs: float) -> str:
    return " ".join(f"{x:.6g}" if abs(x) > 1e-12 else "0" for x in xs)


# ---- inertia of primitives (about the CoM, aligned with the body frame) ------------------------

def box_inertia(m: float, hx: float, hy: float, hz: float) -> tuple[float, float, float]:
    a, b, c = 2 * hx, 2 * hy, 2 * hz
    return (m * (b * b + c * c) / 12, m * (a * a + c * c) / 12, m * (a * a + b * b) / 12)


def rod_inertia(m: float, length: float, r: float, axis: str) -> tuple[float, float, float]:
    """Solid cylinder-like link of total length ``length`` + caps along body axis ``axis``."""
    perp = m * (3 * r * r + (length + 2 * r) ** 2) / 12
    along = m * r * r / 2
    return tuple(along if a == axis else perp for a in "xyz")  # type: ignore[return-value]


def sphere_inertia(m: float, r: float) -> tuple[float, float, float]:
    v = 0.4 * m * r * r
    return (v, v, v)


# ---- a tiny MJCF tree writer ---------------------------------------------------------------------

@dataclass
class Joint:
    name: str
    axis: tuple[float, float, float]
    range: tuple[float, float]
    torque: float
    velocity: float
    nominal: float
    damping: float
    armature: float
    frictionloss: float


@dataclass
class Body:
    name: str
    pos: tuple[float, float, float]
    mass: float
    com: tuple[float, float, float]
    inertia: tuple[float, float, float]
    geoms: list[str] = field(default_factory=list)  # raw <geom .../> strings
    joint: Joint | None = None
    quat: tuple[float, float, float, float] | None = None
    children: list[Body] = field(default_factory=list)
    site: str | None = None  # raw <site .../>

    def walk(self):
        yield self
        for c in self.children:
            yield from c.walk()


def body_xml(b: Body, indent: int, free: bool) -> list[str]:
    pad = "  " * indent
    quat = f' quat="{fmt(*b.quat)}"' if b.quat is not None else ""
    out = [f'{pad}<body name="{b.name}" pos="{fmt(*b.pos)}"{quat}>']
    inner = pad + "  "
    if free:
        out.append(f'{inner}<freejoint name="root"/>')
    out.append(f'{inner}<inertial pos="{fmt(*b.com)}" mass="{b.mass:.6g}" diaginertia="{fmt(*b.inertia)}"/>')
    if b.joint is not None:
        j = b.joint
        out.append(
            f'{inner}<joint name="{j.name}" type="hinge" axis="{fmt(*j.axis)}" range="{fmt(*j.range)}" '
            f'actuatorfrcrange="{fmt(-j.torque, j.torque)}" damping="{j.damping:g}" '
            f'armature="{j.armature:g}" frictionloss="{j.frictionloss:g}"/>'
        )
    out += [inner + g for g in b.geoms]
    if b.site:
        out.append(inner + b.site)
    for c in b.children:
        out += body_xml(c, indent + 1, False)
    out.append(f"{pad}</body>")
    return out


def model_xml(name: str, header: str, trunk: Body, trunk_z: float) -> str:
    joints = [b.joint for b in trunk.walk() if b.joint is not None]
    trunk.pos = (0.0, 0.0, trunk_z)
    lines = [f"<!--\n{header.strip()}\n-->", f'<mujoco model="{name}">',
             '  <compiler angle="radian" autolimits="true"/>',
             '  <option timestep="0.005" integrator="implicitfast"/>',
             "  <worldbody>"]
    lines += body_xml(trunk, 2, True)
    lines += ["  </worldbody>", "  <custom>"]
    for j in joints:  # the velocity-limit convention of urma_cli/onboarding/mjcf_in.py
        lines.append(f'    <numeric name="velocity_limit/{j.name}" data="{j.velocity:g}"/>')
    lines += ["  </custom>", "  <actuator>"]
    for j in joints:
        lines.append(f'    <motor name="{j.name}" joint="{j.name}" gear="1" ctrlrange="{fmt(-j.torque, j.torque)}"/>')
    lines += ["  </actuator>", "  <keyframe>"]
    qpos = [0.0, 0.0, trunk_z, 1.0, 0.0, 0.0, 0.0] + [j.nominal for j in joints]
    lines.append(f'    <key name="home" qpos="{fmt(*qpos)}"/>')
    lines += ["  </keyframe>", "</mujoco>", ""]
    return "\n".join(lines)


def srdf_xml(name: str, trunk: Body) -> str:
    """SRDF with the nominal pose as group_state "standing" (for ``urma add-robot --srdf``)."""
    lines = ["<?xml version=\"1.0\"?>",
             f"<!-- Nominal standing pose of sources/{name}.xml (= its keyframe \"home\"); "
             "generated by sources/build_models.py -->",
             f'<robot name="{name}">', '  <group_state name="standing" group="all_joints">']
    for b in trunk.walk():
        if b.joint is not None:
            lines.append(f'    <joint name="{b.joint.name}" value="{b.joint.nominal:.6g}"/>')
    lines += ["  </group_state>", "</robot>", ""]
    return "\n".join(lines)


def lowest_foot_z(xml: str) -> float:
    """Lowest point of any geom in the home pose with the trunk at the origin of the file."""
    import mujoco

    m = mujoco.MjModel.from_xml_string(xml)
    d = mujoco.MjData(m)
    mujoco.mj_resetDataKeyframe(m, d, 0)
    mujoco.mj_forward(m, d)
    low = math.inf
    for g in range(m.ngeom):
        R = d.geom_xmat[g].reshape(3, 3)
        s = m.geom_size[g]
        t = m.geom_type[g]
        if t == mujoco.mjtGeom.mjGEOM_SPHERE:
            ext = s[0]
        elif t == mujoco.mjtGeom.mjGEOM_CAPSULE:
            ext = abs(R[2, 2]) * s[1] + s[0]
        elif t == mujoco.mjtGeom.mjGEOM_BOX:
            ext = float(abs(R[2]) @ s)
        else:
            raise ValueError("primitive geoms only")
        low = min(low, d.geom_xpos[g][2] - ext)
    return low


def finish(name: str, header: str, trunk: Body) -> str:
    """Place the trunk so that the lowest geom touches z = 0 in the home pose."""
    probe = model_xml(name, header, trunk, 0.0)
    z = -lowest_foot_z(probe)
    return model_xml(name, header, trunk, round(z, 5))


# ---- quadrupeds (silver_badger, honey_badger) -----------------------------------------------------

@dataclass
class QuadrupedDims:
    trunk_half: tuple[float, float, float]  # half extents of the whole trunk box
    hip_x: float  # |x| of the hip abduction axes
    hip_y: float  # |y| of the abduction axes (trunk side)
    hip_offset: float  # abduction axis -> thigh plane, along y
    thigh: float
    shank: float
    link_radius: float
    foot_radius: float
    masses: dict  # trunk (or trunk_rear, trunk_front), hip, thigh, shank, foot
    torque: dict  # abduction, hip, knee, spine
    velocity: float
    nominal: tuple[float, float, float]  # abduction, hip, knee
    spine: bool


QUAD_JOINT = dict(damping=0.1, armature=0.015, frictionloss=0.05)


def quadruped_leg(prefix: str, side: float, x: float, d: QuadrupedDims, parent_x: float) -> Body:
    """A 3-joint leg: abduction about x, hip and knee about y; foot sphere at the shank end."""
    m = d.masses
    r = d.link_radius
    ab, hip, knee = d.nominal
    k = 1.0 if prefix[0] == "F" else -1.0  # knees point inwards: front knees back, rear knees forward
    hip_body = Body(
        name=f"{prefix}_hip", pos=(x - parent_x, side * d.hip_y, 0.0), mass=m["hip"],
        com=(0.0, side * d.hip_offset / 2, 0.0),
        inertia=rod_inertia(m["hip"], d.hip_offset, 0.045, "y"),
        geoms=[f'<geom name="{prefix}_hip" type="capsule" size="0.045" '
               f'fromto="0 0 0 0 {fmt(side * d.hip_offset * 0.6)} 0"/>'],
        joint=Joint(f"{prefix}_hip_abduction", (1, 0, 0), (-0.6, 0.6), d.torque["abduction"], d.velocity,
                    ab, **QUAD_JOINT),
    )
    thigh = Body(
        name=f"{prefix}_thigh", pos=(0.0, side * d.hip_offset, 0.0), mass=m["thigh"],
        com=(0.0, 0.0, -d.thigh / 2), inertia=rod_inertia(m["thigh"], d.thigh, r + 0.005, "z"),
        geoms=[f'<geom name="{prefix}_thigh" type="capsule" size="{fmt(r + 0.005)}" '
               f'fromto="0 0 {fmt(-0.04)} 0 0 {fmt(-d.thigh + 0.03)}"/>'],
        joint=Joint(f"{prefix}_hip_flexion", (0, 1, 0), tuple(sorted((-1.2 * k, 2.6 * k))), d.torque["hip"], d.velocity,
                    k * hip, **QUAD_JOINT),
    )
    shank = Body(
        name=f"{prefix}_shank", pos=(0.0, 0.0, -d.thigh), mass=m["shank"],
        com=(0.0, 0.0, -d.shank / 2), inertia=rod_inertia(m["shank"], d.shank, r, "z"),
        geoms=[f'<geom name="{prefix}_shank" type="capsule" size="{fmt(r)}" '
               f'fromto="0 0 0 0 0 {fmt(-d.shank + d.foot_radius)}"/>'],
        joint=Joint(f"{prefix}_knee", (0, 1, 0), tuple(sorted((-2.7 * k, -0.2 * k))), d.torque["knee"], d.velocity,
                    k * knee, **QUAD_JOINT),
    )
    foot = Body(
        name=f"{prefix}_foot", pos=(0.0, 0.0, -d.shank), mass=m["foot"], com=(0.0, 0.0, 0.0),
        inertia=sphere_inertia(m["foot"], d.foot_radius),
        geoms=[f'<geom name="{prefix}_foot" type="sphere" size="{fmt(d.foot_radius)}" friction="0.9"/>'],
        site=f'<site name="{prefix}_foot_site" size="0.01"/>',
    )
    shank.children.append(foot)
    thigh.children.append(shank)
    hip_body.children.append(thigh)
    return hip_body


def quadruped(d: QuadrupedDims) -> Body:
    hx, hy, hz = d.trunk_half
    m = d.masses
    legs = {p: (1.0 if p[1] == "L" else -1.0, d.hip_x if p[0] == "F" else -d.hip_x) for p in ("FL", "FR", "RL", "RR")}
    if not d.spine:
        trunk = Body(name="trunk", pos=(0, 0, 0), mass=m["trunk"], com=(0, 0, 0),
                     inertia=box_inertia(m["trunk"], hx, hy, hz),
                     geoms=[f'<geom name="trunk" type="box" size="{fmt(hx, hy, hz)}"/>'])
        trunk.children = [quadruped_leg(p, s, x, d, 0.0) for p, (s, x) in legs.items()]
        return trunk
    # two halves of length hx each, split at x = 0 by a pitch spine; the rear half is the trunk
    gap = 0.005
    half = (hx - gap) / 2
    rear = Body(name="trunk", pos=(0, 0, 0), mass=m["trunk_rear"], com=(-gap - half, 0, 0),
                inertia=box_inertia(m["trunk_rear"], half, hy, hz),
                geoms=[f'<geom name="trunk" type="box" size="{fmt(half, hy, hz)}" pos="{fmt(-gap - half, 0, 0)}"/>'])
    front = Body(name="trunk_front", pos=(0, 0, 0), mass=m["trunk_front"], com=(gap + half, 0, 0),
                 inertia=box_inertia(m["trunk_front"], half, hy, hz),
                 geoms=[f'<geom name="trunk_front" type="box" size="{fmt(half, hy, hz)}" '
                        f'pos="{fmt(gap + half, 0, 0)}"/>'],
                 joint=Joint("spine_pitch", (0, 1, 0), (-0.4, 0.4), d.torque["spine"], d.velocity, 0.0, **QUAD_JOINT))
    front.children = [quadruped_leg(p, s, x, d, 0.0) for p, (s, x) in legs.items() if p[0] == "F"]
    rear.children = [front] + [quadruped_leg(p, s, x, d, 0.0) for p, (s, x) in legs.items() if p[0] == "R"]
    return rear


SILVER_BADGER = QuadrupedDims(
    trunk_half=(0.39, 0.10, 0.071), hip_x=0.30, hip_y=0.10, hip_offset=0.08,
    thigh=0.23, shank=0.23, link_radius=0.02, foot_radius=0.025,
    masses=dict(trunk_rear=4.0, trunk_front=4.0, hip=0.55, thigh=0.6, shank=0.11, foot=0.02),
    torque=dict(abduction=30.0, hip=30.0, knee=45.0, spine=30.0), velocity=15.0,
    nominal=(0.0, 0.4, -0.8), spine=True,
)
HONEY_BADGER = QuadrupedDims(
    trunk_half=(0.37, 0.10, 0.071), hip_x=0.28, hip_y=0.10, hip_offset=0.08,
    thigh=0.23, shank=0.23, link_radius=0.02, foot_radius=0.025,
    masses=dict(trunk=7.48, hip=0.55, thigh=0.6, shank=0.11, foot=0.02),
    torque=dict(abduction=30.0, hip=30.0, knee=45.0), velocity=15.0,
    nominal=(0.0, 0.4, -0.8), spine=False,
)

SILVER_HEADER = """
MAB Robotics Silver Badger: quadruped with a spine, written for urma (no package ships it).
Published numbers (paper "One Policy to Run Them All", CoRL 2024, table 1): 13 joints
(spine + 4 legs x 3), kp 20, kd 0.5, sigma_a 0.25, total mass 13.12 kg, nominal-pose bounding box
L x W x H = 0.78 x 0.41 x 0.52 m. In the paper its feet give no observations
(robot.yaml foot_observations: false, see sources/README.md).
Chosen here (geometry of the real robot is not published in the paper):
  spine: one PITCH joint (axis y) at the middle of the trunk; the rear half carries the free
    joint and is the trunk; each half is a 0.385 x 0.20 x 0.142 m box of 4.0 kg (L = 0.78 m).
  hips at x = +-0.30 m, y = +-0.10 m; abduction (x) -> 0.08 m outwards -> hip flexion (y);
  thigh 0.23 m, shank 0.23 m, foot sphere r 0.025 m (so W = 2 (0.10 + 0.08 + 0.025) = 0.41 m);
  legs 1.28 kg each (hip motor 0.55, thigh 0.6, shank 0.11, foot 0.02): total 13.12 kg.
  knees point inwards (front knees bend backwards, rear knees forwards, inside the trunk length).
  nominal pose: abduction 0, hip +-0.4, knee -+0.8 rad (feet under the hips), giving H = 0.52 m;
  rather straight legs, so that the paper's kp = 20 holds the 13 kg robot (knee sag < 0.15 rad).
  torque limits 30 Nm (abduction, hip, spine), 45 Nm (knee, geared); 15 rad/s; damping 0.1,
  armature 0.015, friction loss 0.05 (inside the randomisation ranges of SPEC section 7).
Generated by sources/build_models.py; keyframe "home" = the nominal standing pose.
"""

HONEY_HEADER = """
MAB Robotics Honey Badger: quadruped without a spine, written for urma (no package ships it).
The paper deploys it as an unseen real robot with 12 joints but publishes no numbers for it;
everything here is chosen as "Silver Badger minus the spine" (see templates/paper_robots.yaml):
12 joints, kp 20, kd 0.5, sigma_a 0.25, total mass 12.6 kg (13.12 kg minus about 0.5 kg of
spine actuator and bracket), bounding box 0.74 x 0.41 x 0.52 m (4 cm of trunk less).
  trunk: one 0.74 x 0.20 x 0.142 m box of 7.48 kg; hips at x = +-0.28 m, y = +-0.10 m;
  legs as the Silver Badger's: abduction -> 0.08 m -> hip flexion, thigh 0.23 m, shank 0.23 m,
  foot sphere r 0.025 m, 1.28 kg per leg, knees pointing inwards; nominal pose
  0 / +-0.4 / -+0.8 rad (front / rear).
  torque limits 30 Nm (abduction, hip), 45 Nm (knee); 15 rad/s; damping 0.1, armature 0.015.
Generated by sources/build_models.py; keyframe "home" = the nominal standing pose.
"""


# ---- hexapod -----------------------------------------------------------------------------------------

@dataclass
class HexapodDims:
    body_half: tuple[float, float, float]
    deck_half: tuple[float, float, float]  # electronics/battery deck on top of the body
    deck_z: float
    mount_x: float
    mount_y: float
    corner_angle: float  # front/rear legs turned this far from the lateral direction (rad)
    coxa: float
    femur: float
    tibia: float
    link_radius: float
    foot_radius: float
    masses: dict
    torque: float
    velocity: float
    nominal: tuple[float, float, float]  # coxa, femur (up), tibia


HEX_JOINT = dict(damping=0.05, armature=0.01, frictionloss=0.02)


def hexapod_leg(prefix: str, x: float, y: float, yaw: float, d: HexapodDims) -> Body:
    m = d.masses
    r = d.link_radius
    cz, fe, ti = d.nominal
    coxa = Body(
        name=f"{prefix}_coxa", pos=(x, y, 0.0), quat=(math.cos(yaw / 2), 0.0, 0.0, math.sin(yaw / 2)),
        mass=m["coxa"], com=(d.coxa / 2, 0, 0), inertia=rod_inertia(m["coxa"], d.coxa, r, "x"),
        geoms=[f'<geom name="{prefix}_coxa" type="capsule" size="{fmt(r)}" fromto="0 0 0 {fmt(d.coxa)} 0 0"/>'],
        joint=Joint(f"{prefix}_coxa_yaw", (0, 0, 1), (-0.8, 0.8), d.torque, d.velocity, cz, **HEX_JOINT),
    )
    femur = Body(
        name=f"{prefix}_femur", pos=(d.coxa, 0, 0), mass=m["femur"], com=(d.femur / 2, 0, 0),
        inertia=rod_inertia(m["femur"], d.femur, r, "x"),
        geoms=[f'<geom name="{prefix}_femur" type="capsule" size="{fmt(r)}" '
               f'fromto="0.01 0 0 {fmt(d.femur - 0.01)} 0 0"/>'],
        joint=Joint(f"{prefix}_femur_pitch", (0, -1, 0), (-1.2, 1.5), d.torque, d.velocity, fe, **HEX_JOINT),
    )
    tibia = Body(
        name=f"{prefix}_tibia", pos=(d.femur, 0, 0), mass=m["tibia"], com=(0, 0, -d.tibia / 2),
        inertia=rod_inertia(m["tibia"], d.tibia, r * 0.8, "z"),
        geoms=[f'<geom name="{prefix}_tibia" type="capsule" size="{fmt(r * 0.8)}" '
               f'fromto="0 0 -0.01 0 0 {fmt(-d.tibia + d.foot_radius)}"/>'],
        joint=Joint(f"{prefix}_tibia_pitch", (0, -1, 0), (-1.6, 1.2), d.torque, d.velocity, ti, **HEX_JOINT),
    )
    foot = Body(
        name=f"{prefix}_foot", pos=(0, 0, -d.tibia), mass=m["foot"], com=(0, 0, 0),
        inertia=sphere_inertia(m["foot"], d.foot_radius),
        geoms=[f'<geom name="{prefix}_foot" type="sphere" size="{fmt(d.foot_radius)}" friction="0.9"/>'],
        site=f'<site name="{prefix}_foot_site" size="0.005"/>',
    )
    tibia.children.append(foot)
    femur.children.append(tibia)
    coxa.children.append(femur)
    return coxa


def hexapod(d: HexapodDims) -> Body:
    m = d.masses
    bx, by, bz = d.body_half
    dx, dy, dz = d.deck_half
    total = m["body"] + m["deck"]
    com_z = m["deck"] * d.deck_z / total
    ib = box_inertia(m["body"], bx, by, bz)
    idk = box_inertia(m["deck"], dx, dy, dz)
    # parallel axis theorem for the two boxes about the common CoM (offsets along z only)
    inertia = (ib[0] + idk[0] + m["body"] * com_z ** 2 + m["deck"] * (d.deck_z - com_z) ** 2,
               ib[1] + idk[1] + m["body"] * com_z ** 2 + m["deck"] * (d.deck_z - com_z) ** 2,
               ib[2] + idk[2])
    trunk = Body(
        name="trunk", pos=(0, 0, 0), mass=total, com=(0, 0, com_z), inertia=inertia,
        geoms=[f'<geom name="trunk" type="box" size="{fmt(bx, by, bz)}"/>',
               f'<geom name="deck" type="box" size="{fmt(dx, dy, dz)}" pos="0 0 {fmt(d.deck_z)}"/>'],
    )
    a = d.corner_angle
    layout = [  # prefix, x, side, yaw from +x
        ("LF", d.mount_x, 1, math.pi / 2 - a), ("LM", 0.0, 1, math.pi / 2), ("LR", -d.mount_x, 1, math.pi / 2 + a),
        ("RF", d.mount_x, -1, -(math.pi / 2 - a)), ("RM", 0.0, -1, -math.pi / 2),
        ("RR", -d.mount_x, -1, -(math.pi / 2 + a)),
    ]
    trunk.children = [hexapod_leg(p, x, s * d.mount_y, yaw, d) for p, x, s, yaw in layout]
    return trunk


HEXAPOD = HexapodDims(
    body_half=(0.12, 0.07, 0.035), deck_half=(0.08, 0.05, 0.02), deck_z=0.055,
    mount_x=0.1035, mount_y=0.07, corner_angle=math.radians(30),
    coxa=0.06, femur=0.14, tibia=0.18, link_radius=0.012, foot_radius=0.013,
    masses=dict(body=0.7, deck=0.3, coxa=0.03, femur=0.05, tibia=0.05, foot=0.02),
    torque=3.0, velocity=8.0, nominal=(0.0, 0.2, -0.2),
)

HEXAPOD_HEADER = """
Custom hexapod of the paper, written for urma (no package ships it).
Published numbers (paper "One Policy to Run Them All", CoRL 2024, table 1): 18 joints
(6 legs x coxa/femur/tibia), kp 30, kd 0.5, sigma_a 0.6, total mass 1.9 kg, nominal-pose
bounding box L x W x H = 0.43 x 0.56 x 0.24 m.
Chosen here (the paper publishes no geometry; proportions of common hobby-servo hexapods):
  body: 0.24 x 0.14 x 0.07 m box (0.7 kg) plus a 0.16 x 0.10 x 0.04 m electronics/battery deck
    on top (0.3 kg); leg mounts on the body sides at x = +0.1035, 0, -0.1035 m, y = +-0.07 m; front
    and rear legs turned 30 degrees forwards / backwards from the lateral direction.
  legs: coxa (yaw, axis z) 0.06 m, femur (pitch) 0.14 m, tibia (pitch) 0.18 m, foot sphere
    r 0.013 m; 0.15 kg per leg (coxa servo 0.03, femur 0.05, tibia 0.05, foot 0.02): 1.9 kg.
  nominal pose: coxa 0, femur 0.2 rad up, tibia -0.2 rad (tibia vertical), giving
    W = 2 (0.07 + 0.06 + 0.14 cos 0.2 + 0.013) = 0.56 m, L = 0.43 m, H = 0.24 m.
  servos: torque limit 3 Nm, 8 rad/s; damping 0.05, armature 0.01 (geared hobby servos have a
    large reflected rotor inertia), friction loss 0.02.
Generated by sources/build_models.py; keyframe "home" = the nominal standing pose.
"""

TREES = {
    "silver_badger": (SILVER_HEADER, lambda: quadruped(SILVER_BADGER)),
    "honey_badger": (HONEY_HEADER, lambda: quadruped(HONEY_BADGER)),
    "hexapod": (HEXAPOD_HEADER, lambda: hexapod(HEXAPOD)),
}


def build(name: str) -> dict[str, str]:
    """{file name: text} of one robot: ``<name>.xml`` and ``<name>.srdf``."""
    header, tree = TREES[name]
    return {f"{name}.xml": finish(name, header, tree()), f"{name}.srdf": srdf_xml(name, tree())}


def main() -> None:
    for name in TREES:
        for fname, text in build(name).items():
            (HERE / fname).write_text(text)
            print(f"wrote {HERE / fname}")


if __name__ == "__main__":
    main()
