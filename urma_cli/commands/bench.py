"""`urma bench ...`: speed figures. `urma bench env` measures the environment against raw
batched MuJoCo physics, `urma bench train` whole training iterations of several architectures
side by side; further benchmarks add commands to ``bench_app`` below."""

from __future__ import annotations

import json
from collections.abc import Callable

import typer
from rich.console import Console
from rich.table import Table

bench_app = typer.Typer(
    name="bench",
    help="Speed benchmarks (environment, training). Figures, never pass/fail tests.",
    no_args_is_help=True,
    add_completion=False,
)


def _reporting(json_out: bool, line: str = "{} ...") -> tuple[Console, Callable[[str], None] | None]:
    """The stderr console and the benchmark's progress printer (``line`` formatted with what is
    being measured, dimmed); no progress lines with --json, whose stdout is the JSON alone."""
    err = Console(stderr=True)
    return err, None if json_out else (lambda what: err.print(f"[dim]{line.format(what)}[/]"))


def _print_json(res, json_out: bool) -> bool:
    """Print ``res.to_dict()`` as one JSON object when --json was given; True if it was."""
    if json_out:
        typer.echo(json.dumps(res.to_dict()))
    return json_out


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
    err, progress = _reporting(json_out, f"measuring {{}}, {seconds:g} s each ...")
    res = bench_env(robot_list, envs_per_robot=envs_per_robot, seconds=seconds, threads=threads, seed=seed,
                    progress=progress)
    if _print_json(res, json_out):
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

    err, progress = _reporting(json_out)
    res = bench_mjx_env(robot_list, envs_per_robot=envs_per_robot, seconds=seconds, seed=seed, progress=progress)
    if _print_json(res, json_out):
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


TRAIN_HELP = (
    "End-to-end training speed (env steps/s of real `urma train` runs: rollout + PPO update) of each "
    "--arch, run in alternating rounds on the CPU backend; each figure is the median over the iterations "
    "after --skip, and each arch's ratio to the last --arch (the baseline) is formed within a round. "
    "Run it on an otherwise idle machine."
)


@bench_app.command("train", help=TRAIN_HELP)
def bench_train_cmd(
    robots: str = typer.Option("unitree_go2", "--robots", "-r",
                               help="Robot set: 'all', a group or a comma-separated list."),
    arch: str = typer.Option("urma,single", "--arch",
                             help="Comma-separated architectures; the last is the baseline of the ratios."),
    preset: str = typer.Option("cpu", "--preset", help="paper | cpu"),
    iterations: int = typer.Option(15, "--iterations", "-i", min=2, help="Training iterations per run."),
    skip: int = typer.Option(3, "--skip", min=0, help="First iterations left out of the medians (compilation)."),
    rounds: int = typer.Option(2, "--rounds", min=1, help="Alternating rounds (one run per arch each)."),
    threads: int = typer.Option(0, "--threads", "-t", min=0, help="Physics threads (0 = all CPU cores)."),
    envs_per_robot: int | None = typer.Option(None, "--envs-per-robot", min=1, help="Default: the preset's."),
    rollout_steps: int | None = typer.Option(None, "--rollout-steps", min=1, help="Default: the preset's."),
    json_out: bool = typer.Option(False, "--json", help="Print one JSON object instead of a table."),
) -> None:
    from ..bench.train_speed import bench_train
    from ..errors import UrmaError

    archs = tuple(a.strip() for a in arch.split(",") if a.strip())
    if not archs:
        raise UrmaError("--arch: give at least one architecture")
    _, progress = _reporting(json_out)
    res = bench_train(robots, archs, preset=preset, iterations=iterations, skip=skip, rounds=rounds,
                      threads=threads, envs_per_robot=envs_per_robot, rollout_steps=rollout_steps,
                      progress=progress)
    if _print_json(res, json_out):
        return
    t = Table(title=f"urma bench train: {', '.join(res.robots)}, preset {res.preset}, batch {res.batch_size}, "
                    f"median of iterations {res.skip + 1}-{res.iterations}, {rounds} round(s)")
    for col in ("arch", "env steps/s", "rollout s / iteration", "update s / iteration",
                f"ratio to {res.baseline} (min-max)"):
        t.add_column(col, justify="left" if col == "arch" else "right")
    for s in res.summaries():
        t.add_row(s["arch"], f"{s['steps_per_s']:,.0f}", f"{s['rollout_s']:.2f}", f"{s['update_s']:.2f}",
                  f"{s['ratio']:.2f} ({s['ratio_min']:.2f}-{s['ratio_max']:.2f})")
    Console().print(t)


def register(app: typer.Typer) -> None:
    app.add_typer(bench_app, name="bench")
