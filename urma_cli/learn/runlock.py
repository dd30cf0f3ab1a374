"""One writer per run folder: an exclusive OS file lock on ``<run>/.lock``.

``train``, ``train --resume`` and ``finetune`` hold it for as long as they write the folder;
a second writer is refused with one line naming the holder's PID. The lock is ``flock`` on an
open file, so the kernel releases it when the holder exits in any way (``kill -9`` included):
a stale ``.lock`` file left behind never blocks anyone. Readers (eval, plot, render, export)
take no lock; every file they read is written atomically (temporary file + rename) or is the
append-only metrics.csv.
"""

from __future__ import annotations

import fcntl
import os
from pathlib import Path

from ..errors import UrmaError

LOCK_NAME = ".lock"


class RunLock:
    """Held from construction until :meth:`release` (or process exit)."""

    def __init__(self, run_dir: Path):
        self.path = Path(run_dir) / LOCK_NAME
        try:
            self.path.parent.mkdir(parents=True, exist_ok=True)
            fd = os.open(self.path, os.O_RDWR | os.O_CREAT, 0o644)
        except OSError as exc:
            raise UrmaError(f"cannot create the run folder's lock file ({exc.strerror})", path=self.path) from None
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            holder = _read_pid(fd)
            os.close(fd)
            raise UrmaError(f"the run folder is in use by another urma process (PID {holder}); "
                            "wait for it to finish or stop it first", path=self.path.parent) from None
        os.ftruncate(fd, 0)
        os.write(fd, f"{os.getpid()}\n".encode())
        self._fd: int | None = fd

    def release(self) -> None:
        if self._fd is not None:
            fcntl.flock(self._fd, fcntl.LOCK_UN)
            os.close(self._fd)
            self._fd = None

    def __enter__(self) -> RunLock:
        return self

    def __exit__(self, *exc) -> None:
        self.release()


def _read_pid(fd: int) -> str:
    try:
        os.lseek(fd, 0, os.SEEK_SET)
        text = os.read(fd, 32).decode(errors="replace").strip()
    except OSError:
        text = ""
    return text or "unknown"
