"""A training run through the library, as `urma train` starts one (urma_cli/learn/run.py): plan,
trainer, train to the budget, resume with a longer budget; the trainer is closed afterwards."""

from __future__ import annotations

import pytest

from urma_cli.errors import UrmaError
from urma_cli.learn import run
from urma_cli.learn.checkpoint import list_checkpoints
from urma_cli.learn.runlock import RunLock
from urma_cli.learn.stop import STOP
from urma_cli.registry import robot_names

pytestmark = pytest.mark.skipif("unitree_a1" not in set(robot_names()),
                                reason="registry robot unitree_a1 not onboarded")

SMALL = dict(envs_per_robot=4, rollout_steps=8, epochs=1, minibatches=2, env_threads=1, seed=3)


@pytest.mark.slow
def test_new_run_trains_to_its_budget_and_resumes_with_a_longer_one(tmp_path):
    folder = tmp_path / "runs" / "a1"
    plan = run.new_run("unitree_a1", arch="single", preset="cpu", run_dir=folder, steps=64, **SMALL)
    assert (plan.run_dir, plan.resume, plan.cfg.robots, plan.cfg.steps) == (folder, False, ("unitree_a1",), 64)
    with STOP.catching():
        outcome = run.train(run.make_trainer(plan.cfg, plan.run_dir, backend="cpu"))
    assert (outcome.status, outcome.exit_code, outcome.steps_per_robot, outcome.iteration) == ("finished", 0, 64, 2)
    assert list_checkpoints(folder / "checkpoints")
    RunLock(folder).release()  # train() closed the trainer: the run folder's lock is free again

    with pytest.raises(UrmaError, match="run folder exists"):
        run.new_run("unitree_a1", arch="single", preset="cpu", run_dir=folder, **SMALL)
    with pytest.raises(UrmaError, match="does not match the run's architecture"):
        run.resume_run(folder, arch="urma")

    again = run.resume_run(folder, steps=96)
    assert (again.resume, again.cfg.steps, again.cfg.arch, again.cfg.envs_per_robot) == (True, 96, "single", 4)
    with STOP.catching():
        outcome = run.train(run.make_trainer(again.cfg, again.run_dir, resume=True, backend="cpu"))
    assert (outcome.status, outcome.steps_per_robot, outcome.iteration) == ("finished", 96, 3)


def test_resume_without_a_run_is_one_line(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)  # no runs/ here
    with pytest.raises(UrmaError, match="no run with a checkpoint under runs/"):
        run.resume_run()
    (tmp_path / "empty").mkdir()
    with pytest.raises(UrmaError, match="not a run folder"):
        run.resume_run(tmp_path / "empty")
