"""The `urma` command line. Each command lives in its own module under `urma_cli/commands/`
and registers itself with :func:`register`; heavy imports (MuJoCo, JAX) happen inside the
commands so that `urma --help` is instant."""

from __future__ import annotations

import os
import sys

import typer
from rich.console import Console
from rich.markup import escape

from .commands import add_robot, bench, cache, check, distill, evaluate, export, finetune, plot, render, robots, train
from .errors import UrmaError

app = typer.Typer(
    name="urma",
    help=(
        "Onboard any legged robot and train one locomotion policy for all of them "
        "(URMA, 'One Policy to Run Them All', CoRL 2024)."
    ),
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
    rich_markup_mode="rich",
)

# one module per command, in the order `urma --help` lists them; each has register(app)
COMMANDS = (add_robot, robots, train, distill, check, bench, finetune, evaluate, plot, render, export, cache)
for _command in COMMANDS:
    _command.register(app)

err = Console(stderr=True)


def main() -> None:
    try:
        app(prog_name="urma")
    except UrmaError as exc:
        err.print(f"[bold red]urma: error:[/] {escape(str(exc))}", highlight=False, soft_wrap=True)
        sys.exit(2)
    except KeyboardInterrupt:
        err.print("[yellow]urma: interrupted[/]")
        sys.exit(130)
    except OSError as exc:  # a read-only folder, a full disk, a file that vanished: one line, no traceback
        if os.environ.get("URMA_TRACEBACK"):
            raise
        where = f"{exc.filename}: " if exc.filename else ""
        err.print(f"[bold red]urma: error:[/] {escape(where + str(exc.strerror or exc))}", highlight=False,
                  soft_wrap=True)
        sys.exit(2)


if __name__ == "__main__":
    main()
