"""`urma check` on real registry robots: hold test, zero-action sag, broken models, --json."""

from __future__ import annotations

import json
import shutil
from pathlib import Path
from xml.etree import ElementTree as ET

import pytest
import typer
from defusedxml import ElementTree as SafeET
from typer.testing import CliRunner

from urma_cli.check import CheckConfig, check_robot, compute_feedforward
from urma_cli.registry import load_robot, robot_names

SECONDS = 2.0
FAST = CheckConfig(seconds=SECONDS, mjx_step=False)


def _need(name: str):
    names = robot_names()
    if not names:
        pytest.skip("the robot registry (robots/) is empty: no robot onboarded yet")
    if name not in names:
        pytest.skip(f"robot '{name}' is not in the registry (registered: {', '.join(names)})")
    return load_robot(name)


@pytest.fixture(scope="module")
def a1_result():
    return check_robot(_need("unitree_a1"), FAST)


def _copy_robot(name: str, tmp_path: Path) -> Path:
    src = _need(name).path
    dst = tmp_path / f"{name}_broken"
    shutil.copytree(src, dst)
    return dst


def _edit_model(folder: Path, edit) -> None:
    """Parse model.xml safely, apply edit(root), write it back."""
    tree = SafeET.parse(folder / "model.xml")
    edit(tree.getroot())
    ET.ElementTree(tree.getroot()).write(folder / "model.xml")


def _set_kp(root, kp: float) -> None:
    """Every position-type actuator (and actuator default) gets proportional gain kp."""
    n = 0
    for el in root.iter():
        if el.tag == "position":
            el.set("kp", str(kp))
            n += 1
        elif el.tag == "general" and el.get("biastype") == "affine":
            kv = (el.get("biasprm") or "0 0 0").split()
            kv = kv[2] if len(kv) > 2 else "0"
            el.set("gainprm", str(kp))
            el.set("biasprm", f"0 {-kp} {kv}")
            n += 1
    assert n, "no position actuator found to edit"


@pytest.mark.parametrize("name", ["unitree_a1", "anymal_c"])
def test_hold_passes_on_registry_robot(name):
    res = check_robot(_need(name), FAST)
    assert res.compile.passed, res.compile.reasons
    hold = res.hold
    assert hold.passed, hold.reasons
    assert hold.metrics["min_height_ratio"] >= 0.9
    assert hold.metrics["max_height_ratio"] <= 1.1
    assert 0.0 <= hold.metrics["torque_margin"] <= 1.0
    assert hold.metrics["max_tilt"] < 0.3
    assert hold.metrics["simulated_seconds"] == pytest.approx(SECONDS, abs=0.01)


def test_zero_action_sags_more_than_hold(a1_result):
    zero, hold = a1_result.zero_action, a1_result.hold
    assert zero.passed, zero.reasons
    assert zero.metrics["final_height_ratio"] < hold.metrics["final_height_ratio"]
    # the reference: A1 with kp 20 sags to about 68 % under PD alone
    assert 0.4 < zero.metrics["final_height_ratio"] < 0.9


def test_feedforward_carries_the_weight():
    robot = _need("unitree_a1")
    ff = compute_feedforward(robot, robot.load_model())
    assert ff.source == "pinocchio", ff.notes
    assert not ff.notes, ff.notes  # Pinocchio and MuJoCo agree on mass, gravity and Jacobians
    assert not ff.reasons
    assert sum(ff.foot_forces.values()) == pytest.approx(ff.weight, rel=1e-6)
    assert min(ff.foot_forces.values()) > 0.1 * ff.weight / len(ff.foot_forces)
    assert ff.margin > 0


def test_weak_gains_fail_the_hold_test(tmp_path):
    folder = _copy_robot("unitree_a1", tmp_path)
    _edit_model(folder, lambda root: _set_kp(root, 1.0))
    res = check_robot(load_robot(folder), FAST)
    assert res.compile.passed, res.compile.reasons
    assert not res.hold.passed
    assert res.hold.metrics["min_height_ratio"] < 0.9
    assert not res.passed


def test_soft_gains_are_diagnosed(tmp_path):
    """A third of the gains: the stance becomes unstable and the check names the kp that fixes it
    (at half the gains the elliptic-cone contacts still hold A1 for several seconds)."""
    folder = _copy_robot("unitree_a1", tmp_path)
    kp = float(load_robot(folder).control.kp)
    _edit_model(folder, lambda root: _set_kp(root, kp / 3))
    res = check_robot(load_robot(folder), CheckConfig(seconds=4.0, mjx_step=False))
    assert not res.hold.passed
    assert res.hold.metrics["stance_growth_per_s"] > 0.05
    factor = res.hold.metrics["stable_kp_factor"]
    assert factor is not None and factor > 1.0
    assert any("linearly unstable" in n for n in res.hold.notes)


def test_robot_that_cannot_stand_gets_a_short_hold():
    names = robot_names()
    if not names:
        pytest.skip("the robot registry (robots/) is empty: no robot onboarded yet")
    robots = [load_robot(n) for n in names]
    unstand = [r for r in robots if r.info.can_stand is False]
    if not unstand:
        pytest.skip("no registry robot has can_stand: false")
    robot = unstand[0]
    res = check_robot(robot, FAST)
    assert res.can_stand is False
    assert res.hold.metrics["simulated_seconds"] == pytest.approx(0.5, abs=0.01)
    assert res.zero_action.metrics["simulated_seconds"] == pytest.approx(SECONDS, abs=0.01)
    assert any("can_stand: false" in n for n in res.hold.notes)


def test_zero_action_of_a_robot_that_cannot_stand_judges_only_numerics(tmp_path):
    """talos (can_stand: false) falls under PD alone: its zero-action test passes as long as the
    state stays finite and stable, and the same robot marked can_stand: true fails for tilting."""
    from urma_cli.check import check_zero_action
    from urma_cli.registry import load_model
    from urma_cli.yamlio import load_yaml, write_yaml

    robot = _need("talos")
    assert robot.info.can_stand is False
    model = load_model(robot.model_path)
    res = check_zero_action(robot, model, FAST)
    assert res.passed, res.reasons
    assert res.metrics["max_tilt"] > FAST.max_tilt  # it did fall: upright was not required
    assert any("only NaN/instability" in n for n in res.notes)
    folder = _copy_robot("talos", tmp_path)
    info = load_yaml(folder / "robot.yaml")
    info["can_stand"] = True
    write_yaml(folder / "robot.yaml", info)
    strict = check_zero_action(load_robot(folder), model, FAST)
    assert not strict.passed and any("tilted" in x for x in strict.reasons)


def test_feedforward_problems_are_notes_for_a_robot_that_cannot_stand(tmp_path):
    """A feed-forward beyond the torque limits fails the hold of a robot that should stand; for
    one with can_stand: false it is a note (a reason why it cannot stand, not a broken model)."""
    from urma_cli.check import check_hold
    from urma_cli.registry import load_model
    from urma_cli.yamlio import load_yaml, write_yaml

    folder = _copy_robot("unitree_a1", tmp_path)

    def weak(root):
        for el in root.iter("position"):
            el.set("forcerange", "-1 1")

    _edit_model(folder, weak)
    robot = load_robot(folder)
    cfg = CheckConfig(seconds=0.5, mjx_step=False)
    strict = check_hold(robot, load_model(robot.model_path), cfg)
    assert not strict.passed and any("exceeds the torque limit" in r for r in strict.reasons)
    info = load_yaml(folder / "robot.yaml")
    info["can_stand"] = False
    write_yaml(folder / "robot.yaml", info)
    robot = load_robot(folder)
    lenient = check_hold(robot, load_model(robot.model_path), cfg)
    assert not any("torque limit" in r for r in lenient.reasons)
    assert any("exceeds the torque limit" in n for n in lenient.notes)


def test_mjx_step_runs():
    res = check_robot(_need("unitree_a1"), CheckConfig(seconds=0.2, mjx_step=True))
    assert res.compile.passed, res.compile.reasons
    assert res.compile.metrics["mjx_step_seconds"] > 0


def test_model_without_feet_is_refused(tmp_path):
    """Foot geoms robot.yaml names but model.xml lacks: refused when the folder is loaded
    (urma_cli/robot_schema.py), so check, train and eval all stop with the same line."""
    from urma_cli.errors import UrmaError

    folder = _copy_robot("unitree_a1", tmp_path)
    feet = {f.geom for f in load_robot(folder).feet}

    def drop_feet(root):
        for parent in root.iter():
            for child in list(parent):
                if child.tag == "geom" and child.get("name") in feet:
                    parent.remove(child)

    _edit_model(folder, drop_feet)
    with pytest.raises(UrmaError, match=r"robot\.yaml: feet\['FR_foot'\]\.geom: no geom of this name in model\.xml"):
        load_robot(folder)


def _app() -> typer.Typer:
    from urma_cli.commands import check as check_cmd

    app = typer.Typer()

    @app.callback()
    def _root() -> None:  # keeps `check` a subcommand even when it is the only one
        pass

    check_cmd.register(app)
    return app


def test_json_schema_and_exit_codes(tmp_path):
    _need("unitree_a1")
    runner = CliRunner()
    ok = runner.invoke(_app(), ["check", "unitree_a1", "--json", "--seconds", str(SECONDS), "--no-mjx-step"])
    assert ok.exit_code == 0, ok.output
    data = json.loads(ok.stdout)
    assert isinstance(data, list) and len(data) == 1
    obj = data[0]
    assert obj["name"] == "unitree_a1" and obj["passed"] is True
    for test in ("compile", "hold", "zero_action"):
        assert isinstance(obj[test]["passed"], bool)
        assert isinstance(obj[test]["reasons"], list)
    for test in ("hold", "zero_action"):
        assert 0.0 < obj[test]["min_height_ratio"] <= obj[test]["final_height_ratio"] + 1e-9
    assert 0.0 < obj["hold"]["torque_margin"] <= 1.0

    folder = _copy_robot("unitree_a1", tmp_path)
    _edit_model(folder, lambda root: _set_kp(root, 1.0))
    bad = runner.invoke(_app(), ["check", str(folder), "--json", "--seconds", "1", "--no-mjx-step"])
    assert bad.exit_code == 1
    obj = json.loads(bad.stdout)[0]
    assert obj["passed"] is False and obj["hold"]["passed"] is False and obj["hold"]["reasons"]


def test_table_output():
    _need("unitree_a1")
    res = CliRunner().invoke(_app(), ["check", "unitree_a1", "--seconds", "0.5", "--no-mjx-step"])
    assert res.exit_code == 0, res.output
    assert "unitree_a1" in res.stdout and "settled" in res.stdout and "yes" in res.stdout


def test_unknown_robot_is_a_user_error():
    from urma_cli.errors import UrmaError

    if not robot_names():
        pytest.skip("the robot registry (robots/) is empty: no robot onboarded yet")
    res = CliRunner().invoke(_app(), ["check", "no_such_robot_xyz"])
    assert isinstance(res.exception, UrmaError)


def test_cli_in_a_fresh_process(tmp_path):
    """The installed entry point: valid JSON on stdout (nothing else printed there), exit codes."""
    import subprocess
    import sys

    _need("unitree_a1")
    run = subprocess.run([sys.executable, "-m", "urma_cli", "check", "unitree_a1", "--json", "--seconds", "0.5",
                          "--no-mjx-step"], capture_output=True, text=True, timeout=300)
    assert run.returncode == 0, run.stderr
    assert json.loads(run.stdout)[0]["passed"] is True
    bad = subprocess.run([sys.executable, "-m", "urma_cli", "check", "no_such_robot_xyz"],
                         capture_output=True, text=True, timeout=300)
    assert bad.returncode == 2
    assert "unknown robot" in bad.stderr and "Traceback" not in bad.stderr
