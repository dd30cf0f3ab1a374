"""The nominal pose: an SRDF ``group_state`` or a heuristic.

SRDF lookup (chosen here): ``--srdf FILE`` if given, else ``../srdf/<stem>.srdf`` beside the
model, else the SRDF in ``../srdf/`` whose name is the longest prefix of the model's stem
(``solo12`` → ``solo.srdf``, ``talos_reduced`` → ``talos.srdf``). Group state: ``--pose`` if
given, else the first of standing, half_sitting, straight_standing, default that exists,
else the file's first group_state.

Heuristic without SRDF: every joint at 0 clipped into its range (a joint whose range excludes
0 takes the range bound nearest to 0); this is the reference pose of most URDF exporters.
"""

from __future__ import annotations

from pathlib import Path

from ..errors import UrmaError
from .xmlsafe import read_xml

PREFERRED = ("standing", "half_sitting", "straight_standing", "default")


def find_srdf(model: Path) -> Path | None:
    d = model.parent.parent / "srdf"
    if not d.is_dir():
        return None
    exact = d / f"{model.stem}.srdf"
    if exact.is_file():
        return exact
    best = None
    for f in sorted(d.glob("*.srdf")):
        if model.stem.startswith(f.stem) and (best is None or len(f.stem) > len(best.stem)):
            best = f
    return best


def has_group_states(srdf: Path) -> bool:
    return bool(read_xml(srdf, "SRDF").findall("group_state"))


def read_group_state(srdf: Path, pose: str | None) -> tuple[str, dict[str, float]]:
    root = read_xml(srdf, "SRDF")
    states = {gs.get("name"): gs for gs in root.findall("group_state")}
    if not states:
        raise UrmaError("SRDF has no <group_state>", path=srdf)
    if pose is None:
        pose = next((p for p in PREFERRED if p in states), next(iter(states)))
    elif pose not in states:
        raise UrmaError(f"no group_state '{pose}' (has: {', '.join(states)})", path=srdf)
    values: dict[str, float] = {}
    for j in states[pose].findall("joint"):
        try:
            values[j.get("name")] = float(j.get("value", "0").split()[0])
        except ValueError:
            raise UrmaError(f"group_state '{pose}': joint '{j.get('name')}' has a bad value", path=srdf) from None
    return pose, values


def clip_into(value: float, lower: float | None, upper: float | None) -> float:
    if lower is not None and value < lower:
        return lower
    if upper is not None and value > upper:
        return upper
    return value
