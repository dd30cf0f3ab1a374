"""`urma add-robot` on legged MJCF models other projects ship (the test extra installs
gymnasium and dm_control), run as a user would: each either onboards and passes `urma check`
with the verdict add-robot printed, or is refused with one line naming what is not supported."""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest

from clitools import run_cli

gymnasium = pytest.importorskip("gymnasium", reason="test extra not installed: pip install -e '.[test]'")
dm_control = pytest.importorskip("dm_control", reason="test extra not installed: pip install -e '.[test]'")

GYM = Path(gymnasium.__file__).parent / "envs" / "mujoco" / "assets"
DM = Path(dm_control.__file__).parent


def add_robot(src: Path, out: Path, name: str, monkeypatch, capsys, *extra: str) -> tuple[int, str, str]:
    return run_cli(["add-robot", str(src), "--name", name, "--out", str(out), "--json", *extra], monkeypatch, capsys)


@pytest.mark.parametrize("src,name,extra,can_stand", [
    (GYM / "ant.xml", "gym_ant", (), True),
    # its legs hang from a waist chain the leg finder does not take for legs: named, as the
    # refusal without --feet tells the user to
    (GYM / "humanoid.xml", "gym_humanoid", ("--feet", "left_foot,right_foot"), False),
], ids=["gymnasium-ant", "gymnasium-humanoid"])
def test_onboards_and_passes_urma_check(src, name, extra, can_stand, tmp_path, monkeypatch, capsys):
    code, out, err = add_robot(src, tmp_path, name, monkeypatch, capsys, *extra)
    assert code == 0, err
    report = json.loads(out)
    assert report["can_stand"] is can_stand and report["stand"]["check_passed"] is True
    code, out, err = run_cli(["check", str(tmp_path / name), "--json"], monkeypatch, capsys)
    assert code == 0, out + err
    (result,) = json.loads(out)
    assert result["passed"] is True and result["can_stand"] is can_stand


@pytest.mark.parametrize("src,element", [
    (DM / "suite" / "quadruped.xml", r"found 2 bodies \(torso, ball\)"),  # a ball to push around
    (DM / "suite" / "walker.xml", r"root body 'torso' has joint\(s\) rootz, rootx, rooty"),  # planar
    (DM / "locomotion" / "walkers" / "assets" / "dog_v2" / "dog.xml", r"actuator 'lumbar_extend' drives a tendon"),
], ids=["dm_control-quadruped", "dm_control-walker", "dm_control-dog_v2"])
def test_refused_naming_the_unsupported_element(src, element, tmp_path, monkeypatch, capsys):
    code, out, err = add_robot(src, tmp_path, "third_party", monkeypatch, capsys)
    assert code == 2 and out == ""
    lines = err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith(f"urma: error: {src}: ") and "Traceback" not in err, err
    assert re.search(element, lines[0]), lines[0]
    assert not any(tmp_path.iterdir())  # nothing half-written


def test_feet_above_the_trunk_are_refused(tmp_path, monkeypatch, capsys):
    """dm_control's CMU humanoid with --feet lfoot,rfoot: in its zero pose the named feet are not
    below the trunk, so the trunk would stand on the floor; refused in one line, not a failed
    validation of a file add-robot was writing."""
    src = DM / "suite" / "humanoid_CMU.xml"
    code, out, err = add_robot(src, tmp_path, "cmu", monkeypatch, capsys, "--feet", "lfoot,rfoot")
    assert code == 2 and out == ""
    lines = err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith(f"urma: error: {src}: "), err
    assert re.search(r"the feet \(lfoot, rfoot\) are not below the trunk 'root'", lines[0]), lines[0]
    assert not any(tmp_path.iterdir())
