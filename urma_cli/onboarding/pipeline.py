"""``urma add-robot``: source file → robot folder, written atomically.

Everything is computed first; files are written into a temporary folder next to the
destination which is renamed into place at the end, so a failure leaves nothing behind.
The same input gives the same files byte for byte (no times, no absolute paths: the stored
command leaves out ``--out`` and ``--force``, which do not change the content). Scaffolded
numbers of a robot that is not in the paper depend on the registry's other robots (nearest
neighbour), so rebuilding the registry is idempotent once all its robots exist.

Besides the fields of the registry docstring, robot.yaml records ``locked`` (joints fixed with
``--fix`` and their value), ``repairs`` (inertias/masses changed so MuJoCo accepts them) and
``notes`` (defaults used, meshes replaced, ...). ``can_stand`` comes from a one-second hold of
the nominal pose under the position actuators (zero action); when it fails, the same hold with
10x stiffer PD says whether the model or the gains are the reason (``stand_note``; for a
two-legged robot on soles also the inverted-pendulum numbers ``m g h_com`` against kp). A
robot on two point feet is ``can_stand: false`` even when it survives that second: its support
is a line, statically unstable in pitch (Bolt tips over after about 4 s).

Order of the steps (chosen here): nominal pose (SRDF / keyframe) → structure → without SRDF or
keyframe, for robots with 4+ feet, the IK leg stance of :func:`.pose.leg_stance` and the
structure again → for point-foot
robots whose CoM is outside the support, the hip-pitch centring of :mod:`.balance` and the
structure again → description (Pinocchio) → scaffold (:mod:`.scaffold`) → model.xml → for
robots not in the paper's table (and without ``--kp``) the gravity floor on kp (scaffold
module docstring; the model is written again with the raised gains) → MuJoCo/MJX compile →
stand test → robot.yaml.
"""

from __future__ import annotations

import os
import re
import shutil
import tempfile
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..errors import UrmaError
from ..paths import registry_dir, resolve_uri
from ..yamlio import dump_yaml
from .geometry import package_uri, shape_points
from .pose import clip_into, find_srdf, has_group_states, read_group_state
from .structure import Structure, build
from .xmlsafe import detect_format, read_xml

STAND_SECONDS = 1.0


@dataclass
class AddRobotOptions:
    path: str
    name: str | None = None
    like: str | None = None
    morphology: str | None = None
    feet: list[str] | None = None
    trunk: str | None = None
    pose: str | None = None
    srdf: str | None = None
    fix: list[str] = field(default_factory=list)
    no_collision: list[str] = field(default_factory=list)  # link globs whose collision shapes are dropped
    out: str | None = None
    force: bool = False
    kp: float | None = None
    kd: float | None = None
    sigma_a: float | None = None
    held_out: bool = False
    foot_observations: bool = True
    command: str = ""
    check_mjx: bool = True


@dataclass
class AddRobotResult:
    name: str
    path: Path
    structure: Structure
    description: dict
    control: dict | None
    scaffold_chosen: str | None
    scaffold_distance: float | None
    pose_source: str
    stand: dict
    info: dict
    notes: list[str]


def default_name(path: Path) -> str:
    return re.sub(r"[^a-z0-9_]+", "_", path.stem.lower()).strip("_") or "robot"


def resolve_source(spec: str) -> tuple[Path, str]:
    """(file, how the source is recorded): ``package://`` stays as given."""
    if spec.startswith("package://"):
        p = resolve_uri(spec)
        if not p.is_file():
            raise UrmaError("no such file in the installed packages", path=spec)
        return p, spec
    p = Path(spec).expanduser()
    if not p.exists():
        raise UrmaError("file not found", path=spec)
    return p, (package_uri(p) or spec)


def nominal_pose(src, opts: AddRobotOptions, notes: list[str]) -> tuple[dict[str, float], str]:
    srdf = Path(opts.srdf) if opts.srdf else (find_srdf(src.path) if src.format == "urdf" else None)
    if srdf is None and src.keyframes:  # MJCF keyframes
        if opts.pose is not None and opts.pose not in src.keyframes:
            raise UrmaError(f"--pose {opts.pose}: no keyframe of that name (has: {', '.join(src.keyframes)})", path=src.path)
        key = opts.pose or next((k for k in ("home", "standing", "stand") if k in src.keyframes), next(iter(src.keyframes)))
        values = src.keyframes[key]
        return {j.name: clip_into(values.get(j.name, 0.0), j.lower, j.upper) for j in src.movable()}, f"keyframe {key}"
    if opts.pose and srdf is None:
        raise UrmaError(f"--pose {opts.pose}: no SRDF found beside the model (give --srdf)", path=src.path)
    values: dict[str, float] = {}
    source = "heuristic: zero clipped into range"
    if srdf is not None and not opts.srdf and not opts.pose and not has_group_states(srdf):
        notes.append(f"{srdf.name} beside the model has no group_state: heuristic nominal pose")
        srdf = None
    if srdf is not None:
        pose, values = read_group_state(srdf, opts.pose)
        source = f"{package_uri(srdf) or srdf.name}#{pose}"
    nominal: dict[str, float] = {}
    clipped = []
    for j in src.movable():
        lo, hi = j.lower, j.upper
        v = values.get(j.name, 0.0)
        c = clip_into(v, lo, hi)
        if c != v and j.name in values:
            clipped.append(j.name)
        nominal[j.name] = c
    if clipped:
        notes.append(f"nominal values of {', '.join(clipped[:4])} clipped into the joint range")
    return nominal, source


def _bbox(st: Structure) -> tuple[np.ndarray, np.ndarray]:
    """Nominal-pose bounding box of the collision geometry and the joint anchors (the anchors
    lie inside the geometry of every real robot; they give a size to a model whose links carry
    no collision shapes, e.g. simple_humanoid)."""
    pts = [shape_points(g.kind, st.world[i] @ g.pose, g.size) for i, b in enumerate(st.bodies) for g in b.geoms]
    pts.append(np.array([st.world[i][:3, 3] for i, b in enumerate(st.bodies) if b.joint is not None]).reshape(-1, 3))
    pts = np.concatenate(pts)
    return pts.min(0), pts.max(0)


def _display_name(name: str) -> str:
    """The paper's name for its robots (templates/paper_robots.yaml), else the registry name."""
    from ..paths import templates_dir
    from ..yamlio import load_yaml

    f = templates_dir() / "paper_robots.yaml"
    try:
        entry = (load_yaml(f).get("robots") or {}).get(name) or {} if f.is_file() else {}
    except (UrmaError, AttributeError):
        entry = {}
    return str(entry.get("display_name") or name)


def _symmetry_pairs(feet: list[dict]) -> list[list[str]]:
    """Feet mirrored about the trunk's x-z plane (same x, opposite y, within 3 cm / 15 %)."""
    pairs, used = [], set()
    for i, a in enumerate(feet):
        for b in feet[i + 1:]:
            if a["name"] in used or b["name"] in used:
                continue
            pa, pb = np.asarray(a["position"]), np.asarray(b["position"])
            tol = max(0.03, 0.15 * abs(pa[1] - pb[1]))
            if abs(pa[0] - pb[0]) < tol and abs(pa[1] + pb[1]) < tol and pa[1] * pb[1] < 0:
                left, right = (a, b) if pa[1] > 0 else (b, a)
                pairs.append([left["name"], right["name"]])
                used |= {a["name"], b["name"]}
    return pairs


def stand_test(model_path: Path, joints: list[str], nominal: list[float], seconds: float = STAND_SECONDS) -> dict:
    """Hold the nominal pose under the position actuators (zero action); stood = trunk above
    50 % of its start height and tilted less than 25° after ``seconds`` (a quick sanity loop;
    ``urma check`` runs the full hold test)."""
    import mujoco

    from ..registry import load_model

    m = load_model(model_path, visual=False)

    def hold(model) -> tuple[bool, float, float, float]:
        d = mujoco.MjData(model)
        q0 = np.asarray(nominal)
        d.qpos[7:7 + len(q0)] = q0
        d.ctrl[:] = q0
        mujoco.mj_forward(model, d)
        h0 = float(d.qpos[2])
        mujoco.mj_step(model, d, nstep=int(round(seconds / model.opt.timestep)))
        z_axis = d.xmat[1].reshape(3, 3)[:, 2]
        tilt = float(np.degrees(np.arccos(np.clip(z_axis[2], -1, 1))))
        h = float(d.qpos[2])
        finite = bool(np.all(np.isfinite(d.qpos)))
        return finite and h > 0.5 * h0 and tilt < 25.0, h0, (h if finite else float("nan")), tilt

    stood, h0, h, tilt = hold(m)
    out = {"stood": bool(stood), "start_height": round(h0, 4), "height": round(h, 4),
           "tilt_deg": round(tilt, 2), "seconds": seconds}
    if not stood:  # same model with 10x stiffer PD and unlimited torque: model or gains?
        m.actuator_gainprm[:, 0] *= 10
        m.actuator_biasprm[:, 1] *= 10
        m.actuator_biasprm[:, 2] *= 10
        m.actuator_forcelimited[:] = 0
        out["stood_stiff"] = bool(hold(m)[0])
    return out


def add_robot(opts: AddRobotOptions, progress=None) -> AddRobotResult:
    say = progress or (lambda msg: None)
    file, recorded = resolve_source(opts.path)
    root_el = read_xml(file, "URDF/MJCF")
    fmt = detect_format(file, root_el)
    name = opts.name or default_name(file)
    if not re.fullmatch(r"[A-Za-z0-9_][A-Za-z0-9_.-]*", name):
        raise UrmaError(f"--name '{name}' is not a valid robot name (letters, digits, _ . -)")
    out_dir = Path(opts.out).expanduser() if opts.out else registry_dir()
    dest = out_dir / name
    # refuse early, before any work
    from ..registry import robot_names

    if dest.exists() and not opts.force:
        raise UrmaError(f"robot '{name}' already exists (use --force to overwrite)", path=dest)
    if not opts.force and name in robot_names() and dest.resolve() != (registry_dir() / name).resolve():
        raise UrmaError(f"a robot named '{name}' is already in the registry (choose --name or use --force)")
    if opts.morphology is not None:
        from ..registry import MORPHOLOGIES

        if opts.morphology not in MORPHOLOGIES:
            raise UrmaError(f"--morphology must be one of {', '.join(MORPHOLOGIES)}")

    say(f"reading {fmt.upper()} {recorded}")
    if fmt == "urdf":
        from .urdf import read_urdf

        src = read_urdf(file, root_el)
    else:
        from .mjcf_in import read_mjcf

        src = read_mjcf(file)
    notes: list[str] = []
    _drop_collisions(src, opts.no_collision, notes)
    nominal, pose_source = nominal_pose(src, opts, notes)
    st = build(src, nominal, opts.fix, opts.feet, opts.trunk, opts.morphology)
    if pose_source.startswith("heuristic"):  # no SRDF/keyframe: crouched IK stance for 4+ legs
        stance = _leg_stance(name, st, dest)
        if stance is not None:
            nominal = {**nominal, **stance.joints}
            st = build(src, nominal, opts.fix, opts.feet, opts.trunk, opts.morphology)
            pose_source = (f"heuristic: legs by IK, feet below the hips at {stance.fraction:g} of the "
                           f"stretched depth")
            notes.append(f"nominal pose: {len(stance.depth)} legs solved by IK (feet below the hips at "
                         f"{stance.fraction:g} of the stretched depth, largest foot error "
                         f"{stance.residual * 1000:.1f} mm)")
    centring = _centre_com(name, st, dest)
    if centring is not None:
        nominal = {**nominal, **centring.joints}
        st = build(src, nominal, opts.fix, opts.feet, opts.trunk, opts.morphology)
        pose_source += f" + hip pitch {centring.delta:+.4g} rad (CoM over the support)"
        notes.append(f"nominal pose: {', '.join(centring.joints)} turned by {centring.delta:+.4g} rad to put the "
                     f"centre of mass over the point-foot support ({centring.before * 1000:.1f} mm outside "
                     f"before, {centring.after * 1000:.1f} mm after)")
    notes = st.notes + notes
    if not st.total_mass > 0:
        raise UrmaError("the robot has no mass", path=file)

    say("computing the description with Pinocchio")
    from .kinematics import describe

    kin = describe(file, fmt, st, src.link_offsets)
    lo, hi = _bbox(st)
    size = hi - lo
    mass = float(st.total_mass)

    # ---- scaffold (a colleague's module; absent → control/rewards/randomization not written)
    features = {"name": name, "morphology": st.morphology, "joints": len(st.joints), "mass": mass,
                "size": [float(x) for x in size], "nominal_height": float(st.nominal_height)}
    scaf = None
    try:
        from .scaffold import scaffold
    except ImportError:
        notes.append("scaffold module not available: control/rewards/randomization not written")
    else:
        scaf = scaffold(features, like=opts.like)
    control = dict(scaf.control) if scaf is not None else {}
    for key, val in (("kp", opts.kp), ("kd", opts.kd), ("sigma_a", opts.sigma_a)):
        if val is not None:
            if not (np.isfinite(val) and val >= 0):
                raise UrmaError(f"--{key.replace('_', '-')} must be a finite number >= 0")
            control[key] = float(val)
    kp = float(control.get("kp", 20.0))
    kd = float(control.get("kd", 0.5))

    joints_desc = []
    for cj, kj in zip(st.joints, kin["joints"]):
        joints_desc.append({
            "name": cj.name, "position": kj["position"], "axis": kj["axis"], "child_joints": kj["child_joints"],
            "nominal": cj.nominal, "torque_limit": cj.torque_limit, "velocity_limit": cj.velocity_limit,
            "damping": cj.damping, "armature": cj.armature, "stiffness": cj.stiffness,
            "friction": cj.friction, "range": [cj.lower, cj.upper],
        })
    description = {
        "bbox": {"min": lo, "max": hi},
        "mass": mass,
        "size": size,
        "joints": joints_desc,
        "feet": [{"name": f["name"], "position": f["position"]} for f in kin["feet"]],
    }

    repairs = list(st.repairs)
    from .mjcf_out import write_mjcf

    xml = write_mjcf(name, st, kp, kd, dest, repairs)

    feet_info = [{"name": f.name, "body": st.bodies[f.body].name, "geom": f.geom.name} for f in st.feet]
    termination = dict(scaf.termination) if scaf is not None else None
    info = {
        "name": name,
        "display_name": _display_name(name),
        "morphology": st.morphology,
        "held_out": bool(opts.held_out),
        "source": {"file": recorded, "format": fmt, "pose": pose_source, "command": opts.command},
        "trunk": st.trunk,
        "joints": [j.name for j in st.joints],
        "feet": feet_info,
        "foot_observations": bool(opts.foot_observations),
        "symmetry_pairs": _symmetry_pairs(description["feet"]),
        "nominal_pose": {j.name: j.nominal for j in st.joints},
        "nominal_height": float(st.nominal_height),
        "locked": dict(st.locked),
    }
    if termination is not None:
        info["termination"] = termination

    # ---- write into a temporary folder, check, rename into place -----------------------------
    out_dir.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(prefix=f".{name}.", dir=out_dir))
    try:
        (tmp / "model.xml").write_text(xml)
        floor_applies = scaf is not None and not scaf.exact and opts.kp is None
        if floor_applies:  # gravity floor on kp (scaffold module docstring)
            say("gravity floor on kp (Pinocchio feed-forward)")
            from .scaffold import SAG_MAX, apply_gravity_floor

            tau_max = _max_feedforward_torque(tmp, info, description, control, scaf)
            raised, factor = apply_gravity_floor(control, tau_max)
            if factor > 1.0:
                notes.append(f"kp raised from {control['kp']:g} to {raised['kp']:g} (kd {control['kd']:g} -> "
                             f"{raised['kd']:g}): the nominal stance needs up to {tau_max:.3g} N m, "
                             f"static sag <= {SAG_MAX:g} rad")
                control = raised
                kp, kd = float(control["kp"]), float(control["kd"])
                xml = write_mjcf(name, st, kp, kd, dest, list(repairs))
                (tmp / "model.xml").write_text(xml)
        say("compiling in MuJoCo" + (" and MJX" if opts.check_mjx else ""))
        _compile_checks(tmp / "model.xml", opts.check_mjx)
        stand = stand_test(tmp / "model.xml", info["joints"], [j.nominal for j in st.joints])
        point_biped = len(st.feet) < 3 and all(f.geom.kind == "sphere" for f in st.feet)
        if point_biped and stand["stood"]:  # a line support: statically unstable in pitch
            stand["stood"] = False
            stand["line_support"] = True
        info["can_stand"] = bool(stand["stood"])
        info["stand_note"] = _stand_note(stand, st, kp)
        info["repairs"] = repairs
        info["notes"] = notes
        (tmp / "robot.yaml").write_text(dump_yaml(info))
        (tmp / "description.yaml").write_text(dump_yaml(description))
        if scaf is not None:
            (tmp / "control.yaml").write_text(dump_yaml(control))
            (tmp / "rewards.yaml").write_text(dump_yaml(scaf.rewards))
            (tmp / "randomization.yaml").write_text(dump_yaml(scaf.randomization))
        os.chmod(tmp, 0o755)
        if dest.exists():
            old = Path(tempfile.mkdtemp(prefix=f".{name}.old.", dir=out_dir))
            os.replace(dest, old / name)
            os.replace(tmp, dest)
            shutil.rmtree(old, ignore_errors=True)
        else:
            os.replace(tmp, dest)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    return AddRobotResult(
        name=name, path=dest, structure=st, description=description, control=control or None,
        scaffold_chosen=scaf.chosen if scaf else None, scaffold_distance=scaf.distance if scaf else None,
        pose_source=pose_source, stand=stand, info=info, notes=notes)


def _drop_collisions(src, patterns: list[str], notes: list[str]) -> None:
    """``--no-collision``: links matching a glob lose their collision shapes (mass, inertia and
    visuals stay), e.g. the 2 m test cylinder and box on simple_humanoid's pelvis."""
    import fnmatch

    for p in patterns:
        hits = [n for n in src.links if fnmatch.fnmatchcase(n, p)]
        if not hits:
            raise UrmaError(f"--no-collision pattern '{p}' matches no link", path=src.path)
        for n in hits:
            if src.links[n].shapes:
                notes.append(f"link '{n}': {len(src.links[n].shapes)} collision shape(s) dropped (--no-collision)")
            src.links[n].shapes = []


def _stand_note(stand: dict, st: Structure, kp: float) -> str:
    """robot.yaml ``stand_note``: the 1 s PD hold and, when the robot cannot stand, why."""
    held = (f"{stand['seconds']:g} s under PD (height {stand['height']} of {stand['start_height']} m, "
            f"tilt {stand['tilt_deg']} deg)")
    if stand["stood"]:
        return f"holds the nominal pose for {held}"
    if stand.get("line_support"):
        return (f"point feet: the support is the line between them, statically unstable in pitch (held {held}, "
                "but a line support tips over within seconds; balancing needs the policy)")
    point = all(f.geom.kind == "sphere" for f in st.feet) and len(st.feet) < 3
    why = ("; point feet cannot balance statically" if point
           else "; stands with 10x stiffer PD: statically unstable at these gains (needs the policy)"
           if stand.get("stood_stiff") else "; falls even with 10x stiffer PD")
    return f"falls under PD at the nominal pose within {held}{why}{_pendulum_note(st, kp)}"


def _pendulum_note(st: Structure, kp: float) -> str:
    """Why PD alone cannot hold a two-legged robot on its soles: over its ankles it is an
    inverted pendulum whose gravity stiffness ``m g h_com`` (N m/rad, ``h_com`` the CoM height
    above the floor) the ankle pitch PD of the stance legs (``n_legs * kp``) must exceed."""
    if len(st.feet) != 2 or any(f.geom.kind == "sphere" for f in st.feet):
        return ""
    m = sum(b.mass for b in st.bodies)
    com = sum(b.mass * (W[:3, :3] @ b.com + W[:3, 3]) for b, W in zip(st.bodies, st.world)) / m
    h = float(com[2] + st.nominal_height)
    need = m * 9.81 * h
    return (f"; inverted pendulum over the ankles: holding it needs an ankle stiffness of "
            f"m g h_com = {m:.3g} kg x 9.81 x {h:.3g} m = {need:.0f} N m/rad ({need / 2:.0f} per ankle) "
            f"but kp is {kp:g} (the paper's uniform gains; the policy must balance)"
            if need / 2 > kp else "")


def _leg_stance(name: str, st: Structure, dest: Path):
    """:func:`.pose.leg_stance` on a scratch meshless model.xml of ``st``."""
    from .mjcf_out import write_mjcf
    from .pose import MIN_LEGS, leg_stance

    if len(st.feet) < MIN_LEGS:
        return None
    with tempfile.TemporaryDirectory() as tmp:
        p = Path(tmp) / "model.xml"
        p.write_text(write_mjcf(name, st, 20.0, 0.5, dest, []))
        return leg_stance(p, st)


def _centre_com(name: str, st: Structure, dest: Path):
    """:func:`.balance.centre_com` on a scratch meshless model.xml of ``st``."""
    from .balance import centre_com
    from .mjcf_out import write_mjcf

    if not st.feet or any(f.geom.kind != "sphere" for f in st.feet):
        return None
    with tempfile.TemporaryDirectory() as tmp:
        p = Path(tmp) / "model.xml"
        p.write_text(write_mjcf(name, st, 20.0, 0.5, dest, []))
        return centre_com(p, st)


def _max_feedforward_torque(folder: Path, info: dict, description: dict, control: dict, scaf) -> float:
    """Largest |joint torque| holding the nominal stance (``urma check``'s feed-forward) of the
    robot folder being written (files written provisionally; the caller rewrites them)."""
    from ..check import compute_feedforward
    from ..registry import load_model, load_robot

    (folder / "robot.yaml").write_text(dump_yaml({**info, "can_stand": True}))
    (folder / "description.yaml").write_text(dump_yaml(description))
    (folder / "control.yaml").write_text(dump_yaml(control))
    (folder / "rewards.yaml").write_text(dump_yaml(scaf.rewards))
    (folder / "randomization.yaml").write_text(dump_yaml(scaf.randomization))
    robot = load_robot(folder)
    ff = compute_feedforward(robot, load_model(robot.model_path, visual=False))
    return float(np.max(np.abs(ff.tau))) if len(ff.tau) else 0.0


def _compile_checks(model_path: Path, mjx: bool) -> None:
    from ..registry import load_model

    m = load_model(model_path, visual=False)
    if mjx:
        import contextlib
        import io

        try:
            with contextlib.redirect_stdout(io.StringIO()):  # mjx prints "Failed to import warp"
                from mujoco import mjx as _mjx
            _mjx.put_model(m)
        except Exception as exc:
            raise UrmaError(f"MJX rejects the model: {str(exc).splitlines()[0]}", path=model_path) from None
