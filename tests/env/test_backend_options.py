"""``--backend cpu|mjx`` for evaluation: the MJX env gives the CPU env's numbers on a real robot.

One MJX compilation (30-120 s on a CPU): one robot, one episode of 0.2 s (10 policy steps).
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from urma_cli.errors import UrmaError
from urma_cli.registry import load_robot, robot_names

pytestmark = pytest.mark.skipif("unitree_a1" not in robot_names(), reason="registry robot unitree_a1 not onboarded")

# MJX runs in float32, MuJoCo in float64 (tests/env/test_mjx_parity.py: ~1e-3 rad over 50 steps);
# over 10 policy steps the per-episode metrics agree to well under these bounds (measured on
# unitree_a1: |return difference| ~1e-5 over 50 steps).
RETURN_TOL = 1e-3
ERROR_TOL = 1e-3


@pytest.mark.slow
def test_eval_mjx_backend_matches_cpu_backend(tiny_run):
    from urma_cli.evaluate.evaluation import EvalConfig, evaluate
    from urma_cli.evaluate.policy import Policy
    from urma_cli.evaluate.runs import resolve_run

    with pytest.raises(UrmaError, match="unknown backend"):
        EvalConfig(backend="cuda").validate()

    policy = Policy(resolve_run(tiny_run(("unitree_a1",), train=False)))
    robots = [load_robot("unitree_a1")]
    cfg = EvalConfig(episodes=1, seconds=0.2, seed=3, threads=1, curriculum_steps=policy.curriculum_steps)
    cpu, = evaluate(policy, robots, cfg)
    mjx, = evaluate(policy, robots, replace(cfg, backend="mjx"))
    a, b = cpu.summary(), mjx.summary()
    assert a["backend"] == "cpu" and b["backend"] == "mjx"
    assert a["mean_episode_length"] == b["mean_episode_length"] == 10 and a["fall_rate"] == b["fall_rate"] == 0
    # a real, moving episode (an untrained actor's means are ~0.01: the mean head starts at
    # orthogonal 0.01, SPEC §4)
    assert a["mean_abs_action"] > 1e-3 and a["xy_error"] > 0 and a["mean_return"] > 0
    assert abs(a["mean_abs_action"] - b["mean_abs_action"]) < 0.05 * a["mean_abs_action"]
    assert abs(a["mean_return"] - b["mean_return"]) < RETURN_TOL, (a, b)
    for key in ("xy_error", "yaw_error", "mean_abs_action"):
        assert abs(a[key] - b[key]) < ERROR_TOL, (key, a[key], b[key])
    assert np.isfinite([b[k] for k in ("mean_return", "xy_error", "yaw_error")]).all()
