"""`urma cache`: the mesh cache (visual meshes converted for rendering, urma_cli/meshes.py):
where it is, how large, and removing what no load can reach or all of it."""

from __future__ import annotations

import json

import typer
from rich.console import Console

from ..errors import UrmaError

HELP = """Show the mesh cache, or clean it.

Visual meshes MuJoCo cannot read (COLLADA .dae: Go1, Go2, A1, B1, ANYmal...) are converted once per machine into STL parts for `urma render` and kept in the cache folder ($URMA_CACHE_DIR/meshes, else $XDG_CACHE_HOME/urma/meshes, else ~/.cache/urma/meshes). A folder written by another version of the conversion is never read again; nothing is removed on its own.

--prune removes those folders, incomplete ones, and the temporary folders of conversions that were killed (older than an hour). --clear removes every folder: the next render converts again (Go1's 38 MB of COLLADA take about a minute)."""


def _mb(n: int) -> str:
    return f"{n / 1e6:.1f} MB"


def register(app: typer.Typer) -> None:
    @app.command("cache", help=HELP)
    def cache(
        prune: bool = typer.Option(False, "--prune", help="remove the folders this version cannot use"),
        clear: bool = typer.Option(False, "--clear", help="remove every folder of the mesh cache"),
        json_out: bool = typer.Option(False, "--json", help="print the cache (after any removal) as JSON"),
    ) -> None:
        from .. import meshes  # numpy: not for `urma --help`

        if prune and clear:
            raise UrmaError("--prune and --clear exclude each other (--clear removes every folder)")
        root = meshes.cache_dir()
        removed = meshes.prune_cache(root, everything=clear) if (prune or clear) else []
        entries = meshes.cache_entries(root)
        current = [e for e in entries if e.current]
        stale = [e for e in entries if not e.current]
        if json_out:
            typer.echo(json.dumps({
                "path": str(root), "format": meshes.FORMAT,
                "entries": len(entries), "current": len(current), "unusable": len(stale),
                "bytes": sum(e.bytes for e in entries), "unusable_bytes": sum(e.bytes for e in stale),
                "removed": len(removed), "removed_bytes": sum(e.bytes for e in removed)}, indent=2))
            return
        console = Console()
        if removed:
            console.print(f"removed {len(removed)} folder{'s' * (len(removed) != 1)} "
                          f"({_mb(sum(e.bytes for e in removed))})")
        if not entries:
            console.print(f"mesh cache {root}: empty")
            return
        console.print(f"mesh cache {root}: {len(entries)} folders, {_mb(sum(e.bytes for e in entries))}")
        console.print(f"  usable by this version ({meshes.FORMAT}): {len(current)}, "
                      f"{_mb(sum(e.bytes for e in current))}")
        if stale:
            console.print(f"  unusable (another format, incomplete or abandoned): {len(stale)}, "
                          f"{_mb(sum(e.bytes for e in stale))}: `urma cache --prune` removes them")
