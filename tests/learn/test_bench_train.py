"""`urma bench train`: real short training runs per arch, medians and in-round ratios (no timing asserted)."""

from __future__ import annotations

import json

from typer.testing import CliRunner

from urma_cli.main import app


def test_bench_train_json_reports_each_arch_and_its_ratio(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)  # the throw-away run folders must not land in the project's runs/
    res = CliRunner().invoke(app, ["bench", "train", "--robots", "unitree_go2", "--arch", "urma,single",
                                   "--iterations", "3", "--skip", "1", "--rounds", "1", "--envs-per-robot", "4",
                                   "--rollout-steps", "8", "--threads", "1", "--json"])
    assert res.exit_code == 0, res.output
    out = json.loads([ln for ln in res.output.splitlines() if ln.startswith("{")][-1])
    assert out["robots"] == ["unitree_go2"] and out["baseline"] == "single" and out["batch_size"] == 32
    urma, single = out["archs"]
    assert [urma["arch"], single["arch"]] == ["urma", "single"]
    for a in (urma, single):
        assert len(a["rounds"]["steps_per_s"]) == 1
        assert a["steps_per_s"] > 0 and a["rollout_s"] > 0 and a["update_s"] > 0
        # steps/s is the trainer's batch / (rollout + update), so the medians agree to within their spread
        assert 32 / (max(a["rounds"]["rollout_s"]) + max(a["rounds"]["update_s"])) <= a["steps_per_s"] * 1.01
    assert single["ratio"] == 1.0
    per_round = [u / s for u, s in zip(urma["rounds"]["steps_per_s"], single["rounds"]["steps_per_s"], strict=True)]
    assert urma["rounds"]["ratios"] == per_round
    assert not (tmp_path / "runs").exists()


def test_bench_train_refuses_fewer_iterations_than_skipped():
    res = CliRunner().invoke(app, ["bench", "train", "--iterations", "3", "--skip", "3"])
    assert res.exit_code != 0
    assert "--iterations (3) must be larger than --skip (3)" in str(res.exception) + res.output
