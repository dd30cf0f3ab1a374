"""`urma add-robot` on robot files as people write them, built here from published numbers:
a MuJoCo Menagerie-style MJCF (scene.xml including the robot, meshdir, default classes,
childclass, degrees, keyframe, position/motor/general actuators, several hinges in one body,
sites as feet), a closed chain with passive ball and slide joints, and a URDF with mimic and
continuous joints. Each must onboard, and `urma check` on the result must give the verdict
add-robot printed (the same test, the same duration)."""

from __future__ import annotations

import math
from pathlib import Path

import mujoco
import numpy as np
import pytest

from clitools import run_cli
from mjcf_models import write_go2
from urma_cli.check import CheckConfig, check_robot
from urma_cli.paths import resolve_uri
from urma_cli.registry import load_model, load_robot

GO2_JOINTS = [f"{leg}_{j}_joint" for leg in ("FL", "FR", "RL", "RR") for j in ("hip", "thigh", "calf")]


def onboard(src: Path, out: Path, name: str, monkeypatch, capsys, *extra: str) -> tuple[Path, dict]:
    """`urma add-robot SRC --name NAME --out OUT --json`: the folder and the printed report."""
    import json

    code, stdout, err = run_cli(["add-robot", str(src), "--name", name, "--out", str(out), "--json", *extra],
                                monkeypatch, capsys)
    assert code == 0, err
    return out / name, json.loads(stdout)


def assert_same_verdict(folder: Path, report: dict) -> None:
    """`urma check` (default configuration) agrees with what add-robot printed and wrote."""
    robot = load_robot(folder)
    res = check_robot(robot, CheckConfig())
    assert robot.info.can_stand is report["can_stand"]
    assert res.passed is report["stand"]["check_passed"], (res.hold.reasons, res.zero_action.reasons)
    assert res.passed, (res.compile.reasons, res.hold.reasons, res.zero_action.reasons)
    if report["can_stand"]:
        assert res.hold.metrics["simulated_seconds"] == pytest.approx(10.0)
        assert res.hold.metrics["min_height_ratio"] == pytest.approx(report["stand"]["hold"]["min_height_ratio"])


@pytest.fixture(scope="module")
def go2_position(tmp_path_factory):
    """The Menagerie-layout Go2 with position actuators (inheritrange), onboarded once with
    `urma add-robot .../scene.xml` as a user would."""
    import contextlib
    import io
    import json
    import sys

    from urma_cli.main import main

    root = tmp_path_factory.mktemp("go2_position")
    scene = write_go2(root / "src", "position")
    mp = pytest.MonkeyPatch()
    mp.setattr(sys, "argv", ["urma", "add-robot", str(scene), "--name", "go2_menagerie", "--out",
                             str(root / "out"), "--json"])
    buf = io.StringIO()
    try:
        with contextlib.redirect_stdout(buf):
            main()
    except SystemExit as exc:
        assert not exc.code, f"add-robot exited {exc.code}"
    finally:
        mp.undo()
    return scene, root / "out" / "go2_menagerie", json.loads(buf.getvalue())


def test_menagerie_layout_onboards(go2_position):
    """meshdir="assets", <include>, classes, childclass, degrees, home keyframe and position
    actuators with inheritrange: read as MuJoCo reads them."""
    scene, folder, report = go2_position
    r = load_robot(folder)
    assert r.joints == GO2_JOINTS and [f.name for f in r.feet] == ["FL", "FR", "RL", "RR"]
    assert r.morphology == "quadruped" and r.info.trunk == "base"
    assert r.info.source.pose == "keyframe home"
    assert r.nominal_qpos == pytest.approx([0, 0.9, -1.8] * 4)
    desc = {j.name: j for j in r.description.joints}
    assert desc["FL_hip_joint"].range == pytest.approx([-math.radians(60), math.radians(60)], abs=1e-5)
    assert desc["FL_calf_joint"].range == pytest.approx([math.radians(-156), math.radians(-48)], abs=1e-5)
    assert desc["FL_thigh_joint"].torque_limit == pytest.approx(23.7)  # forcerange x gear
    assert desc["FL_calf_joint"].torque_limit == pytest.approx(45.43)
    assert desc["FL_hip_joint"].damping == pytest.approx(2.0)  # from the childclass default
    # the trunk mesh under meshdir became the trunk's collision box (0.3762 x 0.0935 x 0.114 m)
    m = load_model(r.model_path)
    trunk_geoms = [g for g in range(m.ngeom) if m.geom_bodyid[g] == m.body("base").id]
    assert any(np.allclose(sorted(m.geom_size[g]), sorted([0.1881, 0.04675, 0.057]), atol=1e-4) for g in trunk_geoms)


def test_menagerie_description_matches_source(go2_position):
    """Joint anchors/axes and feet of description.yaml equal MuJoCo's own kinematics of the
    source file at its home keyframe (trunk frame)."""
    scene, folder, _ = go2_position
    r = load_robot(folder)
    s = mujoco.MjModel.from_xml_path(str(scene))
    d = mujoco.MjData(s)
    mujoco.mj_resetDataKeyframe(s, d, 0)
    mujoco.mj_kinematics(s, d)
    tb = s.body("base").id
    R, p = d.xmat[tb].reshape(3, 3), d.xpos[tb]
    for j in r.description.joints:
        jid = s.joint(j.name).id
        np.testing.assert_allclose(j.position, R.T @ (d.xanchor[jid] - p), atol=2e-5, err_msg=j.name)
        np.testing.assert_allclose(j.axis, R.T @ d.xaxis[jid], atol=2e-5, err_msg=j.name)
    for f in r.description.feet:
        np.testing.assert_allclose(f.position, R.T @ (d.geom_xpos[s.geom(f.name).id] - p), atol=2e-5)


def test_menagerie_same_verdict(go2_position):
    _, folder, report = go2_position
    assert report["can_stand"] is True
    assert "urma check's 10 s hold" in load_robot(folder).info.stand_note
    assert_same_verdict(folder, report)


@pytest.mark.parametrize("actuators,merged", [("motor", True), ("general", False)])
def test_actuator_kinds_and_several_hinges_in_one_body(actuators, merged, tmp_path, monkeypatch, capsys):
    """motor / general actuators (torque limit = |ctrlrange| x gain x gear) and a body with two
    hinges (split into a chain through a massless link: one description per joint)."""
    scene = write_go2(tmp_path / "src", actuators, merged_hips=merged)
    folder, report = onboard(scene, tmp_path / "out", f"go2_{actuators}", monkeypatch, capsys)
    r = load_robot(folder)
    assert r.joints == GO2_JOINTS
    desc = {j.name: j for j in r.description.joints}
    assert desc["FR_hip_joint"].torque_limit == pytest.approx(23.7)
    assert desc["RR_calf_joint"].torque_limit == pytest.approx(45.43)
    if merged:
        assert any("has 2 joints: split" in n for n in report["notes"])
        m = load_model(r.model_path)
        link = m.body("FL_hip_joint_link").id  # the massless link between abduction and hip pitch
        assert m.body_mass[link] < 1e-3 and m.body_jntnum[link] == 1
        assert r.mass == pytest.approx(float(m.body_subtreemass[1]), rel=1e-6)
        # abduction anchor at the hip, hip pitch anchor 0.0955 m outwards
        np.testing.assert_allclose(desc["FL_hip_joint"].position[:2], [0.1934, 0.0465], atol=1e-4)
        np.testing.assert_allclose(desc["FL_thigh_joint"].position[1], 0.0465 + 0.0955, atol=1e-4)
        assert desc["FL_hip_joint"].child_joints == 1
    assert_same_verdict(folder, report)


def test_sites_as_feet(tmp_path, monkeypatch, capsys):
    """--feet naming MJCF sites: each site becomes the foot (a sphere of the site's size)."""
    scene = write_go2(tmp_path / "src", "position", site_feet=True)
    feet = "FL_foot,FR_foot,RL_foot,RR_foot"
    folder, report = onboard(scene, tmp_path / "out", "go2_sites", monkeypatch, capsys, "--feet", feet)
    r = load_robot(folder)
    assert [f.name for f in r.feet] == feet.split(",")
    m = load_model(r.model_path)
    for f in r.feet:
        g = m.geom(f.geom).id
        assert m.geom_type[g] == mujoco.mjtGeom.mjGEOM_SPHERE and m.geom_size[g][0] == pytest.approx(0.022)
    assert report["can_stand"] is True


def test_closed_chain_with_passive_ball_and_slide(tmp_path, monkeypatch, capsys):
    """Per leg a damper strut (passive ball + slide joint) whose end a connect equality pins to
    the calf, legs written bent with joint refs (the Cassie kind of model): the passive joints
    and the constraints stay in the simulation; only the 12 actuated joints are controlled,
    observed and described; joint coordinates stay the source's despite the refs."""
    scene = write_go2(tmp_path / "src", "position", struts=True)
    folder, report = onboard(scene, tmp_path / "out", "go2_struts", monkeypatch, capsys)
    r = load_robot(folder)
    assert r.joints == GO2_JOINTS and [j.name for j in r.description.joints] == GO2_JOINTS
    assert r.nominal_qpos == pytest.approx([0, 0.9, -1.8] * 4)
    m = load_model(r.model_path)
    assert m.nu == 12 and m.neq == 4
    assert all(m.eq_type[e] == mujoco.mjtEq.mjEQ_CONNECT for e in range(m.neq))
    assert m.jnt_type[m.joint("FL_strut_ball").id] == mujoco.mjtJoint.mjJNT_BALL
    assert m.jnt_type[m.joint("FL_strut_slide").id] == mujoco.mjtJoint.mjJNT_SLIDE
    assert any("stay passive" in n for n in report["notes"])
    # at the nominal pose the loops are closed
    from urma_cli.check import robot_stance
    from urma_cli.physics.stance import nominal_qpos

    d = mujoco.MjData(m)
    d.qpos[:] = nominal_qpos(m, robot_stance(r))
    mujoco.mj_forward(m, d)
    eq_rows = d.efc_type == mujoco.mjtConstraint.mjCNSTR_EQUALITY
    assert np.abs(d.efc_pos[eq_rows]).max() < 1e-5
    assert_same_verdict(folder, report)


def test_mimic_and_continuous_joints(tmp_path, monkeypatch, capsys):
    """URDF <mimic>: a passive joint coupled by a joint equality (no actuator, not described);
    continuous: no range in model.xml, a note in the report."""
    text = resolve_uri("package://a1_description/urdf/a1.urdf").read_text()
    inertial = ('<inertial><origin xyz="0 0 0"/><mass value="0.2"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" '
                'ixy="0" ixz="0" iyz="0"/></inertial>')
    box = '<collision><origin xyz="-0.05 0 0"/><geometry><box size="0.1 0.02 0.02"/></geometry></collision>'
    extra = f"""
<link name="tail1">{inertial}{box}</link><link name="tail2">{inertial}{box}</link>
<link name="lidar">{inertial}<collision><geometry><cylinder radius="0.03" length="0.04"/></geometry></collision></link>
<joint name="tail1_joint" type="revolute"><parent link="trunk"/><child link="tail1"/><origin xyz="-0.2 0 0.05"/>
  <axis xyz="0 1 0"/><limit lower="-0.5" upper="0.5" effort="5" velocity="10"/></joint>
<joint name="tail2_joint" type="revolute"><parent link="tail1"/><child link="tail2"/><origin xyz="-0.1 0 0"/>
  <axis xyz="0 1 0"/><limit lower="-0.5" upper="0.5" effort="5" velocity="10"/>
  <mimic joint="tail1_joint" multiplier="0.5" offset="0.1"/></joint>
<joint name="lidar_joint" type="continuous"><parent link="trunk"/><child link="lidar"/><origin xyz="0.1 0 0.08"/>
  <axis xyz="0 0 1"/><limit effort="1" velocity="20"/></joint>
</robot>"""
    src = tmp_path / "a1_tail.urdf"
    src.write_text(text.replace("</robot>", extra))
    folder, report = onboard(src, tmp_path / "out", "a1_tail", monkeypatch, capsys)
    r = load_robot(folder)
    assert "tail2_joint" not in r.joints and {"tail1_joint", "lidar_joint"} <= set(r.joints)
    assert "tail2_joint" not in {j.name for j in r.description.joints}
    assert r.info.nominal_pose["tail1_joint"] == pytest.approx(0.0)
    m = load_model(r.model_path)
    assert m.nu == len(r.joints) == 14
    tail2, lidar = m.joint("tail2_joint").id, m.joint("lidar_joint").id
    assert not any(m.actuator_trnid[a, 0] == tail2 for a in range(m.nu))
    assert not m.jnt_limited[lidar] and not m.actuator_ctrllimited[m.actuator("lidar_joint").id]
    assert any("continuous joint(s) lidar_joint" in n and "not a foot" in n for n in report["notes"])
    assert m.neq == 1 and m.eq_type[0] == mujoco.mjtEq.mjEQ_JOINT
    # the coupling holds in simulation: q_tail2 = 0.1 + 0.5 q_tail1 after moving the tail
    d = mujoco.MjData(m)
    from urma_cli.check import robot_stance
    from urma_cli.physics.stance import nominal_qpos

    d.qpos[:] = nominal_qpos(m, robot_stance(r))
    assert d.qpos[m.jnt_qposadr[tail2]] == pytest.approx(0.1)  # starts coupled
    ctrl = np.array(r.nominal_qpos)
    ctrl[r.joints.index("tail1_joint")] = 0.4
    d.ctrl[:] = ctrl
    mujoco.mj_step(m, d, nstep=200)
    q1, q2 = d.qpos[m.jnt_qposadr[m.joint("tail1_joint").id]], d.qpos[m.jnt_qposadr[tail2]]
    assert q1 > 0.3 and q2 == pytest.approx(0.1 + 0.5 * q1, abs=5e-3)
    assert_same_verdict(folder, report)


def test_verdict_raises_gains_when_that_is_what_fails(tmp_path, monkeypatch, capsys):
    """A knee range ending 4 deg above the home pose: at the scaffolded kp the feed-forward
    target leaves ctrlrange and urma check's hold fails; add-robot raises kp (and kd) by the
    factor that brings it inside, records it, and urma check then passes on the same files."""
    scene = write_go2(tmp_path / "src", "position", knee_range=(-156, -99))
    folder, report = onboard(scene, tmp_path / "out", "go2_tight", monkeypatch, capsys)
    stand = report["stand"]
    assert report["can_stand"] is True and 1.0 < stand["kp_factor"] <= 4.0
    assert any(n.startswith(f"kp raised x{stand['kp_factor']:g}") for n in report["notes"])
    r = load_robot(folder)
    assert r.control.kp == pytest.approx(report["control"]["kp"])
    assert load_model(r.model_path).actuator_gainprm[0, 0] == pytest.approx(r.control.kp)
    assert f"with kp x{stand['kp_factor']:g}" in r.info.stand_note
    assert_same_verdict(folder, report)


def test_verdict_records_why_it_cannot_stand(tmp_path, monkeypatch, capsys):
    """2 deg of room: no gain up to 4x brings the target inside ctrlrange; can_stand: false with
    the check's own reason, the gains left as scaffolded, and urma check agrees."""
    scene = write_go2(tmp_path / "src", "position", knee_range=(-156, -101))
    folder, report = onboard(scene, tmp_path / "out", "go2_tighter", monkeypatch, capsys)
    r = load_robot(folder)
    assert report["can_stand"] is False and report["stand"]["kp_factor"] == 1.0
    assert r.info.stand_note.startswith("fails urma check's 10 s hold (feed-forward target outside ctrlrange")
    assert not any(n.startswith("kp raised x") for n in report["notes"])
    assert_same_verdict(folder, report)
    res = check_robot(r, CheckConfig())
    assert not res.can_stand and res.hold.metrics["simulated_seconds"] == pytest.approx(0.5)
