#!/usr/bin/env python3
"""Ship a finished run as a pretrained run: ``pretrained/NAME/``, which ``--from pretrained:NAME``
reads (``--from pretrained`` is NAME = ``urma_quadrupeds_long``, ``DEFAULT_PRETRAINED`` in
``urma_cli/evaluate/runs.py``).

    python scripts/ship_pretrained.py RUN_DIR NAME --command "urma train --robots quadrupeds ..."

Copies into a new folder, in the layout of a run folder:

- ``config.yaml``;
- the newest *valid* checkpoint only, ``checkpoints/ckpt_<iteration>.json`` + ``.msgpack``
  (valid: the JSON side file reads, its weights file exists and matches the SHA-256 it records;
  older or broken checkpoints are left behind), its weights without the optimizer state
  (``learn.checkpoint.params_only``: a third of the size; evaluating, rendering, exporting and
  fine-tuning read the parameters alone, a fine-tune starts a fresh Adam; resuming a shipped
  run is refused) and its side file with their SHA-256 and ``params_only: true``;
- ``metrics.csv`` and ``curves.png`` when the run has them;

and writes ``pretrained.yaml``: the source run, robots, architecture, preset, steps per robot,
global step, iteration, wall time (all from the checkpoint's side file) and the command that
trained it (``--command``; not recorded anywhere else in a run folder).

Refuses with one line and exit status 2 when RUN_DIR has no config.yaml or no valid
checkpoint, or when NAME is already shipped (``--force`` replaces it). The destination root is
``urma_cli.paths.pretrained_dir()``: ``pretrained/`` of the checkout, or ``URMA_PRETRAINED_DIR``
when set; ``--root DIR`` names another. The folder is assembled beside its destination and
renamed into place, so a failed copy leaves no half-shipped run.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import os
import re
import shutil
import sys
from datetime import datetime
from pathlib import Path

try:
    import urma_cli  # noqa: F401
except ImportError:  # run from a checkout without the package installed
    sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from urma_cli import __version__
from urma_cli.errors import UrmaError
from urma_cli.learn.checkpoint import params_only
from urma_cli.paths import pretrained_dir
from urma_cli.yamlio import load_yaml, write_yaml

_CKPT = re.compile(r"^ckpt_(\d+)\.json$")
EXTRAS = ("metrics.csv", "curves.png")


def newest_valid_checkpoint(folder: Path) -> tuple[Path, Path, dict] | None:
    """(side file, weights file, side-file contents) of the newest valid checkpoint, or None."""
    if not folder.is_dir():
        return None
    found = sorted(((int(m.group(1)), p) for p in folder.iterdir() if (m := _CKPT.match(p.name))), reverse=True)
    for _, side in found:
        try:
            meta = json.loads(side.read_text())
            pack = side.with_name(meta.get("weights", side.with_suffix(".msgpack").name))
            blob = pack.read_bytes()
        except (OSError, ValueError, AttributeError):
            continue
        if meta.get("sha256") and hashlib.sha256(blob).hexdigest() != meta["sha256"]:
            continue
        return side, pack, meta
    return None


def ship(run_dir: Path, name: str, command: str | None = None, root: Path | None = None,
         force: bool = False) -> Path:
    """Copy ``run_dir`` to ``root/name`` (see the module docstring); returns the new folder."""
    if not name or "/" in name or "\\" in name or name.startswith("."):
        raise UrmaError(f"'{name}' is not a plain folder name")
    run_dir = Path(run_dir)
    if not run_dir.is_dir():
        raise UrmaError("run folder not found", path=run_dir)
    cfg_path = run_dir / "config.yaml"
    if not cfg_path.is_file():
        raise UrmaError("not a run folder (no config.yaml)", path=run_dir)
    config = load_yaml(cfg_path)
    train = config.get("train") if isinstance(config, dict) else None
    if not isinstance(train, dict) or "robots" not in train:
        raise UrmaError("not a run configuration (no 'train' section with robots)", path=cfg_path)
    found = newest_valid_checkpoint(run_dir / "checkpoints")
    if found is None:
        raise UrmaError("the run has no valid checkpoint (nothing to ship)", path=run_dir / "checkpoints")
    side, pack, meta = found

    root = Path(root) if root is not None else pretrained_dir()
    dest = root / name
    if dest.exists() and not force:
        raise UrmaError("already shipped (--force replaces it)", path=dest)
    if dest.resolve() in [run_dir.resolve(), *run_dir.resolve().parents]:
        raise UrmaError(f"the run lies in the destination {dest}; ship it under another NAME", path=run_dir)
    root.mkdir(parents=True, exist_ok=True)
    tmp = root / f".{name}.shipping-{os.getpid()}"
    shutil.rmtree(tmp, ignore_errors=True)
    try:
        (tmp / "checkpoints").mkdir(parents=True)
        shutil.copy2(cfg_path, tmp / "config.yaml")
        weights = params_only(pack.read_bytes())  # a policy to use and fine-tune, not to resume
        (tmp / "checkpoints" / pack.name).write_bytes(weights)
        shipped_meta = dict(meta, sha256=hashlib.sha256(weights).hexdigest(), params_only=True)
        (tmp / "checkpoints" / side.name).write_text(json.dumps(shipped_meta, indent=1, sort_keys=True) + "\n")
        copied = [f for f in EXTRAS if (run_dir / f).is_file()]
        for f in copied:
            shutil.copy2(run_dir / f, tmp / f)
        wall = meta.get("wall_time")
        record = {
            "name": name,
            "source_run": str(run_dir.resolve()),
            "checkpoint": side.name,
            "robots": list(meta.get("robots", train["robots"])),
            "arch": str(meta.get("arch", train.get("arch", "urma"))),
            "preset": train.get("preset"),
            "steps_per_robot": meta.get("steps_per_robot"),
            "global_step": meta.get("global_step"),
            "iteration": meta.get("iteration"),
            "wall_time_s": None if wall is None else round(float(wall), 1),
            "wall_time_h": None if wall is None else round(float(wall) / 3600.0, 2),
            "saved_at": meta.get("saved_at"),
            "command": command,
            "files": ["config.yaml", f"checkpoints/{side.name}", f"checkpoints/{pack.name}", *copied],
            "shipped_at": datetime.now().isoformat(timespec="seconds"),
            "urma_version": __version__,
        }
        write_yaml(tmp / "pretrained.yaml", record)
        if dest.exists():
            shutil.rmtree(dest)
        os.replace(tmp, dest)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    return dest


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="ship_pretrained.py",
                                 description="Copy a finished run folder into pretrained/NAME/ "
                                             "(newest valid checkpoint only) and write pretrained.yaml.")
    ap.add_argument("run_dir", type=Path, metavar="RUN_DIR", help="the finished run folder (e.g. runs/<run>)")
    ap.add_argument("name", metavar="NAME", help="the shipped run's name (--from pretrained:NAME)")
    ap.add_argument("--command", default=None, help="the command that trained the run (recorded in pretrained.yaml)")
    ap.add_argument("--root", type=Path, default=None,
                    help="pretrained folder to ship into (default: pretrained/ or URMA_PRETRAINED_DIR)")
    ap.add_argument("--force", action="store_true", help="replace an already shipped NAME")
    args = ap.parse_args(argv)
    try:
        dest = ship(args.run_dir, args.name, command=args.command, root=args.root, force=args.force)
    except UrmaError as exc:
        print(f"ship_pretrained: error: {exc}", file=sys.stderr)
        return 2
    meta = load_yaml(dest / "pretrained.yaml")
    print(f"shipped {args.run_dir} as {dest} ({meta['checkpoint']}, {meta['steps_per_robot']} steps/robot on "
          f"{', '.join(meta['robots'])}); use it with --from pretrained:{args.name}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
