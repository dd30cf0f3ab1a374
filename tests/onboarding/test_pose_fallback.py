"""`urma add-robot` tries its other heuristic poses before recording `can_stand: false`.

The robot is the Menagerie-layout Go2 of `mjcf_models.write_go2` without its `home` keyframe
(so the nominal pose is add-robot's own heuristic: the IK leg stance) and with knee motors of a
few N m, the way a user's file with weak or mis-entered motors looks. The crouched first stance
(feet at 0.82 of the stretched depth) needs 5.06 N m at the knees; the more stretched one (0.9)
needs 4.38 N m. With 4.8 N m the first fails urma check's hold on the torque limit and the
second stands; with 4 N m every pose fails. `urma check` on the written folder agrees with the
report in both cases.
"""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest

from clitools import run_cli
from mjcf_models import write_go2
from urma_cli.check import CheckConfig, check_robot
from urma_cli.registry import load_robot
from urma_cli.yamlio import load_yaml

KNEE_LIMIT = 'forcerange="-45.43 45.43"'  # write_go2's knee motors (Menagerie go2.xml)


def go2(folder: Path, knee_torque: float, keyframe: bool = False) -> Path:
    """write_go2's scene.xml, the knee motors limited to ``knee_torque`` N m, without the
    keyframe unless ``keyframe``."""
    scene = write_go2(folder, "position")
    robot = scene.parent / "go2.xml"
    text = robot.read_text()
    assert text.count(KNEE_LIMIT) == 1
    text = text.replace(KNEE_LIMIT, f'forcerange="-{knee_torque:g} {knee_torque:g}"')
    if not keyframe:
        text, n = re.subn(r"<keyframe>.*?</keyframe>", "", text)
        assert n == 1
    robot.write_text(text)
    return scene


def onboard(scene: Path, out: Path, name: str, monkeypatch, capsys) -> tuple[Path, dict]:
    code, stdout, err = run_cli(["add-robot", str(scene), "--name", name, "--out", str(out), "--json"],
                                monkeypatch, capsys)
    assert code == 0, err
    return out / name, json.loads(stdout)


def check_agrees(folder: Path, report: dict) -> tuple[dict, object]:
    """`urma check` (default configuration) on the folder gives add-robot's verdict; returns
    (robot.yaml as written, the check)."""
    info = load_yaml(folder / "robot.yaml")
    res = check_robot(load_robot(folder), CheckConfig())
    assert info["can_stand"] is report["can_stand"] is res.can_stand
    assert res.passed, (res.compile.reasons, res.hold.reasons, res.zero_action.reasons)
    assert res.passed is report["stand"]["check_passed"]
    return info, res


def test_falls_at_the_first_ik_stance_stands_at_the_next(tmp_path, monkeypatch, capsys):
    folder, report = onboard(go2(tmp_path / "src", 4.8), tmp_path / "out", "go2_weak_knees", monkeypatch, capsys)
    assert report["can_stand"] is True
    assert report["stand"]["pose"] == "IK 0.9" and report["stand"]["poses_tried"] == ["IK 0.82"]
    info, res = check_agrees(folder, report)
    assert res.hold.metrics["simulated_seconds"] == pytest.approx(10.0)
    pose = info["source"]["pose"]
    assert pose == ("heuristic: legs by IK, feet below the hips at 0.9 of the stretched depth "
                    "(after IK 0.82 failed urma check)"), pose
    assert report["pose"] == pose
    note = info["stand_note"]
    assert note.startswith("holds the nominal pose in urma check's 10 s hold"), note
    assert re.search(r"other heuristic poses tried first: IK 0\.82 \(fails: feed-forward exceeds the torque "
                     r"limit \(\w\w_calf_joint: 5\.06 of 4\.8 N m\)\)$", note), note
    # the files are those of the 0.9 stance: the feed-forward the check computed fits 4.8 N m
    assert 0 < res.hold.metrics["torque_margin"] and res.hold.metrics["max_feedforward_torque"] < 4.8
    assert any("at 0.9 of the stretched depth" in n for n in info["notes"])
    assert not any("at 0.82 of the stretched depth" in n for n in info["notes"])
    desc = load_yaml(folder / "description.yaml")
    knees = [j["nominal"] for j in desc["joints"] if j["name"].endswith("calf_joint")]
    assert [info["nominal_pose"][j["name"]] for j in desc["joints"]] == pytest.approx(
        [j["nominal"] for j in desc["joints"]])
    assert all(-1.7 < k < -1.0 for k in knees), knees  # bent, less than at 0.82


def test_every_pose_falls_records_what_was_tried(tmp_path, monkeypatch, capsys):
    folder, report = onboard(go2(tmp_path / "src", 4.0), tmp_path / "out", "go2_weaker_knees", monkeypatch, capsys)
    assert report["can_stand"] is False
    assert report["stand"]["pose"] == "IK 0.82"  # the first pose is kept
    assert report["stand"]["poses_tried"] == ["IK 0.9", "IK 0.7", "zero pose"]
    info, res = check_agrees(folder, report)
    assert res.hold.metrics["simulated_seconds"] == pytest.approx(0.5)  # urma check's can_stand: false hold
    assert info["source"]["pose"] == (
        "heuristic: legs by IK, feet below the hips at 0.82 of the stretched depth "
        "(also tried: IK 0.9, IK 0.7, zero pose; none stands)")
    note = info["stand_note"]
    assert re.match(r"fails urma check's 10 s hold \(feed-forward exceeds the torque limit "
                    r"\(\w\w_calf_joint: 5\.06 of 4 N m\)\)", note), note
    tried = note.split("; other heuristic poses tried: ", 1)[1]
    assert re.fullmatch(r"IK 0\.9 \(fails: feed-forward exceeds the torque limit "
                        r"\(\w\w_calf_joint: 4\.38 of 4 N m\)\), "
                        r"IK 0\.7 \(fails: feed-forward exceeds the torque limit "
                        r"\(\w\w_calf_joint: 5\.82 of 4 N m\)\), "
                        r"zero pose \(fails: feed-forward target outside ctrlrange for FL_calf_joint, FR_calf_joint, "
                        r"RL_calf_joint, RR_calf_joint\)", tried), tried
    assert any("at 0.82 of the stretched depth" in n for n in info["notes"])


def test_a_source_pose_is_never_replaced(tmp_path, monkeypatch, capsys):
    """The 4.8 N m knees with the file's `home` keyframe (knees at -1.8 rad, 5.91 N m): that pose
    fails and stays, although add-robot's own 0.9 stance would stand; no other is tried (the
    user's or the source's pose is not add-robot's to change)."""
    folder, report = onboard(go2(tmp_path / "src", 4.8, keyframe=True), tmp_path / "out", "go2_home", monkeypatch,
                             capsys)
    assert report["can_stand"] is False and report["stand"]["poses_tried"] == []
    info, _ = check_agrees(folder, report)
    assert info["source"]["pose"] == "keyframe home"
    assert re.match(r"fails urma check's 10 s hold \(feed-forward exceeds the torque limit "
                    r"\(\w\w_calf_joint: 5\.91 of 4\.8 N m\)\)", info["stand_note"]), info["stand_note"]
    assert "heuristic poses tried" not in info["stand_note"]
