"""`urma bench env --json`: one JSON object with the env and raw figures (no timing asserted)."""

from __future__ import annotations

import json

from typer.testing import CliRunner

from urma_cli.main import app


def test_bench_env_json_reports_both_figures():
    res = CliRunner().invoke(app, ["bench", "env", "--robots", "unitree_a1", "--envs-per-robot", "2",
                                   "--seconds", "0.1", "--threads", "1", "--json"])
    assert res.exit_code == 0, res.output
    line = [ln for ln in res.output.splitlines() if ln.startswith("{")][-1]
    out = json.loads(line)
    for key in ("env_steps_per_s", "raw_steps_per_s", "ratio", "raw_plain_steps_per_s", "ratio_plain"):
        assert out[key] > 0, key
    assert out["ratio"] == out["env_steps_per_s"] / out["raw_steps_per_s"]
    assert out["robots"] == ["unitree_a1"] and out["num_envs"] == 2 and out["substeps"] == 4


def test_bench_env_unknown_robot_is_a_user_error():
    res = CliRunner().invoke(app, ["bench", "env", "--robots", "no_such_robot", "--seconds", "0.1"])
    assert res.exit_code != 0
    assert "no_such_robot" in str(res.exception)
