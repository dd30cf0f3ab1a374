"""The nominal pose: an SRDF ``group_state`` or a heuristic.

SRDF lookup (chosen here): ``--srdf FILE`` if given, else ``../srdf/<stem>.srdf`` beside the
model, else the SRDF in ``../srdf/`` whose name is the longest prefix of the model's stem
(``solo12`` → ``solo.srdf``, ``talos_reduced`` → ``talos.srdf``). Group state: ``--pose`` if
given, else the first of standing, half_sitting, straight_standing, default that exists,
else the file's first group_state.

Heuristic without SRDF: every joint at 0 clipped into its range (a joint whose range excludes
0 takes the range bound nearest to 0); this is the reference pose of most URDF exporters.
For robots with four or more legs (quadrupeds, hexapods) that pose is refined by
:func:`leg_stance`: a crouched, knee-bent stance solved by inverse kinematics (see there).
Robots with one to three legs (bipeds, humanoids) keep the zero pose: straight legs on flat
soles stand, and a bent-knee biped stance would need a coordinated ankle/hip pitch.
When the heuristic pose fails ``urma check``'s hold, add-robot tries the others
(:data:`ALT_FRACTIONS`, then the zero pose; :mod:`.pipeline`).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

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


# ----------------------------------------------------------------------- leg stance (IK)

# Foot depth below the hip / fully stretched depth. Measured (urma check, 5 s, add-robot from the
# source without SRDF): zero-action settled height ratio laikago 0.888 / 0.892 / 0.893 / 0.887 /
# 0.751 / 0.236 and a1 0.886 / 0.892 / 0.895 / 0.896 / 0.889 / 0.857 for 0.70 / 0.75 / 0.80 / 0.85 /
# 0.90 / 0.95 (all passed; laikago's legs fold under PD from 0.9 up): 0.82 sits in the flat optimum.
STANCE_FRACTION = 0.82
# The other IK stances add-robot tries when the first heuristic pose fails urma check's hold
# (pipeline docstring), in this order: more stretched (less knee torque for the same weight: a
# crouched stance's usual failure is a knee torque limit), then more crouched (a stretched leg
# near its singularity folds under PD; laikago's from 0.9 up, above). Both passed on laikago
# and a1 in the measurements above.
ALT_FRACTIONS = (0.9, 0.7)
RANGE_BAND = 0.85  # stance joints stay within 85 % of the range around its middle (T7 soft limit: 90 %)
MIN_LEGS = 4  # the IK stance is used for robots with this many feet or more


@dataclass
class Stance:
    joints: dict[str, float]  # every controlled joint -> new nominal value
    fraction: float  # foot depth / stretched depth actually used
    residual: float  # m, largest foot position error of the solution
    depth: dict[str, float]  # foot -> stretched depth below its hip (m)


def band(lower: float, upper: float, frac: float = RANGE_BAND) -> tuple[float, float]:
    """``frac`` of the range ``[lower, upper]`` around its middle."""
    mid, half = 0.5 * (lower + upper), 0.5 * (upper - lower)
    return mid - frac * half, mid + frac * half


def zero_in_band(lower: float, upper: float) -> float:
    """A non-leg joint's heuristic value: 0 when it lies inside the band, else the middle of the
    range when 0 is outside the range, else the band bound nearest to 0."""
    lo, hi = band(lower, upper)
    if lower > 0 or upper < 0:
        return 0.5 * (lower + upper)
    return float(np.clip(0.0, lo, hi))


def _leg_chains(st) -> list[tuple]:
    """(foot, [controlled hinge joints from the trunk down to the foot]) for every foot; a joint
    on the chains of several feet (a spine or waist) belongs to no leg."""
    chains = [(f, st.hinge_chain(f)) for f in st.feet]
    count: dict[str, int] = {}
    for _, chain in chains:
        for cj in chain:
            count[cj.name] = count.get(cj.name, 0) + 1
    return [(f, [cj for cj in chain if count[cj.name] == 1]) for f, chain in chains]


def _dls(pm, pd, q: np.ndarray, fid: int, local: np.ndarray, idx: list[int], vidx: list[int],
         target: np.ndarray, lo: np.ndarray, hi: np.ndarray, mid: np.ndarray,
         iters: int = 300, damping: float = 1e-2, pull: float = 0.05,
         max_step: float = 0.1) -> tuple[np.ndarray, float]:
    """Damped least squares on the leg's joints for the foot point (frame ``fid``, offset
    ``local``) to reach ``target`` (world = trunk frame), clipped into ``[lo, hi]`` every step
    (steps at most ``max_step`` rad); a small null-space pull (``pull``) to the middle of the
    ranges picks the solution nearest it."""
    import pinocchio as pin

    q = q.copy()
    err = np.inf
    for _ in range(iters):
        pin.forwardKinematics(pm, pd, q)
        pin.updateFramePlacements(pm, pd)
        M = pd.oMf[fid]
        p = M.act(local)
        e = target - p
        err = float(np.linalg.norm(e))
        if err < 1e-5:
            break
        J6 = pin.computeFrameJacobian(pm, pd, q, fid, pin.ReferenceFrame.LOCAL_WORLD_ALIGNED)
        J = J6[:3, vidx] - _skew(p - M.translation) @ J6[3:, vidx]
        free = np.ones(len(idx), bool)
        for _ in range(len(idx)):  # active set: a joint at a bound pushed outwards is held there
            Jf = J * free
            JJt = Jf @ Jf.T + damping ** 2 * np.eye(3)
            dq = Jf.T @ np.linalg.solve(JJt, e)
            N = np.diag(free.astype(float)) - Jf.T @ np.linalg.solve(JJt, Jf)
            dq += pull * N @ (mid - q[idx])
            out = free & (((q[idx] <= lo + 1e-9) & (dq < 0)) | ((q[idx] >= hi - 1e-9) & (dq > 0)))
            if not out.any():
                break
            free &= ~out
        big = np.max(np.abs(dq))
        if big > max_step:
            dq *= max_step / big
        q[idx] = np.clip(q[idx] + dq, lo, hi)
    return q, err


def _skew(v: np.ndarray) -> np.ndarray:
    return np.array([[0, -v[2], v[1]], [v[2], 0, -v[0]], [-v[1], v[0], 0]])


def leg_stance(pm, st, fraction: float | None = None) -> Stance | None:
    """The crouched stance of a many-legged robot without a reference pose.

    For every leg (the hinge joints on the chain trunk → foot, from :mod:`.structure`'s feet):
    the hip is the first leg joint; the target of the foot point is vertically below the hip in
    x, at the lateral position (trunk y) of the leg's second joint (the leg's built-in hip
    offset, so the abduction joint stays near 0), at ``fraction`` of the stretched depth below
    the hip. The stretched depth is measured: the same IK towards a point far below the hip.
    The IK (damped least squares, Pinocchio, on ``pm``: Pinocchio's model of the meshless
    model.xml written from ``st``, :func:`.models.structure_pinocchio`) keeps every leg joint
    within :data:`RANGE_BAND` of its range; it starts from
    both the current pose and the middle of the ranges and keeps the solution whose joint values
    are nearest to the middle (that picks the knee direction the limits allow). None when the
    robot has fewer than :data:`MIN_LEGS` feet or a foot cannot be found in the model.
    Joints in no leg get :func:`zero_in_band`. Returns the new value of every controlled joint.
    """
    import pinocchio as pin

    if len(st.feet) < MIN_LEGS:
        return None
    fraction = STANCE_FRACTION if fraction is None else float(fraction)
    pd = pm.createData()
    q0 = pin.neutral(pm)
    q0[:7] = [0, 0, 0, 0, 0, 0, 1]
    for cj in st.joints:
        if pm.existJointName(cj.name):
            jm = pm.joints[pm.getJointId(cj.name)]
            if jm.nq != 1:
                return None
            q0[jm.idx_q] = cj.nominal
    joints: dict[str, float] = {}
    residual, depth = 0.0, {}
    for foot, chain in _leg_chains(st):
        pin.forwardKinematics(pm, pd, q0)
        pin.updateFramePlacements(pm, pd)
        body = st.bodies[foot.body].name
        if len(chain) < 2 or not pm.existFrame(body) or not all(pm.existJointName(c.name) for c in chain):
            return None
        fid = pm.getFrameId(body)
        local = foot.geom.pose[:3, 3].copy()
        jids = [pm.getJointId(c.name) for c in chain]
        idx = [pm.joints[j].idx_q for j in jids]
        vidx = [pm.joints[j].idx_v for j in jids]
        lo, hi = np.array([band(c.lower, c.upper) for c in chain]).T
        mid = 0.5 * (lo + hi)
        hip = pd.oMi[jids[0]].translation.copy()
        y_leg = pd.oMi[jids[1]].translation[1]
        leg_len = _chain_length(pd, jids, fid, local)
        starts = [np.clip(q0[idx], lo, hi), mid]
        far = np.array([hip[0], y_leg, hip[2] - 2.0 * leg_len])
        stretched = min((_dls(pm, pd, _with(q0, idx, s), fid, local, idx, vidx, far, lo, hi, mid,
                              damping=0.05, pull=0.0)[0]
                         for s in starts), key=lambda q: _foot(pm, pd, q, fid, local)[2])
        d_max = hip[2] - _foot(pm, pd, stretched, fid, local)[2]
        if not d_max > 0:
            return None
        depth[foot.name] = float(d_max)
        target = np.array([hip[0], y_leg, hip[2] - fraction * d_max])
        best = None
        for s in starts:
            q, err = _dls(pm, pd, _with(q0, idx, s), fid, local, idx, vidx, target, lo, hi, mid)
            key = (round(err, 3), float(np.sum(((q[idx] - mid) / (hi - lo + 1e-9)) ** 2)))
            if best is None or key < best[0]:
                best = (key, q, err)
        _, q, err = best
        residual = max(residual, err)
        for c, k in zip(chain, idx):
            joints[c.name] = round(float(q[k]), 6)
    for cj in st.joints:  # joints in no leg (arm, spine, tail)
        if cj.name not in joints:
            joints[cj.name] = round(zero_in_band(cj.lower, cj.upper), 6)
    return Stance(joints=joints, fraction=fraction, residual=residual, depth=depth)


def _with(q0: np.ndarray, idx: list[int], vals: np.ndarray) -> np.ndarray:
    q = q0.copy()
    q[idx] = vals
    return q


def _foot(pm, pd, q: np.ndarray, fid: int, local: np.ndarray) -> np.ndarray:
    import pinocchio as pin

    pin.forwardKinematics(pm, pd, q)
    pin.updateFramePlacements(pm, pd)
    return pd.oMf[fid].act(local)


def _chain_length(pd, jids: list[int], fid: int, local: np.ndarray) -> float:
    """Sum of the distances hip → next joints → foot point (an upper bound of the reach)."""
    pts = [pd.oMi[j].translation for j in jids] + [pd.oMf[fid].act(local)]
    return float(sum(np.linalg.norm(b - a) for a, b in zip(pts, pts[1:])))
