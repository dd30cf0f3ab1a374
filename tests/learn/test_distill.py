"""`urma distill`: an URMA student learns its single-robot teacher's actions (DAgger) in an
ordinary run folder, which `urma train --resume` continues with PPO; bad teachers are refused."""

from __future__ import annotations

import csv
import hashlib
import json
import shutil
from pathlib import Path

import flax.serialization
import numpy as np
import pytest

from clitools import run_cli
from urma_cli.registry import robot_names

pytestmark = pytest.mark.skipif("unitree_a1" not in set(robot_names()),
                                reason="registry robot unitree_a1 not onboarded")

SMALL = ["--envs-per-robot", "4", "--rollout-steps", "8", "--threads", "1", "--quiet"]


@pytest.fixture(scope="module")
def teacher(tiny_run) -> Path:
    return tiny_run(("unitree_a1",), "single", iterations=2)


def _imitation_error(run, teacher_run) -> tuple[float, float]:
    """(mean squared gap between the student's and the teacher's mean actions, mean squared
    teacher action) on real A1 states the teacher visits."""
    from urma_cli.env import EnvConfig, MultiRobotEnv
    from urma_cli.evaluate.policy import Policy
    from urma_cli.evaluate.runs import resolve_run
    from urma_cli.registry import load_robot

    robot = load_robot("unitree_a1")
    student, teacher = Policy(resolve_run(run)), Policy(resolve_run(teacher_run))
    with MultiRobotEnv([robot], EnvConfig.unrandomized(envs_per_robot=8, threads=1), seed=3) as env:
        for p in (student, teacher):
            p.bind([robot.name], int(env.J_max), int(env.F_max))
        obs, gaps, energy = env.reset(), [], []
        for _ in range(20):
            a_t = teacher(obs)
            gaps.append(np.mean((student(obs) - a_t) ** 2))
            energy.append(np.mean(a_t ** 2))
            obs = env.step(a_t).obs
    return float(np.mean(gaps)), float(np.mean(energy))


@pytest.mark.slow
def test_distilled_student_imitates_its_teacher_and_ppo_continues(teacher, tmp_path, monkeypatch, capsys):
    # the teacher's actions, made clearly non-zero so that imitating them is measurable
    from urma_cli.learn.checkpoint import list_checkpoints

    loud = tmp_path / "teacher"
    shutil.copytree(teacher, loud)
    js = list_checkpoints(loud / "checkpoints")[-1]
    state = flax.serialization.msgpack_restore(js.with_suffix(".msgpack").read_bytes())
    out = state["params"]["params"]["actor"]["mlp_out"]
    out["kernel"] = np.asarray(out["kernel"]) * 60.0
    out["bias"] = np.linspace(-0.8, 0.8, np.size(out["bias"])).astype(np.float32)
    blob = flax.serialization.msgpack_serialize(state)
    js.with_suffix(".msgpack").write_bytes(blob)
    js.write_text(json.dumps(dict(json.loads(js.read_text()), sha256=hashlib.sha256(blob).hexdigest())))

    code, o, e = run_cli(["distill", "--teacher", str(loud), "--steps", "320", "--run-dir", str(tmp_path / "s2"),
                          "--randomize-after", "123456", *SMALL], monkeypatch, capsys)
    assert code == 0, o + e
    # the PPO that continues the run randomises when the distill command said (the recipe of
    # scripts/quadrupeds4_pipeline.sh, whose PPO is never randomised)
    from urma_cli.learn.trainer import load_run_config

    assert load_run_config(tmp_path / "s2").randomize_after == 123456
    # a fresh student's means are ~0 (the mean head starts at gain 0.01): its gap is the teacher's
    # action energy; after 10 iterations the student explains more than half of it
    gap, energy = _imitation_error(tmp_path / "s2", loud)
    assert energy > 0.1 and gap < 0.5 * energy, (gap, energy)
    assert (tmp_path / "s2" / "distill.yaml").is_file()

    # PPO continues the same run folder
    code, o, e = run_cli(["train", "--resume", "--run-dir", str(tmp_path / "s2"), "--steps", "352", "--threads", "1",
                          "--quiet"], monkeypatch, capsys)
    assert code == 0, o + e
    rows = list(csv.DictReader(open(tmp_path / "s2" / "metrics.csv")))
    assert rows[-1]["approx_kl"] not in ("", "nan") and rows[0]["approx_kl"] == ""  # distillation logs no KL
    assert int(rows[-1]["steps_per_robot"]) >= 352


def test_a_teacher_may_be_one_checkpoint_of_its_run(teacher, tmp_path):
    """``--teacher RUN/checkpoints/ckpt_<N>.json`` distils that checkpoint, not the run's newest
    (a copy of the run holds a newer one), and is what distill.yaml records."""
    from urma_cli.learn.checkpoint import list_checkpoints
    from urma_cli.learn.distill import load_teachers

    run = tmp_path / "teacher"
    shutil.copytree(teacher, run)
    older = list_checkpoints(run / "checkpoints")[-1]
    for ext in (".json", ".msgpack"):
        shutil.copy(older.with_suffix(ext), (run / "checkpoints" / "ckpt_00000099").with_suffix(ext))
    assert list_checkpoints(run / "checkpoints")[-1].name == "ckpt_00000099.json"
    by_file = load_teachers([older.with_suffix(".msgpack")])["unitree_a1"]
    assert by_file.policy.run.checkpoint == older and by_file.run == str(older.with_suffix(".msgpack"))
    assert load_teachers([run])["unitree_a1"].policy.run.checkpoint.name == "ckpt_00000099.json"


@pytest.mark.slow
def test_bad_teachers_are_refused_in_one_line(teacher, tiny_run, tmp_path, monkeypatch, capsys):
    urma_run = tiny_run(("unitree_a1",))
    for args, msg in [
        (["--teacher", str(urma_run)], "has no state-independent log-std"),
        (["--teacher", str(teacher), "--teacher", str(teacher)], "two teachers for unitree_a1"),
        (["--teacher", str(tmp_path / "nowhere")], "run folder not found"),
        (["--teacher", str(teacher / "config.yaml")], "a --teacher is a run folder or a checkpoint"),
        (["--teacher", str(teacher / "checkpoints" / "ckpt_00000777.json")], "no such checkpoint"),
        (["--teacher", str(teacher), "--teacher-decay", "2"], "--teacher-decay must be in [0, 1]"),
        (["--teacher", str(teacher), "--teacher-command-slew"], "it needs --reward-command-slew R > 0"),
    ]:
        code, o, e = run_cli(["distill", *args, "--steps", "32", "--run-dir", str(tmp_path / "r"), *SMALL],
                             monkeypatch, capsys)
        assert code == 2 and msg in e and "Traceback" not in e + o, (args, o, e)
    assert not (tmp_path / "r").exists() or not any((tmp_path / "r").glob("checkpoints/*"))


def test_teacher_command_slew_shows_the_teachers_the_rate_limited_command(teacher, tmp_path):
    """``--teacher-command-slew`` (with ``--reward-command-slew 2``): after a step in the command
    the student sees the new command at once, the teachers the tracking reward's copy of it,
    which moves toward it by at most 2 per second per component (0.04 a step at 50 Hz)."""
    from contextlib import closing

    from urma_cli.env.task import OBS_SCALES
    from urma_cli.env.types import critic_columns, general_columns
    from urma_cli.learn import run
    from urma_cli.learn.distill import DistillTrainer, load_teachers

    plan = run.new_distill_run(["unitree_a1"], 64, 64, "cpu", tmp_path / "r", envs_per_robot=2, rollout_steps=4,
                               env_threads=1, reward_command_slew=2.0, command_resample_prob=0.0)
    trainer = DistillTrainer(plan.cfg, plan.run_dir, load_teachers([teacher]), 64, teacher_command_slew=True)
    with closing(trainer):
        env, zeros = trainer.env, np.zeros((trainer.env.num_envs, trainer.env.J_max))
        seen = lambda o: np.asarray(o.general)[:, general_columns("command")] / OBS_SCALES["command"]  # noqa: E731
        before = np.array([[0.0, 1.0, 0.0], [0.5, -0.5, 0.2]])
        after = np.array([[0.0, -1.0, 0.0], [0.5, 0.5, 0.2]])
        env.set_commands(before)
        for _ in range(60):  # the reward's copy reaches ``before`` from the episodes' first commands
            obs = env.step(zeros).obs
        np.testing.assert_allclose(seen(trainer.teacher_observation(obs)), before, atol=1e-5)
        env.set_commands(after)
        obs = env.step(zeros).obs
        teacher_obs = trainer.teacher_observation(obs)
        np.testing.assert_allclose(seen(obs), after, atol=1e-5)  # the student: the raw command
        # the teachers: two steps of 0.04 toward it (the step just taken, and the one to come)
        np.testing.assert_allclose(seen(teacher_obs), before + np.clip(after - before, -0.08, 0.08), atol=1e-5)
        critic = np.asarray(teacher_obs.critic_general)[:, critic_columns("command")] / OBS_SCALES["command"]
        np.testing.assert_allclose(critic, seen(teacher_obs), atol=1e-6)
        for _ in range(60):
            obs = env.step(zeros).obs
        np.testing.assert_allclose(seen(trainer.teacher_observation(obs)), after, atol=1e-5)
        trainer.teacher_command_slew = False  # without the option the teachers see what the student sees
        assert trainer.teacher_observation(obs) is obs
