"""scripts/torque_margins.py: how close a policy drives the joints to their torque and velocity
limits, read from the actuator force sensors of `urma eval`'s episodes."""

from __future__ import annotations

import re
import subprocess
import sys
from pathlib import Path

import pytest

from urma_cli.registry import robot_names

ROOT = Path(__file__).resolve().parents[2]
SCRIPT = ROOT / "scripts" / "torque_margins.py"


def _run(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, str(SCRIPT), *args], capture_output=True, text=True, timeout=300)


def test_margins_of_the_shipped_policy_lie_within_the_limits():
    if not {"unitree_go2", "anymal_c"} <= set(robot_names()):
        pytest.skip("unitree_go2 or anymal_c not in the registry")
    res = _run("--from", "pretrained", "--robots", "unitree_go2,anymal_c", "--episodes", "2", "--seconds", "1")
    assert res.returncode == 0, res.stdout + res.stderr
    lines = [ln for ln in res.stdout.splitlines() if "joints like" in ln]
    assert len(lines) == 6 and "FL_thigh_joint" in lines[1] and "LF_KFE" in lines[5], res.stdout
    for ln in lines:
        tau_p99, tau_share, qd_p99, qd_share = map(float, re.findall(r"(\d+\.\d+)", ln))
        # the actuators' force range is the torque limit: a standing robot holds itself up with
        # some torque, and no force exceeds the limit; shares are fractions of the steps
        assert 0.0 < tau_p99 <= 1.0 + 1e-6 and 0.0 <= tau_share <= 1.0 and 0.0 <= qd_share <= 1.0, ln
        assert qd_p99 >= 0.0, ln
    assert re.search(r"^unitree_go2: \d+ falls, \d+ steps$", res.stdout, re.M), res.stdout


def test_an_unknown_robot_is_one_line():
    res = _run("--from", "pretrained", "--robots", "no_such_robot", "--episodes", "1", "--seconds", "0.1")
    assert res.returncode == 2 and "Traceback" not in res.stderr, res.stderr
    assert res.stderr.startswith("torque_margins: error:") and "no_such_robot" in res.stderr, res.stderr
