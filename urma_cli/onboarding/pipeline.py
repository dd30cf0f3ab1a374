"""``urma add-robot``: source file → robot folder, written atomically.

Everything is computed first; files are written into a temporary folder next to the
destination which is renamed into place at the end, so a failure leaves nothing behind.
The same input gives the same files byte for byte (no times, no absolute paths: the stored
command leaves out ``--out`` and ``--force``, which do not change the content). Scaffolded
numbers of a robot that is not in the paper depend on the registry's other robots (nearest
neighbour), so rebuilding the registry is idempotent once all its robots exist.

Besides the fields of the registry docstring, robot.yaml records ``locked`` (joints fixed with
``--fix`` and their value), ``repairs`` (inertias/masses changed so MuJoCo accepts them) and
``notes`` (defaults used, meshes replaced, files read from outside the source's folder, ...).
``can_stand`` and ``stand_note`` come from ``urma check``'s own tests run on the folder being
written (:mod:`.verdict`: one verdict, alternatives tried, the reason when it cannot stand), so
``urma check`` on a freshly added robot agrees with the report.

Refused before any work, one line each: a missing file, a dangling symlink or a symlink loop,
``--name ""`` or an invalid name, ``--out`` naming a file (or under one), an existing robot
without ``--force``. A failed run leaves nothing: the temporary folder and any ``--out``
folders it created are removed.

Order of the steps (chosen here): nominal pose (SRDF / keyframe) → structure → without SRDF or
keyframe, for robots with 4+ feet, the IK leg stance of :func:`.pose.leg_stance` and the
structure again → for point-foot
robots whose CoM is outside the support, the hip-pitch centring of :mod:`.balance` and the
structure again → description (Pinocchio) → scaffold (:mod:`.scaffold`) → model.xml → for
robots not in the paper's table (and without ``--kp``) the gravity floor on kp (scaffold
module docstring; the model is written with the raised gains) → MuJoCo/MJX compile →
the verdict (``urma check``) → robot.yaml.

Other poses when the heuristic one cannot stand (chosen here): a pose add-robot chose itself
(never an SRDF group_state, a keyframe or ``--pose``) that fails the verdict, gain raising
included, is followed by the other heuristic poses, each carried through the same steps from
the structure on (description, scaffold, gravity floor, model.xml, the same verdict): for 4+
legs the IK stance at 0.9 (more stretched: less knee torque), at 0.7 (more crouched: a
stretched leg folds), then the zero pose clipped into range (:data:`.pose.ALT_FRACTIONS`); at
most :data:`MAX_EXTRA_POSES`. The first that stands is kept; when none does, the first pose is
kept with ``can_stand: false``. ``source.pose``, ``stand_note`` and the report (``stand.pose``,
``stand.poses_tried``) name the pose kept and the others tried with urma check's first failure
of each. A robot whose first verdict stands, or whose pose came from its source, is written as
before. Robots with fewer than 4 feet have one heuristic (the zero pose) and nothing to try.

The steps before the verdict measure the structure in memory (:mod:`.models`: MuJoCo's and
Pinocchio's models of the model.xml text; the gravity floor's feed-forward reads the robot
record as its YAML files will hold it); the staged folder (:mod:`.folder_write`) receives the
robot's files only, which the verdict checks as ``urma check`` will.
"""

from __future__ import annotations

import contextlib
import fnmatch
import io
import itertools
import re
from collections.abc import Iterator
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import yaml

from ..errors import UrmaError
from ..paths import registry_dir, resolve_uri, templates_dir
from ..physics.stance import Stance
from ..physics.statics import feedforward, meshless_spec, read_pinocchio
from ..registry import MORPHOLOGIES, load_model, robot_names
from ..yamlio import dump_yaml, load_yaml
from .balance import centre_com
from .folder_write import RobotFiles, check_out_dir, publish, staged
from .geometry import package_uri, shape_points
from .kinematics import describe, urdf_pinocchio
from .mjcf_in import read_mjcf
from .mjcf_out import write_mjcf
from .models import structure_pinocchio
from .pose import (
    ALT_FRACTIONS,
    MIN_LEGS,
    STANCE_FRACTION,
    clip_into,
    find_srdf,
    has_group_states,
    leg_stance,
    read_group_state,
)
from .scaffold import SAG_MAX, ScaffoldResult, apply_gravity_floor, scaffold
from .source import Joint, Link, Shape
from .structure import Structure, build
from .urdf import read_urdf
from .verdict import Verdict, decide, fall_note, first_reason, run_check
from .xmlsafe import check_file, detect_format, outside_files, read_xml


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
    check_file(p)  # missing, dangling symlink, symlink loop, folder: one line each
    return p, (package_uri(p) or spec)


def nominal_pose(src, opts: AddRobotOptions, notes: list[str]) -> tuple[dict[str, float], str]:
    """Nominal value of every movable joint and where it came from; a coupled (mimic) joint
    takes the value its joint equality gives."""
    nominal, source = _source_pose(src, opts, notes)
    return _coupled(nominal, src), source


def _coupled(nominal: dict[str, float], src) -> dict[str, float]:
    """``q1 = c0 + c1 q2 + ...`` of every joint equality, applied until the values settle (a
    mimic of a mimic), each clipped into its joint's range."""
    joints = {j.name: j for j in src.movable()}
    eqs = [e for e in src.equalities if e.kind == "joint" and e.names[0] in joints]
    out = dict(nominal)
    for _ in range(len(eqs)):
        for e in eqs:
            x = out.get(e.names[1], 0.0) if e.names[1] else 0.0
            j = joints[e.names[0]]
            out[e.names[0]] = clip_into(float(np.polynomial.polynomial.polyval(x, e.data)), j.lower, j.upper)
    return out


def _source_pose(src, opts: AddRobotOptions, notes: list[str]) -> tuple[dict[str, float], str]:
    srdf = Path(opts.srdf) if opts.srdf else (find_srdf(src.path) if src.format == "urdf" else None)
    if srdf is None and src.keyframes:  # MJCF keyframes
        if opts.pose is not None and opts.pose not in src.keyframes:
            raise UrmaError(f"--pose {opts.pose}: no keyframe of that name (has: {', '.join(src.keyframes)})",
                            path=src.path)
        key = opts.pose or next((k for k in ("home", "standing", "stand") if k in src.keyframes),
                                next(iter(src.keyframes)))
        values = src.keyframes[key]
        return ({j.name: clip_into(values.get(j.name, j.ref), j.lower, j.upper) for j in src.movable()},
                f"keyframe {key}")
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
        v = values.get(j.name, j.ref)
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


@dataclass
class _Target:
    """Where the robot goes, decided (and refused) before any work."""

    file: Path
    recorded: str  # how the source is recorded in robot.yaml
    root_el: object  # the source's checked XML root
    fmt: str  # "urdf" | "mjcf"
    name: str
    out_dir: Path
    dest: Path


def _target(opts: AddRobotOptions) -> _Target:
    """The source read safely and the destination checked: refused early, one line each."""
    file, recorded = resolve_source(opts.path)
    root_el = read_xml(file, "URDF/MJCF")
    fmt = detect_format(file, root_el)
    name = _robot_name(opts.name, file)
    out_dir = Path(opts.out).expanduser() if opts.out else registry_dir()
    check_out_dir(out_dir)
    dest = out_dir / name
    if dest.exists() and not opts.force:
        raise UrmaError(f"robot '{name}' already exists (use --force to overwrite)", path=dest)
    if not opts.force and name in robot_names() and dest.resolve() != (registry_dir() / name).resolve():
        raise UrmaError(f"a robot named '{name}' is already in the registry (choose --name or use --force)")
    if opts.morphology is not None and opts.morphology not in MORPHOLOGIES:
        raise UrmaError(f"--morphology must be one of {', '.join(MORPHOLOGIES)}")
    return _Target(file, recorded, root_el, fmt, name, out_dir, dest)


@dataclass
class _Pose:
    """One nominal pose add-robot may keep: its structure, ``source.pose`` as robot.yaml records
    it, a short label for the list of poses tried, and the notes that belong to it."""

    st: Structure
    source: str
    label: str
    notes: list[str]


def _poses(src, opts: AddRobotOptions, t: _Target, notes: list[str]) -> Iterator[_Pose]:
    """The nominal poses to try, in order, each built when asked for (module docstring): the
    source's pose alone (SRDF group_state, keyframe, ``--pose``); without one, for 4+ legs the
    IK leg stance at :data:`.pose.STANCE_FRACTION`, then at each of :data:`.pose.ALT_FRACTIONS`,
    then the zero pose clipped into range; else the zero pose alone. Every pose gets the CoM
    centring over point feet."""
    nominal, pose_source = nominal_pose(src, opts, notes)

    def structure(q: dict[str, float]) -> Structure:
        return build(src, q, opts.fix, opts.feet, opts.trunk, opts.morphology)

    def centred(q: dict[str, float], source: str, label: str, pose_notes: list[str]) -> _Pose:
        st = structure(q)
        if st.feet and all(f.geom.kind == "sphere" for f in st.feet):  # point feet: CoM over the support
            centring = centre_com(structure_pinocchio(t.name, st, t.dest), st)
            if centring is not None:
                q = _coupled({**q, **centring.joints}, src)
                st = structure(q)
                source += f" + hip pitch {centring.delta:+.4g} rad (CoM over the support)"
                note = (f"nominal pose: {', '.join(centring.joints)} turned by {centring.delta:+.4g} rad to put "
                        f"the centre of mass over the point-foot support ({centring.before * 1000:.1f} mm outside "
                        f"before, {centring.after * 1000:.1f} mm after)")
                pose_notes = [*pose_notes, note]
        return _Pose(st, source, label, pose_notes)

    if not pose_source.startswith("heuristic"):  # the user's or the source's pose: only that one
        yield centred(nominal, pose_source, pose_source, [])
        return
    zero = structure(nominal)
    if len(zero.feet) >= MIN_LEGS:  # crouched IK stance for 4+ legs
        pm = structure_pinocchio(t.name, zero, t.dest)
        for fraction in (STANCE_FRACTION, *ALT_FRACTIONS):
            stance = leg_stance(pm, zero, fraction)
            if stance is None:
                break  # no leg stance for this robot (structural: the same at every fraction)
            note = (f"nominal pose: {len(stance.depth)} legs solved by IK (feet below the hips at "
                    f"{stance.fraction:g} of the stretched depth, largest foot error "
                    f"{stance.residual * 1000:.1f} mm)")
            yield centred(_coupled({**nominal, **stance.joints}, src),
                          f"heuristic: legs by IK, feet below the hips at {stance.fraction:g} of the stretched depth",
                          f"IK {stance.fraction:g}", [note])
    yield centred(nominal, pose_source, "zero pose", [])


def _kinematics(st: Structure, t: _Target) -> dict:
    """:func:`.kinematics.describe` on the source URDF, or on the model.xml of an MJCF source."""
    if t.fmt == "urdf":
        return describe(urdf_pinocchio(t.file), st, "urdf", t.file)
    try:
        pm = structure_pinocchio(t.name, st, t.dest)
    except Exception as exc:  # Pinocchio's reader: one line naming the source
        raise UrmaError(f"Pinocchio cannot read the model ({str(exc).splitlines()[0]})", path=t.file) from None
    return describe(pm, st, "model", t.file)


def _description(st: Structure, kin: dict) -> dict:
    """description.yaml: bounding box, mass, size, the joints and the feet (trunk frame)."""
    lo, hi = _bbox(st)
    joints = [{"name": cj.name, "position": kj["position"], "axis": kj["axis"], "child_joints": kj["child_joints"],
               "nominal": cj.nominal, "torque_limit": cj.torque_limit, "velocity_limit": cj.velocity_limit,
               "damping": cj.damping, "armature": cj.armature, "stiffness": cj.stiffness,
               "friction": cj.friction, "range": [cj.lower, cj.upper]}
              for cj, kj in zip(st.joints, kin["joints"])]
    return {"bbox": {"min": lo, "max": hi}, "mass": float(st.total_mass), "size": hi - lo, "joints": joints,
            "feet": [{"name": f["name"], "position": f["position"]} for f in kin["feet"]]}


def _control(scaf: ScaffoldResult, opts: AddRobotOptions) -> dict:
    """control.yaml: the scaffold's gains with ``--kp/--kd/--sigma-a`` applied."""
    control = dict(scaf.control)
    for key, val in (("kp", opts.kp), ("kd", opts.kd), ("sigma_a", opts.sigma_a)):
        if val is not None:
            if not (np.isfinite(val) and val >= 0):
                raise UrmaError(f"--{key.replace('_', '-')} must be a finite number >= 0")
            control[key] = float(val)
    return control


def _robot_info(st: Structure, t: _Target, opts: AddRobotOptions, pose_source: str, description: dict,
                scaf: ScaffoldResult) -> dict:
    """robot.yaml up to the verdict (``can_stand``, ``stand_note``, ``repairs``, ``notes`` follow)."""
    return {
        "name": t.name,
        "display_name": _display_name(t.name),
        "morphology": st.morphology,
        "held_out": bool(opts.held_out),
        "source": {"file": t.recorded, "format": t.fmt, "pose": pose_source, "command": opts.command},
        "trunk": st.trunk,
        "joints": [j.name for j in st.joints],
        "feet": [{"name": f.name, "body": st.bodies[f.body].name, "geom": f.geom.name} for f in st.feet],
        "foot_observations": bool(opts.foot_observations),
        "symmetry_pairs": _symmetry_pairs(description["feet"]),
        "nominal_pose": {j.name: j.nominal for j in st.joints},
        "nominal_height": float(st.nominal_height),
        "locked": dict(st.locked),
        "termination": dict(scaf.termination),
    }


MAX_EXTRA_POSES = 3  # other heuristic poses tried at most when the first fails (cost bound)


@dataclass
class _Attempt:
    """One pose carried through to the verdict: the robot's files staged for it and the verdict."""

    pose: _Pose
    description: dict
    scaf: ScaffoldResult
    files: RobotFiles
    notes: list[str]
    tune: bool  # the gains are ours to choose (the verdict may raise them)
    verdict: Verdict


def add_robot(opts: AddRobotOptions, progress=None) -> AddRobotResult:
    """The whole ``urma add-robot`` run (module docstring); returns what was written."""
    say = progress or (lambda msg: None)
    t = _target(opts)
    say(f"reading {t.fmt.upper()} {t.recorded}")
    src = read_urdf(t.file, t.root_el) if t.fmt == "urdf" else read_mjcf(t.file, t.root_el)
    notes: list[str] = _outside_notes(src)
    _drop_collisions(src, opts.no_collision, notes)
    _site_feet(src, opts.feet)
    poses = _poses(src, opts, t, notes)
    pose = next(poses)
    if not pose.st.total_mass > 0:
        raise UrmaError("the robot has no mass", path=t.file)
    with staged(t.out_dir, t.name) as tmp:
        att = first = _attempt(pose, src, opts, t, notes, tmp, say)
        tried: list[tuple[str, str]] = []  # (pose, why it fails) of the poses tried and not kept
        if not first.verdict.can_stand:  # the other heuristic poses, first that stands kept
            for pose in itertools.islice(poses, MAX_EXTRA_POSES):
                say(f"{first.pose.label} fails urma check's hold: trying {pose.label}")
                try:
                    att = _attempt(pose, src, opts, t, notes, tmp, say)
                except UrmaError as exc:  # this pose cannot be carried through: the next one
                    tried.append((pose.label, str(exc)))
                    continue
                if att.verdict.can_stand:
                    tried.insert(0, _why(first))
                    break
                tried.append(_why(att))
            else:  # none stands: the first pose, its files again as its verdict saw them
                att = first
                att.files.write(1.0)
                v = att.verdict
                v.note = fall_note(v.check, att.files.path, att.pose.st, _kp(att.files), v.tried)
        stand, control = _record(att, tried)
        publish(tmp, t.dest)
    return AddRobotResult(
        name=t.name, path=t.dest, structure=att.pose.st, description=att.description, control=control or None,
        scaffold_chosen=att.scaf.chosen, scaffold_distance=att.scaf.distance,
        pose_source=att.files.info["source"]["pose"], stand=stand, info=att.files.info, notes=att.notes)


def _kp(files: RobotFiles) -> float:
    return float(files.control_base.get("kp", 20.0))


def _attempt(pose: _Pose, src, opts: AddRobotOptions, t: _Target, base_notes: list[str], tmp: Path,
             say) -> _Attempt:
    """Description, scaffold, model.xml, gravity floor and the robot's files staged in ``tmp``
    for the nominal pose ``pose``, compiled, and ``urma check``'s verdict on them."""
    st = pose.st
    notes = st.notes + base_notes + pose.notes
    say("computing the description with Pinocchio")
    description = _description(st, _kinematics(st, t))
    scaf = scaffold({"name": t.name, "morphology": st.morphology, "joints": len(st.joints),
                     "mass": float(st.total_mass), "size": [float(x) for x in description["size"]],
                     "nominal_height": float(st.nominal_height)}, like=opts.like)
    control = _control(scaf, opts)
    repairs = list(st.repairs)
    xml = write_mjcf(t.name, st, float(control.get("kp", 20.0)), float(control.get("kd", 0.5)), t.dest, repairs)
    info = _robot_info(st, t, opts, pose.source, description, scaf)
    tune = not scaf.exact and opts.kp is None
    if tune:  # gravity floor on kp (scaffold module docstring)
        say("gravity floor on kp (Pinocchio feed-forward)")
        control = _gravity_floor(xml, info, description, control, t.dest, notes)
    files = RobotFiles(tmp, t.name, st, t.dest, repairs, info, description, control, scaf)
    files.write(1.0)
    say("compiling in MuJoCo" + (" and MJX" if opts.check_mjx else ""))
    _compile_checks(tmp / "model.xml", opts.check_mjx)
    say(f"urma check (the same hold and zero-action tests; nominal pose: {pose.label})")
    info.update(can_stand=True, stand_note="", repairs=files.repairs, notes=notes)  # the order of robot.yaml
    files.write(1.0)
    verdict = decide(files.path, st, _kp(files), tune=tune, regain=files.write, explain=False)
    return _Attempt(pose, description, scaf, files, notes, tune, verdict)


NAME_PATTERN = r"[A-Za-z0-9_][A-Za-z0-9_.-]*"


def _robot_name(given: str | None, file: Path) -> str:
    """``--name`` (refused when empty or invalid), else the file's stem."""
    if given is None:
        return default_name(file)
    if not given.strip():
        raise UrmaError("--name is empty (give a robot name, or leave --name out to use the file's stem)")
    if not re.fullmatch(NAME_PATTERN, given):
        raise UrmaError(f"--name '{given}' is not a valid robot name (letters, digits, _ . -)")
    return given


def _outside_notes(src) -> list[str]:
    """A note for every file the source reads from outside its folder or package roots."""
    out = outside_files(src.path, src.files)
    if not out:
        return []
    return [f"reads {len(out)} file(s) from outside its folder and package roots: "
            f"{', '.join(out[:4])}" + (" ..." if len(out) > 4 else "")]


def _site_feet(src, feet: list[str] | None) -> None:
    """``--feet`` naming an MJCF site: the site becomes a leaf link with a sphere of its size."""
    for f in feet or []:
        if f in src.links or f not in src.sites:
            continue
        link, pose, radius = src.sites[f]
        src.links[f] = Link(name=f, shapes=[Shape("sphere", np.eye(4), (max(radius, 0.005),))])
        src.joints.append(Joint(name=f"{f}_weld", kind="fixed", parent=link, child=f, origin=pose,
                                axis=np.array([1.0, 0, 0])))


def _drop_collisions(src, patterns: list[str], notes: list[str]) -> None:
    """``--no-collision``: links matching a glob lose their collision shapes (mass, inertia and
    visuals stay), e.g. the 2 m test cylinder and box on simple_humanoid's pelvis."""
    for p in patterns:
        hits = [n for n in src.links if fnmatch.fnmatchcase(n, p)]
        if not hits:
            raise UrmaError(f"--no-collision pattern '{p}' matches no link", path=src.path)
        for n in hits:
            if src.links[n].shapes:
                notes.append(f"link '{n}': {len(src.links[n].shapes)} collision shape(s) dropped (--no-collision)")
            src.links[n].shapes = []


def _as_written(data):
    """``data`` as its YAML file will hold it (numbers rounded as ``dump_yaml`` writes them), in
    memory: what ``urma check`` reads back."""
    return yaml.safe_load(dump_yaml(data))


def _gravity_floor(xml: str, info: dict, description: dict, control: dict, dest: Path, notes: list[str]) -> dict:
    """control.yaml with kp raised to the scaffold's gravity floor: the largest |joint torque|
    holding the nominal stance (``urma check``'s feed-forward, on the model.xml text ``xml`` and
    the robot record as written, in memory) over ``SAG_MAX``; a note when it is raised."""
    spec = meshless_spec(xml)
    model = spec.compile()
    stance = Stance.from_record(_as_written(info), _as_written(description), dest)
    ff = feedforward(model, stance, read_pinocchio(spec))
    tau_max = float(np.max(np.abs(ff.tau))) if len(ff.tau) else 0.0
    raised, factor = apply_gravity_floor(control, tau_max)
    if factor <= 1.0:
        return control
    notes.append(f"kp raised from {control['kp']:g} to {raised['kp']:g} (kd {control['kd']:g} -> "
                 f"{raised['kd']:g}): the nominal stance needs up to {tau_max:.3g} N m, "
                 f"static sag <= {SAG_MAX:g} rad")
    return raised


def _why(att: _Attempt) -> tuple[str, str]:
    """(pose, urma check's first failure and the gains tried) of an attempt that cannot stand."""
    gains = f"; kp x{', x'.join(f'{f:g}' for f in att.verdict.tried)} tried" if att.verdict.tried else ""
    return att.pose.label, first_reason(att.verdict.check) + gains


def _record(att: _Attempt, tried: list[tuple[str, str]]) -> tuple[dict, dict]:
    """``can_stand`` and ``stand_note`` of the kept attempt ``att`` written into its staged
    folder, with the other poses ``tried`` (before it when it stands, after it when none stood)
    in ``source.pose``, ``stand_note`` and the notes; returns (the stand summary, control)."""
    files, verdict, info = att.files, att.verdict, att.files.info
    control = files.control(verdict.kp_factor)
    if verdict.kp_factor != 1.0:
        att.notes.append(f"kp raised x{verdict.kp_factor:g} to {float(control['kp']):g} (kd {float(control['kd']):g}) "
                         "so that urma check's hold passes")
    note = verdict.note
    if tried:
        listed = ", ".join(f"{label} (fails: {why})" for label, why in tried)
        labels = ", ".join(label for label, _ in tried)
        if verdict.can_stand:
            info["source"]["pose"] += f" (after {labels} failed urma check)"
            note += f"; nominal pose {att.pose.label}, other heuristic poses tried first: {listed}"
            att.notes.append(f"nominal pose {att.pose.label}: the heuristic poses tried before it fail urma "
                             f"check's hold ({labels})")
        else:
            info["source"]["pose"] += f" (also tried: {labels}; none stands)"
            note += f"; other heuristic poses tried: {listed}"
    info["can_stand"] = verdict.can_stand
    info["stand_note"] = note
    verdict.note = note
    files.write(verdict.kp_factor)
    if not verdict.can_stand:  # what `urma check` will report for the folder as written
        verdict.check = run_check(files.path)
    return {**verdict.summary(), "pose": att.pose.label, "poses_tried": [label for label, _ in tried]}, control


def _compile_checks(model_path: Path, mjx: bool) -> None:
    """The written model.xml compiles in MuJoCo and, with ``mjx``, MJX accepts it."""
    m = load_model(model_path, visual=False)
    if mjx:
        try:
            with contextlib.redirect_stdout(io.StringIO()):  # mjx prints "Failed to import warp"
                from mujoco import mjx as _mjx
            _mjx.put_model(m)
        except Exception as exc:
            raise UrmaError(f"MJX rejects the model: {str(exc).splitlines()[0]}", path=model_path) from None
