"""Shared fixtures of the tests.

``tiny_run`` makes real run folders: a URMA policy (or a baseline) trained for a couple of PPO
iterations on registry robots (a few seconds of environment time; most of the cost is JAX
compiling the update once), cached for the whole pytest session so that every test module
shares them. The tests of ``urma eval/finetune/export/render/distill`` and of the fault
handling start from these.

Tests slower than about 15 s on the project's 2-core machine are marked ``slow``
(``python -m pytest -m "not slow"`` leaves them out; CI runs everything).
"""

from __future__ import annotations

import os
import shutil
import tempfile
from collections.abc import Callable
from pathlib import Path

import pytest

# XLA's CPU runtime without Eigen's thread pool, set before JAX is first imported: the tests
# run in two processes on two cores (README: `python -m pytest -q -n 2`), and each process's
# pool of spinning threads then takes the other's core. Measured on the whole suite with -n 2,
# quiet 2-core machine: 772 s against 933 s with the pool (1,505 CPU-s against 1,782). The
# tests' arrays are tiny, so one thread loses nothing. Inherited by the CLI subprocesses;
# a user's `urma train` is not affected.
if "xla_cpu_multi_thread_eigen" not in os.environ.get("XLA_FLAGS", ""):
    os.environ["XLA_FLAGS"] = (os.environ.get("XLA_FLAGS", "") + " --xla_cpu_multi_thread_eigen=false").strip()

# urma's package __init__ puts OpenBLAS on one thread; imported here, before the test modules
# import NumPy (beside a busy process on two cores, as the tests' two processes are, OpenBLAS's
# spinning threads made the network initialisation's QR 300x slower: a tiny run folder took 44 s
# against 18 s). It imports nothing heavy.
import urma_cli  # noqa: E402, F401

# A persistent XLA compilation cache for this pytest run only (a fresh temporary folder,
# removed at the end), set before JAX is first imported: the many trainers of the same tiny
# config compile once (tests/evaluate/test_finetune.py: 0.88x the time without it, measured
# side by side). pytest-xdist's workers and the CLI subprocesses the tests start inherit the
# variable, so they share the folder. A JAX_COMPILATION_CACHE_DIR already set is kept.
if "JAX_COMPILATION_CACHE_DIR" not in os.environ:
    _JAX_CACHE: str | None = tempfile.mkdtemp(prefix="urma-test-xla-cache-")
    os.environ["JAX_COMPILATION_CACHE_DIR"] = _JAX_CACHE
    os.environ.setdefault("JAX_PERSISTENT_CACHE_MIN_COMPILE_TIME_SECS", "0")
else:
    _JAX_CACHE = None


def pytest_sessionfinish(session, exitstatus):
    if _JAX_CACHE is not None:
        shutil.rmtree(_JAX_CACHE, ignore_errors=True)


TINY_ENVS_PER_ROBOT = 4
TINY_ROLLOUT_STEPS = 16


def make_tiny_run(root: Path, robots: tuple[str, ...] = ("unitree_go1",), arch: str = "urma", iterations: int = 2,
                  train: bool = True, readout: bool = False, contrast: bool = False, lin_vel: bool = False) -> Path:
    """A run folder ``<root>/runs/<...>`` with a checkpoint: ``iterations`` PPO iterations of 4
    envs per robot x 16 steps (``train=False``: the initial parameters, saved without training;
    ``readout``, ``contrast``: URMA's ``--readout`` and ``--desc-contrast`` variants; ``lin_vel``:
    ``--actor-lin-vel``)."""
    # the trainer loads JAX (about 2.5 s): only test sessions that make a run pay it
    from urma_cli.learn.config import preset_config, with_overrides
    from urma_cli.learn.trainer import Trainer

    envs, rollout = TINY_ENVS_PER_ROBOT, TINY_ROLLOUT_STEPS
    cfg = preset_config("cpu", list(robots), arch)
    cfg = with_overrides(cfg, steps=envs * rollout * iterations, envs_per_robot=envs, rollout_steps=rollout,
                         epochs=1, minibatches=2, env_threads=1, checkpoint_every=10**9,
                         decoder_readout=readout or None, desc_contrast=contrast or None,
                         actor_lin_vel=lin_vel or None)
    run_dir = root / "runs" / f"20000101-000000-{arch}"
    trainer = Trainer(cfg, run_dir)
    try:
        if train:
            trainer.train()
        else:
            trainer.save()
    finally:
        trainer.close()
    return run_dir


@pytest.fixture(scope="session")
def tiny_run(tmp_path_factory) -> Callable[..., Path]:
    """``tiny_run(robots=("unitree_go1",), arch="urma", iterations=2, train=True, readout=False,
    contrast=False, lin_vel=False)``: the run folder of :func:`make_tiny_run` for these arguments, made once per
    session (tests that change a run copy it first)."""
    cache: dict[tuple, Path] = {}

    def get(robots: tuple[str, ...] = ("unitree_go1",), arch: str = "urma", iterations: int = 2,
            train: bool = True, readout: bool = False, contrast: bool = False, lin_vel: bool = False) -> Path:
        key = (tuple(robots), arch, iterations, train, readout, contrast, lin_vel)
        if key not in cache:
            root = tmp_path_factory.mktemp(f"{len(cache):02d}-{arch}-{'-'.join(robots)}")
            cache[key] = make_tiny_run(root, tuple(robots), arch, iterations, train, readout, contrast, lin_vel)
        return cache[key]

    return get
