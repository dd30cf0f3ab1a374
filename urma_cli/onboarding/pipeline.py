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
module docstring; the model is written again with the raised gains) → MuJoCo/MJX compile →
the verdict (``urma check``) → robot.yaml.
"""

from __future__ import annotations

import contextlib
import os
import re
import shutil
import tempfile
from collections.abc import Iterator
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..errors import UrmaError
from ..paths import registry_dir, resolve_uri
from ..yamlio import dump_yaml
from .geometry import package_uri, shape_points
from .pose import clip_into, find_srdf, has_group_states, read_group_state
from .structure import Structure, build
from .verdict import decide, run_check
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
            raise UrmaError(f"--pose {opts.pose}: no keyframe of that name (has: {', '.join(src.keyframes)})", path=src.path)
        key = opts.pose or next((k for k in ("home", "standing", "stand") if k in src.keyframes), next(iter(src.keyframes)))
        values = src.keyframes[key]
        return {j.name: clip_into(values.get(j.name, j.ref), j.lower, j.upper) for j in src.movable()}, f"keyframe {key}"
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


def add_robot(opts: AddRobotOptions, progress=None) -> AddRobotResult:
    say = progress or (lambda msg: None)
    file, recorded = resolve_source(opts.path)
    root_el = read_xml(file, "URDF/MJCF")
    fmt = detect_format(file, root_el)
    name = _robot_name(opts.name, file)
    out_dir = Path(opts.out).expanduser() if opts.out else registry_dir()
    _check_out_dir(out_dir)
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

        src = read_mjcf(file, root_el)
    notes: list[str] = _outside_notes(src)
    _drop_collisions(src, opts.no_collision, notes)
    _site_feet(src, opts.feet)
    nominal, pose_source = nominal_pose(src, opts, notes)
    st = build(src, nominal, opts.fix, opts.feet, opts.trunk, opts.morphology)
    if pose_source.startswith("heuristic"):  # no SRDF/keyframe: crouched IK stance for 4+ legs
        stance = _leg_stance(name, st, dest)
        if stance is not None:
            nominal = _coupled({**nominal, **stance.joints}, src)
            st = build(src, nominal, opts.fix, opts.feet, opts.trunk, opts.morphology)
            pose_source = (f"heuristic: legs by IK, feet below the hips at {stance.fraction:g} of the "
                           f"stretched depth")
            notes.append(f"nominal pose: {len(stance.depth)} legs solved by IK (feet below the hips at "
                         f"{stance.fraction:g} of the stretched depth, largest foot error "
                         f"{stance.residual * 1000:.1f} mm)")
    centring = _centre_com(name, st, dest)
    if centring is not None:
        nominal = _coupled({**nominal, **centring.joints}, src)
        st = build(src, nominal, opts.fix, opts.feet, opts.trunk, opts.morphology)
        pose_source += f" + hip pitch {centring.delta:+.4g} rad (CoM over the support)"
        notes.append(f"nominal pose: {', '.join(centring.joints)} turned by {centring.delta:+.4g} rad to put the "
                     f"centre of mass over the point-foot support ({centring.before * 1000:.1f} mm outside "
                     f"before, {centring.after * 1000:.1f} mm after)")
    notes = st.notes + notes
    if not st.total_mass > 0:
        raise UrmaError("the robot has no mass", path=file)

    say("computing the description with Pinocchio")
    kin = _describe(name, file, fmt, st, dest)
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
    created = _make_dirs(out_dir)
    try:
        tmp = Path(tempfile.mkdtemp(prefix=f".{name}.", dir=out_dir))
    except OSError as exc:
        _remove_dirs(created)
        raise UrmaError(f"cannot write into the folder ({exc.strerror})", path=out_dir) from None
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
        say("urma check (the same hold and zero-action tests)")
        info.update(can_stand=True, stand_note="", repairs=repairs, notes=notes)  # the order of robot.yaml
        files = _Folder(tmp, name, st, dest, repairs, info, description, control, scaf)
        files.write(1.0)
        verdict = decide(tmp, st, kp, tune=floor_applies, regain=files.write)
        if verdict.kp_factor != 1.0:
            control = files.control(verdict.kp_factor)
            kp, kd = float(control["kp"]), float(control["kd"])
            notes.append(f"kp raised x{verdict.kp_factor:g} to {kp:g} (kd {kd:g}) so that urma check's hold passes")
        info["can_stand"] = verdict.can_stand
        info["stand_note"] = verdict.note
        files.write(verdict.kp_factor)
        if not verdict.can_stand:  # what `urma check` will report for the folder as written
            verdict.check = run_check(tmp)
        stand = verdict.summary()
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
        _remove_dirs(created)
        raise
    return AddRobotResult(
        name=name, path=dest, structure=st, description=description, control=control or None,
        scaffold_chosen=scaf.chosen if scaf else None, scaffold_distance=scaf.distance if scaf else None,
        pose_source=pose_source, stand=stand, info=info, notes=notes)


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


def _check_out_dir(out_dir: Path) -> None:
    """``--out`` must be a folder or a path that can become one (refused before any work)."""
    p = out_dir
    while not p.exists() and p != p.parent:
        if p.is_symlink():
            raise UrmaError("--out is a dangling symlink or a symlink loop", path=p)
        p = p.parent
    if not p.is_dir():
        raise UrmaError("--out " + ("is a file, not a folder" if p == out_dir else f"cannot be made: {p} is a file"),
                        path=out_dir)
    if not os.access(p, os.W_OK | os.X_OK):
        raise UrmaError(f"--out: no permission to write into {p}", path=out_dir)


def _make_dirs(out_dir: Path) -> list[Path]:
    """Create ``out_dir`` and its missing parents; returns those created (innermost first)."""
    missing = []
    p = out_dir
    while not p.exists():
        missing.append(p)
        p = p.parent
    try:
        out_dir.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise UrmaError(f"cannot create the folder ({exc.strerror})", path=out_dir) from None
    return missing


def _remove_dirs(created: list[Path]) -> None:
    """Remove the folders :func:`_make_dirs` created, if still empty (a failed run leaves nothing)."""
    for p in created:
        with contextlib.suppress(OSError):
            p.rmdir()


def _outside_notes(src) -> list[str]:
    """A note for every file the source reads from outside its folder or package roots."""
    out = outside_files(src.path, src.files)
    if not out:
        return []
    return [f"reads {len(out)} file(s) from outside its folder and package roots: "
            f"{', '.join(out[:4])}" + (" ..." if len(out) > 4 else "")]


def _site_feet(src, feet: list[str] | None) -> None:
    """``--feet`` naming an MJCF site: the site becomes a leaf link with a sphere of its size."""
    from .source import Joint, Link, Shape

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
    import fnmatch

    for p in patterns:
        hits = [n for n in src.links if fnmatch.fnmatchcase(n, p)]
        if not hits:
            raise UrmaError(f"--no-collision pattern '{p}' matches no link", path=src.path)
        for n in hits:
            if src.links[n].shapes:
                notes.append(f"link '{n}': {len(src.links[n].shapes)} collision shape(s) dropped (--no-collision)")
            src.links[n].shapes = []


@dataclass
class _Folder:
    """The files of the robot folder being written, with the gains scaled by a factor."""

    path: Path
    name: str
    st: Structure
    dest: Path
    repairs: list[str]
    info: dict
    description: dict
    control_base: dict
    scaf: object

    def control(self, factor: float) -> dict:
        from .scaffold import GRAVITY_KP_MAX, KD_BOUNDS

        c = dict(self.control_base)
        if factor != 1.0:  # the scaffold's bounds and rounding (apply_gravity_floor)
            c["kp"] = round(min(float(c.get("kp", 20.0)) * factor, GRAVITY_KP_MAX), 4)
            c["kd"] = round(min(float(c.get("kd", 0.5)) * factor, KD_BOUNDS[1]), 4)
        return c

    def write(self, factor: float) -> None:
        from .mjcf_out import write_mjcf

        c = self.control(factor)
        scratch = list(self.repairs)  # the inertia repairs are recorded once, by the first write_mjcf
        (self.path / "model.xml").write_text(
            write_mjcf(self.name, self.st, float(c.get("kp", 20.0)), float(c.get("kd", 0.5)), self.dest, scratch))
        (self.path / "robot.yaml").write_text(dump_yaml(self.info))
        (self.path / "description.yaml").write_text(dump_yaml(self.description))
        (self.path / "control.yaml").write_text(dump_yaml(c))
        if self.scaf is not None:
            (self.path / "rewards.yaml").write_text(dump_yaml(self.scaf.rewards))
            (self.path / "randomization.yaml").write_text(dump_yaml(self.scaf.randomization))


@contextlib.contextmanager
def _scratch_model(name: str, st: Structure, dest: Path) -> Iterator[Path]:
    """A meshless model.xml of ``st`` in a temporary folder (gains do not matter here)."""
    from .mjcf_out import write_mjcf

    with tempfile.TemporaryDirectory() as tmp:
        p = Path(tmp) / "model.xml"
        p.write_text(write_mjcf(name, st, 20.0, 0.5, dest, []))
        yield p


def _describe(name: str, file: Path, fmt: str, st: Structure, dest: Path) -> dict:
    """:func:`.kinematics.describe` on the URDF, or on the model.xml of an MJCF source."""
    from .kinematics import describe

    if fmt == "urdf":
        return describe(file, "urdf", st)
    with _scratch_model(name, st, dest) as p:
        return describe(p, "model", st)


def _leg_stance(name: str, st: Structure, dest: Path):
    """:func:`.pose.leg_stance` on a scratch meshless model.xml of ``st``."""
    from .pose import MIN_LEGS, leg_stance

    if len(st.feet) < MIN_LEGS:
        return None
    with _scratch_model(name, st, dest) as p:
        return leg_stance(p, st)


def _centre_com(name: str, st: Structure, dest: Path):
    """:func:`.balance.centre_com` on a scratch meshless model.xml of ``st``."""
    from .balance import centre_com

    if not st.feet or any(f.geom.kind != "sphere" for f in st.feet):
        return None
    with _scratch_model(name, st, dest) as p:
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
