"""Centre the centre of mass over the support of point-foot robots (nominal-pose adjustment).

A robot whose feet are all spheres (point contacts) can only carry its weight with vertical
forces when the projection of its centre of mass lies in the support: the convex hull of the
foot contact points (a segment for two feet, e.g. Bolt). When the source's pose (SRDF
group_state, keyframe) leaves the CoM more than ``TOLERANCE`` outside it, the hip pitch joints
are turned by one common angle ``delta`` (each with the sign of its axis along the trunk's y)
so that the CoM distance to the support is minimal; the swing moves the feet fore/aft under
the trunk, which stays level. Chosen here (SPEC is silent):

* hip pitch joint of a leg: the joint closest to the trunk on the chain to the foot whose axis
  in the trunk frame is within 25 deg of the trunk's y axis;
* ``delta`` in ``[-MAX_DELTA, MAX_DELTA]`` (0.3 rad), found by bounded scalar minimisation of
  ``distance(CoM_xy, hull) + 1e-3 m/rad * |delta|`` (the small term picks the smallest turn
  when a whole interval reaches the hull), joint ranges respected;
* CoM and foot frames from Pinocchio on the meshless model.xml (the same reader as
  ``urma check``'s feed-forward, :func:`urma_cli.physics.statics.pinocchio_model`).

Robots with a flat foot (box sole) or a CoM already inside the support are left unchanged.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .structure import Structure

TOLERANCE = 0.002  # m outside the support before the pose is adjusted
MAX_DELTA = 0.3  # rad
PITCH_AXIS_COS = float(np.cos(np.radians(25.0)))


@dataclass
class Centring:
    joints: dict[str, float]  # adjusted joint -> new nominal value
    delta: float  # rad, common turn (signed along +y of the trunk)
    before: float  # m, CoM distance outside the support
    after: float


def hull_distance(p: np.ndarray, pts: np.ndarray) -> float:
    """Distance from the 2-D point ``p`` to the convex hull of ``pts`` (0 inside)."""
    pts = np.asarray(pts, float)
    if len(pts) == 1:
        return float(np.linalg.norm(p - pts[0]))

    def seg(a, b):
        ab = b - a
        t = 0.0 if not ab @ ab > 0 else float(np.clip((p - a) @ ab / (ab @ ab), 0, 1))
        return float(np.linalg.norm(p - (a + t * ab)))

    if len(pts) >= 3:
        from scipy.spatial import ConvexHull, QhullError

        try:
            hull = ConvexHull(pts)
        except QhullError:  # collinear feet: the support is a segment
            hull = None
        if hull is not None:
            eq = hull.equations  # a x + b y + c <= 0 inside
            if np.all(eq[:, :2] @ p + eq[:, 2] <= 1e-12):
                return 0.0
            v = pts[hull.vertices]
            return min(seg(v[i], v[(i + 1) % len(v)]) for i in range(len(v)))
    # segment between the two most distant points
    d = np.linalg.norm(pts[:, None] - pts[None], axis=-1)
    i, j = np.unravel_index(np.argmax(d), d.shape)
    return seg(pts[i], pts[j])


def hip_pitch_joints(st: Structure) -> dict[str, float]:
    """{joint name: sign of its axis along trunk y} of the hip pitch joint of every leg."""
    out: dict[str, float] = {}
    for f in st.feet:
        for cj in st.hinge_chain(f):  # from the trunk down
            a = st.world[cj.body][:3, :3] @ (np.asarray(cj.axis, float) / np.linalg.norm(cj.axis))
            if abs(a[1]) >= PITCH_AXIS_COS:
                out[cj.name] = float(np.sign(a[1]))
                break
    return out


def centre_com(pm, st: Structure) -> Centring | None:
    """The hip-pitch adjustment of :mod:`this module <.balance>` for the robot whose Pinocchio
    model (of the meshless model.xml written from ``st``, :func:`.models.structure_pinocchio`) is
    ``pm``; None when nothing is to be done."""
    if not st.feet or any(f.geom.kind != "sphere" for f in st.feet):
        return None
    hips = hip_pitch_joints(st)
    if not hips:
        return None
    import pinocchio as pin
    from scipy.optimize import minimize_scalar

    pd = pm.createData()
    q0 = pin.neutral(pm)
    lo = {cj.name: cj.lower for cj in st.joints}
    hi = {cj.name: cj.upper for cj in st.joints}
    nominal = {cj.name: cj.nominal for cj in st.joints}
    feet = []
    for f in st.feet:
        body = st.bodies[f.body].name
        if not pm.existFrame(body):
            return None
        feet.append((pm.getFrameId(body), f.geom.pose[:3, 3].copy()))

    def q_of(delta: float) -> tuple[np.ndarray, dict[str, float]]:
        q = q0.copy()
        q[:7] = [0, 0, 0, 0, 0, 0, 1]
        vals = dict(nominal)
        for name, sgn in hips.items():
            vals[name] = float(np.clip(nominal[name] + sgn * delta, lo[name], hi[name]))
        for name, v in vals.items():
            if not pm.existJointName(name):
                continue
            jm = pm.joints[pm.getJointId(name)]
            if jm.nq == 2:
                q[jm.idx_q:jm.idx_q + 2] = [np.cos(v), np.sin(v)]
            else:
                q[jm.idx_q] = v
        return q, vals

    def outside(delta: float) -> float:
        q, _ = q_of(delta)
        com = pin.centerOfMass(pm, pd, q)
        pin.framesForwardKinematics(pm, pd, q)
        pts = np.array([(pd.oMf[fid].act(local))[:2] for fid, local in feet])
        return hull_distance(com[:2], pts)

    before = outside(0.0)
    if before <= TOLERANCE:
        return None
    res = minimize_scalar(lambda d: outside(d) + 1e-3 * abs(d), bounds=(-MAX_DELTA, MAX_DELTA),
                          method="bounded", options={"xatol": 1e-5})
    delta = round(float(res.x), 4)
    after = outside(delta)
    if after >= before:
        return None
    _, vals = q_of(delta)
    return Centring(joints={n: round(vals[n], 6) for n in hips}, delta=delta, before=before, after=after)
