"""The rules a robot folder's records are read by (layout: the docstring of :mod:`urma_cli.registry`).

Every field of a record in :mod:`urma_cli.robot_records` is declared with :func:`entry`: the
rule its YAML value must pass and how the value is stored. :func:`read_record` reads a mapping
into a record by those declarations, so the types, ranges and defaults of every robot file live
in one place (the dataclasses) and every refusal is one line ``<file>: <field>: <problem> (got
<value>)``. The checks across fields and files follow: the joint and foot names of
``description.yaml`` and ``model.xml`` against ``robot.yaml``, the per-joint gains, and the mesh
files ``model.xml`` names (training drops mesh geoms, so without this check a missing mesh
failed ``urma check`` only). ``registry.load_robot`` runs them all.
"""

from __future__ import annotations

import dataclasses
import math
import os
from collections.abc import Callable, Mapping
from pathlib import Path
from types import MappingProxyType
from typing import TYPE_CHECKING, Any, TypeVar

from .errors import UrmaError
from .onboarding.xmlsafe import read_xml
from .paths import resolve_uri

if TYPE_CHECKING:
    from .robot_records import Control, Description, RobotInfo

Rule = Callable[[Any], str | None]
Reader = Callable[[Any, Path, str], Any]  # (checked YAML value, file, field label) -> stored value
R = TypeVar("R")


# ---- rules: a value -> the problem with it, or None -----------------------------------------

def finite_number(v: Any) -> bool:
    """A real number (bool is not one) that is finite; .nan and .inf are not."""
    if isinstance(v, bool) or not isinstance(v, (int, float)):
        return False
    try:
        return math.isfinite(v)
    except OverflowError:  # an int too large for a float
        return False


def number(gt: float | None = None, ge: float | None = None, le: float | None = None) -> Rule:
    bounds = [f"{op} {b:g}" for op, b in ((">", gt), (">=", ge), ("<=", le)) if b is not None]
    want = " ".join(["must be a finite number", " and ".join(bounds)]).strip()

    def rule(v: Any) -> str | None:
        ok = finite_number(v) and (gt is None or v > gt) and (ge is None or v >= ge) and (le is None or v <= le)
        return None if ok else want
    return rule


def integer(ge: int = 0) -> Rule:
    def rule(v: Any) -> str | None:
        ok = isinstance(v, int) and not isinstance(v, bool) and v >= ge
        return None if ok else f"must be an integer >= {ge}"
    return rule


def vector(n: int, item: Rule = number(), nonzero: bool = False) -> Rule:
    def rule(v: Any) -> str | None:
        if not isinstance(v, (list, tuple)) or len(v) != n:
            return f"must be a list of {n} numbers"
        for i, x in enumerate(v):
            problem = item(x)
            if problem:
                return f"value {i} {problem}"
        if nonzero and not any(v):
            return "must not be all zero"
        return None
    return rule


def ordered_pair(strict: bool) -> Rule:
    op = "<" if strict else "<="

    def rule(v: Any) -> str | None:
        if vector(2)(v):
            return f"must be a range of two finite numbers lo, hi with lo {op} hi"
        lo, hi = v
        return None if (lo < hi if strict else lo <= hi) else f"must be ordered: lo {op} hi"
    return rule


def per_joint_gain(v: Any) -> str | None:
    """kp or kd: one positive number, or one per joint (the length is checked across files)."""
    positive = number(gt=0)
    if isinstance(v, list) and v:
        return None if not any(map(positive, v)) else "must be finite numbers > 0"
    return positive(v)


def text(v: Any) -> str | None:
    return None if isinstance(v, str) and v.strip() else "must be a non-empty string"


def string(v: Any) -> str | None:
    return None if isinstance(v, str) else "must be a string"


def strings(v: Any) -> str | None:
    return None if isinstance(v, list) and all(isinstance(x, str) for x in v) else "must be a list of strings"


def flag(v: Any) -> str | None:
    return None if isinstance(v, bool) else "must be true or false"


def mapping(v: Any) -> str | None:
    return None if isinstance(v, dict) else "must be a mapping"


def sequence(v: Any) -> str | None:
    return None if isinstance(v, list) else "must be a list"


def one_of(choices: tuple[str, ...]) -> Rule:
    return lambda v: None if v in choices else f"must be one of {', '.join(choices)}"


def choices(allowed: tuple[str, ...]) -> Rule:
    """A non-empty list of names from ``allowed`` (e.g. pushes.modes)."""
    return lambda v: (None if isinstance(v, list) and v and all(x in allowed for x in v)
                      else f"must be a non-empty list of {', '.join(allowed)}")


def unique_names(v: Any) -> str | None:
    if not isinstance(v, list) or not v or not all(isinstance(x, str) and x for x in v):
        return "must be a non-empty list of names"
    dup = sorted({x for x in v if v.count(x) > 1})
    return f"names {', '.join(dup)} more than once" if dup else None


# ---- fields and records ---------------------------------------------------------------------

def frozen(v: Any) -> Any:
    """A loaded YAML value, immutable: lists as tuples, mappings as read-only mappings."""
    if isinstance(v, list):
        return tuple(frozen(x) for x in v)
    if isinstance(v, dict):
        return MappingProxyType({k: frozen(x) for k, x in v.items()})
    return v


def as_is(v: Any, path: Path, label: str) -> Any:
    return frozen(v)


def float_pair(v: Any, path: Path, label: str) -> tuple[float, float]:
    return float(v[0]), float(v[1])


def entry(rule: Rule, default: Any = dataclasses.MISSING, factory: Any = dataclasses.MISSING,
          read: Reader = as_is) -> Any:
    """A record field read from the YAML key of its name: ``rule`` checks the loaded value,
    ``read`` stores it (default: as loaded, immutable). No default (nor ``factory``): required."""
    return dataclasses.field(default=default, default_factory=factory, metadata={"rule": rule, "read": read})


def nested(cls: type) -> Reader:
    """Reads a mapping into the record ``cls`` (its fields labelled ``<field>.<key>``)."""
    return lambda v, path, label: read_record(cls, v, path, f"{label}.")


def items(cls: type) -> Reader:
    """Reads a list of mappings into a tuple of ``cls`` (labelled ``<field>['<name>'].<key>``)."""
    def read(v: list, path: Path, label: str) -> tuple:
        out = []
        for i, item in enumerate(v):
            name = item.get("name") if isinstance(item, dict) and isinstance(item.get("name"), str) else i
            out.append(read_record(cls, item, path, f"{label}[{name!r}]."))
        return tuple(out)
    return read


def _show(v: Any, limit: int = 80) -> str:
    s = repr(plain(v))
    return s if len(s) <= limit else s[: limit - 3] + "..."


def fail(field: str, problem: str, value: Any, path: Path) -> UrmaError:
    return UrmaError(f"{field}: {problem} (got {_show(value)})", path=path)


def read_record(cls: type[R], data: Any, path: Path, prefix: str = "") -> R:
    """The record ``cls`` of the YAML mapping ``data`` (file ``path``), every field checked by
    its rule; a key ``cls`` does not declare is refused, None counts as absent."""
    if not isinstance(data, dict):
        if not prefix:
            raise UrmaError(f"must be a mapping of fields (got {_show(data)})", path=path)
        raise fail(prefix.rstrip("."), "must be a mapping of fields", data, path)
    declared = dataclasses.fields(cls)  # type: ignore[arg-type]
    names = [f.name for f in declared]
    for key in data:
        if key not in names:
            raise fail(f"{prefix}{key}", f"unknown field (known: {', '.join(names)})", data[key], path)
    values = {}
    for f in declared:
        value = data.get(f.name)
        if value is None:
            if f.default is dataclasses.MISSING and f.default_factory is dataclasses.MISSING:
                raise UrmaError(f"{prefix}{f.name}: missing", path=path)
            continue
        problem = f.metadata["rule"](value)
        if problem:
            raise fail(prefix + f.name, problem, value, path)
        values[f.name] = f.metadata["read"](value, path, prefix + f.name)
    return cls(**values)


def plain(v: Any) -> Any:
    """Records, tuples and read-only mappings back to the dicts and lists YAML holds; a record
    field that is None (absent, no default) is left out."""
    if dataclasses.is_dataclass(v) and not isinstance(v, type):
        return {f.name: plain(getattr(v, f.name)) for f in dataclasses.fields(v) if getattr(v, f.name) is not None}
    if isinstance(v, (list, tuple)):
        return [plain(x) for x in v]
    if isinstance(v, Mapping):
        return {k: plain(x) for k, x in v.items()}
    return v


# ---- checks across the fields of robot.yaml, and across files --------------------------------

def check_robot_info(info: RobotInfo, path: Path) -> None:
    """Every joint has a finite nominal value; symmetry pairs name feet (or index them)."""
    for j in info.joints:
        if not finite_number(info.nominal_pose.get(j)):
            raise fail(f"nominal_pose.{j}", "must be a finite number for every joint", info.nominal_pose.get(j), path)
    foot_names = [f.name for f in info.feet]

    def is_foot(f: Any) -> bool:  # a name in feet, or an index into it (env/robot_table.py)
        return f in foot_names or (integer()(f) is None and f < len(foot_names))

    for i, pair in enumerate(info.symmetry_pairs):
        if not (len(pair) == 2 and all(map(is_foot, pair))):
            raise fail(f"symmetry_pairs[{i}]", "must be a pair (left, right) of names in 'feet'", pair, path)


def symmetry_pairs(v: list, path: Path, label: str) -> tuple:
    """``[left, right]`` or ``{left, right}`` entries as (left, right) pairs (checked by
    :func:`check_robot_info` once the feet are known)."""
    pairs = []
    for i, pair in enumerate(v):
        ends = [pair.get("left"), pair.get("right")] if isinstance(pair, dict) else pair
        if not isinstance(ends, list):
            raise fail(f"{label}[{i}]", "must be a pair (left, right) of names in 'feet'", pair, path)
        pairs.append(tuple(ends))
    return tuple(pairs)


def check_bbox(desc: Description, path: Path) -> None:
    if any(a > b for a, b in zip(desc.bbox.min, desc.bbox.max)):
        raise fail("bbox", "min must be <= max in every axis", desc.bbox, path)


def _same_names(got: list[str], want: list[str], field: str, what: str, path: Path) -> None:
    """``got`` (this file's entries) must be ``want`` (robot.yaml's), in the same order."""
    missing = [n for n in want if n not in got]
    extra = [n for n in got if n not in want]
    if missing:
        raise fail(field, f"no entry for the {what} '{missing[0]}' of robot.yaml", got, path)
    if extra:
        raise fail(field, f"'{extra[0]}' is not a {what} of robot.yaml", got, path)
    for i, (g, w) in enumerate(zip(got, want)):
        if g != w:
            raise fail(f"{field}[{i}].name", f"must be '{w}' (the order of robot.yaml)", g, path)


def check_description_names(desc: Description, info: RobotInfo, path: Path) -> None:
    """description.yaml describes robot.yaml's joints and feet, in their order."""
    _same_names([j.name for j in desc.joints], list(info.joints), "joints", "joint", path)
    _same_names([f.name for f in desc.feet], [f.name for f in info.feet], "feet", "foot", path)


def check_gains(control: Control, n_joints: int, path: Path) -> None:
    for key in ("kp", "kd"):
        v = getattr(control, key)
        if isinstance(v, tuple) and len(v) != n_joints:
            raise fail(key, f"must be one number or one per joint ({n_joints})", v, path)


def mesh_file(uri: str, model_dir: Path) -> Path:
    """Where a ``<mesh file=...>`` of model.xml is read from (as ``registry.load_spec`` does)."""
    if uri.startswith("package:/") and not uri.startswith("package://"):
        uri = "package://" + uri[len("package:/"):]  # MjSpec collapses the '//'
    return resolve_uri(uri, model_dir)


def visual_meshes_required() -> bool:
    """Must every mesh file of model.xml exist for the robot to load? Yes, unless
    ``URMA_REQUIRE_VISUAL_MESHES=0``: a machine that only trains (a GPU node without the mesh
    packages, such as ``example-robot-data``) simulates without meshes (``load_spec(visual=False)``
    drops them); rendering there fails in one line naming the missing file."""
    return os.environ.get("URMA_REQUIRE_VISUAL_MESHES", "1").strip() != "0"


def check_model(folder: Path, info: RobotInfo) -> None:
    """The names robot.yaml gives exist in model.xml, actuators follow the joint order, and
    every mesh file is there (unless :func:`visual_meshes_required` says not; safe XML parse
    only: no MuJoCo compile)."""
    model_path = folder / "model.xml"
    robot_yaml = folder / "robot.yaml"
    root = read_xml(model_path, "MJCF")
    names = {tag: {e.get("name") for e in root.iter(tag)} for tag in ("joint", "body", "geom")}
    for i, j in enumerate(info.joints):
        if j not in names["joint"]:
            raise fail(f"joints[{i}]", "no joint of this name in model.xml", j, robot_yaml)
    if info.trunk is not None and info.trunk not in names["body"]:
        raise fail("trunk", "no body of this name in model.xml", info.trunk, robot_yaml)
    for foot in info.feet:
        for key, tag in (("body", "body"), ("geom", "geom")):
            if getattr(foot, key) not in names[tag]:
                raise fail(f"feet[{foot.name!r}].{key}", f"no {tag} of this name in model.xml", getattr(foot, key),
                           robot_yaml)
    actuated = [e.get("joint") for a in root.iter("actuator") for e in a]
    if actuated != list(info.joints):
        raise fail("actuator", "must drive the joints of robot.yaml, one each, in their order", actuated, model_path)
    if not visual_meshes_required():
        return
    for mesh in root.iter("mesh"):
        uri = mesh.get("file")
        if uri and not mesh_file(uri, folder).is_file():
            raise fail(f"mesh[{mesh.get('name')!r}].file", f"file not found: {mesh_file(uri, folder)}", uri, model_path)


def check_across_files(folder: Path, info: RobotInfo, desc: Description, control: Control) -> None:
    """What no single file can say: the names of description.yaml and model.xml, the gains per joint."""
    check_description_names(desc, info, folder / "description.yaml")
    check_gains(control, len(info.joints), folder / "control.yaml")
    check_model(folder, info)
