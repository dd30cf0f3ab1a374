"""`urma check ROBOT|all`: physical sanity check of onboarded robots (see urma_cli/check.py)."""

from __future__ import annotations

import json

import typer
from rich.console import Console
from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn
from rich.table import Table

from ..errors import UrmaError


def _robots(spec: str, exclude: str | None):
    from ..registry import load_robot, resolve_robot_set, robot_names  # numpy: not for `urma --help`

    if spec.strip() == "all":
        # unlike training sets, `check all` includes held-out robots
        names = robot_names()
        excl = [e.strip() for e in (exclude or "").split(",") if e.strip()]
        for e in excl:
            if e not in names:
                raise UrmaError(f"--exclude names an unknown robot '{e}'")
        robots = [load_robot(n) for n in names if n not in excl]
        if not robots:
            raise UrmaError("the registry has no robots to check" + (" after --exclude" if excl else ""))
        return robots
    return resolve_robot_set(spec, exclude)


def _ratio(x) -> str:
    return "-" if x is None else f"{x:.0%}" if abs(x) < 10 else f"{x:.3g}"


def _table(results) -> Table:
    t = Table(title="urma check", show_lines=False)
    t.add_column("robot", no_wrap=True)
    t.add_column("compile")
    t.add_column("hold\nmin", justify="right")
    t.add_column("hold\nfinal", justify="right")
    t.add_column("torque\nmargin", justify="right")
    t.add_column("zero-\naction\nsettled", justify="right")
    t.add_column("passed", no_wrap=True)
    t.add_column("note", overflow="fold")
    for r in results:
        comp = "[green]ok[/]" if r.compile.passed else "[red]FAIL[/]"
        if r.compile.passed and "mjx_step_seconds" in r.compile.metrics:
            comp += f"\n[dim]mjx {r.compile.metrics['mjx_step_seconds']:.0f} s[/]"
        margin = r.hold.metrics.get("torque_margin")
        held = r.hold.metrics.get("simulated_seconds")
        note = "" if r.can_stand else f"can't stand: {held or 0:g} s hold"
        t.add_row(
            r.name, comp,
            _ratio(r.hold.metrics.get("min_height_ratio")),
            _ratio(r.hold.metrics.get("final_height_ratio")),
            "-" if margin is None else f"{margin:.2f}",
            _ratio(r.zero_action.metrics.get("final_height_ratio")),
            "[green]yes[/]" if r.passed else "[red]NO[/]",
            note,
        )
    return t


def _details(results) -> list[str]:
    """Failure reasons and notes, one line each, printed below the table."""
    lines = []
    for r in results:
        if not r.can_stand and r.stand_note:
            lines.append(f"[bold]{r.name}[/] [yellow]can_stand: false[/]: {r.stand_note}")
        for test in (r.compile, r.hold, r.zero_action):
            lines += [f"[bold]{r.name}[/] [red]{test.name}:[/] {x}" for x in test.reasons]
            lines += [f"[bold]{r.name}[/] [dim]{test.name}: {x}[/]" for x in test.notes
                      if "can_stand" not in x and "put_model only" not in x]
    return lines


def register(app: typer.Typer) -> None:
    @app.command("check")
    def check(
        robots: str = typer.Argument(..., metavar="ROBOT|all",
                                     help="A robot name, a comma-separated list, a group (quadrupeds, "
                                          "humanoids, ...), a robot folder, or 'all' (every registered "
                                          "robot, held-out ones included)."),
        json_out: bool = typer.Option(False, "--json", help="Print one JSON object per robot (a JSON list)."),
        seconds: float = typer.Option(10.0, "--seconds", min=0.05,
                                      help="Simulated seconds of the hold and zero-action tests."),
        mjx_step: bool = typer.Option(False, "--mjx-step/--no-mjx-step",
                                      help="Also jit and run one mjx.step on the CPU (15-40 s of XLA "
                                           "compile per robot); by default only mjx.put_model is checked."),
        exclude: str | None = typer.Option(None, "--exclude", help="Comma-separated robots to skip."),
    ) -> None:
        """Physical sanity check of onboarded robots, without randomisation.

        [b]compile[/]: model.xml compiles in MuJoCo (collision and visual models) and in MJX.

        [b]hold[/]: PD at the nominal pose plus the Pinocchio feed-forward (gravity and the weight spread over the feet, as a target offset tau/kp) must keep the trunk within 10 % of its nominal height, upright (tilt < 0.3 rad) and off the floor, with the feed-forward inside the torque limits. Robots with [i]can_stand: false[/] hold for 0.5 s only.

        [b]zero-action[/]: PD alone at the nominal pose; reports the settled height ratio (the sag a policy must correct); must stay finite, stable and upright for the first second. Robots with [i]can_stand: false[/] (robot.yaml stand_note says why, e.g. humanoid ankles the paper's uniform PD cannot hold) need only stay finite and stable: falling is expected without a policy.

        Every test starts from the nominal pose at robot.yaml nominal_height. Exits 1 when any robot fails.
        """
        from ..check import CheckConfig, check_robot  # imports MuJoCo (about 1 s): only when run

        selected = _robots(robots, exclude)
        cfg = CheckConfig(seconds=seconds, mjx_step=mjx_step)
        err = Console(stderr=True)
        results = []
        if len(selected) > 1:
            with Progress(TextColumn("{task.description}"), BarColumn(), MofNCompleteColumn(),
                          TimeElapsedColumn(), console=err, transient=True) as prog:
                task = prog.add_task("checking", total=len(selected))
                for robot in selected:
                    prog.update(task, description=f"checking {robot.name}")
                    results.append(check_robot(robot, cfg))
                    prog.advance(task)
        else:
            with err.status(f"checking {selected[0].name}"):
                results.append(check_robot(selected[0], cfg))
        if json_out:
            typer.echo(json.dumps([r.to_dict() for r in results], indent=2))
        else:
            out = Console()
            out.print(_table(results))
            for line in _details(results):
                out.print(line, highlight=False)
        if not all(r.passed for r in results):
            raise typer.Exit(1)
