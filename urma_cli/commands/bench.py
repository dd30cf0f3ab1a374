"""`urma bench ...`: speed figures. `urma bench env` measures the environment against raw
batched MuJoCo physics; further benchmarks (e.g. `urma bench learner`) add commands to
``bench_app`` below."""

from __future__ import annotations

import json

import typer
from rich.console import Console
from rich.table import Table

bench_app = typer.Typer(
    name="bench",
    help="Speed benchmarks (environment, ...). Figures, never pass/fail tests.",
    no_args_is_help=True,
    add_completion=False,
)


ENV_HELP = (
    "Env steps per second of (a) raw batched physics (mujoco.rollout on the same models, substeps and "
    "threads) and (b) the full environment with every randomisation on, and their ratio env/raw."
)


@bench_app.command("env", help=ENV_HELP)
def bench_env_cmd(
    robots: str = typer.Option("unitree_a1", "--robots", "-r",
                               help="Robot set: 'all', a group (quadrupeds, humanoids, ...) or a comma-separated list."),
    envs_per_robot: int = typer.Option(32, "--envs-per-robot", "-n", min=1, help="Environments per robot."),
    seconds: float = typer.Option(5.0, "--seconds", "-s", min=0.1, help="Seconds measured for each of raw and env."),
    threads: int = typer.Option(0, "--threads", "-t", min=0, help="Physics threads (0 = all CPU cores)."),
    seed: int = typer.Option(0, "--seed", help="Seed of the environment and the random actions."),
    json_out: bool = typer.Option(False, "--json", help="Print one JSON object instead of a table."),
    backend: str = typer.Option("auto", "--backend",
                                help="cpu: the measures above; mjx: env steps/s of the MJX env (jitted scan of 16 "
                                     "steps, all randomisation on; compile time reported apart); auto: mjx when "
                                     "JAX runs on a GPU, else cpu."),
) -> None:
    # the benchmarks load numpy and MuJoCo (JAX for mjx): imported when the command runs, so that
    # `urma --help` does not pay them
    from ..bench.env_speed import bench_env
    from ..env.factory import resolve_backend
    from ..registry import resolve_robot_set

    robot_list = resolve_robot_set(robots)
    if resolve_backend(backend) == "mjx":
        _bench_mjx(robot_list, envs_per_robot, seconds, seed, json_out)
        return
    err = Console(stderr=True)
    progress = None if json_out else (lambda what: err.print(f"[dim]measuring {what}, {seconds:g} s each ...[/]"))
    res = bench_env(robot_list, envs_per_robot=envs_per_robot, seconds=seconds, threads=threads, seed=seed,
                    progress=progress)
    if json_out:
        typer.echo(json.dumps(res.to_dict()))
        return
    t = Table(title=f"urma bench env: {len(res.robots)} robot(s) × {res.envs_per_robot} envs, "
                    f"{res.threads} thread(s), {res.substeps} substeps")
    t.add_column("measure")
    t.add_column("env steps/s", justify="right")
    t.add_row("raw physics (mujoco.rollout)", f"{res.raw_steps_per_s:,.0f}")
    t.add_row("environment (all randomisation on)", f"{res.env_steps_per_s:,.0f}")
    t.add_row("ratio env / raw", f"{res.ratio:.3f}")
    t.add_row("raw physics, plain model.xml (no env sensors, shared model)", f"{res.raw_plain_steps_per_s:,.0f}")
    t.add_row("ratio env / plain", f"{res.ratio_plain:.3f}")
    Console().print(t)
    if res.unstable:
        err.print(f"[yellow]{res.unstable} unstable environment(s) were reset during the run[/]")


def _bench_mjx(robot_list, envs_per_robot: int, seconds: float, seed: int, json_out: bool) -> None:
    from ..bench.mjx_speed import bench_mjx_env

    err = Console(stderr=True)
    progress = None if json_out else (lambda what: err.print(f"[dim]{what} ...[/]"))
    res = bench_mjx_env(robot_list, envs_per_robot=envs_per_robot, seconds=seconds, seed=seed, progress=progress)
    if json_out:
        typer.echo(json.dumps(res.to_dict()))
        return
    t = Table(title=f"urma bench env --backend mjx: {len(res.robots)} robot(s) × {res.envs_per_robot} envs "
                    f"on {res.device}, {res.substeps} substeps")
    t.add_column("measure")
    t.add_column("value", justify="right")
    t.add_row("environment (all randomisation on), env steps/s", f"{res.env_steps_per_s:,.0f}")
    t.add_row("first call (XLA compile + 1 call), s", f"{res.compile_seconds:.1f}")
    Console().print(t)
    if res.unstable:
        err.print(f"[yellow]{res.unstable} unstable environment(s) were reset during the run[/]")


def register(app: typer.Typer) -> None:
    app.add_typer(bench_app, name="bench")
