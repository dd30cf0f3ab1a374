"""`urma robots` (the registry as a table) and `urma describe ROBOT` (its description vectors)."""

from __future__ import annotations

import json

import typer
from rich.console import Console
from rich.table import Table


def _short(source: str) -> str:
    """``package://a1_description/urdf/a1.urdf`` → ``a1_description:a1.urdf`` (the table is narrow)."""
    if source.startswith("package://"):
        pkg, _, rel = source[len("package://"):].partition("/")
        return f"{pkg}:{rel.rsplit('/', 1)[-1]}"
    return source.rsplit("/", 1)[-1]


def robots(json_out: bool = typer.Option(False, "--json", help="Print a JSON list instead of a table.")) -> None:
    """List the registry: name, morphology, joints, feet, mass, L×W×H, source, held-out."""
    from ..registry import load_robot, robot_names

    rows = [load_robot(n).summary() for n in robot_names()]
    if json_out:
        typer.echo(json.dumps(rows, indent=2))
        return
    t = Table(title=f"urma registry ({len(rows)} robots)")
    for col, kw in (("name", {"no_wrap": True}), ("morphology", {}), ("joints", {"justify": "right"}),
                    ("feet", {"justify": "right"}), ("mass kg", {"justify": "right"}), ("L×W×H m", {"no_wrap": True}),
                    ("source", {"overflow": "fold", "ratio": None}), ("held out", {})):
        t.add_column(col, **kw)
    for r in rows:
        t.add_row(r["name"], r["morphology"], str(r["joints"]),
                  str(r["feet"]) + ("" if r["foot_observations"] else " (no obs)"),
                  f"{r['mass']:.2f}", " × ".join(f"{x:.2f}" for x in r["size"]), _short(r["source"]),
                  "yes" if r["held_out"] else "")
    Console().print(t)


def describe_data(name: str) -> dict:
    """Raw description values and the normalised vectors (descriptors.joint_vectors/foot_vectors)."""
    import numpy as np

    from descriptors import foot_vectors, joint_vectors

    from ..errors import UrmaError
    from ..registry import load_robot

    r = load_robot(name)
    d, c = r.description, r.control
    try:
        bmin = np.asarray(d["bbox"]["min"], float)
        bsize = np.asarray(d["bbox"]["max"], float) - bmin
        js = d["joints"]
        kp, kd, sig = float(c["kp"]), float(c["kd"]), float(c["sigma_a"])
        col = lambda k: np.array([float(j[k]) for j in js])  # noqa: E731
        jv = joint_vectors(
            position=np.array([j["position"] for j in js], float), axis=np.array([j["axis"] for j in js], float),
            child_joints=col("child_joints"), nominal=col("nominal"), torque_limit=col("torque_limit"),
            velocity_limit=col("velocity_limit"), damping=col("damping"), armature=col("armature"),
            stiffness=col("stiffness"), friction=col("friction"),
            range_lo=np.array([float(j["range"][0]) for j in js]), range_hi=np.array([float(j["range"][1]) for j in js]),
            kp=kp, kd=kd, sigma_a=sig, mass=r.mass, size=np.asarray(r.size), bbox_min=bmin, bbox_size=bsize)
        fs = d.get("feet", [])
        fv = foot_vectors(position=np.array([f["position"] for f in fs], float).reshape(-1, 3), kp=kp, kd=kd,
                          sigma_a=sig, mass=r.mass, size=np.asarray(r.size), bbox_min=bmin, bbox_size=bsize)
    except (KeyError, TypeError, ValueError, IndexError) as exc:
        raise UrmaError(f"description data incomplete ({exc})", path=r.path / "description.yaml") from None
    raw_keys = ("position", "axis", "child_joints", "nominal", "torque_limit", "velocity_limit", "damping",
                "armature", "stiffness", "friction", "range")
    return {
        "robot": r.name,
        "trunk": r.info.get("trunk"),
        "joints": [{"name": j["name"], "raw": {k: j[k] for k in raw_keys}, "vector": [round(float(x), 6) for x in v]}
                   for j, v in zip(js, jv)],
        "feet": [{"name": f["name"], "raw": {"position": f["position"]}, "vector": [round(float(x), 6) for x in v]}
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
    console = Console()
    g = data["general"]
    console.print(f"[bold]{data['robot']}[/]  trunk {data['trunk']}  kp {g['kp']}  kd {g['kd']}  sigma_a {g['sigma_a']}  "
                  f"mass {g['mass']:.2f} kg  L×W×H {' × '.join(f'{x:.2f}' for x in g['size'])} m")

    def fmt(v) -> str:
        if isinstance(v, (list, tuple)):
            return " ".join(f"{float(x):.3g}" for x in v)
        return f"{float(v):.3g}"

    def table(title, rows, columns, raw_of):
        t = Table(title=title)
        t.add_column("name", no_wrap=True)
        for col, n in columns:
            t.add_column(f"{col}\n[dim]raw → norm[/]", justify="right")
        for row in rows:
            cells, k = [], 0
            for col, n in columns:
                norm = row["vector"][k:k + n]
                k += n
                raw = raw_of(row, col)
                cells.append(f"{raw}\n[dim]{fmt(norm)}[/]")
            t.add_row(row["name"], *cells)
        console.print(t)

    gen = {"gains": [g["kp"], g["kd"], g["sigma_a"]], "mass": g["mass"], "size": g["size"]}

    def raw_joint(row, col):
        if col == "range":
            return fmt(row["raw"]["range"])
        return fmt(row["raw"][col]) if col in row["raw"] else fmt(gen[col])

    table("joint descriptions (23)", data["joints"], JOINT_COLUMNS, raw_joint)
    table("foot descriptions (10)", data["feet"], FOOT_COLUMNS,
          lambda row, col: fmt(row["raw"]["position"]) if col == "position" else fmt(gen[col]))


def register(app: typer.Typer) -> None:
    app.command("robots")(robots)
    app.command("describe")(describe)
