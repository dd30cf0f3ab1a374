"""Tiny real training runs for the tests of ``urma eval/finetune/export/render``.

:func:`tiny_run` trains a URMA policy for a couple of PPO iterations on real registry robots
(a few seconds of environment time; most of the cost is JAX compiling the update once) and
caches the run folder for the rest of the Python process, so all test modules of one pytest
session share it. The folders live in one temporary directory removed at exit.
"""

from __future__ import annotations

import atexit
import shutil
import tempfile
from pathlib import Path

_ROOT: Path | None = None
_CACHE: dict[tuple, Path] = {}


def _root() -> Path:
    global _ROOT
    if _ROOT is None:
        _ROOT = Path(tempfile.mkdtemp(prefix="urma-test-runs-"))
        atexit.register(shutil.rmtree, _ROOT, True)
    return _ROOT


def tiny_run(robots: tuple[str, ...] = ("unitree_go1",), arch: str = "urma", iterations: int = 2,
             train: bool = True, readout: bool = False, contrast: bool = False) -> Path:
    """A run folder ``runs/<...>`` with a checkpoint: ``iterations`` PPO iterations of 4 envs per
    robot x 16 steps (``train=False``: the initial parameters, saved without training;
    ``readout``, ``contrast``: URMA's ``--readout`` and ``--desc-contrast`` variants)."""
    key = (tuple(robots), arch, iterations, train, readout, contrast)
    if key in _CACHE:
        return _CACHE[key]
    from ..learn.config import preset_config, with_overrides
    from ..learn.trainer import Trainer

    envs, rollout = 4, 16
    cfg = preset_config("cpu", list(robots), arch)
    cfg = with_overrides(cfg, steps=envs * rollout * iterations, envs_per_robot=envs, rollout_steps=rollout,
                         epochs=1, minibatches=2, env_threads=1, checkpoint_every=10**9,
                         decoder_readout=readout or None, desc_contrast=contrast or None)
    run_dir = _root() / f"{len(_CACHE):02d}-{arch}-{'-'.join(robots)}" / "runs" / f"20000101-000000-{arch}"
    trainer = Trainer(cfg, run_dir)
    try:
        if train:
            trainer.train()
        else:
            trainer.save()
    finally:
        trainer.close()
    _CACHE[key] = run_dir
    return run_dir
