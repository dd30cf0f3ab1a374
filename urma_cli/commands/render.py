"""`urma render`: an offscreen MuJoCo video of a policy driving one robot."""

from __future__ import annotations

from pathlib import Path

import typer
from rich.console import Console
from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn

from ..evaluate.runs import CHECKPOINT_HELP, refuse_pretrained_output, resolve_run

console = Console()

HELP = """Render an offscreen MuJoCo video of a policy driving one robot.

The run's policy acts with deterministic actions, randomisation off and a constant --command, or a schedule of commands: `--command '0,0.8,0;0,-0.8,0@2.5'` walks sideways and reverses at 2.5 s, the moment the shipped policies fall when they do; --command-slew 1 then has the command follow the schedule at most 1 m/s (rad/s) per second, as `urma eval --command-slew` and a joystick filter on a robot do. Frames show the robot's visual meshes (its collision shapes when it has none) from a camera tracking the trunk. Writes seconds x fps frames as .mp4 (H.264 via imageio-ffmpeg) or .gif.

Offscreen OpenGL: MUJOCO_GL if set, else EGL, else OSMesa (whichever works); on Debian/Ubuntu `apt-get install -y libegl1` or `libosmesa6` provides one. Without --from the newest run under runs/ is used. --from pretrained uses the shipped pretrained policy (pretrained/urma_quadrupeds_long), --from pretrained:NAME another shipped run; shipped runs are read-only (the video goes to --out)."""


def register(app: typer.Typer) -> None:
    @app.command("render", help=HELP)
    def render(
        from_: Path | None = typer.Option(None, "--from",
                                          help="run folder, runs/NAME, or pretrained / pretrained:NAME "
                                               "(a shipped, read-only run) (default: newest under runs/)"),
        checkpoint: str | None = typer.Option(None, "--checkpoint", help=CHECKPOINT_HELP),
        robot: str | None = typer.Option(None, "--robot", help="robot to render (default: the run's first)"),
        out: Path = typer.Option(Path("policy.mp4"), "--out", "-o", help="video file (.mp4 or .gif)"),
        seconds: float = typer.Option(5.0, "--seconds", help="video length in seconds"),
        command: str | None = typer.Option(None, "--command",
                                           help="VX,VY,YAW (m/s, m/s, rad/s), or segments VX,VY,YAW;VX,VY,YAW@SECONDS;... "
                                                "each from its start time (default: 0.5,0,0)"),
        command_slew: float = typer.Option(0.0, "--command-slew",
                                           help="follow the command at most this much per second per component "
                                                "(m/s or rad/s per s; 0: step changes)"),
        fps: int = typer.Option(25, "--fps", help="frames per second (at most 50, the control rate)"),
        width: int = typer.Option(640, "--width", help="frame width in pixels"),
        height: int = typer.Option(480, "--height", help="frame height in pixels"),
        seed: int = typer.Option(0, "--seed", help="env seed"),
    ) -> None:
        from ..evaluate.command_rate import check_command_slew  # numpy: not for --help
        from ..evaluate.render import describe_command, parse_command, select_backend, validate_video

        cmd = parse_command(command)
        check_command_slew(command_slew)  # refused before any model is loaded
        validate_video(out, seconds, fps, width, height)
        refuse_pretrained_output(out, "video")
        backend = select_backend()  # sets MUJOCO_GL, which MuJoCo reads when first imported: so after it
        from ..evaluate.policy import Policy
        from ..evaluate.render import render_video
        from ..registry import load_robot

        run = resolve_run(from_, announce=lambda p: console.print(f"using the newest run: {p}", highlight=False),
                          checkpoint=checkpoint)
        r = load_robot(robot or run.robots[0])
        policy = Policy(run)
        progress = Progress(TextColumn("[bold]rendering[/]"), BarColumn(), MofNCompleteColumn(), TextColumn("frames"),
                            TimeElapsedColumn(), console=console, transient=True, disable=not console.is_terminal)
        with progress:
            task = progress.add_task("render", total=int(round(seconds * fps)))
            rep = render_video(policy, r, out, seconds=seconds, command=cmd, fps=fps, width=width, height=height,
                               seed=seed, progress=lambda i, n: progress.update(task, completed=i),
                               command_slew=command_slew)
        console.print(f"wrote {rep['path']}: {rep['frames']} frames at {fps} fps ({seconds:g} s, {width}x{height}, "
                      f"MUJOCO_GL={backend}), {describe_command(cmd, command_slew)}, falls {rep['falls']}",
                      highlight=False)
