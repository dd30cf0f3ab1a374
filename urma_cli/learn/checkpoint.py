"""Checkpoints without pickle: ``ckpt_<iteration>.msgpack`` + ``ckpt_<iteration>.json``.

The msgpack file (``flax.serialization.to_bytes``) holds the parameters and the Optax state
(a shipped policy's, the parameters only: :func:`params_only`);
the JSON side file holds everything else: step counters, RNG states (JAX key data and the
numpy bit-generator state), the configuration, the robot list, the architecture and the
SHA-256 of the msgpack file. Both are written to a temporary file in the same folder, flushed
to disk and renamed (``os.replace``), the JSON last: a checkpoint exists only once its JSON
exists, so a ``kill -9`` at any moment leaves the previous checkpoint intact.

Readers take the newest checkpoint that is whole (:func:`newest_valid_checkpoint`): an
unreadable side file, a missing weights file or a checksum mismatch makes them fall back to
the next older one and say which file they skipped. Each save removes what a killed save can
leave behind: temporary files and weights whose side file is gone (orphans).
"""

from __future__ import annotations

import hashlib
import json
import re
from pathlib import Path
from typing import Any

import flax.serialization
import jax
import numpy as np

from ..errors import UrmaError
from ..yamlio import atomic_write
from .ppo import TrainState

_NAME = re.compile(r"^ckpt_(\d+)\.json$")


def _atomic_write(path: Path, data: bytes) -> None:
    atomic_write(path, data, "the checkpoint")


def key_to_json(key) -> list[int]:
    return [int(x) for x in np.asarray(jax.random.key_data(key)).ravel()]


def key_from_json(data: list[int]):
    return jax.random.wrap_key_data(np.asarray(data, dtype=np.uint32))


def save_checkpoint(folder: Path, iteration: int, state: TrainState, meta: dict[str, Any], keep: int = 3) -> Path:
    """Write checkpoint ``iteration``; keep the newest ``keep`` (0 = all). Returns the JSON path."""
    folder.mkdir(parents=True, exist_ok=True)
    blob = flax.serialization.to_bytes({"params": state.params, "opt_state": state.opt_state})
    pack = folder / f"ckpt_{iteration:08d}.msgpack"
    _atomic_write(pack, blob)
    side = dict(meta, iteration=iteration, weights=pack.name, sha256=hashlib.sha256(blob).hexdigest())
    js = folder / f"ckpt_{iteration:08d}.json"
    _atomic_write(js, (json.dumps(side, indent=1, sort_keys=True) + "\n").encode())
    if keep > 0:
        for old in list_checkpoints(folder)[:-keep]:
            old.unlink(missing_ok=True)
            old.with_suffix(".msgpack").unlink(missing_ok=True)
    remove_orphans(folder)
    return js


def remove_orphans(folder: Path) -> list[Path]:
    """Delete temporary files of interrupted saves and weights without a side file; returns them."""
    removed = []
    for p in folder.iterdir():
        orphan = p.suffix == ".msgpack" and not p.with_suffix(".json").is_file()
        if orphan or (p.name.startswith(".ckpt_") and p.name.endswith(".tmp")):
            p.unlink(missing_ok=True)
            removed.append(p)
    return removed


def list_checkpoints(folder: Path) -> list[Path]:
    """Complete checkpoints (JSON side file present), oldest first."""
    if not folder.is_dir():
        return []
    found = [(int(m.group(1)), p) for p in folder.iterdir() if (m := _NAME.match(p.name))]
    return [p for _, p in sorted(found)]


def read_meta(path: Path) -> dict[str, Any]:
    try:
        meta = json.loads(path.read_text())
    except (OSError, ValueError) as exc:  # ValueError covers undecodable bytes too
        raise UrmaError(f"unreadable checkpoint side file ({exc})", path=path) from None
    if not isinstance(meta, dict):
        raise UrmaError("checkpoint side file is not a JSON object", path=path)
    return meta


def read_weights(path: Path, meta: dict[str, Any]) -> tuple[Path, bytes]:
    """The msgpack file of the checkpoint whose side file is ``path``: (its path, its bytes),
    the SHA-256 recorded in ``meta`` checked."""
    pack = path.with_name(meta.get("weights", path.with_suffix(".msgpack").name))
    try:
        blob = pack.read_bytes()
    except OSError:
        raise UrmaError("checkpoint weights file is missing", path=pack) from None
    if meta.get("sha256") and hashlib.sha256(blob).hexdigest() != meta["sha256"]:
        raise UrmaError("checkpoint weights do not match their checksum (corrupt file)", path=pack)
    return pack, blob


def newest_valid_checkpoint(folder: Path, warn=None) -> Path | None:
    """The newest checkpoint whose side file parses and whose weights match their checksum;
    ``warn(message)`` is told of every newer one skipped. None when there is no valid one."""
    for path in reversed(list_checkpoints(folder)):
        try:
            read_weights(path, read_meta(path))
        except UrmaError as exc:
            if warn is not None:
                warn(f"skipped checkpoint {path.name}: {exc}")
            continue
        return path
    return None


def params_only(blob: bytes) -> bytes:
    """The weights of a checkpoint without its optimizer state: what a shipped policy needs
    (evaluating, rendering, exporting and fine-tuning read the parameters alone; a fine-tune
    starts a fresh Adam) at a third of the size (Adam keeps two moments per parameter)."""
    state = flax.serialization.msgpack_restore(blob)
    if not isinstance(state, dict) or "params" not in state:
        raise UrmaError("checkpoint weights hold no parameters")
    return flax.serialization.msgpack_serialize({"params": state["params"]})


def load_checkpoint(path: Path, template: TrainState, optimizer: bool = True) -> tuple[TrainState, dict[str, Any]]:
    """Restore a checkpoint into the structure of ``template`` (a freshly initialised state).

    ``optimizer=False``: the parameters alone (the template's optimizer state is returned),
    which also reads a checkpoint shipped without its optimizer state (:func:`params_only`);
    resuming one (``optimizer=True``) is refused in one line."""
    meta = read_meta(path)
    pack, blob = read_weights(path, meta)
    try:
        raw = flax.serialization.msgpack_restore(blob)
    except Exception as exc:
        raise UrmaError(f"unreadable checkpoint weights ({str(exc).splitlines()[0][:120]})", path=pack) from None
    if not isinstance(raw, dict) or "params" not in raw:
        raise UrmaError("checkpoint weights hold no parameters", path=pack)
    if optimizer and "opt_state" not in raw:
        raise UrmaError("the checkpoint holds the parameters only, without the optimizer state (a shipped "
                        "policy): it can be evaluated or fine-tuned (urma finetune --from), not resumed", path=pack)
    try:  # structure mismatch: other architecture or robot set
        params = flax.serialization.from_state_dict(template.params, raw["params"])
        opt_state = flax.serialization.from_state_dict(template.opt_state, raw["opt_state"]) if optimizer \
            else template.opt_state
    except Exception as exc:
        raise UrmaError(f"checkpoint does not fit this network ({str(exc).splitlines()[0][:160]})", path=pack) from None
    shapes_ok = jax.tree_util.tree_all(jax.tree_util.tree_map(
        lambda a, b: np.shape(a) == np.shape(b), params, template.params))
    if not shapes_ok:
        raise UrmaError("checkpoint parameter shapes do not fit this network", path=pack)
    return TrainState(params, opt_state), meta
