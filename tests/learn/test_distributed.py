"""Data parallelism: several devices (MJX) and several processes (CPU backend) give the
one-device / one-process training up to floating-point tolerance (learn/distributed.py).

* ``test_two_processes_match_one_process``: ``urma train --distributed`` in two processes that
  find each other over 127.0.0.1 (coordinator address, process count and id from the
  environment, as on a cluster; gloo collectives), each in its own working folder with the
  same relative ``--run-dir`` (as on machines without a shared disk), against the same command
  in one process: two robots (unitree_a1, unitree_go1; the ``padding`` MLP to keep the compile
  short), 4 environments per robot in total, 8 rollout steps, 2 epochs x 2 minibatches, every
  randomisation on, 3 iterations. The parameters and Adam moments after iterations 1 and 3,
  the metrics, and who wrote what are compared.
* ``test_dead_process_stops_the_other``: ``kill -9`` of process 1 in the middle of a run; process
  0 must exit non-zero with one clear line within a bounded time (and keep a checkpoint).
* ``test_two_devices_match_one_device``: the MJX trainer on a 1- and a 2-device mesh of one
  process, in a subprocess with ``XLA_FLAGS=--xla_force_host_platform_device_count=2`` (the
  flag must be set before JAX starts, and must not leak into the other tests): unitree_a1, the
  ``single`` MLP policy, every randomisation on, 2 envs, 2 iterations of 4 steps, one PPO
  gradient step per iteration; parameters, metrics and the environment state are compared.

The two-process tests start fresh interpreters (a JAX process can join one distributed run
only); they share a persistent XLA compilation cache, so the second pair compiles little.
"""

from __future__ import annotations

import csv
import json
import os
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from urma_cli.registry import robot_names

SCRIPT = r"""
import json, sys, tempfile
import numpy as np
import jax
from urma_cli.learn.config import preset_config, with_overrides
from urma_cli.learn.distributed import make_mesh
from urma_cli.learn.jax_trainer import MjxTrainer
from urma_cli.env.mjx_env import MjxConfig

assert len(jax.devices()) == 2, jax.devices()
cfg = with_overrides(preset_config("cpu", ["unitree_a1"], "single"), envs_per_robot=2, rollout_steps=4,
                     epochs=1, minibatches=1, steps=16, seed=3)
import dataclasses
if hasattr(cfg.ppo, "warmup_updates"):  # full-size Adam steps, so that training visibly moves the weights
    cfg = dataclasses.replace(cfg, ppo=dataclasses.replace(cfg.ppo, warmup_updates=0))
out = {}
for ndev in (1, 2):
    with tempfile.TemporaryDirectory() as d:
        tr = MjxTrainer(cfg, d + "/run", mesh=make_mesh(ndev), mjx_cfg=MjxConfig(bank_size=16))
        p0 = jax.device_get(tr.state.params)
        rows = [tr.iterate() for _ in range(2)]
        leaf = tr.env_state.robots[0].data.qpos
        out[ndev] = dict(params=jax.device_get(tr.state.params), p0=p0, rows=rows,
                         qpos=np.asarray(jax.device_get(leaf)),
                         obs=np.asarray(jax.device_get(tr.env_state.obs.joint_obs)),
                         devices=len(leaf.sharding.device_set))
        tr.tb.close()
fl = lambda t: np.concatenate([np.ravel(x) for x in jax.tree_util.tree_leaves(t)])
a, b = fl(out[1]["params"]), fl(out[2]["params"])
res = {
    "devices": [out[1]["devices"], out[2]["devices"]],
    "param_diff": float(np.abs(a - b).max()),
    "param_change": float(np.abs(a - fl(out[1]["p0"])).max()),
    "qpos_diff": float(np.abs(out[1]["qpos"] - out[2]["qpos"]).max()),
    "obs_diff": float(np.abs(out[1]["obs"] - out[2]["obs"]).max()),
    "loss": [[r["loss"] for r in out[n]["rows"]] for n in (1, 2)],
    "value_loss": [[r["value_loss"] for r in out[n]["rows"]] for n in (1, 2)],
}
print("RESULT " + json.dumps(res))
"""


@pytest.mark.slow
def test_two_devices_match_one_device(tmp_path: Path):
    if "unitree_a1" not in robot_names():
        pytest.skip("robot 'unitree_a1' is not in the registry")
    env = dict(os.environ)
    env["XLA_FLAGS"] = (env.get("XLA_FLAGS", "") + " --xla_force_host_platform_device_count=2").strip()
    if "xla_backend_optimization_level" not in env["XLA_FLAGS"]:
        # LLVM's optimisation of the CPU code off: the script runs each compiled program for two
        # iterations, and compiling the MJX trainer's iteration is its cost (measured for the
        # one-device program: 91 s, 70 s without the optimisation; the runs take under 1 s)
        env["XLA_FLAGS"] += " --xla_backend_optimization_level=0"
    env["JAX_PLATFORMS"] = "cpu"
    proc = subprocess.run([sys.executable, "-c", SCRIPT], env=env, cwd=tmp_path, capture_output=True, text=True,
                          timeout=900)
    lines = [ln for ln in proc.stdout.splitlines() if ln.startswith("RESULT ")]
    assert proc.returncode == 0 and lines, proc.stdout[-3000:] + proc.stderr[-3000:]
    res = json.loads(lines[-1][len("RESULT "):])
    print(res)
    assert res["devices"] == [1, 2], res  # the 2-device run really shards the environments
    assert res["param_change"] > 1e-4, res  # training moved the parameters
    # ... identically on 1 and 2 devices, up to float32 rounding of the sharded reductions that
    # Adam's normalised steps carry into the weights (measured 1.8e-6 of a 6e-4 change with the
    # shard_map update; 1.2e-5 with XLA's automatic partitioning before)
    assert res["param_diff"] < 0.05 * res["param_change"], res
    # the physics of each environment is the same program on 1 or 2 devices, but XLA fuses the
    # differently shaped shards differently; float32 rounding then grows through the contact
    # solver over the 8 steps (measured ~8e-5), hence 1e-3 (the CPU/MJX parity scale)
    assert res["qpos_diff"] < 1e-3, res
    assert res["obs_diff"] < 1e-3, res
    for x, y in zip(res["loss"][0] + res["value_loss"][0], res["loss"][1] + res["value_loss"][1]):
        assert abs(x - y) <= 1e-4 * max(1.0, abs(x)), res


# ---------------------------------------------------------------------- several processes (CPU backend)
ROBOTS = ("unitree_a1", "unitree_go1")
TINY = ["--robots", ",".join(ROBOTS), "--arch", "padding", "--envs-per-robot", "4", "--rollout-steps", "8",
        "--epochs", "2", "--minibatches", "2", "--threads", "1", "--seed", "3", "--randomize-after", "0",
        "--run-dir", "run", "--quiet"]
START_LIMIT_S = 400  # compile + 3 iterations of three processes on a loaded 2-core machine
EXIT_LIMIT_S = 90  # a survivor must be gone this long after its peer died


def _need_robots():
    missing = [r for r in ROBOTS if r not in robot_names()]
    if missing:
        pytest.skip(f"robot(s) {', '.join(missing)} not in the registry")


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _start(folder: Path, args: list[str], cache: Path, process: int | None = None, port: int = 0):
    """``urma train ARGS`` in ``folder``; ``process`` (0/1): one of a two-process run on ``port``."""
    folder.mkdir(parents=True, exist_ok=True)
    env = {k: v for k, v in os.environ.items()
           if not k.startswith(("JAX_NUM_PROCESSES", "JAX_PROCESS_ID", "JAX_COORDINATOR", "URMA_DISTRIBUTED"))}
    env.update(JAX_PLATFORMS="cpu", JAX_COMPILATION_CACHE_DIR=str(cache),
               JAX_PERSISTENT_CACHE_MIN_COMPILE_TIME_SECS="0", PYTHONUNBUFFERED="1")
    if process is not None:
        env.update(URMA_DISTRIBUTED="1", JAX_COORDINATOR_ADDRESS=f"127.0.0.1:{port}", JAX_NUM_PROCESSES="2",
                   JAX_PROCESS_ID=str(process), URMA_HEARTBEAT_TIMEOUT="30")
    out = open(folder / "output.txt", "w")
    proc = subprocess.Popen([sys.executable, "-m", "urma_cli.main", "train", *args], cwd=folder, env=env,
                            stdout=out, stderr=subprocess.STDOUT)
    proc.log = folder / "output.txt"  # type: ignore[attr-defined]
    return proc


def _finish(procs, limit: float) -> None:
    deadline = time.monotonic() + limit
    try:
        for p in procs:
            p.wait(timeout=max(deadline - time.monotonic(), 1))
    finally:
        for p in procs:
            if p.poll() is None:
                p.kill()
                p.wait()


def _weights(run: Path, iteration: int) -> dict[str, np.ndarray]:
    """Parameters and Adam moments of a checkpoint, flattened ({'params': ..., 'opt_state': ...})."""
    import flax.serialization
    import jax

    tree = flax.serialization.msgpack_restore((run / "checkpoints" / f"ckpt_{iteration:08d}.msgpack").read_bytes())
    flat = lambda t: np.concatenate([np.ravel(np.asarray(x, np.float64)) for x in jax.tree_util.tree_leaves(t)  # noqa: E731
                                     if np.asarray(x).dtype.kind == "f"])
    return {k: flat(v) for k, v in tree.items()}


def _rows(run: Path) -> list[dict[str, str]]:
    with open(run / "metrics.csv", newline="") as f:
        return list(csv.DictReader(f))


@pytest.fixture(scope="module")
def xla_cache(tmp_path_factory) -> Path:
    return tmp_path_factory.mktemp("xla-cache")


@pytest.mark.slow
def test_two_processes_match_one_process(tmp_path: Path, xla_cache: Path):
    _need_robots()
    args = TINY + ["--steps", "96", "--checkpoint-every", "32"]  # 32 steps/robot per iteration: 3 iterations
    cache, port = xla_cache, _free_port()
    t0 = time.monotonic()
    procs = [_start(tmp_path / "one", args, cache),
             _start(tmp_path / "p0", args, cache, 0, port), _start(tmp_path / "p1", args, cache, 1, port)]
    _finish(procs, START_LIMIT_S)
    logs = {p.log.parent.name: p.log.read_text()[-3000:] for p in procs}
    assert [p.returncode for p in procs] == [0, 0, 0], logs
    print(f"one process and two processes, side by side: {time.monotonic() - t0:.0f} s")
    one, two = tmp_path / "one" / "run", tmp_path / "p0" / "run"
    # process 1 never touched its run folder; process 0 wrote the run, as the one-process run did
    assert not (tmp_path / "p1" / "run").exists(), sorted(os.listdir(tmp_path / "p1"))
    assert "process 1 of 2" in logs["p1"], logs["p1"]
    assert sorted(os.listdir(two)) == sorted(os.listdir(one)), (os.listdir(one), os.listdir(two))
    from urma_cli.yamlio import load_yaml

    assert load_yaml(two / "config.yaml")["parallel"]["processes"] == 2
    assert load_yaml(two / "config.yaml")["train"]["envs_per_robot"] == 4  # the global count
    # the parameters and Adam moments after 1 and 3 iterations are the one-process run's
    w1, w3 = _weights(one, 1), _weights(one, 3)
    change = float(np.abs(w3["params"] - w1["params"]).max())
    assert change > 1e-5, change  # training moved the parameters between iterations 1 and 3 ...
    for it, ref in ((1, w1), (3, w3)):
        got = _weights(two, it)
        for part in ("params", "opt_state"):
            diff = float(np.abs(got[part] - ref[part]).max())
            print(f"iteration {it} {part}: max |two processes - one| = {diff:.2e} (change 1->3: {change:.2e})")
            # ... identically up to float reassociation of the sharded sums (measured 1.6e-7)
            assert diff < 1e-2 * change, (it, part, diff, change)
    # metrics.csv: the same rows (statistics of every process's environments, in the same order)
    ra, rb = _rows(one), _rows(two)
    assert len(ra) == len(rb) == 3
    keys = ["loss", "value_loss", "approx_kl", "entropy", "action_std", "step_reward", "xy_tracking_fraction",
            "yaw_tracking", "learning_rate", "lr_scale", "episodes"] + [f"xy_tracking_fraction/{r}" for r in ROBOTS]
    for a, b in zip(ra, rb):
        assert a["global_step"] == b["global_step"]
        for k in keys:
            x, y = float(a[k]), float(b[k])
            assert abs(x - y) <= 1e-3 * max(abs(x), 1e-3), (a["iteration"], k, x, y)


@pytest.mark.slow
def test_dead_process_stops_the_other(tmp_path: Path, xla_cache: Path):
    _need_robots()
    args = TINY + ["--steps", "1000000"]  # runs until stopped
    cache, port = xla_cache, _free_port()
    procs = [_start(tmp_path / "p0", args, cache, 0, port), _start(tmp_path / "p1", args, cache, 1, port)]
    try:
        metrics = tmp_path / "p0" / "run" / "metrics.csv"
        deadline = time.monotonic() + START_LIMIT_S
        while not (metrics.is_file() and len(metrics.read_text().splitlines()) >= 2):  # an iteration done
            assert all(p.poll() is None for p in procs), [p.log.read_text()[-2000:] for p in procs]
            assert time.monotonic() < deadline, "the two-process run did not start"
            time.sleep(0.5)
        procs[1].send_signal(signal.SIGKILL)
        t0 = time.monotonic()
        try:
            procs[0].wait(timeout=EXIT_LIMIT_S)
        except subprocess.TimeoutExpired:
            pytest.fail(f"process 0 still runs {EXIT_LIMIT_S} s after process 1 died")
        took = time.monotonic() - t0
    finally:
        _finish(procs, 5)
    log = procs[0].log.read_text()
    print(f"process 0 exited {took:.1f} s after process 1 was killed: {log.strip().splitlines()[-1]}")
    assert procs[0].returncode == 2, log[-3000:]
    assert "urma: error: distributed run: another process of the run failed" in " ".join(log.split()), log[-3000:]
    assert list((tmp_path / "p0" / "run" / "checkpoints").glob("ckpt_*.msgpack")), log[-3000:]  # progress kept
