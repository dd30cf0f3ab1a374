"""Scaffold a new robot's ``control.yaml``, ``rewards.yaml``, ``randomization.yaml`` and
termination rule from the most similar known robot.

Known robots
    The paper's robots (``templates/paper_robots.yaml``: tables 1 and 3 of the paper, plus
    ``honey_badger``, chosen as silver_badger minus the spine) and every robot of the registry
    (``robots/`` and ``URMA_ROBOT_PATH``; its ``control.yaml`` and ``rewards.yaml``). A
    registry robot named like a paper robot is represented by the paper's numbers; a registry
    robot named like the robot being scaffolded is left out (a robot is not its own source);
    registry folders that cannot be read are skipped.

Exact paper match
    A robot whose ``name`` is a paper robot gets the paper's numbers exactly (distance 0, no
    scaling).

Similarity (nearest neighbour, chosen here; SPEC is silent)
    Feature vector ``x = [ln J, ln m, ln(L*W*H)]`` (joint count, total mass in kg, volume of
    the nominal bounding box in m^3) with weights ``W = [2, 1, 1]``: a different joint count
    (another leg layout) matters twice as much as a mass or volume ratio of the same factor.
    ``distance = penalty(morphology) + |W * (x - x_known)|_2`` with a penalty of 100 for a
    different morphology (50 between biped and humanoid, both two-legged). Candidates are
    ranked by (penalty, distance, table order) so a robot of a different morphology never wins
    over one of the same morphology, whatever the other features. Ties go to the paper's
    table order, then registry names in alphabetical order: the result is deterministic.

Scaling (when the robot is not the chosen one itself)
    ``load = m * H / J``: the gravity torque a joint has to hold, per joint (H, the nominal
    height of the bounding box, stands in for the leg length).
    ``r = load_new / load_known``.

    - ``kp`` is multiplied by ``clip(r ** 0.25, 0.5, 2)``. Equal static sag under gravity would
      need ``r ** 1``; the paper's own gains grow far more slowly than the load (a least-squares
      fit of ln kp on ln load over table 1 has slope 0.18: small robots with servos and tiny
      link inertias get relatively stiff gains), so the exponent is 0.25 and the factor is kept
      within [0.5, 2].
    - ``kd`` is multiplied by the same factor: kp/kd is about 40 for almost every robot of table
      1, i.e. the PD time constant kd/kp (about 25 ms) stays the same.
    - ``sigma_a`` is unchanged (the action scale is a joint-angle scale, not a load scale).
    - Absolute bounds afterwards: kp in [5, 200], kd in [0.1, 10].
    - ``joint_acc`` (T8, a sum of J squared accelerations) is multiplied by ``J_known / J_new``.
    - ``torque`` (T9, a sum of J squared torques, each about proportional to ``load``) is
      multiplied by ``(J_known * load_known^2) / (J_new * load_new^2)`` clipped to [0.1, 10]
      (the paper keeps T9 constant over quadrupeds of 0.2 to 45 kg, so no more than a decade).
    - Every other coefficient and the curriculum length T are copied.

Gravity floor on kp (robots that are not in ``paper_robots.yaml``; applied by add-robot)
    The scaled kp above is a similarity guess; it can be too soft for a heavy robot (Unitree
    B1 and HyQ scaled to kp 77 and 94 could not hold their stance). After the model is
    written, add-robot computes the feed-forward joint torques that hold the nominal pose with
    the weight spread over the feet (``urma_cli.physics.statics.feedforward``: Pinocchio gravity
    torques minus the foot-force Jacobian terms, the same function ``urma check`` uses) and
    raises kp to ``kp >= max_j |tau_j| / SAG_MAX`` with ``SAG_MAX = 0.15 rad``: under PD alone
    no joint sags more than 0.15 rad from its nominal angle at the nominal stance
    (:func:`gravity_kp_floor`). kd is multiplied by the same factor (kd/kp, the PD time
    constant, is kept). The floor is capped at ``GRAVITY_KP_MAX = 500`` and kd at its bound.
    Robots whose name is in the table (the paper's robots, and honey_badger's chosen entry)
    keep the table's gains exactly, and ``--kp`` overrides everything.

Randomisation, termination and foot settings come from ``templates/<morphology>.yaml``; a
height termination ``{kind: height, min_height_ratio: k}`` becomes ``{kind: height,
min_height: k * nominal_height}`` (``nominal_height`` falls back to H when not given). No known
robot has the morphology ``other``: such a robot gets the nearest robot of any morphology (its
distance then includes the penalty) and the ``other`` template's trunk-contact termination.
"""

from __future__ import annotations

import copy
import math
from dataclasses import dataclass, field, replace
from functools import lru_cache
from pathlib import Path
from typing import Any

from ..errors import UrmaError
from ..paths import templates_dir
from ..registry import MORPHOLOGIES, REWARD_TERMS, load_robot, robot_names, robot_path
from ..yamlio import load_yaml

PAPER_FILE = "paper_robots.yaml"

FEATURE_WEIGHTS = (2.0, 1.0, 1.0)  # ln J, ln mass, ln volume
MORPHOLOGY_PENALTY = 100.0
TWO_LEGGED_PENALTY = 50.0  # biped <-> humanoid
KP_EXPONENT = 0.25
GAIN_FACTOR_BOUNDS = (0.5, 2.0)
KP_BOUNDS = (5.0, 200.0)
KD_BOUNDS = (0.1, 10.0)
TORQUE_FACTOR_BOUNDS = (0.1, 10.0)
SAG_MAX = 0.15  # rad: largest static joint sag under PD at the nominal stance (gravity floor)
GRAVITY_KP_MAX = 500.0


@dataclass
class ScaffoldResult:
    control: dict  # {kp, kd, sigma_a}
    rewards: dict  # {coefficients: {T1..T14 by name}, curriculum_steps: int, scaffolded_from: str}
    randomization: dict  # the SPEC §7 groups
    termination: dict  # {kind: trunk_contact} or {kind: height, min_height: float}
    chosen: str  # the most similar known robot
    distance: float
    scaled: dict  # what was scaled and by which factor (for printing)
    feet: dict = field(default_factory=dict)  # default foot settings of the morphology template
    exact: bool = False  # the robot's own table entry (paper gains kept exactly, no gravity floor)

    def files(self) -> dict[str, dict]:
        """The three YAML files of a robot folder this result fills."""
        return {
            "control.yaml": self.control,
            "rewards.yaml": self.rewards,
            "randomization.yaml": self.randomization,
        }


@dataclass(frozen=True)
class KnownRobot:
    """A robot whose control and reward numbers can seed a new one."""

    name: str
    origin: str  # "paper", "chosen" (honey_badger) or "registry"
    morphology: str
    joints: int
    mass: float
    size: tuple[float, float, float]
    kp: float
    kd: float
    sigma_a: float
    coefficients: tuple[tuple[str, float], ...]
    curriculum_steps: int

    @property
    def load(self) -> float:
        return self.mass * self.size[2] / self.joints


def _coefficients(raw: Any, where: str) -> tuple[tuple[str, float], ...]:
    if not isinstance(raw, dict) or any(t not in raw for t in REWARD_TERMS):
        missing = [t for t in REWARD_TERMS if not isinstance(raw, dict) or t not in raw]
        raise UrmaError(f"reward coefficients miss {', '.join(missing)}", path=where)
    return tuple((t, float(raw[t])) for t in REWARD_TERMS)


@lru_cache(maxsize=1)
def _paper_cached(path: str) -> tuple[KnownRobot, ...]:
    data = load_yaml(path)
    if not isinstance(data, dict) or not isinstance(data.get("robots"), dict):
        raise UrmaError("expected a mapping 'robots'", path=path)
    out = []
    for name, r in data["robots"].items():
        try:
            out.append(KnownRobot(
                name=str(name), origin=str(r.get("source", "paper")), morphology=r["morphology"],
                joints=int(r["joints"]), mass=float(r["mass"]),
                size=tuple(float(x) for x in r["size"]),  # type: ignore[arg-type]
                kp=float(r["kp"]), kd=float(r["kd"]), sigma_a=float(r["sigma_a"]),
                coefficients=_coefficients(r["rewards"], path),
                curriculum_steps=int(r["curriculum_steps"]),
            ))
        except (KeyError, TypeError, ValueError) as exc:
            raise UrmaError(f"robot '{name}': bad entry ({exc})", path=path) from None
    return tuple(out)


def paper_robots() -> dict[str, KnownRobot]:
    """The robots of ``templates/paper_robots.yaml``, in table order."""
    return {r.name: r for r in _paper_cached(str(templates_dir() / PAPER_FILE))}


_REGISTRY_FILES = ("robot.yaml", "description.yaml", "control.yaml", "rewards.yaml")


@lru_cache(maxsize=256)
def _registry_entry(path: str, signature: tuple) -> KnownRobot | None:
    """One registry folder as a KnownRobot (None when unreadable); cached on the files' stats."""
    try:
        r = load_robot(Path(path))
        ctl, rew = r.control, r.rewards
        return KnownRobot(
            name=r.name, origin="registry", morphology=r.morphology, joints=len(r.joints),
            mass=r.mass, size=tuple(r.size),  # type: ignore[arg-type]
            kp=float(ctl.kp), kd=float(ctl.kd), sigma_a=float(ctl.sigma_a),
            coefficients=_coefficients(dict(rew.coefficients), str(r.path / "rewards.yaml")),
            curriculum_steps=int(rew.curriculum_steps),
        )
    except (UrmaError, KeyError, TypeError, ValueError, AttributeError):
        return None  # an unreadable folder is `urma check`'s business, not the scaffolder's


def _signature(folder: Path) -> tuple:
    sig = []
    for f in _REGISTRY_FILES:
        try:
            st = (folder / f).stat()
            sig.append((f, st.st_mtime_ns, st.st_size))
        except OSError:
            sig.append((f, None, None))
    return tuple(sig)


def registry_robots(exclude: str | None = None) -> dict[str, KnownRobot]:
    """Registry robots (not named like a paper robot nor like ``exclude``), alphabetical;
    folders that cannot be read are skipped."""
    paper = paper_robots()
    out: dict[str, KnownRobot] = {}
    for name in robot_names():
        folder = robot_path(name)
        if name in paper or name == exclude or folder is None:
            continue
        k = _registry_entry(str(folder), _signature(folder))
        if k is not None:
            out[name] = replace(k, name=name)
    return out


def known_robots(exclude: str | None = None) -> dict[str, KnownRobot]:
    """Paper robots then registry robots (the candidate order, used to break ties)."""
    return {**paper_robots(), **registry_robots(exclude)}


def morphology_template(morphology: str) -> dict:
    """The content of ``templates/<morphology>.yaml``."""
    if morphology not in MORPHOLOGIES:
        raise UrmaError(f"unknown morphology '{morphology}' (one of {', '.join(MORPHOLOGIES)})")
    path = templates_dir() / f"{morphology}.yaml"
    data = load_yaml(path)
    for key in ("control", "rewards", "randomization", "termination"):
        if not isinstance(data, dict) or key not in data:
            raise UrmaError(f"template has no '{key}'", path=path)
    return data


def _check_features(features: dict) -> dict:
    try:
        name = str(features["name"])
        morph = str(features["morphology"])
        joints = int(features["joints"])
        mass = float(features["mass"])
        size = [float(x) for x in features["size"]]
    except (KeyError, TypeError, ValueError) as exc:
        raise UrmaError(f"scaffold needs name, morphology, joints, mass, size ({exc})") from None
    if morph not in MORPHOLOGIES:
        raise UrmaError(f"robot '{name}': unknown morphology '{morph}' (one of {', '.join(MORPHOLOGIES)})")
    if joints < 1 or not mass > 0 or len(size) != 3 or not all(s > 0 for s in size):
        raise UrmaError(f"robot '{name}': need joints >= 1, mass > 0 and a size [L, W, H] > 0 "
                        f"(got joints={joints}, mass={mass}, size={size})")
    nominal_height = float(features.get("nominal_height") or size[2])
    return {"name": name, "morphology": morph, "joints": joints, "mass": mass, "size": size,
            "nominal_height": nominal_height}


def morphology_penalty(a: str, b: str) -> float:
    if a == b:
        return 0.0
    if {a, b} <= {"biped", "humanoid"}:
        return TWO_LEGGED_PENALTY
    return MORPHOLOGY_PENALTY


def feature_distance(f: dict, k: KnownRobot) -> float:
    """Weighted distance of the log features (without the morphology penalty)."""
    wj, wm, wv = FEATURE_WEIGHTS
    dj = math.log(f["joints"] / k.joints)
    dm = math.log(f["mass"] / k.mass)
    dv = math.log(math.prod(f["size"]) / math.prod(k.size))
    return math.sqrt((wj * dj) ** 2 + (wm * dm) ** 2 + (wv * dv) ** 2)


def rank(features: dict, candidates: dict[str, KnownRobot] | None = None) -> list[tuple[str, float]]:
    """All candidates, most similar first, as (name, distance including the penalty)."""
    f = _check_features(features)
    candidates = known_robots(exclude=f["name"]) if candidates is None else candidates
    keyed = []
    for order, (name, k) in enumerate(candidates.items()):
        pen = morphology_penalty(f["morphology"], k.morphology)
        d = feature_distance(f, k)
        keyed.append(((pen, d, order), name, pen + d))
    keyed.sort(key=lambda t: t[0])
    return [(name, dist) for _, name, dist in keyed]


def _clip(x: float, bounds: tuple[float, float]) -> float:
    return min(max(x, bounds[0]), bounds[1])


def scale_numbers(f: dict, k: KnownRobot) -> tuple[dict, dict, dict]:
    """(control, coefficients, factors) of robot ``f`` scaled from the known robot ``k``."""
    load = f["mass"] * f["size"][2] / f["joints"]
    r = load / k.load
    g = _clip(r ** KP_EXPONENT, GAIN_FACTOR_BOUNDS)
    kp = _clip(k.kp * g, KP_BOUNDS)
    kd = _clip(k.kd * g, KD_BOUNDS)
    coef = dict(k.coefficients)
    acc_f = k.joints / f["joints"]
    tau_f = _clip((k.joints * k.load ** 2) / (f["joints"] * load ** 2), TORQUE_FACTOR_BOUNDS)
    coef["joint_acc"] = coef["joint_acc"] * acc_f
    coef["torque"] = coef["torque"] * tau_f
    control = {"kp": round(kp, 4), "kd": round(kd, 4), "sigma_a": k.sigma_a}
    coef = {t: float(f"{v:.4g}") for t, v in coef.items()}
    factors = {"kp": kp / k.kp, "kd": kd / k.kd, "joint_acc": acc_f, "torque": tau_f}
    return control, coef, {n: round(v, 4) for n, v in factors.items()}


def scaffold(features: dict, like: str | None = None) -> ScaffoldResult:
    """Control, rewards, randomisation and termination for a new robot (see module doc).

    ``features`` = ``{name, morphology, joints, mass, size: [L, W, H], nominal_height}``;
    ``like`` forces the known robot to start from (UrmaError if there is none of that name).
    """
    f = _check_features(features)
    template = morphology_template(f["morphology"])
    paper = paper_robots()
    if like is not None:
        candidates = known_robots()  # like= may name any known robot, the robot itself included
        if like not in candidates:
            raise UrmaError(f"--like: unknown robot '{like}' (known: {', '.join(candidates)})")
        chosen = candidates[like]
        distance = morphology_penalty(f["morphology"], chosen.morphology) + feature_distance(f, chosen)
    elif f["name"] in paper:
        chosen, distance = paper[f["name"]], 0.0
    else:
        candidates = known_robots(exclude=f["name"])
        best, distance = rank(f, candidates)[0]
        chosen = candidates[best]

    exact = chosen.name == f["name"] and chosen.name in paper
    if exact:
        control = {"kp": chosen.kp, "kd": chosen.kd, "sigma_a": chosen.sigma_a}
        coef, scaled = dict(chosen.coefficients), {}
    else:
        control, coef, scaled = scale_numbers(f, chosen)

    termination = dict(template["termination"])
    if termination.get("kind") == "height":
        ratio = float(termination.pop("min_height_ratio"))
        termination["min_height"] = round(ratio * f["nominal_height"], 4)
    return ScaffoldResult(
        control=control,
        rewards={"coefficients": coef, "curriculum_steps": int(chosen.curriculum_steps),
                 "scaffolded_from": chosen.name},
        randomization=copy.deepcopy(template["randomization"]),
        termination=termination,
        chosen=chosen.name,
        distance=round(float(distance), 6),
        scaled=scaled,
        feet=copy.deepcopy(template.get("feet", {})),
        exact=exact,
    )


def gravity_kp_floor(max_torque: float, sag: float = SAG_MAX) -> float:
    """Smallest kp that keeps the static sag ``max_torque / kp`` below ``sag`` (rad)."""
    if not (max_torque >= 0 and sag > 0):
        raise ValueError("need max_torque >= 0 and sag > 0")
    return max_torque / sag


def apply_gravity_floor(control: dict, max_torque: float) -> tuple[dict, float]:
    """(control with kp raised to the gravity floor and kd scaled alike, factor applied).
    Factor 1 (control unchanged) when the scaffolded kp already meets the floor."""
    kp = float(control["kp"])
    need = min(gravity_kp_floor(max_torque), GRAVITY_KP_MAX)
    if not kp > 0 or need <= kp:
        return dict(control), 1.0
    factor = need / kp
    out = dict(control)
    out["kp"] = round(need, 4)
    out["kd"] = round(min(float(control["kd"]) * factor, KD_BOUNDS[1]), 4)
    return out, round(factor, 4)
