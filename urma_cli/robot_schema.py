"""Validation of a robot folder (layout: the docstring of :mod:`urma_cli.registry`).

:func:`validate_robot` is called by ``registry.load_robot``, so every command that loads a
robot refuses an invalid one the same way: one line ``<file>: <field>: <problem> (got
<value>)``. Each YAML file is described by a table ``field -> (rule, required)``; a rule
returns the problem with a value, or None. Checks across files follow the tables: the joint and
foot names of ``description.yaml`` and ``model.xml``, and the mesh files ``model.xml`` names
(training drops mesh geoms, so without this check a missing mesh failed ``urma check`` only).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from pathlib import Path
from typing import Any, Optional

from .errors import UrmaError
from .paths import resolve_uri
from .registry import MORPHOLOGIES, REWARD_TERMS

Rule = Callable[[Any], Optional[str]]
Table = dict[str, tuple[Rule, bool]]  # field -> (rule, required)
TERMINATIONS = ("trunk_contact", "height")


# ---- rules ----------------------------------------------------------------------------------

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


def flag(v: Any) -> str | None:
    return None if isinstance(v, bool) else "must be true or false"


def mapping(v: Any) -> str | None:
    return None if isinstance(v, dict) else "must be a mapping"


def sequence(v: Any) -> str | None:
    return None if isinstance(v, list) else "must be a list"


def one_of(choices: tuple[str, ...]) -> Rule:
    return lambda v: None if v in choices else f"must be one of {', '.join(choices)}"


def unique_names(v: Any) -> str | None:
    if not isinstance(v, list) or not v or not all(isinstance(x, str) and x for x in v):
        return "must be a non-empty list of names"
    dup = sorted({x for x in v if v.count(x) > 1})
    return f"names {', '.join(dup)} more than once" if dup else None


# ---- tables, one per file (nested mappings and list items have their own) -------------------

ROBOT: Table = {
    "name": (text, False),
    "morphology": (one_of(MORPHOLOGIES), True),
    "joints": (unique_names, True),
    "trunk": (text, False),
    "feet": (sequence, False),
    "nominal_pose": (mapping, True),
    "nominal_height": (number(gt=0), True),
    "held_out": (flag, False),
    "foot_observations": (flag, False),
    "can_stand": (flag, False),
    "symmetry_pairs": (sequence, False),
    "termination": (mapping, False),
}
ROBOT_FOOT: Table = {"name": (text, True), "body": (text, True), "geom": (text, True)}
TERMINATION: Table = {
    "kind": (one_of(TERMINATIONS), True),
    "min_height": (number(gt=0), False),
    "min_height_ratio": (number(gt=0, le=1), False),
}
POSITION = vector(3)
DESCRIPTION: Table = {
    "bbox": (mapping, True),
    "mass": (number(gt=0), True),
    "size": (vector(3, number(gt=0)), True),
    "joints": (sequence, True),
    "feet": (sequence, False),
}
BBOX: Table = {"min": (POSITION, True), "max": (POSITION, True)}
JOINT: Table = {
    "name": (text, True),
    "position": (POSITION, True),
    "axis": (vector(3, nonzero=True), True),
    "child_joints": (integer(ge=0), True),
    "nominal": (number(), True),
    "torque_limit": (number(gt=0), True),
    "velocity_limit": (number(gt=0), True),
    "damping": (number(ge=0), True),
    "armature": (number(ge=0), True),
    "stiffness": (number(ge=0), True),
    "friction": (number(ge=0), True),
    "range": (ordered_pair(strict=True), True),
}
DESCRIPTION_FOOT: Table = {"name": (text, True), "position": (POSITION, True)}
CONTROL: Table = {"kp": (per_joint_gain, True), "kd": (per_joint_gain, True), "sigma_a": (number(gt=0), True)}
REWARDS: Table = {"coefficients": (mapping, True), "curriculum_steps": (number(ge=0), True)}
COEFFICIENTS: Table = {term: (number(), True) for term in REWARD_TERMS}


# ---- checking -------------------------------------------------------------------------------

def _show(v: Any, limit: int = 80) -> str:
    s = repr(v)
    return s if len(s) <= limit else s[: limit - 3] + "..."


def fail(field: str, problem: str, value: Any, path: Path) -> UrmaError:
    return UrmaError(f"{field}: {problem} (got {_show(value)})", path=path)


def check_table(data: Any, table: Table, path: Path, prefix: str = "") -> None:
    """Every field of ``table`` in the mapping ``data``; None counts as absent."""
    if not isinstance(data, dict):
        if not prefix:
            raise UrmaError(f"must be a mapping of fields (got {_show(data)})", path=path)
        raise fail(prefix.rstrip("."), "must be a mapping of fields", data, path)
    for key, (rule, required) in table.items():
        value = data.get(key)
        if value is None:
            if required:
                raise UrmaError(f"{prefix}{key}: missing", path=path)
            continue
        problem = rule(value)
        if problem:
            raise fail(prefix + key, problem, value, path)


def _check_items(items: list, table: Table, path: Path, field: str) -> None:
    for i, item in enumerate(items):
        label = item.get("name") if isinstance(item, dict) and isinstance(item.get("name"), str) else i
        check_table(item, table, path, f"{field}[{label!r}].")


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


def check_robot_yaml(info: Any, path: Path) -> None:
    check_table(info, ROBOT, path)
    joints = info["joints"]
    feet = info.get("feet") or []
    _check_items(feet, ROBOT_FOOT, path, "feet")
    foot_names = [f["name"] for f in feet]
    pose = info["nominal_pose"]
    for j in joints:
        if not finite_number(pose.get(j)):
            raise fail(f"nominal_pose.{j}", "must be a finite number for every joint", pose.get(j), path)
    if info.get("termination") is not None:
        check_table(info["termination"], TERMINATION, path, "termination.")
    def is_foot(f: Any) -> bool:  # a name in feet, or an index into it (env/robot_table.py)
        return f in foot_names or (integer()(f) is None and f < len(foot_names))

    for i, pair in enumerate(info.get("symmetry_pairs") or []):
        ends = [pair.get("left"), pair.get("right")] if isinstance(pair, dict) else pair
        if not (isinstance(ends, list) and len(ends) == 2 and all(map(is_foot, ends))):
            raise fail(f"symmetry_pairs[{i}]", "must be a pair (left, right) of names in 'feet'", pair, path)


def check_description(desc: Any, info: dict, path: Path) -> None:
    check_table(desc, DESCRIPTION, path)
    check_table(desc["bbox"], BBOX, path, "bbox.")
    lo, hi = desc["bbox"]["min"], desc["bbox"]["max"]
    if any(a > b for a, b in zip(lo, hi)):
        raise fail("bbox", "min must be <= max in every axis", desc["bbox"], path)
    _check_items(desc["joints"], JOINT, path, "joints")
    _same_names([j["name"] for j in desc["joints"]], info["joints"], "joints", "joint", path)
    feet = desc.get("feet") or []
    _check_items(feet, DESCRIPTION_FOOT, path, "feet")
    _same_names([f["name"] for f in feet], [f["name"] for f in info.get("feet") or []], "feet", "foot", path)


def check_control(control: Any, n_joints: int, path: Path) -> None:
    check_table(control, CONTROL, path)
    for key in ("kp", "kd"):
        v = control[key]
        if isinstance(v, list) and len(v) != n_joints:
            raise fail(key, f"must be one number or one per joint ({n_joints})", v, path)


def check_rewards(rewards: Any, path: Path) -> None:
    check_table(rewards, REWARDS, path)
    coefs = rewards["coefficients"]
    check_table(coefs, COEFFICIENTS, path, "coefficients.")
    unknown = [k for k in coefs if k not in COEFFICIENTS]
    if unknown:
        raise fail(f"coefficients.{unknown[0]}", f"unknown reward term (known: {', '.join(REWARD_TERMS)})",
                   coefs[unknown[0]], path)


def _randomization_value(key: str, v: Any) -> str | None:
    if key == "enabled":
        return flag(v)
    if isinstance(v, list) and v and all(isinstance(x, str) for x in v):
        return None  # choices, e.g. pushes.modes
    if isinstance(v, list):
        return ordered_pair(strict=False)(v)
    if key == "probability" or key.endswith("_probability"):
        return number(ge=0, le=1)(v)
    return number()(v)


def check_randomization(data: Any, path: Path) -> None:
    """Groups of ranges ``[lo, hi]`` (finite, ordered), switches and finite scalars."""
    if isinstance(data, dict) and isinstance(data.get("randomization"), dict):
        data = data["randomization"]
    if not isinstance(data, dict):
        raise UrmaError(f"must be a mapping of groups (got {_show(data)})", path=path)
    for group, values in data.items():
        if group == "resample_probability":
            entries = {group: values}
        elif values is None:
            continue
        elif isinstance(values, dict):
            entries = {f"{group}.{key}": v for key, v in values.items()}
        else:
            raise fail(str(group), "must be a mapping of ranges", values, path)
        for field, v in entries.items():
            problem = _randomization_value(field.rsplit(".", 1)[-1], v)
            if problem:
                raise fail(field, problem, v, path)


def mesh_file(uri: str, model_dir: Path) -> Path:
    """Where a ``<mesh file=...>`` of model.xml is read from (as ``registry.load_spec`` does)."""
    if uri.startswith("package:/") and not uri.startswith("package://"):
        uri = "package://" + uri[len("package:/"):]  # MjSpec collapses the '//'
    return resolve_uri(uri, model_dir)


def check_model(folder: Path, info: dict) -> None:
    """The names robot.yaml gives exist in model.xml, actuators follow the joint order, and
    every mesh file is there (safe XML parse only: no MuJoCo compile)."""
    from .onboarding.xmlsafe import read_xml

    model_path = folder / "model.xml"
    robot_yaml = folder / "robot.yaml"
    root = read_xml(model_path, "MJCF")
    names = {tag: {e.get("name") for e in root.iter(tag)} for tag in ("joint", "body", "geom")}
    for i, j in enumerate(info["joints"]):
        if j not in names["joint"]:
            raise fail(f"joints[{i}]", "no joint of this name in model.xml", j, robot_yaml)
    if info.get("trunk") is not None and info["trunk"] not in names["body"]:
        raise fail("trunk", "no body of this name in model.xml", info["trunk"], robot_yaml)
    for foot in info.get("feet") or []:
        for key, tag in (("body", "body"), ("geom", "geom")):
            if foot[key] not in names[tag]:
                raise fail(f"feet[{foot['name']!r}].{key}", f"no {tag} of this name in model.xml", foot[key],
                           robot_yaml)
    actuated = [e.get("joint") for a in root.iter("actuator") for e in a]
    if actuated != info["joints"]:
        raise fail("actuator", "must drive the joints of robot.yaml, one each, in their order", actuated, model_path)
    for mesh in root.iter("mesh"):
        uri = mesh.get("file")
        if uri and not mesh_file(uri, folder).is_file():
            raise fail(f"mesh[{mesh.get('name')!r}].file", f"file not found: {mesh_file(uri, folder)}", uri, model_path)


def validate_robot(folder: Path, files: Mapping[str, Any]) -> None:
    """Raise a one-line UrmaError for the first invalid field of a robot folder.

    ``files`` maps the YAML file names to their loaded content."""
    info = files["robot.yaml"]
    check_robot_yaml(info, folder / "robot.yaml")
    check_description(files["description.yaml"], info, folder / "description.yaml")
    check_control(files["control.yaml"], len(info["joints"]), folder / "control.yaml")
    check_rewards(files["rewards.yaml"], folder / "rewards.yaml")
    check_randomization(files["randomization.yaml"], folder / "randomization.yaml")
    check_model(folder, info)
