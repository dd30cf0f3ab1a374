"""User-facing errors: one line, naming the file and the problem, non-zero exit, no traceback."""

from __future__ import annotations

from pathlib import Path


class UrmaError(Exception):
    """An error caused by the user's input or environment.

    The CLI prints ``urma: error: <message>`` and exits with code 2. Raise it with the
    file the problem is in whenever there is one: ``UrmaError("bad XML", path=p)``.
    """

    def __init__(self, message: str, path: str | Path | None = None):
        self.path = None if path is None else str(path)
        super().__init__(f"{self.path}: {message}" if self.path else message)


def read_bytes(path: str | Path, what: str | None = None) -> bytes:
    """The bytes of ``path``, or a one-line UrmaError naming it when it is missing or cannot be
    read. ``what`` names the kind of file in the message ("visual mesh": "visual mesh file not
    found", "cannot read the visual mesh (...)"); without it, "file not found", "cannot read (...)"."""
    path = Path(path)
    try:
        return path.read_bytes()
    except FileNotFoundError:
        raise UrmaError(f"{what} file not found" if what else "file not found", path=path) from None
    except OSError as exc:
        where = f" the {what}" if what else ""
        raise UrmaError(f"cannot read{where} ({exc.strerror})", path=path) from None
