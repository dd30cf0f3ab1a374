"""`urma plot`: training curves of one or more runs as one PNG."""

from __future__ import annotations

from pathlib import Path

import typer
from rich.console import Console

from ..errors import UrmaError
from ..evaluate.runs import (
    is_pretrained_path,
    pretrained_name,
    pretrained_run_dir,
    refuse_pretrained_output,
    resolve_run,
)

console = Console()

HELP = """Plot the training curves of one or more runs as one PNG.

The panels show episode return, episode length and xy tracking (mean over robots thick, each robot thin) from each run's metrics.csv, one colour per run.

Without RUN the newest run under runs/ is plotted. RUN may also be pretrained or pretrained:NAME (a shipped run). The default output is curves.png in the run folder for one run (runs/<name>-curves.png for a shipped run, whose folder is read-only), runs/compare.png for several."""


def register(app: typer.Typer) -> None:
    @app.command("plot", help=HELP)
    def plot(
        runs: list[Path] | None = typer.Argument(None, help="run folders (or pretrained[:NAME])"),
        out: Path | None = typer.Option(None, "--out", "-o", help="PNG file to write"),
        labels: str | None = typer.Option(None, "--labels", help="comma-separated legend labels, one per run"),
    ) -> None:
        from ..evaluate.plotting import plot_runs  # numpy (metrics.csv, registry): not for `urma --help`

        refuse_pretrained_output(out, "plot")

        def shipped(r: Path) -> Path:  # pretrained[:NAME], unless a run folder of that name is here
            name = pretrained_name(r)
            return pretrained_run_dir(name) if name and not (Path(r) / "metrics.csv").is_file() else r

        runs = [shipped(r) for r in runs or []]
        if not runs:
            runs = [resolve_run(None, announce=lambda p: console.print(f"using the newest run: {p}",
                                                                     highlight=False)).path]
        for r in runs:
            if not (Path(r) / "metrics.csv").is_file():
                raise UrmaError("not a run folder (no metrics.csv)", path=r)
        names = [s.strip() for s in labels.split(",")] if labels else None
        if names is not None and len(names) != len(runs):
            raise UrmaError(f"--labels gives {len(names)} labels for {len(runs)} runs")
        if out is None:
            out = Path(runs[0]) / "curves.png" if len(runs) == 1 else Path("runs") / "compare.png"
            if is_pretrained_path(out):  # a shipped run's folder is read-only
                out = Path("runs") / f"{Path(runs[0]).resolve().name}-curves.png"
        path = plot_runs(runs, out, names)
        console.print(f"wrote {path}", highlight=False)
