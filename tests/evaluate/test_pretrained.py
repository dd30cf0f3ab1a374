"""Shipped pretrained runs: `scripts/ship_pretrained.py` copies a real (tiny) run, every `--from`
accepts `pretrained` / `pretrained:NAME`, a missing one is a one-line error, and the shipped
folder is read-only (fine-tuning from it writes its run under runs/, nothing into it)."""

from __future__ import annotations

import hashlib
import importlib.util
import json
import subprocess
import sys
from pathlib import Path

import pytest
from typer.testing import CliRunner

from clitools import run_cli
from urma_cli.errors import UrmaError
from urma_cli.evaluate.runs import DEFAULT_PRETRAINED
from urma_cli.registry import robot_names
from urma_cli.yamlio import load_yaml

pytestmark = pytest.mark.skipif("unitree_a1" not in set(robot_names()),
                                reason="registry robot unitree_a1 not onboarded")

SCRIPT = Path(__file__).resolve().parents[2] / "scripts" / "ship_pretrained.py"
TRAIN_CMD = ["train", "--robots", "unitree_a1", "--preset", "cpu", "--steps", "64", "--envs-per-robot", "4",
             "--rollout-steps", "8", "--epochs", "1", "--minibatches", "2", "--checkpoint-every", "32",
             "--threads", "1", "--quiet"]
QUICK_EVAL = ["--episodes", "1", "--seconds", "0.2", "--threads", "1", "--backend", "cpu"]


def _invoke(*args):
    from urma_cli.main import app

    return CliRunner().invoke(app, list(args), catch_exceptions=True)


def _script():
    spec = importlib.util.spec_from_file_location("ship_pretrained", SCRIPT)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def _snapshot(root: Path) -> dict[str, tuple[int, int]]:
    """Every file and folder under ``root``: (size, mtime in ns)."""
    return {str(p.relative_to(root)): (p.stat().st_size if p.is_file() else -1, p.stat().st_mtime_ns)
            for p in [root, *root.rglob("*")]}


@pytest.fixture(scope="module")
def shipped(tmp_path_factory):
    """(the source run, the pretrained root): a 2-iteration run trained with `urma train`
    (2 checkpoints) and shipped as DEFAULT_PRETRAINED into a temporary URMA_PRETRAINED_DIR."""
    base = tmp_path_factory.mktemp("pretrained-test")
    run = base / "runs" / "tiny"
    res = _invoke(*TRAIN_CMD, "--run-dir", str(run))
    assert res.exit_code == 0, res.output + repr(res.exception)
    root = base / "pretrained"
    with pytest.MonkeyPatch.context() as mp:
        mp.setenv("URMA_PRETRAINED_DIR", str(root))
        code = _script().main([str(run), DEFAULT_PRETRAINED, "--command", "urma " + " ".join(TRAIN_CMD)])
    assert code == 0
    return run, root


@pytest.fixture
def pretrained_env(shipped, monkeypatch, tmp_path):
    """URMA_PRETRAINED_DIR set to the shipped root, working in an empty folder."""
    monkeypatch.setenv("URMA_PRETRAINED_DIR", str(shipped[1]))
    monkeypatch.chdir(tmp_path)
    return shipped


def test_ship_copies_the_newest_checkpoint_only(shipped):
    run, root = shipped
    dest = root / DEFAULT_PRETRAINED
    assert sorted(p.name for p in (run / "checkpoints").glob("*.json")) == ["ckpt_00000001.json", "ckpt_00000002.json"]
    files = sorted(str(p.relative_to(dest)) for p in dest.rglob("*") if p.is_file())
    assert files == ["checkpoints/ckpt_00000002.json", "checkpoints/ckpt_00000002.msgpack", "config.yaml",
                     "curves.png", "metrics.csv", "pretrained.yaml"]
    meta = load_yaml(dest / "pretrained.yaml")
    side = json.loads((run / "checkpoints" / "ckpt_00000002.json").read_text())
    assert meta["source_run"] == str(run.resolve()) and meta["robots"] == ["unitree_a1"] and meta["arch"] == "urma"
    assert meta["steps_per_robot"] == side["steps_per_robot"] == 64 and meta["checkpoint"] == "ckpt_00000002.json"
    assert meta["wall_time_s"] == pytest.approx(side["wall_time"], rel=1e-3, abs=0.05)
    assert meta["command"].startswith("urma train --robots unitree_a1")
    # the weights without the optimizer state: the same parameters at a third of the size
    import flax.serialization
    import numpy as np

    src = flax.serialization.msgpack_restore((run / "checkpoints" / "ckpt_00000002.msgpack").read_bytes())
    blob = (dest / "checkpoints" / "ckpt_00000002.msgpack").read_bytes()
    got = flax.serialization.msgpack_restore(blob)
    assert set(src) == {"params", "opt_state"} and set(got) == {"params"}
    from flax import traverse_util

    flat = lambda t: {k: np.asarray(v) for k, v in traverse_util.flatten_dict(t).items()}  # noqa: E731
    a, b = flat(src["params"]), flat(got["params"])
    assert a.keys() == b.keys() and all(np.array_equal(a[k], b[k]) for k in a)
    assert len(blob) < 0.4 * (run / "checkpoints" / "ckpt_00000002.msgpack").stat().st_size
    shipped_side = json.loads((dest / "checkpoints" / "ckpt_00000002.json").read_text())
    assert shipped_side["params_only"] is True and shipped_side["sha256"] == hashlib.sha256(blob).hexdigest()
    assert ({k: v for k, v in shipped_side.items() if k not in ("sha256", "params_only")}
            == {k: v for k, v in side.items() if k != "sha256"})


def test_a_shipped_run_is_not_resumed_in_a_copy(pretrained_env, tmp_path, monkeypatch, capsys):
    """Its checkpoint has no optimizer state: `urma train --resume` on a copy of the folder
    refuses in one line (fine-tuning is the way to continue it) and writes no checkpoint."""
    import shutil

    _, root = pretrained_env
    copy = tmp_path / "copy"
    shutil.copytree(root / DEFAULT_PRETRAINED, copy)
    before = sorted(p.name for p in (copy / "checkpoints").iterdir())
    code, out, err = run_cli(["train", "--resume", "--run-dir", str(copy), "--threads", "1", "--quiet"],
                             monkeypatch, capsys)
    assert code == 2 and "parameters only" in err and "not resumed" in err, err
    assert len(err.strip().splitlines()) == 1 and "Traceback" not in err
    assert sorted(p.name for p in (copy / "checkpoints").iterdir()) == before


def test_ship_refuses_a_run_without_checkpoint(tmp_path):
    run = tmp_path / "runs" / "empty"
    (run / "checkpoints").mkdir(parents=True)
    (run / "config.yaml").write_text("train: {robots: [unitree_a1]}\n")
    proc = subprocess.run([sys.executable, str(SCRIPT), str(run), "x", "--root", str(tmp_path / "pt")],
                          capture_output=True, text=True, timeout=60)
    assert proc.returncode == 2, proc.stderr
    assert len(proc.stderr.strip().splitlines()) == 1 and "no valid checkpoint" in proc.stderr
    assert "Traceback" not in proc.stderr and not (tmp_path / "pt" / "x").exists()


def test_eval_from_pretrained(pretrained_env):
    _, root = pretrained_env
    before = _snapshot(root)
    for spec in ("pretrained", f"pretrained:{DEFAULT_PRETRAINED}"):
        res = _invoke("eval", "--from", spec, "--json", *QUICK_EVAL)
        assert res.exit_code == 0, res.output + repr(res.exception)
        rows = json.loads(res.stdout)
        assert [r["robot"] for r in rows] == ["unitree_a1"]
        assert rows[0]["run"] == f"pretrained:{DEFAULT_PRETRAINED}" and rows[0]["checkpoint"] == "ckpt_00000002.json"
        assert Path(rows[0]["run_path"]).resolve() == (root / DEFAULT_PRETRAINED).resolve()
    assert _snapshot(root) == before
    assert not any(Path.cwd().iterdir())  # and nothing in the working folder either


def test_missing_pretrained_is_a_one_line_error(pretrained_env, monkeypatch, capsys, tmp_path):
    code, out, err = run_cli(["eval", "--from", "pretrained:missing", *QUICK_EVAL], monkeypatch, capsys)
    assert code == 2 and "Traceback" not in err + out
    assert err.strip().splitlines() == [
        f"urma: error: no pretrained run 'missing' is shipped (available: {DEFAULT_PRETRAINED})"]
    monkeypatch.setenv("URMA_PRETRAINED_DIR", str(tmp_path / "nothing-shipped"))
    code, out, err = run_cli(["export", "--from", "pretrained"], monkeypatch, capsys)
    assert code == 2 and err.strip().splitlines() == [
        f"urma: error: no pretrained run '{DEFAULT_PRETRAINED}' is shipped (available: none)"]


def test_resolution_order(pretrained_env, tmp_path):
    from urma_cli.evaluate.runs import resolve_run

    run, root = pretrained_env
    (tmp_path / "pretrained").mkdir()  # like the checkout's folder of all shipped runs: not a run
    (tmp_path / "pretrained" / "README.md").write_text("shipped runs\n")
    info = resolve_run("pretrained")
    assert info.path.resolve() == (root / DEFAULT_PRETRAINED).resolve() and info.pretrained == DEFAULT_PRETRAINED
    assert resolve_run(str(run)).pretrained is None  # a folder path comes first
    with pytest.raises(UrmaError, match="plain folder name"):
        resolve_run("pretrained:../runs")


def test_finetune_from_pretrained_writes_nothing_into_it(pretrained_env, tmp_path):
    _, root = pretrained_env
    before = _snapshot(root)
    # the new run may not go into the shipped folder
    res = _invoke("finetune", "--from", "pretrained", "--target", "unitree_a1",
                  "--run-dir", str(root / DEFAULT_PRETRAINED / "ft"))
    assert isinstance(res.exception, UrmaError) and "read-only" in str(res.exception)
    res = _invoke("finetune", "--from", f"pretrained:{DEFAULT_PRETRAINED}", "--target", "unitree_a1",
                  "--steps", "32", "--envs-per-robot", "4", "--rollout-steps", "8", "--threads", "1", "--quiet",
                  "--max-iterations", "0")  # the new run folder and its checkpoint, no PPO update to compile
    assert res.exit_code == 0, res.output + repr(res.exception)
    (new,) = (tmp_path / "runs").iterdir()
    assert new.name.endswith("-urma-finetune") and list((new / "checkpoints").glob("ckpt_*.json"))
    ft = load_yaml(new / "config.yaml")["finetune"]
    assert ft["parent_pretrained"] == DEFAULT_PRETRAINED and ft["parent_checkpoint"] == "ckpt_00000002.json"
    assert _snapshot(root) == before


@pytest.mark.parametrize("args", [["export", "--out", "{dest}/p.onnx"], ["render", "--out", "{dest}/p.gif"],
                                  ["eval", "--plot", "{dest}/p.png"], ["plot", "{dest}"]])
def test_no_command_writes_into_a_shipped_run(pretrained_env, args, monkeypatch, capsys):
    _, root = pretrained_env
    before = _snapshot(root)
    dest = str(root / DEFAULT_PRETRAINED)
    code, out, err = run_cli([a.format(dest=dest) for a in args] + (["--from", "pretrained"] if args[0] != "plot"
                                                                    else []), monkeypatch, capsys)
    if args[0] == "plot":  # its default output beside the run moves to runs/
        assert code == 0, err
        assert (Path("runs") / f"{DEFAULT_PRETRAINED}-curves.png").is_file()
    else:
        assert code == 2 and "read-only" in err and len(err.strip().splitlines()) == 1
    assert _snapshot(root) == before


@pytest.mark.parametrize("command", ["eval", "render", "finetune", "export"])
def test_help_of_from_mentions_pretrained(command):
    res = _invoke(command, "--help")
    assert res.exit_code == 0 and "pretrained:NAME" in res.output


def _checkout_shipped() -> list[str]:
    from urma_cli.paths import _data_dir

    root = _data_dir("pretrained")
    return sorted(p.name for p in root.iterdir() if (p / "pretrained.yaml").is_file()) if root.is_dir() else []


@pytest.mark.parametrize("name", _checkout_shipped())
def test_every_shipped_run_loads_and_acts_on_its_robots(name, monkeypatch):
    """The runs in the package's pretrained/ folder (not a temporary one): the checkpoint verifies
    and fits its network, pretrained.yaml agrees with it, and the deterministic action on a reset
    observation of each of its robots is finite and not all zero."""
    import numpy as np

    from urma_cli.env import EnvConfig, MultiRobotEnv
    from urma_cli.evaluate.policy import Policy
    from urma_cli.evaluate.runs import resolve_run
    from urma_cli.registry import resolve_robot_set

    monkeypatch.delenv("URMA_PRETRAINED_DIR", raising=False)
    run = resolve_run(Path(f"pretrained:{name}"))
    policy = Policy(run)
    card = load_yaml(run.path / "pretrained.yaml")
    assert card["name"] == name and card["checkpoint"] == run.checkpoint.name
    assert list(card["robots"]) == policy.train_robots and card["steps_per_robot"] == policy.steps_per_robot
    import flax.serialization

    weights = run.checkpoint.with_suffix(".msgpack")
    assert set(flax.serialization.msgpack_restore(weights.read_bytes())) == {"params"}  # no optimizer state
    assert weights.stat().st_size < 4_000_000  # "a few MB" (issue 10)
    robots = resolve_robot_set(",".join(policy.train_robots))
    env = MultiRobotEnv(robots, EnvConfig.evaluation(envs_per_robot=1, threads=1))
    try:
        obs = env.reset()
        policy.bind(policy.train_robots, env.J_max, env.F_max)
        action = policy(obs)
    finally:
        env.close()
    assert np.isfinite(action).all() and (np.abs(action).sum(axis=1) > 0).all()
