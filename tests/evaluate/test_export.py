"""`urma export`: the ONNX actor matches the JAX actor within 1e-5 on real observations, and the
deployment manifest describes joints, control, observation layout and descriptions."""

from __future__ import annotations

import numpy as np
import pytest
from typer.testing import CliRunner

from urma_cli.errors import UrmaError
from urma_cli.registry import load_robot, robot_names
from urma_cli.yamlio import load_yaml

ort = pytest.importorskip("onnxruntime", reason="onnxruntime not installed (pip install 'urma[export]')")
pytest.importorskip("onnx", reason="onnx not installed (pip install 'urma[export]')")
pytestmark = pytest.mark.skipif(not {"unitree_go1", "unitree_a1"} <= set(robot_names()),
                                reason="registry robots unitree_go1 and unitree_a1 not onboarded")


@pytest.fixture(scope="module")
def policy(tiny_run):
    from urma_cli.evaluate.policy import Policy
    from urma_cli.evaluate.runs import resolve_run

    return Policy(resolve_run(tiny_run(("unitree_go1",), train=False)))


def _check_equivalence(policy, robot, path):
    from urma_cli.evaluate.onnx_export import sample_inputs

    obs, feed = sample_inputs(robot, steps=25, seed=7, lin_vel=policy.net.cfg.actor_lin_vel)
    policy.bind([robot.name], obs.joint_obs.shape[1], obs.foot_obs.shape[1])
    ref = policy(obs)[:, :len(robot.joints)]
    sess = ort.InferenceSession(str(path), providers=["CPUExecutionProvider"])
    assert {i.name for i in sess.get_inputs()} == set(feed)
    action, target = sess.run(["action", "joint_target"], feed)
    assert action.shape == ref.shape
    assert np.abs(action - ref).max() <= 1e-5
    assert np.abs(ref).max() > 1e-3  # a non-trivial action
    want = robot.nominal_qpos + float(robot.control.sigma_a) * action
    np.testing.assert_allclose(target, want, atol=1e-5)
    return feed


def test_export_cli_matches_jax_and_writes_manifest(policy, tmp_path):
    from urma_cli.main import app

    out = tmp_path / "a1.onnx"
    res = CliRunner().invoke(app, ["export", "--from", str(policy.run.path), "--robot", "unitree_a1",
                                   "--out", str(out), "--command-slew", "2"])
    assert res.exit_code == 0, res.output
    assert "max |error|" in res.stdout
    robot = load_robot("unitree_a1")  # zero-shot: the run was trained on go1 only
    feed = _check_equivalence(policy, robot, out)
    assert {"foot_obs", "foot_desc"} <= set(feed)
    man = load_yaml(out.with_suffix(".yaml"))
    assert [j["name"] for j in man["joints"]] == robot.joints
    assert [j["nominal"] for j in man["joints"]] == pytest.approx(list(robot.nominal_qpos), abs=1e-6)
    assert man["control"]["rate_hz"] == 50
    assert man["command"]["slew_per_s"] == 2.0 and "--command-slew 2" in man["command"]["note"]
    for k in ("kp", "kd", "sigma_a"):
        assert man["control"][k] == pytest.approx(float(getattr(robot.control, k)))
    assert man["observation"]["missing_value"] == 0.0
    assert len(man["observation"]["general"]["layout"]) == 16
    jd = np.asarray(man["descriptions"]["joint_desc"])
    assert jd.shape == (12, 23)
    from urma_cli.evaluate.onnx_export import robot_descriptions

    np.testing.assert_allclose(jd, robot_descriptions(robot)["joint_desc"], atol=1e-5)
    assert man["verification"]["checked"] and man["verification"]["max_abs_error"] <= 1e-5


def test_export_robot_without_foot_observations(policy, tmp_path):
    from urma_cli.evaluate.onnx_export import export_policy

    if "silver_badger" not in robot_names():
        pytest.skip("silver_badger (no foot observations) not onboarded")
    robot = load_robot("silver_badger")
    rep = export_policy(policy, robot, tmp_path / "sb.onnx")
    assert not rep["feet_observed"]
    feed = _check_equivalence(policy, robot, rep["onnx"])
    assert "foot_obs" not in feed
    assert load_yaml(rep["manifest"])["command"]["slew_per_s"] == 0.0  # step changes unless told
    with pytest.raises(UrmaError, match="--command-slew must be >= 0"):
        export_policy(policy, robot, tmp_path / "neg.onnx", command_slew=-1.0)
    assert not (tmp_path / "neg.onnx").exists()


@pytest.mark.slow
def test_export_readout_contrast_and_lin_vel_variants_match_jax(tiny_run, tmp_path):
    """URMA's --readout (per-joint readout of the core latent), --desc-contrast (contrasted
    description inputs) and --actor-lin-vel (an extra lin_vel input) variants export exactly too."""
    from urma_cli.evaluate.onnx_export import export_policy
    from urma_cli.evaluate.policy import Policy
    from urma_cli.evaluate.runs import resolve_run

    pol = Policy(resolve_run(tiny_run(("unitree_go1",), iterations=1, readout=True, contrast=True, lin_vel=True)))
    assert "readout" in pol.actor_params
    assert pol.actor_params["joint_encoder"]["desc_in"]["kernel"].shape[0] == 2 * 23  # contrasted input
    assert pol.net.cfg.actor_lin_vel
    robot = load_robot("unitree_go1")
    rep = export_policy(pol, robot, tmp_path / "ro.onnx")
    feed = _check_equivalence(pol, robot, rep["onnx"])
    assert feed["lin_vel"].shape == (feed["general"].shape[0], 3) and np.abs(feed["lin_vel"]).max() > 0
    man = load_yaml(rep["manifest"])
    assert [i["name"] for i in man["policy"]["inputs"]][-1] == "lin_vel"
    # the graph really reads it: another velocity, another action
    sess = ort.InferenceSession(str(rep["onnx"]), providers=["CPUExecutionProvider"])
    moved = sess.run(["action"], {**feed, "lin_vel": feed["lin_vel"] + 1.0})[0]
    assert np.abs(moved - sess.run(["action"], feed)[0]).max() > 1e-6


def test_export_refuses_baselines_and_bad_names(tiny_run, tmp_path):
    from urma_cli.evaluate.onnx_export import export_policy
    from urma_cli.evaluate.policy import Policy
    from urma_cli.evaluate.runs import resolve_run

    pad = Policy(resolve_run(tiny_run(("unitree_go1",), "padding", train=False)))
    with pytest.raises(UrmaError, match="URMA actors only"):
        export_policy(pad, load_robot("unitree_go1"), tmp_path / "p.onnx")
