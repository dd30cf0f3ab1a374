"""Safe YAML in and deterministic YAML out."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import yaml

from .errors import UrmaError, read_bytes

# libyaml's C loader when PyYAML was built with it (same safe subset, several times faster)
_SAFE_LOADER = getattr(yaml, "CSafeLoader", yaml.SafeLoader)


def load_yaml(path: str | Path) -> Any:
    path = Path(path)
    data = read_bytes(path)
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise UrmaError(f"not UTF-8 text (byte {exc.start})", path=path) from None
    try:
        return yaml.load(text, Loader=_SAFE_LOADER)  # noqa: S506 - a safe loader
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f" at line {mark.line + 1}" if mark is not None else ""
        raise UrmaError(f"invalid YAML{where}: {getattr(exc, 'problem', exc)}", path=path) from None


def _clean(obj: Any) -> Any:
    """numpy scalars/arrays and tuples to plain Python so that the dump is stable and safe."""
    import numpy as np

    if isinstance(obj, dict):
        return {str(k): _clean(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [_clean(v) for v in obj]
    if isinstance(obj, np.ndarray):
        return _clean(obj.tolist())
    if isinstance(obj, np.generic):
        return obj.item()
    if isinstance(obj, float):
        return float(f"{obj:.6g}") if obj == obj and abs(obj) != float("inf") else obj
    return obj


def dump_yaml(data: Any) -> str:
    return yaml.safe_dump(_clean(data), sort_keys=False, default_flow_style=None, width=100)


def write_yaml(path: str | Path, data: Any) -> None:
    atomic_write(Path(path), dump_yaml(data).encode())


def atomic_write(path: Path, data: bytes, what: str = "") -> None:
    """Write ``data`` to a temporary file beside ``path``, flushed to disk, then renamed over it:
    a full disk or a kill never leaves half a file, and a write error is one UrmaError naming
    ``path`` (``what``: e.g. "the checkpoint", for the message)."""
    import os

    tmp = path.with_name(f".{path.name}.tmp")
    try:
        with open(tmp, "wb") as fh:
            fh.write(data)
            fh.flush()
            os.fsync(fh.fileno())
        os.replace(tmp, path)
    except OSError as exc:  # full disk, read-only folder: nothing half-written stays behind
        tmp.unlink(missing_ok=True)
        raise UrmaError(f"cannot write{' ' + what if what else ''} ({exc.strerror})", path=path) from None
