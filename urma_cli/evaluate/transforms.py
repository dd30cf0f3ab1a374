"""Observation transformations of the paper's transfer experiments (``urma eval``).

- **Dropped observations** (``--drop feet|joints|NAME,...``): the observations of the named
  feet / joints are replaced by the environment's documented missing value
  (:data:`urma_cli.env.MISSING`, the value its observation dropout writes). Masks and
  descriptions stay as they are, exactly as in training-time dropout. Names may be shell
  patterns (``*_calf_joint``); ``feet`` means every foot of every robot, ``joints`` every joint.
- **Perturbed descriptions** (``--perturb ATTR=FACTOR,...``, paper appendix "Investigation on
  policy conditioning"): the raw (un-normalised) value of one attribute of the *joint*
  descriptions is multiplied by FACTOR; the physics, the foot descriptions and the general
  observation stay as they are. Implemented as decode -> multiply the raw value -> encode with
  :func:`descriptors.joint_vectors`, and only the columns of the named attribute are written
  back, so nothing else changes. Attributes are the description fields of
  :data:`descriptors.JOINT_COLUMNS` (``gains`` = kp, kd and sigma_a together, as in the paper's
  "PD gains + action scaling factor") plus ``kp``, ``kd``, ``sigma_a`` alone.
- **Shuffled descriptions** (``--shuffle-descriptions``): the joint description vectors of each
  robot are permuted across its joints (one fixed random permutation per robot name and seed,
  never the identity), while the joint observations stay in place.
"""

from __future__ import annotations

import fnmatch
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

import descriptors
from descriptors import vectors as dv

from ..env import MISSING
from ..env.streams import robot_key
from ..errors import UrmaError

# joint_vectors keyword, source column, index inside the column
_JOINT_OFFSETS: dict[str, tuple[int, int]] = {}
_o = 0
for _name, _n in descriptors.JOINT_COLUMNS:
    _JOINT_OFFSETS[_name] = (_o, _n)
    _o += _n

# attribute -> (column, sub-indices) of the joint description
ATTRIBUTES: dict[str, tuple[str, tuple[int, ...]]] = {
    name: (name, tuple(range(n))) for name, n in descriptors.JOINT_COLUMNS
}
ATTRIBUTES.update({"kp": ("gains", (0,)), "kd": ("gains", (1,)), "sigma_a": ("gains", (2,)),
                   "range_lo": ("range", (0,)), "range_hi": ("range", (1,))})
# attribute -> the joint_vectors keywords it multiplies
_RAW_KEYS = {
    "position": ("position",), "axis": ("axis",), "child_joints": ("child_joints",), "nominal": ("nominal",),
    "torque_limit": ("torque_limit",), "velocity_limit": ("velocity_limit",), "damping": ("damping",),
    "armature": ("armature",), "stiffness": ("stiffness",), "friction": ("friction",),
    "range": ("range_lo", "range_hi"), "range_lo": ("range_lo",), "range_hi": ("range_hi",),
    "gains": ("kp", "kd", "sigma_a"), "kp": ("kp",), "kd": ("kd",), "sigma_a": ("sigma_a",),
    "mass": ("mass",), "size": ("size",),
}
assert set(_RAW_KEYS) == set(ATTRIBUTES)


def description_columns(attr: str) -> list[int]:
    """Indices (into the 23 joint-description values) that attribute ``attr`` occupies."""
    col, sub = ATTRIBUTES[attr]
    start, _ = _JOINT_OFFSETS[col]
    return [start + i for i in sub]


@dataclass(frozen=True)
class TransformConfig:
    drop: tuple[str, ...] = ()                       # "feet", "joints" or joint/foot names (patterns)
    perturb: tuple[tuple[str, float], ...] = ()      # (attribute, factor)
    shuffle_descriptions: bool = False
    seed: int = 0

    @property
    def active(self) -> bool:
        return bool(self.drop or self.perturb or self.shuffle_descriptions)

    def describe(self) -> dict:
        return {"drop": list(self.drop), "perturb": {a: f for a, f in self.perturb},
                "shuffle_descriptions": self.shuffle_descriptions}


def parse_drop(text: str | None) -> tuple[str, ...]:
    if not text:
        return ()
    items = tuple(dict.fromkeys(s.strip() for s in text.split(",") if s.strip()))
    if not items:
        raise UrmaError("--drop needs 'feet', 'joints' or joint/foot names")
    return items


def parse_perturb(text: str | None) -> tuple[tuple[str, float], ...]:
    """``kp=3,armature=0.333`` -> (("kp", 3.0), ("armature", 0.333))."""
    if not text:
        return ()
    out: dict[str, float] = {}
    for item in (s.strip() for s in text.split(",")):
        if not item:
            continue
        attr, sep, val = item.partition("=")
        attr = attr.strip()
        if not sep:
            raise UrmaError(f"--perturb expects ATTR=FACTOR, got '{item}'")
        if attr not in ATTRIBUTES:
            raise UrmaError(f"--perturb: unknown description attribute '{attr}' "
                            f"(choose from {', '.join(ATTRIBUTES)})")
        try:
            factor = float(val)
        except ValueError:
            raise UrmaError(f"--perturb {attr}: factor '{val}' is not a number") from None
        if not np.isfinite(factor):
            raise UrmaError(f"--perturb {attr}: factor must be finite")
        out[attr] = out.get(attr, 1.0) * factor
    overlap = [(a, b) for a in out for b in out if a < b and set(_RAW_KEYS[a]) & set(_RAW_KEYS[b])]
    if overlap:
        raise UrmaError(f"--perturb: {overlap[0][0]} and {overlap[0][1]} name the same values; give one")
    return tuple(out.items())


# ---------------------------------------------------------------------- description codec
def decode_joint_descriptions(desc: np.ndarray, bbox_min: np.ndarray, bbox_size: np.ndarray) -> dict[str, np.ndarray]:
    """Raw values behind normalised joint descriptions ``[B, J, 23]`` (the inverse of
    :func:`descriptors.joint_vectors`); robot-level values (gains, mass, size) are read from
    joint 0. ``bbox_min``/``bbox_size`` are ``[B, 3]``."""
    d = np.asarray(desc, dtype=np.float64)

    def col(name):
        s, n = _JOINT_OFFSETS[name]
        return d[..., s:s + n]

    size = np.maximum(np.asarray(bbox_size, np.float64), 1e-6)[:, None, :]
    scales = dv.SCALES
    raw = {
        "position": (col("position") + 1.0) * 0.5 * size + np.asarray(bbox_min, np.float64)[:, None, :],
        "axis": col("axis"),
        "child_joints": col("child_joints")[..., 0] + 1.0,
        "nominal": col("nominal")[..., 0] * dv.POSITION_RANGE,
    }
    for name in ("torque_limit", "velocity_limit", "damping", "armature", "stiffness", "friction"):
        scale, offset = scales[name]
        raw[name] = (col(name)[..., 0] + offset) * scale
    rng = col("range") * dv.POSITION_RANGE
    raw["range_lo"], raw["range_hi"] = rng[..., 0], rng[..., 1]
    gains = (col("gains")[:, 0] + 1.0) * dv.GAIN_SCALES
    raw["kp"], raw["kd"], raw["sigma_a"] = gains[:, 0], gains[:, 1], gains[:, 2]
    raw["mass"] = (col("mass")[:, 0, 0] + scales["mass"][1]) * scales["mass"][0]
    raw["size"] = col("size")[:, 0] + 1.0
    return raw


def perturb_joint_descriptions(desc: np.ndarray, mask: np.ndarray, bbox_min: np.ndarray, bbox_size: np.ndarray,
                               perturb: Sequence[tuple[str, float]]) -> np.ndarray:
    """Joint descriptions ``[B, J, 23]`` with each named raw attribute multiplied by its factor.

    Only the columns of the named attributes change, and only on real joints (``mask``)."""
    if not perturb:
        return desc
    raw = decode_joint_descriptions(desc, bbox_min, bbox_size)
    for attr, factor in perturb:
        for key in _RAW_KEYS[attr]:
            raw[key] = raw[key] * factor
    enc = descriptors.joint_vectors(**raw, bbox_min=bbox_min, bbox_size=bbox_size)
    out = np.array(desc, dtype=np.float32, copy=True)
    cols = [c for attr, _ in perturb for c in description_columns(attr)]
    m = np.asarray(mask, bool)[..., None]
    new = np.where(m, enc[..., cols], out[..., cols])
    if not (np.isfinite(new) & (np.abs(new) < np.finfo(np.float32).max)).all():
        named = ", ".join(f"{a}={f:g}" for a, f in perturb)
        raise UrmaError(f"--perturb {named} makes the joint descriptions non-finite (beyond float32); "
                        "use smaller factors")
    out[..., cols] = new.astype(np.float32)
    return out


# ---------------------------------------------------------------------- the transformation
class ObservationTransform:
    """Applies a :class:`TransformConfig` to the observations of one ``MultiRobotEnv``
    (rows grouped by robot, ``robot_index[B]`` into ``robots``)."""

    def __init__(self, robots, robot_index: np.ndarray, j_max: int, f_max: int, cfg: TransformConfig):
        self.cfg = cfg
        self.missing = float(MISSING)
        self.robot_index = np.asarray(robot_index)
        B = len(self.robot_index)
        self.joint_drop = np.zeros((B, j_max), bool)
        self.foot_drop = np.zeros((B, f_max), bool)
        unmatched = []
        for item in cfg.drop:
            hit = False
            for r_i, r in enumerate(robots):
                rows = self.robot_index == r_i
                feet = [f.name for f in r.feet]
                if item == "feet":
                    self.foot_drop[np.ix_(rows, np.arange(len(feet)))] = True
                    hit = hit or bool(feet)
                elif item == "joints":
                    self.joint_drop[np.ix_(rows, np.arange(len(r.joints)))] = True
                    hit = True
                else:
                    for j, name in enumerate(r.joints):
                        if fnmatch.fnmatchcase(name, item):
                            self.joint_drop[rows, j] = hit = True
                    for k, name in enumerate(feet):
                        if fnmatch.fnmatchcase(name, item):
                            self.foot_drop[rows, k] = hit = True
            if not hit:
                unmatched.append(item)
        if unmatched:
            names = sorted({n for r in robots for n in r.joints + [f.name for f in r.feet]})
            raise UrmaError(f"--drop: {', '.join(unmatched)} matches no joint or foot of "
                            f"{', '.join(r.name for r in robots)} (names: {', '.join(names[:40])}"
                            f"{' ...' if len(names) > 40 else ''})")
        self.bbox_min = np.zeros((B, 3))
        self.bbox_size = np.ones((B, 3))
        self.perm = np.tile(np.arange(j_max), (B, 1))
        for r_i, r in enumerate(robots):
            rows = self.robot_index == r_i
            bmin = np.asarray(r.description.bbox.min, np.float64)
            bmax = np.asarray(r.description.bbox.max, np.float64)
            self.bbox_min[rows] = bmin
            self.bbox_size[rows] = np.maximum(bmax - bmin, 1e-6)
            if cfg.shuffle_descriptions:
                J = len(r.joints)
                rng = np.random.default_rng([cfg.seed, int(robot_key(r.name)), J])
                p = np.arange(J)
                while J > 1 and np.array_equal(p, np.arange(J)):
                    p = rng.permutation(J)
                self.perm[rows, :J] = p

    def __call__(self, obs):
        if not self.cfg.active:
            return obs
        joint_obs, foot_obs, joint_desc = obs.joint_obs, obs.foot_obs, obs.joint_desc
        if self.joint_drop.any():
            joint_obs = np.where(self.joint_drop[..., None], np.float32(self.missing), joint_obs).astype(np.float32)
        if self.foot_drop.any():
            foot_obs = np.where(self.foot_drop[..., None], np.float32(self.missing), foot_obs).astype(np.float32)
        if self.cfg.perturb:
            joint_desc = perturb_joint_descriptions(joint_desc, obs.joint_mask, self.bbox_min, self.bbox_size,
                                                    self.cfg.perturb)
        if self.cfg.shuffle_descriptions:
            joint_desc = np.take_along_axis(np.asarray(joint_desc), self.perm[..., None], axis=1)
        return obs._replace(joint_obs=joint_obs, foot_obs=foot_obs, joint_desc=joint_desc)
