"""Ctrl-C and SIGTERM as a request to stop, checked between training iterations.

A signal handler that raises (Python's default for SIGINT) interrupts whatever runs at that
moment: a MuJoCo rollout on the physics threads, an XLA compilation, an asynchronous JAX
computation. Raised in the first iteration after a resume it left compiler threads running
into interpreter shutdown, and the process segfaulted after saving (issue 12). So the
handler only records the signal; the training loop finishes its iteration (a few seconds; the
first one includes the compilation), saves and exits with 128 + the signal number (130 for
SIGINT, 143 for SIGTERM). A second signal raises ``KeyboardInterrupt`` at once, for a user
who will not wait; the loop then saves the state of the last completed iteration.
"""

from __future__ import annotations

import signal
import threading
from contextlib import contextmanager

SIGNALS = (signal.SIGINT, signal.SIGTERM)


class StopRequest:
    def __init__(self):
        self.signum: int | None = None
        self._depth = 0
        self._previous: dict[int, object] = {}

    @property
    def requested(self) -> bool:
        return self.signum is not None

    @property
    def exit_code(self) -> int:
        return 128 + int(self.signum or signal.SIGINT)

    def _handle(self, signum, frame) -> None:
        if self.signum is not None:
            raise KeyboardInterrupt
        self.signum = signum

    @contextmanager
    def catching(self):
        """Route SIGINT/SIGTERM to this request while the block runs (nested blocks share it;
        outside the main thread nothing is installed)."""
        install = self._depth == 0 and threading.current_thread() is threading.main_thread()
        if install:
            self.signum = None
            self._previous = {s: signal.getsignal(s) for s in SIGNALS}
            for s in SIGNALS:
                signal.signal(s, self._handle)
        self._depth += 1
        try:
            yield self
        finally:
            self._depth -= 1
            if install:
                for s, h in self._previous.items():
                    signal.signal(s, h)


STOP = StopRequest()
