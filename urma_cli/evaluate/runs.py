"""Run folders: which run ``--from`` means, its configuration and its newest checkpoint.

A run folder is what ``urma train`` (or ``urma finetune``) writes: ``config.yaml`` with a
``train`` section, ``checkpoints/ckpt_<iteration>.json`` + ``.msgpack``, ``metrics.csv``.
When ``--from`` is left out, the newest run under ``runs/`` (the one whose newest checkpoint
was written last, :func:`urma_cli.learn.trainer.newest_run_dir`) is used and printed.

Pretrained runs: ``--from pretrained`` is the shipped run ``pretrained/<DEFAULT_PRETRAINED>/``
and ``--from pretrained:NAME`` the shipped run ``pretrained/NAME/``
(:func:`urma_cli.paths.pretrained_dir`; ``URMA_PRETRAINED_DIR`` replaces it). They have the
layout of a run folder (plus ``pretrained.yaml``, written by ``scripts/ship_pretrained.py``)
and are read-only: :func:`refuse_pretrained_output` keeps every command's output out of them.

``--from X`` is resolved in this order: the folder ``X``; ``runs/X``; then, for ``pretrained``
or ``pretrained:NAME``, the shipped run. (For those two spellings a folder ``X`` or ``runs/X``
counts only if it is a run folder, with a ``config.yaml``: in a checkout ``pretrained/`` is the
folder of all shipped runs, not a run.)

``--checkpoint`` (eval, render, export, finetune) picks another checkpoint than the newest: an
iteration of the run's ``checkpoints/`` or a checkpoint file elsewhere (e.g. one copied aside
while the run kept only its last few), which must come from a run of the same architecture on
the same robots.
"""

from __future__ import annotations

import sys
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from ..errors import UrmaError
from ..paths import pretrained_dir
from ..yamlio import load_yaml

RUNS_ROOT = Path("runs")
CHECKPOINT_HELP = ("checkpoint of --from to use instead of its newest: an iteration number (see the run's "
                   "checkpoints/) or a checkpoint's .json/.msgpack file")
PRETRAINED = "pretrained"               # --from pretrained, --from pretrained:NAME
DEFAULT_PRETRAINED = "urma_quadrupeds_long"  # the run --from pretrained means


@dataclass(frozen=True)
class RunInfo:
    path: Path
    config: dict[str, Any]          # the whole config.yaml
    checkpoint: Path                # newest checkpoint side file (JSON)
    pretrained: str | None = None   # the shipped run's name (read-only folder), else None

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
        return f"{PRETRAINED}:{self.pretrained}" if self.pretrained else self.path.name


def curriculum_position(config: dict[str, Any], steps_per_robot: int) -> int:
    """Where a run's penalty curriculum stands after ``steps_per_robot`` of its own steps: a
    fine-tuning run (config.yaml's ``finetune`` record) continued its parent's from
    ``curriculum_offset``."""
    return int(steps_per_robot) + int((config.get("finetune") or {}).get("curriculum_offset", 0))


def pretrained_name(run: Path | str) -> str | None:
    """The shipped run ``run`` names (``pretrained`` -> :data:`DEFAULT_PRETRAINED`,
    ``pretrained:NAME`` -> NAME), or None when it is no such spelling."""
    s = str(run)
    if s == PRETRAINED:
        return DEFAULT_PRETRAINED
    if not s.startswith(PRETRAINED + ":"):
        return None
    return s[len(PRETRAINED) + 1:] or DEFAULT_PRETRAINED


def pretrained_names() -> list[str]:
    """The shipped pretrained runs (folders with a config.yaml under the pretrained folder)."""
    root = pretrained_dir()
    if not root.is_dir():
        return []
    return sorted(d.name for d in root.iterdir() if d.is_dir() and (d / "config.yaml").is_file())


def pretrained_run_dir(name: str) -> Path:
    """The folder of the shipped pretrained run ``name``; a one-line error listing the shipped
    ones when there is none of that name."""
    if not name or "/" in name or "\\" in name or name.startswith("."):
        raise UrmaError(f"'{PRETRAINED}:{name}': a shipped run is named {PRETRAINED}:NAME, NAME a plain folder name")
    path = pretrained_dir() / name
    if not (path / "config.yaml").is_file():
        available = ", ".join(pretrained_names()) or "none"
        raise UrmaError(f"no pretrained run '{name}' is shipped (available: {available})")
    return path


def is_pretrained_path(path: Path | str) -> bool:
    """Whether ``path`` lies in the pretrained folder (read-only shipped data)."""
    try:
        Path(path).resolve().relative_to(pretrained_dir().resolve())
    except ValueError:
        return False
    return True


def refuse_pretrained_output(path: Path | str | None, what: str = "output") -> None:
    """A one-line error when a command would write ``path`` into the pretrained folder."""
    if path is not None and is_pretrained_path(path):
        raise UrmaError(f"the pretrained runs are read-only shipped data; write the {what} elsewhere", path=path)


def resolve_run(run: Path | str | None, root: Path | str = RUNS_ROOT, announce=None,
                checkpoint: str | None = None) -> RunInfo:
    """The run ``--from`` names (a folder, ``runs/NAME``, ``pretrained``, ``pretrained:NAME``),
    or the newest run under ``root`` (``announce(path)`` is told); ``checkpoint`` (``--checkpoint``:
    an iteration or a checkpoint file, see :func:`chosen_checkpoint`) instead of its newest."""
    # learn/ loads JAX (about 2.5 s, measured with python -X importtime), and every command imports
    # this module at start-up for refuse_pretrained_output: so learn/ is imported here, when a run is read
    from ..learn.checkpoint import list_checkpoints, newest_valid_checkpoint
    from ..learn.trainer import newest_run_dir

    pretrained = None
    if run is None:
        found = newest_run_dir(root)
        if found is None:
            raise UrmaError(f"no run with a checkpoint under {root}/ (train one with `urma train`, "
                            "name one with --from RUN, or use the shipped --from pretrained)")
        if announce is not None:
            announce(found)
        path = found
    else:
        path = Path(run)
        name = pretrained_name(run)

        def usable(p: Path) -> bool:
            return p.is_dir() and (name is None or (p / "config.yaml").is_file())

        if not usable(path):
            if usable(Path(root) / str(run)):
                path = Path(root) / str(run)
            elif name is not None:
                path = pretrained_run_dir(name)
                pretrained = name
    if not path.is_dir():
        raise UrmaError("run folder not found", path=path)
    if pretrained is None and is_pretrained_path(path):  # a shipped run named by its path
        pretrained = path.resolve().name
    cfg_path = path / "config.yaml"
    if not cfg_path.is_file():
        raise UrmaError("not a run folder (no config.yaml)", path=path)
    config = load_yaml(cfg_path)
    if not isinstance(config, dict) or not isinstance(config.get("train"), dict) or "robots" not in config["train"]:
        raise UrmaError("not a run configuration (no 'train' section with robots)", path=cfg_path)
    from ..learn.config import TrainConfig  # (JAX: see above)

    TrainConfig.from_dict(config["train"], path=cfg_path)  # types, robot names, known keys: one line
    if checkpoint is not None:
        chosen = chosen_checkpoint(path, checkpoint, str(config["train"].get("arch", "urma")),
                                   [str(r) for r in config["train"]["robots"]])
        return RunInfo(path=path, config=config, checkpoint=chosen, pretrained=pretrained)
    if not list_checkpoints(path / "checkpoints"):
        raise UrmaError("the run has no checkpoint yet", path=path / "checkpoints")
    newest = newest_valid_checkpoint(path / "checkpoints", warn=_warn)
    if newest is None:
        raise UrmaError("no checkpoint of the run is readable (every one is corrupt or incomplete)",
                        path=path / "checkpoints")
    return RunInfo(path=path, config=config, checkpoint=newest, pretrained=pretrained)


def chosen_checkpoint(run_dir: Path, choice: str, arch: str, robots: list[str]) -> Path:
    """The side file (JSON) of the checkpoint ``--checkpoint CHOICE`` names: an iteration number
    (``ckpt_<N>.json`` in ``run_dir/checkpoints``) or the path of a checkpoint's ``.json`` or
    ``.msgpack``; its weights checked against their checksum, and written by a run of
    architecture ``arch`` on ``robots`` (the run's)."""
    from ..learn.checkpoint import list_checkpoints, read_meta, read_weights

    text = str(choice).strip()
    if text.isascii() and text.isdigit():
        path = Path(run_dir) / "checkpoints" / f"ckpt_{int(text):08d}.json"
        if not path.is_file():
            have = [str(int(p.stem.split("_")[1])) for p in list_checkpoints(Path(run_dir) / "checkpoints")]
            raise UrmaError(f"--checkpoint {text}: the run has no checkpoint of that iteration (it has: "
                            f"{', '.join(have) or 'none'})", path=Path(run_dir) / "checkpoints")
    else:
        path = Path(text)
        if path.suffix == ".msgpack":
            path = path.with_suffix(".json")
        if path.suffix != ".json":
            raise UrmaError("--checkpoint: give an iteration number or a checkpoint's .json or .msgpack file",
                            path=path)
        if not path.is_file():
            raise UrmaError("--checkpoint: no such checkpoint (its .json side file is missing)", path=path)
    meta = read_meta(path)
    read_weights(path, meta)  # present and matching its checksum: one line otherwise
    if str(meta.get("arch", arch)) != arch:
        raise UrmaError(f"--checkpoint is a '{meta.get('arch')}' checkpoint; the run {run_dir} is '{arch}'",
                        path=path)
    if "robots" in meta and list(meta["robots"]) != list(robots):
        raise UrmaError(f"--checkpoint was trained on {', '.join(map(str, meta['robots']))}; the run {run_dir} "
                        f"on {', '.join(robots)}", path=path)
    return path


def _warn(message: str) -> None:
    print(f"urma: warning: {message}", file=sys.stderr)
