"""Robot files written by the tests themselves, as people write them (shared by the tests).

The quadruped is a Unitree Go2 in the layout of MuJoCo Menagerie (``unitree_go2/go2.xml``,
``scene.xml``), with the published dimensions, masses and ranges of that model: a ``scene.xml``
that includes the robot file, ``<compiler angle="degree" meshdir="assets">`` with a trunk mesh
in ``assets/``, default classes and ``childclass``, ``eulerseq``, a ``home`` keyframe, and
actuators of the kind given (position with ``inheritrange``, motor, or general). With
``merged_hips`` the front legs carry abduction and hip pitch in one body (two hinges), as MJCF
humanoids often do.
"""

from __future__ import annotations

import math
from pathlib import Path

# Menagerie unitree_go2 (go2.xml): positions (m), masses (kg), diagonal inertias (kg m^2)
TRUNK = {"mass": 6.921, "inertia": "0.02448 0.098077 0.107", "half": (0.1881, 0.04675, 0.057)}
HIP_POS = (0.1934, 0.0465)
THIGH_Y = 0.0955
LEG = 0.213
HIP = {"mass": 0.678, "inertia": "0.00048 0.000884 0.000596"}
THIGH = {"mass": 1.152, "inertia": "0.00584 0.0058 0.00103"}
CALF = {"mass": 0.154, "inertia": "0.00108 0.0011 3.29e-05"}
FOOT_R = 0.022
HOME_DEG = (0.0, 51.566, -103.132)  # 0, 0.9, -1.8 rad


def box_obj(half: tuple[float, float, float]) -> str:
    """A closed box as Wavefront OBJ text (8 vertices, 12 triangles)."""
    hx, hy, hz = half
    v = [(sx * hx, sy * hy, sz * hz) for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)]
    faces = [(1, 3, 4), (1, 4, 2), (5, 6, 8), (5, 8, 7), (1, 2, 6), (1, 6, 5),
             (3, 7, 8), (3, 8, 4), (1, 5, 7), (1, 7, 3), (2, 4, 8), (2, 8, 6)]
    lines = [f"v {x:g} {y:g} {z:g}" for x, y, z in v] + [f"f {a} {b} {c}" for a, b, c in faces]
    return "\n".join(lines) + "\n"


def _actuator_defaults(kind: str) -> str:
    if kind == "position":
        return ('<position kp="60" kv="2" inheritrange="1" forcerange="-23.7 23.7"/>',
                '<position forcerange="-45.43 45.43"/>')
    if kind == "motor":
        return ('<motor ctrlrange="-23.7 23.7"/>', '<motor ctrlrange="-45.43 45.43"/>')
    return ('<general gainprm="1" ctrlrange="-1 1" gear="23.7"/>', '<general gear="45.43"/>')


def _strut(prefix: str) -> tuple[str, str]:
    """A passive damper strut from the thigh to the shin (legs written bent, see write_go2): a
    ball joint at the thigh, a slide joint along the strut, its end connected to the calf."""
    hip, knee = math.radians(HOME_DEG[1]), math.radians(HOME_DEG[2])
    a = (0.0, 0.0, -0.05)  # on the thigh
    b = (-0.04 * math.sin(knee), 0.0, -LEG - 0.04 * math.cos(knee))  # 4 cm down the shin, thigh frame
    d = tuple(bi - ai for ai, bi in zip(a, b))
    n = math.sqrt(sum(x * x for x in d))
    u = " ".join(f"{x / n:.6g}" for x in d)
    half = " ".join(f"{x / 2:.6g}" for x in d)
    full = " ".join(f"{x:.6g}" for x in d)
    body = (f'<body name="{prefix}_strut" pos="{a[0]:g} {a[1]:g} {a[2]:g}">'
            f'<joint name="{prefix}_strut_ball" type="ball" damping="0.01"/>'
            f'<geom class="collision" type="capsule" fromto="0 0 0 {half}" size="0.006" mass="0.02"/>'
            f'<body name="{prefix}_piston">'
            f'<joint name="{prefix}_strut_slide" type="slide" axis="{u}" range="-0.05 0.05" damping="1"/>'
            f'<geom class="collision" type="capsule" fromto="{half} {full}" size="0.005" mass="0.02"/>'
            f'</body></body>')
    eq = f'<connect name="{prefix}_strut_end" body1="{prefix}_piston" body2="{prefix}_calf" anchor="{full}"/>'
    del hip
    return body, eq


def _leg(prefix: str, x: float, y: float, merged: bool, kind: str, struts: bool = False) -> str:
    s = 1 if y > 0 else -1
    thigh_pos = f"0 {s * THIGH_Y:g} 0"
    # struts: the legs are written in the home pose (euler) with the joints' ref at the home values
    thigh_rot = f' euler="0 {HOME_DEG[1]:g} 0"' if struts else ""
    thigh_ref = f' ref="{HOME_DEG[1]:g}"' if struts else ""
    calf_rot = f' euler="0 {HOME_DEG[2]:g} 0"' if struts else ""
    calf_ref = f' ref="{HOME_DEG[2]:g}"' if struts else ""
    strut = _strut(prefix)[0] if struts else ""
    calf = (f'<body name="{prefix}_calf" pos="0 0 {-LEG:g}"{calf_rot}>'
            f'<inertial pos="0.006 0 -0.133" mass="{CALF["mass"]}" diaginertia="{CALF["inertia"]}"/>'
            f'<joint name="{prefix}_calf_joint" class="knee"{calf_ref}/>'
            f'<geom class="collision" type="capsule" fromto="0 0 0 0 0 -0.19" size="0.012"/>'
            f'<geom name="{prefix}" class="foot"/>'
            f'</body>{strut}')
    thigh_geoms = ('<geom class="collision" type="capsule" fromto="0 0 0 0 0 -0.2" size="0.0245"/>')
    if merged:  # abduction and hip pitch in one body, anchors at the hip and the thigh
        return (f'<body name="{prefix}_thigh" pos="{x:g} {y:g} 0">'
                f'<inertial pos="0 {s * THIGH_Y:g} -0.03" mass="{HIP["mass"] + THIGH["mass"]:g}" '
                f'diaginertia="{THIGH["inertia"]}"/>'
                f'<joint name="{prefix}_hip_joint" class="abduction"/>'
                f'<joint name="{prefix}_thigh_joint" class="hip" pos="{thigh_pos}"/>'
                f'<body pos="{thigh_pos}">{thigh_geoms}{calf}</body>'
                f'</body>')
    return (f'<body name="{prefix}_hip" pos="{x:g} {y:g} 0">'
            f'<inertial pos="0 {s * 0.005:g} 0" mass="{HIP["mass"]}" diaginertia="{HIP["inertia"]}"/>'
            f'<joint name="{prefix}_hip_joint" class="abduction"/>'
            f'<geom class="collision" type="cylinder" size="0.046 0.02" pos="0 {s * 0.08:g} 0" euler="0 90 90"/>'
            f'<body name="{prefix}_thigh" pos="{thigh_pos}"{thigh_rot}>'
            f'<inertial pos="0 0 -0.03" mass="{THIGH["mass"]}" diaginertia="{THIGH["inertia"]}"/>'
            f'<joint name="{prefix}_thigh_joint" class="hip"{thigh_ref}/>'
            f'{thigh_geoms}{calf}</body></body>')


def write_go2(folder: Path, actuators: str = "position", merged_hips: bool = False, struts: bool = False,
              site_feet: bool = False, knee_range: tuple[float, float] = (-156, -48)) -> Path:
    """Menagerie-layout Go2 in ``folder``; returns the ``scene.xml`` a user would pass.

    ``struts``: a closed chain per leg (a passive ball + slide strut connected to the calf), the
    legs written bent at the home pose with joint ``ref``s. ``site_feet``: the foot spheres are
    unnamed and named sites ``<leg>_foot`` mark the feet (for ``--feet``). ``knee_range`` in
    degrees (Menagerie: -156..-48)."""
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "assets").mkdir(exist_ok=True)
    (folder / "assets" / "trunk.obj").write_text(box_obj(TRUNK["half"]))
    hip_act, knee_act = _actuator_defaults(actuators)
    legs = [("FL", HIP_POS[0], HIP_POS[1]), ("FR", HIP_POS[0], -HIP_POS[1]),
            ("RL", -HIP_POS[0], HIP_POS[1]), ("RR", -HIP_POS[0], -HIP_POS[1])]
    bodies = "".join(_leg(p, x, y, merged_hips and p[0] == "F", actuators, struts) for p, x, y in legs)
    equality = f"<equality>{''.join(_strut(p)[1] for p, _, _ in legs)}</equality>" if struts else ""
    if site_feet:
        for p, _, _ in legs:
            bodies = bodies.replace(f'<geom name="{p}" class="foot"/>',
                                    f'<geom class="foot"/><site name="{p}_foot" '
                                    f'pos="-0.002 0 {-LEG:g}" size="{FOOT_R}"/>')
    tag = {"position": "position", "motor": "motor", "general": "general"}[actuators]
    acts = "".join(f'<{tag} class="{c}" name="{p}_{j}" joint="{p}_{j}_joint"/>'
                   for p, _, _ in legs for j, c in (("hip", "abduction"), ("thigh", "hip"), ("calf", "knee")))
    leg_home = "0 0.9 -1.8" if not struts else "0 0.9 -1.8 1 0 0 0 0"  # + strut ball (quaternion), slide
    home = " ".join(["0 0 0.27 1 0 0 0"] + [leg_home] * 4)
    robot = f"""<mujoco model="go2">
  <compiler angle="degree" meshdir="assets" autolimits="true" eulerseq="xyz"/>
  <option cone="elliptic" impratio="100"/>
  <default>
    <default class="go2">
      <geom friction="0.6" margin="0.001" condim="1"/>
      <joint axis="0 1 0" damping="2" armature="0.01" frictionloss="0.2"/>
      {hip_act}
      <default class="abduction"><joint axis="1 0 0" range="-60 60"/></default>
      <default class="hip"><joint range="-90 200"/></default>
      <default class="knee"><joint range="{knee_range[0]:g} {knee_range[1]:g}"/>{knee_act}</default>
      <default class="visual"><geom type="mesh" contype="0" conaffinity="0" group="2"/></default>
      <default class="collision">
        <geom group="3"/>
        <default class="foot"><geom type="sphere" size="{FOOT_R}" pos="-0.002 0 {-LEG:g}" priority="1" condim="6"
          friction="0.4 0.02 0.01"/></default>
      </default>
    </default>
  </default>
  <asset>
    <material name="metal" rgba=".9 .95 .95 1"/>
    <mesh name="trunk" file="trunk.obj"/>
  </asset>
  <worldbody>
    <body name="base" pos="0 0 0.445" childclass="go2">
      <inertial pos="0.021112 0 -0.005366" quat="-0.000543471 0.713435 -0.00173769 0.700719" mass="{TRUNK['mass']}"
        diaginertia="0.107027 0.0980771 0.0244531"/>
      <freejoint name="root"/>
      <geom class="visual" mesh="trunk" material="metal"/>
      <geom class="collision" type="mesh" mesh="trunk"/>
      <site name="imu" pos="-0.02557 0 0.04232"/>
      {bodies}
    </body>
  </worldbody>
  <actuator>{acts}</actuator>
  {equality}
  <keyframe><key name="home" qpos="{home}"/></keyframe>
</mujoco>
"""
    (folder / "go2.xml").write_text(robot)
    scene = """<mujoco model="go2 scene">
  <include file="go2.xml"/>
  <statistic center="0 0 0.1" extent="0.8"/>
  <visual><headlight diffuse="0.6 0.6 0.6" ambient="0.3 0.3 0.3" specular="0 0 0"/></visual>
  <asset>
    <texture type="2d" name="groundplane" builtin="checker" mark="edge" rgb1="0.2 0.3 0.4" rgb2="0.1 0.2 0.3"
      markrgb="0.8 0.8 0.8" width="300" height="300"/>
    <material name="groundplane" texture="groundplane" texuniform="true" texrepeat="5 5" reflectance="0.2"/>
  </asset>
  <worldbody>
    <light pos="0 0 1.5" dir="0 0 -1" directional="true"/>
    <geom name="floor" size="0 0 0.05" type="plane" material="groundplane"/>
  </worldbody>
</mujoco>
"""
    (folder / "scene.xml").write_text(scene)
    return folder / "scene.xml"
