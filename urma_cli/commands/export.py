"""`urma export`: a URMA actor for one robot as ONNX, with a deployment manifest."""

from __future__ import annotations

from pathlib import Path

import typer
from rich.console import Console

from ..errors import UrmaError
from ..evaluate.runs import CHECKPOINT_HELP, refuse_pretrained_output, resolve_run

console = Console()

HELP = """Export a URMA actor for one robot as ONNX, with a deployment manifest.

The ONNX graph computes the deterministic action (the policy mean); beside it is a deployment manifest (same name, .yaml): joint order and names, nominal pose, kp, kd, sigma_a, control rate 50 Hz, the observation layout with its scales and missing value, the ONNX inputs/outputs, the description vectors the network is given, and how the velocity command is fed (--command-slew R: rate-limited to R per second, the way `urma eval --command-slew R` scores it; the shipped pretrained policy falls in 0 of 2,048 evaluation episodes at 2, and in 14 of 1,024 with step changes; docs/results, twentieth session).

ONNX inputs: joint_obs [batch, J, 3], joint_desc [batch, J, 23], foot_obs [batch, F, 2], foot_desc [batch, F, 10] (absent for robots without foot observations), general [batch, 16]. Outputs: action [batch, J] and joint_target = q_nominal + sigma_a * action. The export is checked with onnxruntime against JAX on real observations (printed max error).

URMA runs only. --robot defaults to the run's first training robot; any registry robot works (zero-shot). Without --from the newest run under runs/ is used. --from pretrained uses the shipped pretrained policy (pretrained/urma_quadrupeds_long), --from pretrained:NAME another shipped run; shipped runs are read-only (the ONNX file and manifest go to --out)."""


def register(app: typer.Typer) -> None:
    @app.command("export", help=HELP)
    def export(
        from_: Path | None = typer.Option(None, "--from",
                                          help="run folder, runs/NAME, or pretrained / pretrained:NAME "
                                               "(a shipped, read-only run) (default: newest under runs/)"),
        checkpoint: str | None = typer.Option(None, "--checkpoint", help=CHECKPOINT_HELP),
        out: Path = typer.Option(Path("policy.onnx"), "--out", "-o",
                                 help="ONNX file to write (manifest: same name .yaml)"),
        robot: str | None = typer.Option(None, "--robot", help="robot to export for (default: the run's first)"),
        no_verify: bool = typer.Option(False, "--no-verify", help="skip the onnxruntime check"),
        command_slew: float = typer.Option(0.0, "--command-slew",
                                           help="record in the manifest that the velocity command is to be "
                                                "rate-limited to this much per second per component before the "
                                                "policy (m/s or rad/s per s; 0: step changes)"),
    ) -> None:
        # the export loads numpy, JAX and MuJoCo (about 3 s, measured with python -X importtime):
        # imported when the command runs, so that `urma --help` does not pay it
        from ..evaluate.command_rate import check_command_slew
        from ..evaluate.onnx_export import export_policy
        from ..evaluate.policy import Policy
        from ..registry import load_robot

        refuse_pretrained_output(out, "ONNX file")
        check_command_slew(command_slew)  # refused before the policy is loaded

        try:
            import onnx  # noqa: F401
        except ImportError:
            raise UrmaError("the onnx package is not installed (pip install 'urma[export]')") from None
        run = resolve_run(from_, announce=lambda p: console.print(f"using the newest run: {p}", highlight=False),
                          checkpoint=checkpoint)
        policy = Policy(run)
        r = load_robot(robot or run.robots[0])
        rep = export_policy(policy, r, out, verify=not no_verify, command_slew=command_slew)
        console.print(f"wrote {rep['onnx']} ({r.name}: {rep['joints']} joints, {rep['feet']} feet"
                      f"{'' if rep['feet_observed'] else ', no foot observations'}) and {rep['manifest']}",
                      highlight=False)
        v = rep["verification"] or {}
        if v.get("checked"):
            console.print(f"onnxruntime vs JAX on {v['samples']} observations: max |error| {v['max_abs_error']:.2e}",
                          highlight=False)
        elif v:
            console.print(f"[yellow]not verified:[/] {v.get('reason')}", highlight=False)
