"""`urma add-robot PATH`: onboard a URDF/MJCF robot into the registry (see urma_cli/onboarding)."""

from __future__ import annotations

import json
import shlex
import time

import typer
from rich.console import Console
from rich.table import Table


def _split(s: str | None) -> list[str]:
    return [x.strip() for x in (s or "").split(",") if x.strip()]


def _command(path: str, **opts) -> str:
    """The exact command that builds this robot (without --out/--force, which change nothing)."""
    parts = ["urma", "add-robot", path]
    for key, val in opts.items():
        if val is None or val is False:
            continue
        flag = "--" + key.replace("_", "-")
        parts.extend([flag] if val is True else [flag, str(val)])
    return shlex.join(parts)


def add_robot(
    path: str = typer.Argument(..., help="URDF or MJCF file, or package://<pkg>/<path> of the installed example-robot-data."),
    name: str | None = typer.Option(None, "--name", help="Registry name (default: the file's stem)."),
    like: str | None = typer.Option(None, "--like", help="Scaffold control/rewards from this robot instead of the nearest one."),
    morphology: str | None = typer.Option(None, "--morphology", help="quadruped, biped, humanoid, hexapod or other (default: detected)."),
    feet: str | None = typer.Option(None, "--feet", help="Comma-separated foot links (default: lowest leaf of each leg)."),
    trunk: str | None = typer.Option(None, "--trunk", help="Trunk link (a link of the floating base; default: first link with mass)."),
    pose: str | None = typer.Option(None, "--pose", help="Nominal pose: SRDF group_state (URDF) or keyframe (MJCF); default standing / half_sitting / home / ..."),
    srdf: str | None = typer.Option(None, "--srdf", help="SRDF file (default: ../srdf/<name>.srdf beside the model)."),
    fix: str | None = typer.Option(None, "--fix", help="Comma-separated joint globs to lock at their nominal value (hands, head, ...)."),
    no_collision: str | None = typer.Option(
        None, "--no-collision",
        help="Comma-separated link globs whose collision shapes are dropped (mass and visuals stay), for "
             "test or placeholder geometry in a source file."),
    out: str | None = typer.Option(None, "--out", help="Folder to write <name>/ into (default: the registry robots/)."),
    force: bool = typer.Option(False, "--force", help="Overwrite an existing robot of that name."),
    kp: float | None = typer.Option(None, "--kp", help="Override the scaffolded kp."),
    kd: float | None = typer.Option(None, "--kd", help="Override the scaffolded kd."),
    sigma_a: float | None = typer.Option(None, "--sigma-a", help="Override the scaffolded action scale sigma_a."),
    held_out: bool = typer.Option(False, "--held-out", help="Tag the robot held out (left out of 'all' training sets)."),
    no_foot_observations: bool = typer.Option(
        False, "--no-foot-observations",
        help="Write foot_observations: false (the policy gets no foot tokens; the feet stay in the "
             "model for contacts and rewards), as for the paper's Silver Badger."),
    json_out: bool = typer.Option(False, "--json", help="Print the result as JSON."),
) -> None:
    """Onboard a legged robot: MJCF for MuJoCo/MJX, description data, scaffolded YAML.

    Reads the URDF/MJCF safely, takes the nominal pose from the SRDF beside it, detects trunk,
    feet and morphology, writes robots/<name>/ (model.xml, robot.yaml, description.yaml,
    control.yaml, rewards.yaml, randomization.yaml) atomically and checks that the model
    compiles in MuJoCo and MJX, and runs `urma check`'s own tests on it: can_stand in robot.yaml
    is their verdict (with higher gains tried where ours to choose), so the two commands agree.
    """
    # the pipeline imports MuJoCo, Pinocchio and trimesh (measured: importing mujoco alone takes
    # about 1 s): deferred so that `urma --help` and the other commands do not pay for it
    from ..onboarding.pipeline import AddRobotOptions
    from ..onboarding.pipeline import add_robot as run

    console = Console(stderr=json_out)
    command = _command(path, name=name, like=like, morphology=morphology, feet=feet, trunk=trunk, pose=pose,
                       srdf=srdf, fix=fix, no_collision=no_collision, kp=kp, kd=kd, sigma_a=sigma_a, held_out=held_out,
                       no_foot_observations=no_foot_observations)
    opts = AddRobotOptions(path=path, name=name, like=like, morphology=morphology, feet=_split(feet) or None,
                           trunk=trunk, pose=pose, srdf=srdf, fix=_split(fix),
                           no_collision=_split(no_collision), out=out, force=force, kp=kp,
                           kd=kd, sigma_a=sigma_a, held_out=held_out,
                           foot_observations=not no_foot_observations, command=command)
    t0 = time.perf_counter()
    with console.status("onboarding") as status:
        res = run(opts, progress=lambda msg: status.update(msg))
    seconds = time.perf_counter() - t0
    if json_out:
        typer.echo(json.dumps(_report(res, seconds), indent=2))
    else:
        console.print(_table(res, seconds))


def _report(res, seconds: float) -> dict:
    """The ``--json`` report of an add-robot result."""
    st, info, desc = res.structure, res.info, res.description
    return {
        "name": res.name, "path": str(res.path), "morphology": st.morphology, "trunk": st.trunk,
        "joints": info["joints"], "feet": [f["name"] for f in info["feet"]],
        "foot_observations": info["foot_observations"], "mass": round(float(desc["mass"]), 4),
        "size": [round(float(x), 4) for x in desc["size"]], "nominal_height": round(st.nominal_height, 4),
        "pose": res.pose_source, "locked": sorted(st.locked), "control": res.control,
        "scaffold": {"chosen": res.scaffold_chosen, "distance": res.scaffold_distance},
        "can_stand": info["can_stand"], "stand": res.stand, "repairs": info["repairs"],
        "notes": res.notes, "seconds": round(seconds, 3)}


def _table(res, seconds: float) -> Table:
    """The human-readable report of an add-robot result."""
    st, info, desc = res.structure, res.info, res.description
    t = Table(title=f"{res.name}  →  {res.path}", show_header=False)
    t.add_column(style="bold")
    t.add_column()
    t.add_row("source", f"{info['source']['file']} ({info['source']['format']})")
    t.add_row("morphology", st.morphology)
    t.add_row("trunk", st.trunk)
    t.add_row("joints", f"{len(st.joints)} controlled" + (f", {len(st.locked)} locked" if st.locked else ""))
    t.add_row("feet", ", ".join(f"{f.name} ({f.geom.kind})" for f in st.feet)
              + ("" if info["foot_observations"] else "  [dim](no foot observations)[/]"))
    t.add_row("mass", f"{desc['mass']:.2f} kg")
    t.add_row("size L×W×H", " × ".join(f"{x:.2f}" for x in desc["size"]) + " m")
    t.add_row("nominal pose", res.pose_source)
    t.add_row("nominal height", f"{st.nominal_height:.3f} m")
    if res.control:
        t.add_row("control", f"kp {res.control.get('kp')}  kd {res.control.get('kd')}  sigma_a {res.control.get('sigma_a')}")
    if res.scaffold_chosen:
        t.add_row("scaffolded from", f"{res.scaffold_chosen} (distance {res.scaffold_distance:.3f})")
    t.add_row("stands", ("[green]yes[/] " if info["can_stand"] else "[yellow]no[/] ") + info["stand_note"])
    check = "[green]passed[/]" if res.stand.get("check_passed") else "[red]fails[/]: " + "; ".join(res.stand.get("reasons", []))
    t.add_row("urma check", check + f" ({res.stand.get('seconds', 0):g} s tests, as `urma check {res.name}` runs them)")
    for r in info["repairs"]:
        t.add_row("[yellow]repaired[/]", r)
    for n in res.notes:
        t.add_row("[cyan]note[/]", n)
    t.add_row("time", f"{seconds:.2f} s")
    return t


def register(app: typer.Typer) -> None:
    app.command("add-robot")(add_robot)
