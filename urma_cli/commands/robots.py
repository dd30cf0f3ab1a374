"""`urma robots` (the registry as a table) and `urma describe ROBOT` (its description vectors)."""

from __future__ import annotations

import json

import typer
from rich import box
from rich.console import Console
from rich.markup import escape
from rich.table import Table

from ..errors import UrmaError


def _short(source: str) -> str:
    """The source file's name (the table is narrow; ``--json`` has the full ``package://`` URI)."""
    return source.rsplit("/", 1)[-1]


def _rows() -> tuple[list[dict], list[dict]]:
    """(valid robots' summaries, invalid folders as {name, path, error})."""
    from ..registry import load_robot, robot_names, robot_path  # numpy: not for `urma --help`

    rows, broken = [], []
    for n in robot_names():
        try:
            r = load_robot(n)
        except UrmaError as exc:
            broken.append({"name": n, "path": str(robot_path(n)), "error": str(exc)})
            continue
        row = r.summary()
        row["trunk"] = r.info.trunk
        row["nominal_height"] = round(float(r.info.nominal_height), 3)
        row["can_stand"] = r.info.can_stand
        row["error"] = None
        rows.append(row)
    return rows, broken


def robots(json_out: bool = typer.Option(False, "--json", help="Print a JSON list instead of a table.")) -> None:
    """List the registry: name, morphology, joints, feet, mass, L×W×H, trunk height, held-out, source.

    A robot folder that fails validation is listed after the table with its error (in --json:
    an entry with name, path and error; valid entries have error null); the others are listed."""
    rows, broken = _rows()
    if json_out:
        typer.echo(json.dumps(rows + broken, indent=2))
        return
    console = Console()
    wide = console.width >= 100  # at 80 columns (a pipe, a small terminal) the source column is dropped
    invalid = f", {len(broken)} invalid" if broken else ""
    t = Table(title=f"urma registry ({len(rows)} robots{invalid})", box=box.SIMPLE_HEAD, pad_edge=False,
              collapse_padding=True,
              caption=None if wide else "narrow output: source column left out (see --json)")
    for col, kw in (("name", {}), ("morphology", {}), ("J", {"justify": "right"}), ("feet", {"justify": "right"}),
                    ("kg", {"justify": "right"}), ("L×W×H m", {}), ("h m", {"justify": "right"}), ("held", {})):
        t.add_column(col, no_wrap=True, **kw)
    if wide:
        t.add_column("source", no_wrap=True, overflow="ellipsis", min_width=10)
    for r in rows:
        cells = [r["name"], r["morphology"], str(r["joints"]),
                 str(r["feet"]) + ("" if r["foot_observations"] else " (no obs)"),
                 f"{r['mass']:.1f}", "×".join(f"{x:.2f}" for x in r["size"]), f"{r['nominal_height']:.2f}",
                 "yes" if r["held_out"] else ""]
        t.add_row(*cells, *([_short(r["source"])] if wide else []))
    console.print(t)
    for b in broken:
        console.print(f"[bold]{escape(b['name'])}[/] [red]invalid:[/] {escape(b['error'])}", highlight=False,
                      soft_wrap=True)


def describe_data(name: str) -> dict:
    """Raw description values and the normalised vectors (descriptors.joint_vectors/foot_vectors)."""
    import numpy as np  # numpy (descriptors, registry): not for `urma --help`

    from descriptors import foot_vectors, joint_vectors

    from ..registry import load_robot

    r = load_robot(name)
    d, c = r.description, r.control
    try:
        bmin = np.asarray(d.bbox.min, float)
        bsize = np.asarray(d.bbox.max, float) - bmin
        js = d.joints
        kp, kd, sig = float(c.kp), float(c.kd), float(c.sigma_a)
        col = lambda k: np.array([float(getattr(j, k)) for j in js])  # noqa: E731
        jv = joint_vectors(
            position=np.array([j.position for j in js], float), axis=np.array([j.axis for j in js], float),
            child_joints=col("child_joints"), nominal=col("nominal"), torque_limit=col("torque_limit"),
            velocity_limit=col("velocity_limit"), damping=col("damping"), armature=col("armature"),
            stiffness=col("stiffness"), friction=col("friction"),
            range_lo=np.array([float(j.range[0]) for j in js]), range_hi=np.array([float(j.range[1]) for j in js]),
            kp=kp, kd=kd, sigma_a=sig, mass=r.mass, size=np.asarray(r.size), bbox_min=bmin, bbox_size=bsize)
        fs = d.feet
        fv = foot_vectors(position=np.array([f.position for f in fs], float).reshape(-1, 3), kp=kp, kd=kd,
                          sigma_a=sig, mass=r.mass, size=np.asarray(r.size), bbox_min=bmin, bbox_size=bsize)
    except (KeyError, TypeError, ValueError, IndexError) as exc:
        raise UrmaError(f"description data incomplete ({exc})", path=r.path / "description.yaml") from None
    raw_keys = ("position", "axis", "child_joints", "nominal", "torque_limit", "velocity_limit", "damping",
                "armature", "stiffness", "friction", "range")
    return {
        "robot": r.name,
        "trunk": r.info.trunk,
        "joints": [{"name": j.name, "raw": {k: raw[k] for k in raw_keys}, "vector": [round(float(x), 6) for x in v]}
                   for j, raw, v in zip(js, (j.to_dict() for j in js), jv)],
        "feet": [{"name": f.name, "raw": {"position": list(f.position)}, "vector": [round(float(x), 6) for x in v]}
                 for f, v in zip(fs, fv)],
        "general": {"kp": kp, "kd": kd, "sigma_a": sig, "mass": r.mass, "size": r.size},
    }


def describe(
    robot: str = typer.Argument(..., help="A registry robot name."),
    json_out: bool = typer.Option(False, "--json", help="Print JSON instead of tables."),
) -> None:
    """Show a robot's joint (23) and foot (10) description vectors: raw and normalised values."""
    from descriptors import FOOT_COLUMNS, JOINT_COLUMNS

    data = describe_data(robot)
    if json_out:
        typer.echo(json.dumps(data, indent=2))
        return
    probe = Console()
    # the table needs ~170 columns; a pipe or file gets that width instead of rich's 80
    console = probe if probe.is_terminal else Console(width=170)
    g = data["general"]
    shared = ("gains", "mass", "size")  # the same for every joint and foot: shown once
    n_joint = sum(n for c, n in JOINT_COLUMNS if c not in shared)
    tail = (data["joints"] or data["feet"])[0]["vector"][n_joint:] if (data["joints"] or data["feet"]) else []
    console.print(f"[bold]{data['robot']}[/]  trunk {data['trunk']}")
    console.print(f"general  kp {g['kp']:g}  kd {g['kd']:g}  sigma_a {g['sigma_a']:g}  mass {g['mass']:.2f} kg  "
                  f"L×W×H {' × '.join(f'{x:.2f}' for x in g['size'])} m  [dim]→ {' '.join(f'{x:.3g}' for x in tail)}[/]")

    def fmt(v) -> str:
        if isinstance(v, (list, tuple)):
            return " ".join(f"{float(x):.3g}" for x in v)
        return f"{float(v):.3g}"

    def table(title, rows, columns):
        t = Table(title=title, caption="each cell: raw value, then [dim]normalised[/] (descriptors)")
        t.add_column("name", no_wrap=True)
        for col, _ in columns:
            t.add_column(col.replace("_", " "), justify="right")
        for row in rows:
            cells, k = [], 0
            for col, n in columns:
                norm = row["vector"][k:k + n]
                k += n
                cells.append(f"{fmt(row['raw'][col])}\n[dim]{fmt(norm)}[/]")
            t.add_row(row["name"], *cells)
        console.print(t)

    table(f"joint descriptions (23 = these {n_joint} + 7 general)", data["joints"],
          [(c, n) for c, n in JOINT_COLUMNS if c not in shared])
    table("foot descriptions (10 = position 3 + 7 general)", data["feet"],
          [(c, n) for c, n in FOOT_COLUMNS if c not in shared])


def register(app: typer.Typer) -> None:
    app.command("robots")(robots)
    app.command("describe")(describe)
