"""The MJCF sources this project wrote itself (sources/*.xml): they compile in MuJoCo, MJX and
Pinocchio, match the paper's joint count, mass and bounding box, and stand under the paper's PD
gains at their ``home`` keyframe."""

from __future__ import annotations

import math
import sys
from pathlib import Path

import mujoco
import numpy as np
import pytest

from urma_cli.paths import sources_dir
from urma_cli.yamlio import load_yaml

ROOT = Path(__file__).resolve().parents[2]
PAPER = load_yaml(ROOT / "templates" / "paper_robots.yaml")["robots"]
ROBOTS = ["silver_badger", "hexapod", "honey_badger"]
N_FEET = {"silver_badger": 4, "hexapod": 6, "honey_badger": 4}


def source(name: str) -> Path:
    return sources_dir() / f"{name}.xml"


def home_qpos(model: mujoco.MjModel) -> np.ndarray:
    k = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_KEY, "home")
    assert k >= 0, "no keyframe named home"
    return model.key_qpos[k].copy()


def nominal_bbox(model: mujoco.MjModel) -> tuple[np.ndarray, np.ndarray]:
    """Exact bounding box of all (primitive) geoms at the home pose, in the trunk frame."""
    data = mujoco.MjData(model)
    data.qpos[:] = home_qpos(model)
    mujoco.mj_kinematics(model, data)
    trunk = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, "trunk")
    Rt, pt = data.xmat[trunk].reshape(3, 3), data.xpos[trunk]
    lo, hi = np.full(3, np.inf), np.full(3, -np.inf)
    for g in range(model.ngeom):
        R = Rt.T @ data.geom_xmat[g].reshape(3, 3)
        c = Rt.T @ (data.geom_xpos[g] - pt)
        s = model.geom_size[g]
        t = model.geom_type[g]
        if t == mujoco.mjtGeom.mjGEOM_SPHERE:
            ext = np.full(3, s[0])
        elif t == mujoco.mjtGeom.mjGEOM_CAPSULE:
            ext = np.abs(R[:, 2]) * s[1] + s[0]
        elif t == mujoco.mjtGeom.mjGEOM_BOX:
            ext = np.abs(R) @ s
        else:
            raise AssertionError(f"geom {g} is not a primitive (type {t})")
        lo, hi = np.minimum(lo, c - ext), np.maximum(hi, c + ext)
    return lo, hi


def pd_model(name: str) -> mujoco.MjModel:
    """The source with a floor and its motors turned into PD position actuators (paper kp, kd)."""
    spec = mujoco.MjSpec.from_file(str(source(name)))
    spec.worldbody.add_geom(name="floor", type=mujoco.mjtGeom.mjGEOM_PLANE, size=[5, 5, 0.1])
    kp, kd = PAPER[name]["kp"], PAPER[name]["kd"]
    for act in spec.actuators:
        lim = act.ctrlrange[1]
        act.set_to_position(kp=kp, kv=kd)
        act.ctrlrange = [-math.pi, math.pi]
        act.forcelimited = mujoco.mjtLimited.mjLIMITED_TRUE
        act.forcerange = [-lim, lim]
    return spec.compile()


def stand(name: str, seconds: float) -> dict:
    model = pd_model(name)
    data = mujoco.MjData(model)
    q0 = home_qpos(model)
    data.qpos[:] = q0
    data.ctrl[:] = q0[7:]
    mujoco.mj_forward(model, data)
    trunk = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, "trunk")
    floor = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, "floor")
    feet = {mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, g) for g in
            (model.geom(i).name for i in range(model.ngeom)) if g.endswith("_foot")}
    z0 = data.xpos[trunk][2]
    self_contacts = [c for c in data.contact[: data.ncon] if floor not in (c.geom1, c.geom2)]
    assert not self_contacts, f"{name}: self-collisions in the home pose"
    min_z, min_up, bad_contacts = np.inf, np.inf, set()
    for _ in range(int(round(seconds / model.opt.timestep))):
        mujoco.mj_step(model, data)
        min_z = min(min_z, data.xpos[trunk][2])
        min_up = min(min_up, data.xmat[trunk][8])  # z axis of the trunk . world z
        for c in data.contact[: data.ncon]:
            other = c.geom2 if c.geom1 == floor else c.geom1 if c.geom2 == floor else None
            if other is not None and other not in feet:
                bad_contacts.add(model.geom(other).name)
    return {"z0": z0, "min_z": min_z, "min_up": min_up, "bad_contacts": bad_contacts,
            "drift": float(np.linalg.norm(data.xpos[trunk][:2] - q0[:2])),
            "speed": float(np.linalg.norm(data.qvel[:6])), "feet": len(feet)}


@pytest.mark.parametrize("name", ROBOTS)
def test_compiles_everywhere(name):
    model = mujoco.MjModel.from_xml_path(str(source(name)))
    assert model.njnt == PAPER[name]["joints"] + 1 and model.jnt_type[0] == mujoco.mjtJoint.mjJNT_FREE
    assert model.nu == PAPER[name]["joints"]
    hinges = model.jnt_type[1:] == mujoco.mjtJoint.mjJNT_HINGE
    assert hinges.all() and model.jnt_limited[1:].all() and model.jnt_actfrclimited[1:].all()
    assert (model.dof_armature[6:] > 0).all() and (model.dof_damping[6:] > 0).all()
    from mujoco import mjx

    mjx.put_model(model)
    import pinocchio as pin

    pm = pin.buildModelFromMJCF(str(source(name)))
    assert pm.nv == 6 + PAPER[name]["joints"]
    assert pin.computeTotalMass(pm) == pytest.approx(float(model.body_subtreemass[1]))
    assert [pm.names[i] for i in range(2, pm.njoints)] == [model.joint(i).name for i in range(1, model.njnt)]
    # same forward kinematics at the home pose (Pinocchio's free flyer: xyz, quaternion x y z w)
    q0 = home_qpos(model)
    data = mujoco.MjData(model)
    data.qpos[:] = q0
    mujoco.mj_kinematics(model, data)
    pdata = pm.createData()
    pin.framesForwardKinematics(pm, pdata, np.concatenate([q0[:3], q0[4:7], q0[3:4], q0[7:]]))
    for b in range(1, model.nbody):
        fid = pm.getFrameId(model.body(b).name, pin.FrameType.BODY)
        np.testing.assert_allclose(pdata.oMf[fid].translation, data.xpos[b], atol=1e-9)
    # the feet: one body and one site per leg end
    bodies = [model.body(i).name for i in range(model.nbody)]
    sites = [model.site(i).name for i in range(model.nsite)]
    feet = [b for b in bodies if b.endswith("_foot")]
    assert len(feet) == N_FEET[name] and sorted(sites) == sorted(f + "_site" for f in feet)


@pytest.mark.parametrize("name", ROBOTS)
def test_mass_and_bbox_match_table(name):
    model = mujoco.MjModel.from_xml_path(str(source(name)))
    mass = float(model.body_subtreemass[1])
    assert mass == pytest.approx(PAPER[name]["mass"], rel=0.05)
    lo, hi = nominal_bbox(model)
    np.testing.assert_allclose(hi - lo, PAPER[name]["size"], rtol=0.05)


@pytest.mark.parametrize("name", ROBOTS)
def test_home_keyframe_touches_the_ground(name):
    model = pd_model(name)
    data = mujoco.MjData(model)
    data.qpos[:] = home_qpos(model)
    mujoco.mj_forward(model, data)
    lo = min(data.geom_xpos[i][2] - model.geom_rbound[i]
             for i in range(model.ngeom) if model.geom(i).name.endswith("_foot"))
    assert abs(lo) < 2e-3  # feet (spheres) touch z = 0


@pytest.mark.parametrize("name", ROBOTS)
def test_stands_under_pd(name):
    r = stand(name, 1.0)
    assert r["feet"] == N_FEET[name]
    assert not r["bad_contacts"], f"non-foot geoms touched the floor: {r['bad_contacts']}"
    assert r["min_z"] > 0.8 * r["z0"] and r["min_up"] > 0.97 and r["drift"] < 0.05
    assert r["speed"] < 0.05  # at rest after one second


def test_sources_are_the_generator_output():
    import importlib.util

    spec = importlib.util.spec_from_file_location("build_models", sources_dir() / "build_models.py")
    mod = importlib.util.module_from_spec(spec)
    sys.modules["build_models"] = mod  # dataclasses look their module up
    try:
        spec.loader.exec_module(mod)
    finally:
        del sys.modules["build_models"]
    for name in ROBOTS:
        for fname, text in mod.build(name).items():
            assert text == (sources_dir() / fname).read_text(), f"{fname} differs from sources/build_models.py"


@pytest.mark.parametrize("name", ROBOTS)
def test_srdf_standing_is_the_home_keyframe(name):
    from defusedxml import ElementTree

    model = mujoco.MjModel.from_xml_path(str(source(name)))
    root = ElementTree.parse(sources_dir() / f"{name}.srdf").getroot()
    states = root.findall("group_state")
    assert [s.get("name") for s in states] == ["standing"]
    pose = {j.get("name"): float(j.get("value")) for j in states[0].findall("joint")}
    assert list(pose) == [model.joint(i).name for i in range(1, model.njnt)]
    np.testing.assert_allclose(list(pose.values()), home_qpos(model)[7:], atol=1e-9)


VELOCITY = {"silver_badger": 15.0, "hexapod": 8.0, "honey_badger": 15.0}
MORPH = {"silver_badger": "quadruped", "hexapod": "hexapod", "honey_badger": "quadruped"}


@pytest.mark.parametrize("name", ROBOTS)
def test_onboarded_registry_robot(name):
    """The registry folder built from the source (scripts/build_registry.sh): nominal pose from
    the ``home`` keyframe (no --srdf, no --feet, no --morphology), velocity limits from the
    ``velocity_limit/<joint>`` custom numerics, the paper's gains, the flags of the paper."""
    from urma_cli.registry import load_model, load_robot

    r = load_robot(name)
    model = mujoco.MjModel.from_xml_path(str(source(name)))
    cmd = r.info.source.command
    assert "--feet" not in cmd and "--srdf" not in cmd and "--morphology" not in cmd
    assert r.info.source.pose == "keyframe home"
    np.testing.assert_allclose(r.nominal_qpos, home_qpos(model)[7:], atol=1e-6)
    assert r.morphology == MORPH[name] and len(r.feet) == N_FEET[name]
    assert sorted(f.name for f in r.feet) == sorted(model.body(i).name for i in range(model.nbody)
                                                          if model.body(i).name.endswith("_foot"))
    assert [j.velocity_limit for j in r.description.joints] == [VELOCITY[name]] * len(r.joints)
    assert r.info.foot_observations is (name != "silver_badger")
    assert r.info.held_out is (name == "honey_badger")
    assert (r.control.kp, r.control.kd, r.control.sigma_a) == (
        PAPER[name]["kp"], PAPER[name]["kd"], PAPER[name]["sigma_a"])
    assert load_model(r.model_path).nu == PAPER[name]["joints"]


def test_spine_does_not_hide_legs():
    """silver_badger's spine joint splits the trunk (front legs hang from the front half): foot
    detection still finds four legs, each foot the lowest leaf of its leg chain."""
    from urma_cli.onboarding.mjcf_in import read_mjcf
    from urma_cli.onboarding.pipeline import AddRobotOptions, nominal_pose
    from urma_cli.onboarding.structure import build

    src = read_mjcf(source("silver_badger"))
    q, pose = nominal_pose(src, AddRobotOptions(path=""), [])
    assert pose == "keyframe home"
    st = build(src, q, [], None, None, None)
    assert st.morphology == "quadruped"
    assert sorted(f.name for f in st.feet) == ["FL_foot", "FR_foot", "RL_foot", "RR_foot"]


def test_mjcf_velocity_limit_convention_and_bad_values(tmp_path):
    from urma_cli.errors import UrmaError
    from urma_cli.onboarding.mjcf_in import read_mjcf

    src = read_mjcf(source("hexapod"))
    assert {j.velocity for j in src.movable()} == {8.0}
    text = source("hexapod").read_text()
    bad = tmp_path / "bad.xml"
    bad.write_text(text.replace('name="velocity_limit/LF_coxa_yaw" data="8"',
                                'name="velocity_limit/LF_coxa_yaw" data="-1"'))
    with pytest.raises(UrmaError, match="one positive number"):
        read_mjcf(bad)
    bad.write_text(text.replace("velocity_limit/LF_coxa_yaw", "velocity_limit/no_such_joint"))
    with pytest.raises(UrmaError, match="names no joint"):
        read_mjcf(bad)


def test_body_with_several_named_geoms(tmp_path):
    """Several named collision geoms in one body (a foot with a toe and a heel) each become a
    welded leaf link; the reader used to crash comparing numpy arrays."""
    from urma_cli.onboarding.mjcf_in import read_mjcf

    text = source("honey_badger").read_text()
    head, tail = text.split('<geom name="FL_foot"', 1)
    line_end = tail.index("/>") + 2
    foot = '<geom name="FL_foot"' + tail[:line_end]
    heel = foot.replace('name="FL_foot"', 'name="FL_heel"')
    toe = foot.replace('name="FL_foot"', 'name="FL_toe"')
    f = tmp_path / "two_geoms.xml"
    f.write_text(head + foot + heel + toe + tail[line_end:])
    src = read_mjcf(f)
    for g in ("FL_foot", "FL_heel", "FL_toe"):
        assert g in src.links and len(src.links[g].shapes) == 1
    assert sum(1 for j in src.joints if j.name in ("FL_heel_weld", "FL_toe_weld")) == 2
