"""`urma describe` and `urma robots`: the description vectors with named columns, checked
against the SPEC §3 formulas written out here independently."""

from __future__ import annotations

import json

import numpy as np
import pytest

from clitools import run_cli
from urma_cli.registry import load_robot, robot_names


@pytest.mark.parametrize("name", ["unitree_a1", "talos", "bolt"])
def test_describe_json(name, monkeypatch, capsys):
    code, out, err = run_cli(["describe", name, "--json"], monkeypatch, capsys)
    assert code == 0, err
    data = json.loads(out)
    r = load_robot(name)
    assert data["robot"] == name and data["trunk"] == r.info.trunk
    assert [j["name"] for j in data["joints"]] == r.joints
    assert [f["name"] for f in data["feet"]] == [f.name for f in r.feet]
    g = data["general"]
    assert (g["kp"], g["kd"], g["sigma_a"]) == (r.control.kp, r.control.kd, r.control.sigma_a)
    bmin = np.array(r.description.bbox.min)
    bsize = np.array(r.description.bbox.max) - bmin
    L, W, H = r.size
    tail = [g["kp"] / 50 - 1, g["kd"] / 1 - 1, g["sigma_a"] / 0.4 - 1, r.mass / 85 - 1, L - 1, W - 1, H - 1]
    for j in data["joints"]:
        raw, v = j["raw"], np.array(j["vector"])
        assert v.shape == (23,)
        expect = np.concatenate([
            2 * (np.array(raw["position"]) - bmin) / bsize - 1,
            raw["axis"],
            [raw["child_joints"] - 1, raw["nominal"] / 4.6, raw["torque_limit"] / 500 - 1,
             raw["velocity_limit"] / 17.5 - 1, raw["damping"] / 5 - 1, raw["armature"] / 0.1 - 1,
             raw["stiffness"] / 15 - 1, raw["friction"] / 0.6 - 1, raw["range"][0] / 4.6, raw["range"][1] / 4.6],
            tail])
        np.testing.assert_allclose(v, expect, atol=1e-5, err_msg=j["name"])
        assert np.all(np.abs(v[:3]) <= 1 + 1e-6), j["name"]  # joints lie inside the nominal bounding box
        assert np.linalg.norm(v[3:6]) == pytest.approx(1, abs=1e-5)
    for f in data["feet"]:
        v = np.array(f["vector"])
        assert v.shape == (10,)
        np.testing.assert_allclose(v[:3], 2 * (np.array(f["raw"]["position"]) - bmin) / bsize - 1, atol=1e-5)
        np.testing.assert_allclose(v[3:], tail, atol=1e-5)
        assert v[2] < -0.8  # feet are at the bottom of the bounding box


def test_describe_table(monkeypatch, capsys):
    monkeypatch.setenv("COLUMNS", "250")
    code, out, err = run_cli(["describe", "unitree_go1"], monkeypatch, capsys)
    assert code == 0, err
    for word in ("joint descriptions (23", "foot descriptions (10", "FR_hip_joint", "torque limit", "FR_foot", "kp 20"):
        assert word in out


def test_describe_unknown_robot(monkeypatch, capsys):
    code, out, err = run_cli(["describe", "no_such_robot"], monkeypatch, capsys)
    assert code == 2 and "unknown robot" in err and "Traceback" not in err


def test_robots_json(monkeypatch, capsys):
    code, out, err = run_cli(["robots", "--json"], monkeypatch, capsys)
    assert code == 0, err
    rows = {r["name"]: r for r in json.loads(out)}
    assert sorted(rows) == robot_names()
    for key in ("name", "morphology", "joints", "feet", "mass", "size", "source", "held_out", "path"):
        assert all(key in r for r in rows.values()), key
    a1 = rows["unitree_a1"]
    assert (a1["morphology"], a1["joints"], a1["feet"]) == ("quadruped", 12, 4)
    assert a1["source"] == "package://a1_description/urdf/a1.urdf"
    assert 12 < a1["mass"] < 15 and 0.5 < a1["size"][0] < 0.7
    t = rows["talos"]
    assert (t["morphology"], t["joints"], t["feet"]) == ("humanoid", 24, 2)
    # SPEC §8: Talos 93.3 kg, 0.46 x 1.10 x 1.65 m
    assert t["mass"] == pytest.approx(93.3, rel=0.05)
    np.testing.assert_allclose(t["size"], [0.46, 1.10, 1.65], rtol=0.06)


def test_robots_table(monkeypatch, capsys):
    monkeypatch.setenv("COLUMNS", "200")
    code, out, err = run_cli(["robots"], monkeypatch, capsys)
    assert code == 0, err
    assert "unitree_a1" in out and "humanoid" in out and "a1.urdf" in out and "talos_reduced.urdf" in out


def test_robots_table_at_80_columns(monkeypatch, capsys):
    """Non-TTY output at 80 columns: one line per robot, nothing wrapped, source column dropped."""
    monkeypatch.setenv("COLUMNS", "80")
    code, out, err = run_cli(["robots"], monkeypatch, capsys)
    assert code == 0, err
    lines = out.splitlines()
    assert max(len(x) for x in lines) <= 80
    for name in robot_names():
        assert sum(1 for x in lines if x.split() and x.split()[0] == name) == 1, name
    assert "a1.urdf" not in out and "source column left out" in out
    sb = next(x for x in lines if x.split() and x.split()[0] == "silver_badger")
    assert "(no obs)" in sb
