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
