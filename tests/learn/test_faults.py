"""Fault injection on real tiny runs (issue 12): one writer per run folder, Ctrl-C / SIGTERM
at awkward moments, corrupt and orphaned checkpoints, NaN, full disks and undecodable files.
Each test does to a run what a hostile user or a crash would and checks for a clean, named
refusal or the right behaviour."""

from __future__ import annotations

import errno
import json
import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from clitools import run_cli
from urma_cli.errors import UrmaError
from urma_cli.learn import checkpoint as ckpt
from urma_cli.learn.runlock import RunLock
from urma_cli.registry import robot_names

pytestmark = pytest.mark.skipif("unitree_a1" not in set(robot_names()),
                                reason="registry robot unitree_a1 not onboarded")

TINY = ["--robots", "unitree_a1", "--preset", "cpu", "--envs-per-robot", "4", "--rollout-steps", "8",
        "--epochs", "1", "--minibatches", "2", "--threads", "1", "--quiet"]


@pytest.fixture(scope="module")
def a1_run(tiny_run) -> Path:
    return tiny_run(("unitree_a1",))


def _copy_run(source: Path, tmp_path: Path, name: str = "run") -> Path:
    dst = tmp_path / name
    shutil.copytree(source, dst)
    return dst


def _second_checkpoint(run: Path) -> tuple[Path, Path]:
    """Copy the run's checkpoint under a newer iteration number: (older json, newer json)."""
    old = ckpt.list_checkpoints(run / "checkpoints")[-1]
    meta = json.loads(old.read_text())
    it = int(meta["iteration"]) + 5
    new = old.with_name(f"ckpt_{it:08d}.json")
    shutil.copy(old.with_suffix(".msgpack"), new.with_suffix(".msgpack"))
    new.write_text(json.dumps(dict(meta, iteration=it, weights=new.with_suffix(".msgpack").name)))
    return old, new


# ---------------------------------------------------------------- one writer per run folder

def test_second_writer_is_refused_with_the_holders_pid(tmp_path):
    lock = RunLock(tmp_path / "run")
    try:
        with pytest.raises(UrmaError, match=rf"in use by another urma process \(PID {os.getpid()}\)"):
            RunLock(tmp_path / "run")
    finally:
        lock.release()
    RunLock(tmp_path / "run").release()  # released: the next writer gets it


def test_train_resume_on_a_locked_run_exits_with_one_line(a1_run, tmp_path, monkeypatch, capsys):
    run = _copy_run(a1_run, tmp_path)
    rows_before = (run / "metrics.csv").read_text()
    lock = RunLock(run)  # another process writing this run
    try:
        code, out, err = run_cli(["train", "--resume", "--run-dir", str(run), "--steps", "10000", "--quiet"],
                                 monkeypatch, capsys)
    finally:
        lock.release()
    assert code == 2
    assert "in use by another urma process" in err and "Traceback" not in err + out
    assert (run / "metrics.csv").read_text() == rows_before  # nothing written


def test_a_killed_writer_releases_the_lock(tmp_path):
    code = ("import sys, time; from urma_cli.learn.runlock import RunLock; "
            f"RunLock({str(tmp_path / 'run')!r}); print('locked', flush=True); time.sleep(60)")
    p = subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.PIPE, text=True)
    try:
        assert p.stdout.readline().strip() == "locked"
        with pytest.raises(UrmaError, match=f"PID {p.pid}"):
            RunLock(tmp_path / "run")
        p.kill()
        p.wait(10)
        RunLock(tmp_path / "run").release()  # the kernel dropped the dead holder's lock
    finally:
        p.kill()


def test_new_run_into_a_folder_holding_a_run_is_refused(a1_run, tmp_path):
    from urma_cli.learn.config import preset_config, with_overrides
    from urma_cli.learn.trainer import Trainer

    run = _copy_run(a1_run, tmp_path)
    cfg = with_overrides(preset_config("cpu", ["unitree_a1"]), envs_per_robot=4, rollout_steps=8)
    with pytest.raises(UrmaError, match="holds a run already"):
        Trainer(cfg, run)
    RunLock(run).release()  # the refused trainer gave the lock back


# ---------------------------------------------------------------- signals

def _wait_for(predicate, timeout: float, proc) -> None:
    t0 = time.monotonic()
    while not predicate():
        if proc.poll() is not None:
            raise AssertionError(f"urma exited early with {proc.returncode}: {proc.stdout.read()}")
        if time.monotonic() - t0 > timeout:
            raise AssertionError("timed out")
        time.sleep(0.2)


def _metric_rows(run: Path) -> int:
    p = run / "metrics.csv"
    return max(0, len(p.read_text().splitlines()) - 1) if p.is_file() else 0


@pytest.mark.slow
def test_sigterm_saves_and_exits_143_then_ctrl_c_right_after_resume_exits_130(tmp_path):
    run = tmp_path / "run"
    urma = [sys.executable, "-m", "urma_cli", "train", *TINY, "--steps", "100000", "--run-dir", str(run)]
    p = subprocess.Popen(urma, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    try:
        _wait_for(lambda: _metric_rows(run) >= 2, 300, p)
        p.send_signal(signal.SIGTERM)
        out = p.communicate(timeout=120)[0]
    finally:
        p.kill()
    assert p.returncode == 143, out
    assert "interrupted at" in out and "resume with: urma train --resume" in out
    saved = ckpt.list_checkpoints(run / "checkpoints")
    assert saved and json.loads(saved[-1].read_text())["iteration"] == _metric_rows(run)

    # Ctrl-C during the first iteration after a resume (compiling): saves, exits 130, no crash
    p = subprocess.Popen(urma + ["--resume"], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    try:
        buf = []
        while "resumed at" not in "".join(buf):
            line = p.stdout.readline()
            assert line, "".join(buf)
            buf.append(line)
        p.send_signal(signal.SIGINT)
        out = "".join(buf) + p.communicate(timeout=120)[0]
    finally:
        p.kill()
    assert p.returncode == 130, out
    assert "Traceback" not in out and "Segmentation" not in out
    assert ckpt.newest_valid_checkpoint(run / "checkpoints") is not None


# ---------------------------------------------------------------- checkpoints

def test_corrupt_newest_checkpoint_falls_back_to_the_older_one(a1_run, tmp_path, monkeypatch, capsys):
    from urma_cli.evaluate.runs import resolve_run

    run = _copy_run(a1_run, tmp_path)
    old, new = _second_checkpoint(run)
    pack = new.with_suffix(".msgpack")
    data = bytearray(pack.read_bytes())
    data[len(data) // 2] ^= 0xFF
    pack.write_bytes(bytes(data))
    assert resolve_run(run).checkpoint == old
    assert f"skipped checkpoint {new.name}" in capsys.readouterr().err
    code, out, err = run_cli(["eval", "--from", str(run), "--episodes", "1", "--seconds", "0.1", "--threads", "1",
                              "--backend", "cpu"], monkeypatch, capsys)
    assert code == 0, out + err
    assert "skipped checkpoint" in err


def test_resume_falls_back_past_an_unreadable_side_file(a1_run, tmp_path):
    from urma_cli.learn.trainer import Trainer, load_run_config

    run = _copy_run(a1_run, tmp_path)
    old, new = _second_checkpoint(run)
    new.write_text("{ not json")
    trainer = Trainer(load_run_config(run), run, resume=True)
    try:
        assert trainer.resumed_from == old
        assert trainer.iteration == json.loads(old.read_text())["iteration"]
    finally:
        trainer.close()


def test_every_checkpoint_corrupt_is_one_clear_error(a1_run, tmp_path, monkeypatch, capsys):
    run = _copy_run(a1_run, tmp_path)
    for js in ckpt.list_checkpoints(run / "checkpoints"):
        js.with_suffix(".msgpack").write_bytes(b"truncated")
    code, out, err = run_cli(["eval", "--from", str(run), "--episodes", "1", "--seconds", "0.1"], monkeypatch, capsys)
    assert code == 2 and "no checkpoint of the run is readable" in err and "Traceback" not in err


def test_orphans_and_temporary_files_are_cleaned_at_the_next_save(tmp_path):
    from urma_cli.learn.ppo import TrainState

    folder = tmp_path / "checkpoints"
    folder.mkdir()
    (folder / "ckpt_00000003.msgpack").write_bytes(b"weights whose side file was deleted")
    (folder / ".ckpt_00000004.msgpack.tmp").write_bytes(b"a save killed half-way")
    state = TrainState({"w": np.ones(3, np.float32)}, {"m": np.zeros(3, np.float32)})
    ckpt.save_checkpoint(folder, 5, state, {"global_step": 5})
    assert sorted(p.name for p in folder.iterdir()) == ["ckpt_00000005.json", "ckpt_00000005.msgpack"]


def test_full_disk_during_a_save_keeps_the_previous_checkpoint(tmp_path, monkeypatch):
    from urma_cli.learn.ppo import TrainState

    folder = tmp_path / "checkpoints"
    state = TrainState({"w": np.ones(3, np.float32)}, {"m": np.zeros(3, np.float32)})
    first = ckpt.save_checkpoint(folder, 1, state, {"global_step": 1})

    def no_space(fd):
        raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))

    monkeypatch.setattr(os, "fsync", no_space)  # every atomic write (yamlio.atomic_write)
    with pytest.raises(UrmaError, match="No space left on device"):
        ckpt.save_checkpoint(folder, 2, state, {"global_step": 2})
    monkeypatch.undo()
    assert sorted(p.name for p in folder.iterdir()) == ["ckpt_00000001.json", "ckpt_00000001.msgpack"]
    assert ckpt.newest_valid_checkpoint(folder) == first


# ---------------------------------------------------------------- NaN and overflow

def test_metrics_csv_writes_nan_and_inf_as_such(tmp_path):
    from urma_cli.learn.runlog import MetricsCSV, read_metrics

    csv = MetricsCSV(tmp_path / "metrics.csv", ["unitree_a1"])
    csv.append({"iteration": 1, "loss": float("nan"), "grad_norm": float("inf"), "approx_kl": 0.5})
    line = (tmp_path / "metrics.csv").read_text().splitlines()[1].split(",")
    header = (tmp_path / "metrics.csv").read_text().splitlines()[0].split(",")
    cell = dict(zip(header, line))
    assert (cell["loss"], cell["grad_norm"], cell["approx_kl"], cell["entropy"]) == ("nan", "inf", "0.5", "")
    row = read_metrics(tmp_path / "metrics.csv")[0]
    assert np.isnan(row["loss"]) and row["grad_norm"] == float("inf")


class _NanRewards:
    """The real env, with NaN rewards for one robot's environments from the first step."""

    def __init__(self, env, robot_row):
        self._env, self._rows = env, np.asarray(env.robot_index) == robot_row

    def step(self, actions):
        res = self._env.step(actions)
        reward = np.asarray(res.reward, np.float32).copy()
        reward[self._rows] = np.nan
        return res._replace(reward=reward)

    def __getattr__(self, name):
        return getattr(self._env, name)


@pytest.mark.slow
def test_training_stops_at_the_first_non_finite_update_naming_the_robot(tmp_path):
    from urma_cli.learn.config import preset_config, with_overrides
    from urma_cli.learn.trainer import Trainer, _default_env_factory

    cfg = with_overrides(preset_config("cpu", ["unitree_a1", "unitree_go1"]), envs_per_robot=4, rollout_steps=8,
                         epochs=1, minibatches=2, env_threads=1, steps=10_000, checkpoint_every=32)

    def factory(robots, c, seed, randomize=True):
        return _NanRewards(_default_env_factory(robots, c, seed, randomize), robot_row=1)

    trainer = Trainer(cfg, tmp_path / "run", env_factory=factory)
    try:
        match = r"non-finite .* in iteration 1 \(non-finite rollout data from unitree_go1\)"
        with pytest.raises(UrmaError, match=match):
            trainer.train()
    finally:
        trainer.close()
    assert not ckpt.list_checkpoints(tmp_path / "run" / "checkpoints")  # nothing non-finite was kept


def test_eval_and_export_refuse_non_finite_parameters(a1_run, tmp_path, monkeypatch, capsys):
    import flax.serialization

    run = _copy_run(a1_run, tmp_path)
    js = ckpt.list_checkpoints(run / "checkpoints")[-1]
    meta = json.loads(js.read_text())
    pack = js.with_suffix(".msgpack")
    state = flax.serialization.msgpack_restore(pack.read_bytes())
    actor = state["params"]["params"]["actor"]
    actor["core_0"]["kernel"] = np.array(actor["core_0"]["kernel"])
    actor["core_0"]["kernel"][0, 0] = np.nan
    blob = flax.serialization.msgpack_serialize(state)
    pack.write_bytes(blob)
    import hashlib

    js.write_text(json.dumps(dict(meta, sha256=hashlib.sha256(blob).hexdigest())))
    for cmd in (["eval", "--from", str(run), "--episodes", "1", "--seconds", "0.1"],
                ["export", "--from", str(run), "--out", str(tmp_path / "p.onnx")]):
        code, out, err = run_cli(cmd, monkeypatch, capsys)
        assert code == 2, (cmd, out, err)
        assert "checkpoint parameters are not finite (params.actor.core_0.kernel)" in err and "Traceback" not in err
    assert not (tmp_path / "p.onnx").exists()


def test_policy_refuses_non_finite_observations_naming_the_robot(a1_run):
    from urma_cli.env import EnvConfig, MultiRobotEnv
    from urma_cli.evaluate.policy import Policy
    from urma_cli.evaluate.runs import resolve_run
    from urma_cli.registry import load_robot

    policy = Policy(resolve_run(a1_run))
    robots = [load_robot("unitree_a1"), load_robot("unitree_go1")]
    with MultiRobotEnv(robots, EnvConfig.unrandomized(envs_per_robot=2, threads=1), seed=0) as env:
        policy.bind([r.name for r in robots], int(env.J_max), int(env.F_max))
        obs = env.reset()
        assert np.isfinite(policy(obs)).all()
        desc = np.array(obs.joint_desc)
        desc[np.asarray(env.robot_index) == 1] = np.inf  # e.g. --perturb mass=1e300 in float32
        with pytest.raises(UrmaError, match=r"non-finite observation for unitree_go1 in 2 of 4 environments"):
            policy(obs._replace(joint_desc=desc))


# ---------------------------------------------------------------- undecodable and unwritable files

def test_plot_of_a_non_utf8_metrics_file_is_one_line(a1_run, tmp_path, monkeypatch, capsys):
    run = _copy_run(a1_run, tmp_path)
    with open(run / "metrics.csv", "ab") as fh:
        fh.write(b"\xff\xfe\x00garbage\n")
    code, out, err = run_cli(["plot", str(run), "--out", str(tmp_path / "c.png")], monkeypatch, capsys)
    assert code == 2 and "metrics.csv: metrics file is not UTF-8 text" in err and "Traceback" not in err


def test_an_os_error_in_any_command_is_one_line(tmp_path, monkeypatch, capsys):
    from urma_cli.learn import trainer as trainer_mod

    def read_only(*args, **kwargs):
        raise PermissionError(errno.EROFS, os.strerror(errno.EROFS), str(tmp_path / "run" / "config.yaml"))

    monkeypatch.setattr(trainer_mod, "write_yaml", read_only)
    code, out, err = run_cli(["train", *TINY, "--steps", "64", "--run-dir", str(tmp_path / "run")], monkeypatch,
                             capsys)
    assert code == 2
    assert f"{tmp_path / 'run' / 'config.yaml'}: Read-only file system" in err and "Traceback" not in err + out
