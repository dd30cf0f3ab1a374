"""Run folders: which run ``--from`` means, its configuration and its newest checkpoint.

A run folder is what ``urma train`` (or ``urma finetune``) writes: ``config.yaml`` with a
``train`` section, ``checkpoints/ckpt_<iteration>.json`` + ``.msgpack``, ``metrics.csv``.
When ``--from`` is left out, the newest run under ``runs/`` (the one whose newest checkpoint
was written last, :func:`urma_cli.learn.trainer.newest_run_dir`) is used and printed.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

from ..errors import UrmaError
from ..yamlio import load_yaml

RUNS_ROOT = Path("runs")


@dataclass(frozen=True)
class RunInfo:
    path: Path
    config: dict[str, Any]          # the whole config.yaml
    checkpoint: Path                # newest checkpoint side file (JSON)

    @property
    def train(self) -> dict[str, Any]:
        return self.config["train"]

    @property
    def arch(self) -> str:
        return str(self.train.get("arch", "urma"))

    @property
    def robots(self) -> list[str]:
        return list(self.train["robots"])

    @property
    def label(self) -> str:
        return self.path.name


def resolve_run(run: Path | str | None, root: Path | str = RUNS_ROOT, announce=None) -> RunInfo:
    """The run ``--from`` names, or the newest run under ``root`` (``announce(path)`` is told)."""
    from ..learn.checkpoint import list_checkpoints
    from ..learn.trainer import newest_run_dir

    if run is None:
        found = newest_run_dir(root)
        if found is None:
            raise UrmaError(f"no run with a checkpoint under {root}/ (train one with `urma train`, "
                            "or name one with --from RUN)")
        if announce is not None:
            announce(found)
        path = found
    else:
        path = Path(run)
        if not path.is_dir() and (Path(root) / str(run)).is_dir():
            path = Path(root) / str(run)
    if not path.is_dir():
        raise UrmaError("run folder not found", path=path)
    cfg_path = path / "config.yaml"
    if not cfg_path.is_file():
        raise UrmaError("not a run folder (no config.yaml)", path=path)
    config = load_yaml(cfg_path)
    if not isinstance(config, dict) or not isinstance(config.get("train"), dict) or "robots" not in config["train"]:
        raise UrmaError("not a run configuration (no 'train' section with robots)", path=cfg_path)
    ckpts = list_checkpoints(path / "checkpoints")
    if not ckpts:
        raise UrmaError("the run has no checkpoint yet", path=path / "checkpoints")
    return RunInfo(path=path, config=config, checkpoint=ckpts[-1])
