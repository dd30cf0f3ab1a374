"""`urma add-robot` on real robots: detection, description values against MuJoCo's own
kinematics, MJX compilation, standing, determinism, atomic writes."""

from __future__ import annotations

import sys
from pathlib import Path

import mujoco
import numpy as np
import pytest

from clitools import run_cli
from urma_cli.main import main
from urma_cli.registry import load_model, load_robot, robot_names
from urma_cli.robot_records import RobotInfo
from urma_cli.yamlio import load_yaml

# name: (morphology, joints, feet, trunk)
EXPECTED = {
    "unitree_a1": ("quadruped", 12, ["FR_foot", "FL_foot", "RR_foot", "RL_foot"], "trunk"),
    "unitree_go1": ("quadruped", 12, ["FR_foot", "FL_foot", "RR_foot", "RL_foot"], "base"),
    "unitree_go2": ("quadruped", 12, ["FL_foot", "FR_foot", "RL_foot", "RR_foot"], "base"),
    "anymal_b": ("quadruped", 12, ["LF_FOOT", "RF_FOOT", "LH_FOOT", "RH_FOOT"], "base"),
    "anymal_c": ("quadruped", 12, ["LF_FOOT", "RF_FOOT", "LH_FOOT", "RH_FOOT"], "base_inertia"),
    "solo12": ("quadruped", 12, ["FL_FOOT", "FR_FOOT", "HL_FOOT", "HR_FOOT"], "base_link"),
    "hyq": ("quadruped", 12, ["lf_foot", "rf_foot", "lh_foot", "rh_foot"], "base_link"),
    "bolt": ("biped", 6, ["FL_FOOT", "FR_FOOT"], "base_link"),
    "talos": ("humanoid", 24, ["left_sole_link", "right_sole_link"], "base_link"),
    "unitree_g1": ("humanoid", 23, ["left_ankle_roll_link", "right_ankle_roll_link"], "pelvis"),
}
KINEMATICS_ROBOTS = ["unitree_a1", "anymal_c", "solo12", "talos", "unitree_g1", "bolt"]




def nominal_data(robot):
    m = load_model(robot.model_path)
    d = mujoco.MjData(m)
    d.qpos[2] = robot.info.nominal_height
    d.qpos[7:] = robot.nominal_qpos
    mujoco.mj_forward(m, d)
    return m, d


@pytest.mark.parametrize("name", sorted(EXPECTED))
def test_detection_registry(name):
    """Morphology, joints, feet and trunk as detected and stored for the registry robots."""
    from urma_cli.onboarding.pipeline import AddRobotOptions, nominal_pose, resolve_source
    from urma_cli.onboarding.structure import build
    from urma_cli.onboarding.urdf import read_urdf
    from urma_cli.onboarding.xmlsafe import read_xml

    morph, nj, feet, trunk = EXPECTED[name]
    r = load_robot(name)
    assert (r.morphology, len(r.joints), [f.name for f in r.feet], r.info.trunk) == (morph, nj, feet, trunk)
    # detection run again from the source (no files written): same answer
    cmd = r.info.source.command.split()
    fix = cmd[cmd.index("--fix") + 1].strip("'").split(",") if "--fix" in cmd else []
    file, _ = resolve_source(r.info.source.file)
    src = read_urdf(file, read_xml(file))
    nominal, _ = nominal_pose(src, AddRobotOptions(path=str(file)), [])
    st = build(src, nominal, fix, None, None, None)
    assert st.morphology == morph and st.trunk == trunk
    assert [f.name for f in st.feet] == feet and [j.name for j in st.joints] == r.joints


@pytest.mark.parametrize("name", KINEMATICS_ROBOTS)
def test_description_matches_mujoco(name):
    """Joint positions/axes and foot positions of description.yaml (Pinocchio) against MuJoCo's
    xanchor/xaxis/geom_xpos at the nominal pose, in the trunk frame."""
    r = load_robot(name)
    m, d = nominal_data(r)
    tb = m.body(r.info.trunk).id
    R, p = d.xmat[tb].reshape(3, 3), d.xpos[tb]
    desc = {j.name: j for j in r.description.joints}
    assert list(desc) == r.joints
    for jn in r.joints:
        jid = m.joint(jn).id
        np.testing.assert_allclose(desc[jn].position, R.T @ (d.xanchor[jid] - p), atol=2e-5, err_msg=jn)
        np.testing.assert_allclose(desc[jn].axis, R.T @ d.xaxis[jid], atol=2e-5, err_msg=jn)
        assert desc[jn].range == pytest.approx(list(m.jnt_range[jid]), abs=1e-5)
        assert desc[jn].armature == pytest.approx(m.dof_armature[m.jnt_dofadr[jid]], abs=1e-9)
        assert desc[jn].armature > 0
    # child_joints: controlled joints whose nearest controlled ancestor is this joint
    for jn in r.joints:
        jid = m.joint(jn).id
        count = 0
        for other in r.joints:
            b = m.body_parentid[m.jnt_bodyid[m.joint(other).id]]
            while b > 0 and m.body_jntnum[b] == 0:
                b = m.body_parentid[b]
            if b > 0 and m.body_jntadr[b] == jid:
                count += 1
        assert desc[jn].child_joints == count, jn
    for f, fd in zip(r.feet, r.description.feet):
        gid = m.geom(f.geom).id
        np.testing.assert_allclose(fd.position, R.T @ (d.geom_xpos[gid] - p), atol=2e-5, err_msg=f.name)
    assert r.mass == pytest.approx(float(m.body_subtreemass[1]), rel=1e-5)
    lo, hi = np.asarray(r.description.bbox.min), np.asarray(r.description.bbox.max)
    np.testing.assert_allclose(r.size, hi - lo, atol=1e-5)
    # the lowest point of the bounding box is the floor: feet touch it in the nominal pose
    assert lo[2] == pytest.approx(-r.info.nominal_height, abs=2e-3)


@pytest.mark.parametrize("name", KINEMATICS_ROBOTS)
def test_model_contract(name):
    """Actuators, gains, limits, contact filtering and primitive collisions of model.xml."""
    r = load_robot(name)
    m = load_model(r.model_path)
    assert m.opt.timestep == pytest.approx(0.005)
    assert m.opt.integrator == mujoco.mjtIntegrator.mjINT_IMPLICITFAST
    assert m.jnt_type[0] == mujoco.mjtJoint.mjJNT_FREE and m.njnt == len(r.joints) + 1
    assert [m.joint(i).name for i in range(1, m.njnt)] == r.joints  # qpos order
    assert [m.actuator(i).name for i in range(m.nu)] == r.joints
    desc = {j.name: j for j in r.description.joints}
    for i, jn in enumerate(r.joints):
        assert m.actuator_trnid[i, 0] == m.joint(jn).id
        assert m.actuator_gainprm[i, 0] == pytest.approx(r.control.kp)
        assert -m.actuator_biasprm[i, 2] == pytest.approx(r.control.kd)
        assert list(m.actuator_forcerange[i]) == pytest.approx([-desc[jn].torque_limit, desc[jn].torque_limit],
                                                               rel=1e-5)
        assert list(m.actuator_ctrlrange[i]) == pytest.approx(desc[jn].range, abs=1e-5)
    floor = m.geom("floor").id
    assert (m.geom_contype[floor], m.geom_conaffinity[floor]) == (1, 0)
    allowed = {mujoco.mjtGeom.mjGEOM_SPHERE, mujoco.mjtGeom.mjGEOM_CAPSULE, mujoco.mjtGeom.mjGEOM_BOX}
    for g in range(m.ngeom):
        if g == floor:
            continue
        assert int(m.geom_type[g]) in {int(t) for t in allowed}
        assert (m.geom_contype[g], m.geom_conaffinity[g]) == (0, 1)
    for f in r.feet:
        assert m.geom_bodyid[m.geom(f.geom).id] == m.body(f.body).id
    text = r.model_path.read_text()
    assert 'file="/' not in text and "/work/" not in text


def test_mjx_put_model_all_registry_robots():
    import contextlib
    import io

    with contextlib.redirect_stdout(io.StringIO()):
        from mujoco import mjx
    for name in robot_names():
        r = load_robot(name)
        if (r.info.source.file if r.info.source else "").startswith("package://"):
            mjx.put_model(load_model(r.model_path))


def test_visual_meshes_resolve():
    """Visual meshes stay package:// references; visual=True resolves and compiles them."""
    r = load_robot("solo12")
    text = r.model_path.read_text()
    assert 'file="package://solo_description/meshes/' in text
    mv = load_model(r.model_path, visual=True)
    m = load_model(r.model_path, visual=False)
    assert mv.nmesh > 0 and m.nmesh == 0
    vis = [g for g in range(mv.ngeom) if mv.geom_type[g] == mujoco.mjtGeom.mjGEOM_MESH]
    assert vis and all(mv.geom_group[g] == 2 and mv.geom_contype[g] == 0 and mv.geom_conaffinity[g] == 0 for g in vis)
    assert mv.body_subtreemass[1] == pytest.approx(m.body_subtreemass[1])


def hold(model_path: Path, info: RobotInfo, seconds: float = 1.0):
    m = load_model(model_path)
    d = mujoco.MjData(m)
    q0 = np.array([info.nominal_pose[j] for j in info.joints])
    d.qpos[7:] = q0
    d.ctrl[:] = q0
    mujoco.mj_forward(m, d)
    h0 = d.qpos[2]
    mujoco.mj_step(m, d, nstep=int(seconds / m.opt.timestep))
    tilt = np.degrees(np.arccos(np.clip(d.xmat[1].reshape(3, 3)[2, 2], -1.0, 1.0)))
    return h0, d.qpos[2], tilt


@pytest.mark.parametrize("name", ["unitree_a1", "unitree_go2", "anymal_b", "anymal_c", "solo12", "hyq"])
def test_registry_quadrupeds_stand(name):
    r = load_robot(name)
    h0, h, tilt = hold(r.model_path, r.info)
    assert h0 == pytest.approx(r.info.nominal_height, abs=2e-3)
    assert h > 0.6 * h0 and tilt < 15, (h0, h, tilt)
    assert r.info.can_stand is True


def test_bolt_com_centred_over_its_point_feet():
    """Bolt's SRDF pose leaves the CoM ~19 mm behind its point feet; onboarding turns the hip
    pitch joints so that the CoM is over the support line, and then the robot holds its pose."""
    from urma_cli.check import compute_feedforward
    from urma_cli.onboarding.pose import find_srdf, read_group_state

    r = load_robot("bolt")
    assert "CoM over the support" in r.info.source.pose
    file, _ = _resolve("package://bolt_description/robots/bolt.urdf")
    _, srdf = read_group_state(find_srdf(file), None)
    for j in ("FL_HFE", "FR_HFE"):
        assert 0.80 < r.info.nominal_pose[j] < 0.90 and r.info.nominal_pose[j] != srdf[j]
    for j in ("FL_HAA", "FL_KFE", "FR_HAA", "FR_KFE"):  # only the hip pitch joints move
        assert r.info.nominal_pose[j] == pytest.approx(srdf[j], abs=1e-5)
    ff = compute_feedforward(r, load_model(r.model_path))
    assert not ff.reasons, ff.reasons  # vertical foot forces can carry the weight
    h0, h, tilt = hold(r.model_path, r.info)
    assert h > 0.8 * h0 and tilt < 10  # holds for a second ...
    # ... but two point feet are a line support: urma check's 10 s hold sees it tip over
    assert r.info.can_stand is False and "point feet cannot balance statically" in r.info.stand_note
    assert r.info.stand_note.startswith("fails urma check's 10 s hold (trunk sank")


def test_com_centring_is_generic():
    """The centring acts on any point-foot robot whose CoM is off the support (a Solo12 leaning
    forward), on its hip pitch joints only, and leaves a centred robot alone."""
    from urma_cli.onboarding.balance import centre_com, hip_pitch_joints, hull_distance
    from urma_cli.onboarding.models import structure_pinocchio
    from urma_cli.onboarding.pipeline import AddRobotOptions, nominal_pose
    from urma_cli.onboarding.structure import build

    assert hull_distance(np.zeros(2), np.array([[1.0, 1], [1, -1], [-1, 1], [-1, -1]])) == 0.0
    assert hull_distance(np.array([0.0, 0.3]), np.array([[0.1, 0], [0.1, 1e-9]])) == pytest.approx(0.316, abs=1e-3)
    src = _source("package://solo_description/robots/solo12.urdf")
    q, _ = nominal_pose(src, AddRobotOptions(path=""), [])
    st = build(src, q, [], None, None, None)
    assert sorted(hip_pitch_joints(st)) == ["FL_HFE", "FR_HFE", "HL_HFE", "HR_HFE"]
    here = Path(".")
    assert centre_com(structure_pinocchio("solo12", st, here), st) is None  # the standing pose is already balanced
    # Bolt (two point feet): the SRDF pose with the hips offset either way is brought back
    src = _source("package://bolt_description/robots/bolt.urdf")
    q, _ = nominal_pose(src, AddRobotOptions(path=""), [])
    results = {}
    for off in (-0.15, 0.15):
        q2 = {**q, "FL_HFE": q["FL_HFE"] + off, "FR_HFE": q["FR_HFE"] + off}
        st2 = build(src, q2, [], None, None, None)
        results[off] = centre_com(structure_pinocchio("bolt", st2, here), st2)
    for _off, c in results.items():
        assert c is not None and set(c.joints) == {"FL_HFE", "FR_HFE"}
        assert c.after < c.before and c.after <= 0.002
    # the two answers land on the same hip angle, whatever the starting offset
    assert results[-0.15].joints["FL_HFE"] == pytest.approx(results[0.15].joints["FL_HFE"], abs=0.015)
    assert results[-0.15].delta > 0 > results[0.15].delta


def _resolve(uri):
    from urma_cli.onboarding.pipeline import resolve_source

    return resolve_source(uri)


@pytest.fixture(scope="module")
def solo8(tmp_path_factory):
    """solo.urdf (8 dof, not in the registry) onboarded twice into two temporary folders."""
    outs = []
    mp = pytest.MonkeyPatch()
    for k in range(2):
        out = tmp_path_factory.mktemp(f"solo8_{k}")
        mp.setattr(sys, "argv", ["urma", "add-robot", "package://solo_description/robots/solo.urdf",
                                 "--name", "solo8", "--out", str(out)])
        try:
            main()
        except SystemExit as exc:
            assert not exc.code, f"add-robot exited {exc.code}"
        outs.append(out / "solo8")
    mp.undo()
    return outs


def test_new_robot_compiles_and_stands(solo8):
    path = solo8[0]
    r = load_robot(path)
    assert r.morphology == "quadruped" and len(r.joints) == 8 and len(r.feet) == 4
    assert r.info.source.pose.endswith("#standing")
    assert r.info.source.command == ("urma add-robot package://solo_description/robots/solo.urdf --name solo8")
    m = load_model(r.model_path)
    assert m.nu == 8
    h0, h, tilt = hold(r.model_path, r.info)
    assert h > 0.8 * h0 and tilt < 10, (h0, h, tilt)
    assert sorted(p.name for p in path.iterdir()) == sorted(
        ["model.xml", "robot.yaml", "description.yaml", "control.yaml", "rewards.yaml", "randomization.yaml"])
    assert not [p for p in path.parent.iterdir() if p.name.startswith(".")], "temporary folder left behind"


def test_deterministic(solo8):
    a, b = solo8
    for f in sorted(p.name for p in a.iterdir()):
        assert (a / f).read_bytes() == (b / f).read_bytes(), f


def test_force_overwrites(solo8, monkeypatch, capsys, tmp_path):
    out = solo8[1].parent
    (solo8[1] / "stale.txt").write_text("old")
    code, _, err = run_cli(["add-robot", "package://solo_description/robots/solo.urdf", "--name", "solo8",
                            "--out", str(out), "--force", "--kp", "3", "--like", "unitree_go1"], monkeypatch, capsys)
    assert code == 0, err
    assert not (solo8[1] / "stale.txt").exists()
    assert load_yaml(solo8[1] / "control.yaml")["kp"] == 3.0
    assert load_yaml(solo8[1] / "rewards.yaml")["scaffolded_from"] == "unitree_go1"
    assert "--like unitree_go1" in load_yaml(solo8[1] / "robot.yaml")["source"]["command"]
    assert load_model(solo8[1] / "model.xml").actuator_gainprm[0, 0] == pytest.approx(3.0)


def test_fix_locks_joints_at_nominal():
    """talos: --fix removes the joints from the model and bakes their nominal value in."""
    r = load_robot("talos")
    locked = r.info.locked
    assert len(locked) == 8 and all(not set(locked) & set(r.joints) for _ in [0])
    m = load_model(r.model_path)
    names = {m.joint(i).name for i in range(m.njnt)}
    assert not names & set(locked)


def test_repairs_recorded():
    """iCub's URDF has zero inertias on the right leg: repaired and said so in robot.yaml."""
    info = load_robot("icub").info
    assert any("r_upper_leg" in rep and "inertia" in rep for rep in info.repairs)


def test_mjcf_input_roundtrip(tmp_path, monkeypatch, capsys):
    """An MJCF source (the registry's own A1 model plus a 'home' keyframe at the nominal pose)
    gives the same joints, feet and description as the URDF it came from."""
    r = load_robot("unitree_a1")
    q = [0, 0, r.info.nominal_height, 1, 0, 0, 0, *r.nominal_qpos]
    text = r.model_path.read_text().replace(
        "</actuator>", f'</actuator>\n  <keyframe><key name="home" qpos="{" ".join(map(str, q))}"/></keyframe>')
    src = tmp_path / "a1_key.xml"
    src.write_text(text)
    code, _, err = run_cli(["add-robot", str(src), "--name", "a1_mjcf", "--out", str(tmp_path / "out")],
                           monkeypatch, capsys)
    assert code == 0, err
    b = load_robot(tmp_path / "out" / "a1_mjcf")
    assert b.info.source.format == "mjcf" and b.info.source.pose == "keyframe home"
    assert b.joints == r.joints and [f.name for f in b.feet] == [f.name for f in r.feet]
    assert b.morphology == "quadruped" and b.mass == pytest.approx(r.mass, rel=1e-5)
    np.testing.assert_allclose(b.size, r.size, atol=1e-4)
    for ja, jb in zip(r.description.joints, b.description.joints):
        np.testing.assert_allclose(ja.position, jb.position, atol=1e-5)
        np.testing.assert_allclose(ja.axis, jb.axis, atol=1e-5)
        assert ja.child_joints == jb.child_joints
    for fa, fb in zip(r.description.feet, b.description.feet):
        np.testing.assert_allclose(fa.position, fb.position, atol=1e-5)
    assert b.info.can_stand is True


def _source(uri: str):
    from urma_cli.onboarding.pipeline import resolve_source
    from urma_cli.onboarding.urdf import read_urdf
    from urma_cli.onboarding.xmlsafe import read_xml

    file, _ = resolve_source(uri)
    return read_urdf(file, read_xml(file))


def test_overrides_feet_morphology_pose():
    """--feet / --morphology / --pose / --srdf reach the detection (no files written)."""
    from urma_cli.errors import UrmaError
    from urma_cli.onboarding.pipeline import AddRobotOptions, nominal_pose
    from urma_cli.onboarding.structure import build

    src = _source("package://hyq_description/robots/hyq_no_sensors.urdf")
    q_std, pose_std = nominal_pose(src, AddRobotOptions(path=""), [])
    q_str, pose_str = nominal_pose(src, AddRobotOptions(path="", pose="straight_standing"), [])
    assert pose_std.endswith("#standing") and pose_str.endswith("#straight_standing") and q_std != q_str
    h_std = build(src, q_std, [], None, None, None).nominal_height
    h_str = build(src, q_str, [], None, None, None).nominal_height
    assert h_str > h_std  # straight legs stand taller
    st = build(src, q_std, [], ["lf_foot", "rf_foot"], None, "biped")
    assert [f.name for f in st.feet] == ["lf_foot", "rf_foot"] and st.morphology == "biped"
    with pytest.raises(UrmaError, match="no group_state 'flying'"):
        nominal_pose(src, AddRobotOptions(path="", pose="flying"), [])
    with pytest.raises(UrmaError, match="unknown link"):
        build(src, q_std, [], ["nope"], None, None)
    with pytest.raises(UrmaError, match="matches no movable joint"):
        build(src, q_std, ["nothing_*"], None, None, None)


def test_quadruped_with_arm_is_a_quadruped():
    """ANYmal with a Kinova arm: the arm is not a leg (its end is far above the floor)."""
    from urma_cli.onboarding.pipeline import AddRobotOptions, nominal_pose
    from urma_cli.onboarding.structure import build

    src = _source("package://anymal_b_simple_description/robots/anymal-kinova.urdf")
    q, pose = nominal_pose(src, AddRobotOptions(path=""), [])
    st = build(src, q, [], None, None, None)
    assert pose.endswith("#standing_with_arm_up")
    assert st.morphology == "quadruped" and len(st.feet) == 4 and len(st.joints) == 18


def test_romeo_stands_once_add_robot_raised_its_gains():
    """Romeo is not in the paper's table: its gains are scaffolded, so when urma check's hold
    fails at them add-robot tries higher ones; at 2x (kp 182 > m g h_com / 2 = 132 per ankle)
    the hold passes, and robot.yaml, control.yaml and model.xml say so."""
    r = load_robot("romeo")
    assert r.info.can_stand is True and r.info.stand_note.endswith("with kp x2")
    assert any(n.startswith("kp raised x2 to") for n in r.info.notes)
    m = load_model(r.model_path)
    assert m.actuator_gainprm[0, 0] == pytest.approx(r.control.kp) and r.control.kp > 132


@pytest.mark.parametrize("name", ["talos", "unitree_g1", "icub"])
def test_humanoid_models_stand_with_stiff_pd(name):
    """The humanoids fall at the paper's gains (kp below m·g·h: they need the policy, so
    can_stand is false), but their models -- soles, masses, pose -- hold with 10x stiffer PD."""
    r = load_robot(name)
    assert r.info.can_stand is False and "10x stiffer PD" in r.info.stand_note
    # the computed reason: the ankles' gravity stiffness m g h_com against kp
    note = r.info.stand_note
    assert "inverted pendulum over the ankles" in note and f"kp is {r.control.kp:g}" in note
    need = float(note.split("m g h_com = ")[1].split(" = ")[1].split(" N")[0])
    assert need / 2 > r.control.kp
    m0, d0 = nominal_data(r)  # MuJoCo's own CoM height at the nominal pose
    assert need == pytest.approx(r.mass * 9.81 * d0.subtree_com[1][2], rel=0.01)
    m = load_model(r.model_path)
    m.actuator_gainprm[:, 0] *= 10
    m.actuator_biasprm[:, 1:3] *= 10
    m.actuator_forcelimited[:] = 0
    d = mujoco.MjData(m)
    d.qpos[7:] = r.nominal_qpos
    d.ctrl[:] = r.nominal_qpos
    mujoco.mj_forward(m, d)
    h0 = d.qpos[2]
    mujoco.mj_step(m, d, nstep=200)
    tilt = np.degrees(np.arccos(np.clip(d.xmat[1].reshape(3, 3)[2, 2], -1.0, 1.0)))
    assert d.qpos[2] > 0.9 * h0 and tilt < 15, (d.qpos[2], h0, tilt)


def test_stored_command_reproduces_registry_robot(tmp_path, monkeypatch, capsys):
    """robot.yaml source.command rebuilds the registry's unitree_a1 byte for byte (a paper robot:
    its scaffolded numbers do not depend on the rest of the registry)."""
    import shlex

    r = load_robot("unitree_a1")
    args = shlex.split(r.info.source.command)[1:]
    code, _, err = run_cli([*args, "--out", str(tmp_path), "--force"], monkeypatch, capsys)
    assert code == 0, err
    for f in sorted(p.name for p in r.path.iterdir()):
        assert (tmp_path / "unitree_a1" / f).read_bytes() == (r.path / f).read_bytes(), f


def test_registry_mix_and_fifth_humanoid():
    """The paper's mix: 9 quadrupeds, 1 biped, 5 humanoids, 1 hexapod (+ held-out honey_badger);
    simple_humanoid has legs and arms, an upright pose from sources/, its pelvis test geometry
    dropped (--no-collision) and a size from its joint anchors."""
    robots = [load_robot(n) for n in robot_names()]
    train = [r for r in robots if not r.info.held_out]
    count = {m: sum(r.morphology == m for r in train) for m in ("quadruped", "biped", "humanoid", "hexapod")}
    assert count == {"quadruped": 9, "biped": 1, "humanoid": 5, "hexapod": 1} and len(train) == 16
    assert [r.name for r in robots if r.info.held_out] == ["honey_badger"]
    h = load_robot("simple_humanoid")
    assert h.morphology == "humanoid" and len(h.joints) == 22
    assert any("ARM" in j for j in h.joints) and sum("LEG" in j for j in h.joints) == 12
    assert h.info.source.pose.startswith("simple_humanoid.srdf#standing")
    assert any("--no-collision" in n for n in h.info.notes)
    assert 1.0 < h.size[2] < 1.4 and h.size[1] < 0.6  # not the 2 m test box
    assert any("skeleton" in n for n in h.info.notes)  # capsules along the links instead
    m = load_model(h.model_path)
    body = [g for g in range(m.ngeom) if m.geom_bodyid[g] == m.body("BODY").id]
    assert body and all(m.geom_type[g] == mujoco.mjtGeom.mjGEOM_CAPSULE and m.geom_rbound[g] < 0.3 for g in body)


def test_no_collision_pattern_must_match(tmp_path):
    from urma_cli.errors import UrmaError
    from urma_cli.onboarding.pipeline import AddRobotOptions, add_robot

    with pytest.raises(UrmaError, match="--no-collision pattern 'nothing_\\*' matches no link"):
        add_robot(AddRobotOptions(path="package://solo_description/robots/solo.urdf", name="x",
                                  no_collision=["nothing_*"], out=str(tmp_path)))
    assert not list(tmp_path.iterdir())


def test_heuristic_leg_stance_laikago_passes_check(tmp_path):
    """laikago has no SRDF: the IK stance (urma_cli.onboarding.pose.leg_stance) bends the knees
    into their ranges so that the hold and zero-action checks pass (zero clipped into range
    left the calves at their limit and the robot fell)."""
    from urma_cli.check import CheckConfig, check_compile, check_hold, check_zero_action
    from urma_cli.onboarding.pipeline import AddRobotOptions, add_robot
    from urma_cli.onboarding.pose import RANGE_BAND, band

    res = add_robot(AddRobotOptions(path="package://laikago_description/urdf/laikago.urdf", name="laikago",
                                    out=str(tmp_path), check_mjx=False))
    r = load_robot(res.path)
    assert r.info.source.pose.startswith("heuristic: legs by IK"), r.info.source.pose
    assert r.info.can_stand is True
    desc = r.description
    for j in desc.joints:  # every joint inside the band of its range, the knees bent
        lo, hi = band(*j.range, RANGE_BAND + 1e-6)
        assert lo <= j.nominal <= hi, j.name
        if "calf" in j.name:
            assert j.nominal < -1.0, (j.name, j.nominal)
    for f in desc.feet:  # feet below the hips (the legs' first joints), about 0.82 of the stretch
        hip = next(j for j in desc.joints if j.name == f.name.replace("foot", "hip_joint"))
        assert abs(f.position[0] - hip.position[0]) < 0.01, f.name
    assert 0.35 < r.info.nominal_height < 0.45, r.info.nominal_height
    cfg = CheckConfig(seconds=2.0)
    comp, model = check_compile(r, cfg)
    assert comp.passed, comp.reasons
    hold = check_hold(r, model, cfg)
    assert hold.passed, hold.reasons
    zero = check_zero_action(r, model, cfg)
    assert zero.passed, zero.reasons
