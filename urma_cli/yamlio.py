"""Safe YAML in and deterministic YAML out."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import yaml

from .errors import UrmaError

# libyaml's C loader when PyYAML was built with it (same safe subset, several times faster)
_SAFE_LOADER = getattr(yaml, "CSafeLoader", yaml.SafeLoader)


def load_yaml(path: str | Path) -> Any:
    path = Path(path)
    try:
        text = path.read_text()
    except FileNotFoundError:
        raise UrmaError("file not found", path=path) from None
    except OSError as exc:
        raise UrmaError(f"cannot read ({exc.strerror})", path=path) from None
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
    """Write atomically: a temporary file beside ``path``, renamed over it once complete (a full
    disk or a kill never leaves half a file); write errors become one-line UrmaErrors."""
    atomic_write_text(Path(path), dump_yaml(data))


def atomic_write_text(path: Path, text: str) -> None:
    import os

    tmp = path.with_name(f".{path.name}.tmp")
    try:
        with open(tmp, "w") as fh:
            fh.write(text)
            fh.flush()
            os.fsync(fh.fileno())
        os.replace(tmp, path)
    except OSError as exc:
        tmp.unlink(missing_ok=True)
        raise UrmaError(f"cannot write ({exc.strerror})", path=path) from None
