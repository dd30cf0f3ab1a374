"""The `urma` command line. Each command lives in its own module under `urma_cli/commands/`
and registers itself with :func:`register`; heavy imports (MuJoCo, JAX) happen inside the
commands so that `urma --help` is instant."""

from __future__ import annotations

import importlib
import sys

import typer
from rich.console import Console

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

# command modules, in the order `urma --help` lists them
COMMAND_MODULES: list[str] = [
    "add_robot",
    "robots",
    "train",
    "check",
    "bench",
    "finetune",
    "evaluate",
    "plot",
    "render",
    "export",
]

for _mod in COMMAND_MODULES:
    importlib.import_module(f"urma_cli.commands.{_mod}").register(app)

err = Console(stderr=True)


def main() -> None:
    try:
        app(prog_name="urma")
    except UrmaError as exc:
        err.print(f"[bold red]urma: error:[/] {exc}", highlight=False, soft_wrap=True)
        sys.exit(2)
    except KeyboardInterrupt:
        err.print("[yellow]urma: interrupted[/]")
        sys.exit(130)


if __name__ == "__main__":
    main()
