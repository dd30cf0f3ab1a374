"""Run the `urma` CLI in-process, as a user would from the shell (shared by the tests)."""

from __future__ import annotations

import sys

from urma_cli.main import main


def run_cli(args: list[str], monkeypatch, capsys) -> tuple[int, str, str]:
    """``urma ARGS`` in this process: (exit code, stdout, stderr)."""
    monkeypatch.setattr(sys, "argv", ["urma", *args])
    code = 0
    try:
        main()
    except SystemExit as exc:
        code = exc.code or 0
    out, err = capsys.readouterr()
    return code, out, err
