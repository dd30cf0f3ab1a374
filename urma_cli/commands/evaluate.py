"""`urma eval`: deterministic evaluation of a run, with the paper's transfer experiments."""

from __future__ import annotations

import json
from pathlib import Path

import typer
from rich.console import Console
from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn
from rich.table import Table

from ..evaluate.runs import CHECKPOINT_HELP, refuse_pretrained_output, resolve_run
from ..robot_records import RANDOMIZATION_GROUPS, parse_groups

console = Console()
err = Console(stderr=True)

HELP = """Evaluate a trained run: per robot mean return, episode length, fall rate, xy/yaw tracking errors and mean |action|.

Actions are deterministic (the policy mean); randomisation, noise and dropout are off unless --randomize. The reward's penalty curriculum stands where the run's training left it (the same for --compare; --final-penalties for the final coefficients). Each robot runs --episodes episodes of at most --seconds (default 4 episodes of the full 20 s = 1000 policy steps, a few seconds per robot on 2 CPU cores). Commands follow a schedule fixed by --seed (uniform in [-1, 1], resampled with probability 0.002 per step), identical for every robot and for --compare, so runs are compared on the same commands.

Falls are shown as count/episodes with the fall rate's 95 % Wilson interval: 0 falls in 4 episodes still allows a true rate up to 49 %, in 16 up to 19 %, in 64 up to 6 %; use --episodes 64 or more to compare fall rates. --json adds, for each fall, the episode, the step, the command it was following, and the steps since the last mid-episode command change with that change's size (falls tend to come 1-3 s after a large change); the console says how many falls came within 4 s of a change.

--backend cpu runs MuJoCo's C engine (float64), --backend mjx the MJX env (float32, jitted; compiles once per run evaluated, 30-120 s on a CPU, and draws --randomize parameters from its sampled bank); the default is mjx when JAX sees a GPU. The two agree up to float32 drift (measured on unitree_a1, 2 episodes x 1 s: returns within 2e-5).

Transfer experiments (paper §4 and appendix): --robots NAME evaluates zero-shot on robots the run never saw (URMA handles any robot; the padding baseline only its training robots); --drop feet|joints|NAME,... sets those observations to the env's missing value (0); --perturb ATTR=FACTOR,... multiplies a raw joint-description attribute (gains = kp,kd,sigma_a; kp; kd; sigma_a; armature; friction; damping; stiffness; torque_limit; velocity_limit; nominal; range; mass; size; position; axis; child_joints) in the descriptions only, not in the physics; --shuffle-descriptions permutes the joint descriptions across joints.

Without --from the newest run under runs/ is used. --from pretrained uses the shipped pretrained policy (pretrained/urma_quadrupeds_long), --from pretrained:NAME another shipped run; shipped runs are read-only (eval writes only --plot, where you say)."""


def _fmt(v, spec="{:.3f}"):
    return "–" if v is None else spec.format(v)


COLUMNS = (("return", "mean_return", "{:.2f}"), ("length", "mean_episode_length", "{:.0f}"),
           ("falls", "fall_rate", "{:.0%}"), ("xy err", "xy_error", "{:.3f}"),
           ("yaw err", "yaw_error", "{:.3f}"), ("|action|", "mean_abs_action", "{:.3f}"))


def results_table(summaries: list[dict], runs: list[str]) -> Table:
    """One row per robot; with --compare one row per robot and run (A, B, ...) and a Δ row."""
    compare = len(runs) > 1
    t = Table(header_style="bold", show_edge=False)
    t.add_column("robot", no_wrap=True)
    if compare:
        t.add_column("run", no_wrap=True)
    for title, key, _ in COLUMNS:
        # the falls cell "k/n (lo-hi%)" may wrap at its space in a narrow terminal
        t.add_column(title, justify="right", no_wrap=key != "fall_rate", min_width=9 if key == "fall_rate" else None)
    robots = list(dict.fromkeys(s["robot"] for s in summaries))
    groups = [(robot, [next((s for s in summaries if s["robot"] == robot and s["run"] == run), None)
                       for run in runs]) for robot in robots]
    if len(robots) > 1:
        mean = []
        for run in runs:
            rows = [s for s in summaries if s["run"] == run]
            mean.append({key: sum(s[key] for s in rows) / len(rows) for _, key, _ in COLUMNS} if rows else None)
        groups.append(("[bold]mean[/]", mean))
    for g_i, (robot, rows) in enumerate(groups):
        for k, s in enumerate(rows):
            cells = [robot if k == 0 else ""]
            if compare:
                cells.append(_label(k))
            cells += [_cell(s, key, spec) for _, key, spec in COLUMNS]
            t.add_row(*cells)
        if compare and all(s is not None for s in rows[:2]):
            a, b = rows[0], rows[1]
            t.add_row("", "[dim]B-A[/]", *[f"[dim]{_delta(b[key] - a[key], key)}[/]" for _, key, _ in COLUMNS],
                      end_section=g_i < len(groups) - 1)
    return t


def falls_after_change_line(summaries: list[dict], runs: list[str]) -> str:
    """"falls within 4 s after a command change: ROBOT k of n, ..." over the rows that fell
    ("" when none did); with --compare each robot is tagged with its run's letter. The window is
    evaluation.CHANGE_WINDOW (steps), printed in seconds."""
    from ..evaluate.evaluation import CHANGE_WINDOW_S  # loads the env: only once an evaluation ran

    parts = []
    for s in summaries:
        if s.get("falls") and s.get("falls_after_command_change") is not None:
            tag = f" ({_label(runs.index(s['run']))})" if len(runs) > 1 and s["run"] in runs else ""
            parts.append(f"{s['robot']}{tag} {s['falls_after_command_change']} of {s['falls']}")
    return (f"falls within {CHANGE_WINDOW_S:g} s after a mid-episode command change: " + ", ".join(parts)
            if parts else "")


def _delta(d: float, key: str) -> str:
    """B - A of one metric; the fall rate's in percentage points."""
    return f"{100 * d:+.0f} pp" if key == "fall_rate" else f"{d:+.3g}"


def _cell(s: dict | None, key: str, spec: str) -> str:
    """One table cell; a robot's falls as count/episodes with the rate's 95 % Wilson interval."""
    if s is not None and key == "fall_rate" and "fall_rate_ci95" in s:
        lo, hi = s["fall_rate_ci95"]
        return f"{s['falls']}/{s['episodes']} ({100 * lo:.0f}-{hi:.0%})"
    return _fmt(None if s is None else s[key], spec)


def _label(k: int) -> str:
    return "AB"[k] if k < 2 else str(k)


def register(app: typer.Typer) -> None:
    """Add ``urma eval``; long because the command declares every option inline (typer's style)."""

    @app.command("eval", help=HELP)
    def eval_(
        from_: Path | None = typer.Option(None, "--from",
                                          help="run folder, runs/NAME, or pretrained / pretrained:NAME "
                                               "(a shipped, read-only run) (default: newest under runs/)"),
        checkpoint: str | None = typer.Option(None, "--checkpoint", help=CHECKPOINT_HELP),
        robots: str | None = typer.Option(None, "--robots", "-r",
                                          help="robots to evaluate: all | group | NAME,NAME (default: the run's)"),
        exclude: str | None = typer.Option(None, "--exclude", help="comma-separated robots to leave out"),
        drop: str | None = typer.Option(None, "--drop",
                                        help="feet | joints | joint/foot names or patterns, comma-separated"),
        perturb: str | None = typer.Option(None, "--perturb", help="ATTR=FACTOR,... e.g. gains=3 or armature=0.333"),
        shuffle: bool = typer.Option(False, "--shuffle-descriptions", help="permute joint descriptions across joints"),
        episodes: int = typer.Option(4, "--episodes", "-n", help="episodes per robot"),
        seconds: float = typer.Option(20.0, "--seconds", help="episode length cap in seconds (50 policy steps/s)"),
        seed: int = typer.Option(0, "--seed", help="seed of the command schedule and the env"),
        command_slew: float = typer.Option(
            0.0, "--command-slew",
            help="limit how fast the command the policy sees follows the schedule's, per component, in m/s "
                 "per s (rad/s per s for yaw), as a joystick filter on a robot does; returns and tracking errors "
                 "are still measured against the schedule's command (default 0: the paper's step changes)"),
        randomize: bool = typer.Option(False, "--randomize", help="keep the robots' domain randomisation on"),
        randomize_only: str | None = typer.Option(
            None, "--randomize-only",
            help=f"randomise only these groups (comma-separated: {', '.join(RANDOMIZATION_GROUPS)}); "
                 "one at a time shows which makes a policy fall"),
        randomize_strength: float = typer.Option(
            1.0, "--randomize-strength", metavar="S",
            help="with --randomize or --randomize-only: how far each randomised value moves from the nominal "
                 "robot, 0 to 1: a sampled parameter is nominal + S x (draw - nominal), the per-episode ranges "
                 "(pushes, initial state) are S times as wide and the push, noise and dropout rates S times "
                 "as large (default 1: the robots' randomization.yaml as written); a few values of S give a "
                 "policy's robustness curve"),
        randomize_part: str = typer.Option(
            "both", "--randomize-part", metavar="PART",
            help="with --randomize or --randomize-only: where the sampled values the descriptions show (limits, "
                 "damping, armature, stiffness, friction loss, nominal pose, range, kp, kd, sigma_a, added mass) "
                 "go: both (default, the paper: the physics, and the descriptions show them), physics (the "
                 "descriptions keep the nominal robot's values) or descriptions (the physics keeps them); "
                 "tells falls that come from how the policy reads its descriptions from falls the physics "
                 "causes. Unseen parameters are randomised in all three"),
        compare: Path | None = typer.Option(None, "--compare",
                                            help="a second run (folder, runs/NAME or pretrained[:NAME]) "
                                                 "evaluated the same way, side by side"),
        plot: Path | None = typer.Option(None, "--plot", help="write a bar chart per robot (PNG)"),
        as_json: bool = typer.Option(False, "--json", help="print a JSON list, one object per robot (and run)"),
        threads: int = typer.Option(0, "--threads", help="physics threads (default: all cores)"),
        final_penalties: bool = typer.Option(False, "--final-penalties",
                                             help="score with the final penalty coefficients instead of the "
                                                  "curriculum where the (first) run's training left it"),
        backend: str = typer.Option("auto", "--backend",
                                    help="cpu (MuJoCo C engine) | mjx (MJX, jitted; the first step compiles, "
                                         "30-120 s on a CPU) | auto (mjx when JAX sees a GPU, else cpu)"),
    ) -> None:
        # the evaluation loads JAX and MuJoCo (about 3 s, measured with python -X importtime):
        # imported when the command runs, so that `urma --help` does not pay it
        from ..env.factory import resolve_backend
        from ..evaluate.compare import Comparison
        from ..evaluate.evaluation import EvalConfig
        from ..evaluate.plotting import plot_eval
        from ..evaluate.transforms import TransformConfig, parse_drop, parse_perturb

        note = err if as_json else console
        backend = resolve_backend(backend)
        refuse_pretrained_output(plot, "bar chart")
        runs = [resolve_run(from_, announce=lambda p: note.print(f"using the newest run: {p}", highlight=False),
                            checkpoint=checkpoint)]
        if compare is not None:
            runs.append(resolve_run(compare))
        tcfg = TransformConfig(drop=parse_drop(drop), perturb=parse_perturb(perturb), shuffle_descriptions=shuffle,
                               seed=seed)
        groups = parse_groups(randomize_only)
        randomize = randomize or bool(groups)
        cfg = EvalConfig(episodes=episodes, seconds=seconds, seed=seed, randomize=randomize, randomize_groups=groups,
                         randomize_strength=randomize_strength, randomize_part=randomize_part, transform=tcfg,
                         threads=threads, backend=backend,
                         command_slew=command_slew)
        comparison = Comparison.build(runs, cfg, robots, exclude, final_penalties=final_penalties)
        cfg, labels, names = comparison.cfg, list(comparison.labels), [x.name for x in comparison.robots]
        summaries: list[dict] = []
        for k, (label, policy) in enumerate(zip(labels, comparison.policies)):
            unseen = comparison.unseen(k)
            if not as_json:
                console.print(f"[bold]urma eval[/] {label} ({policy.arch}, {policy.steps_per_robot} steps/robot) on "
                              f"{', '.join(names)}"
                              + (f"  [yellow]zero-shot: {', '.join(unseen)}[/]" if unseen else ""), highlight=False)
            progress = Progress(TextColumn(f"[bold]{label}[/]"), BarColumn(), MofNCompleteColumn(),
                                TextColumn("steps"), TimeElapsedColumn(), console=note,
                                transient=True, disable=not note.is_terminal)
            with progress:
                task = progress.add_task("eval", total=cfg.max_steps)
                summaries += comparison.evaluate(k, progress=lambda i, n, p=progress, t=task: p.update(t, completed=i))
        extra = [f"drop {','.join(tcfg.drop)}" if tcfg.drop else "",
                 "perturb " + ",".join(f"{a}={f:g}" for a, f in tcfg.perturb) if tcfg.perturb else "",
                 "shuffled descriptions" if shuffle else "",
                 f"randomised: {','.join(groups)}" if groups else "randomised" if randomize else "",
                 f"randomisation strength {randomize_strength:g}" if randomize_strength != 1.0 else "",
                 f"randomised {randomize_part} only" if randomize_part != "both" else "",
                 f"commands slewed at {command_slew:g}/s" if command_slew > 0 else ""]
        if as_json:
            print(json.dumps(summaries, indent=1))
        else:
            if len(runs) > 1:
                console.print("  ".join(f"{_label(k)} = {lab}" for k, lab in enumerate(labels)),
                              highlight=False)
            console.print(results_table(summaries, labels))
            reward = ("final penalty coefficients" if cfg.curriculum_steps is None
                      else f"penalty curriculum at {cfg.curriculum_steps} steps/robot")
            console.print(f"{episodes} episode(s) x {seconds:g} s per robot, seed {seed}, {backend} backend, {reward}"
                          + "".join(f", {e}" for e in extra if e)
                          + "; falls: count/episodes (95 % interval of the rate)", highlight=False)
            after = falls_after_change_line(summaries, labels)
            if after:
                console.print(after, highlight=False)
        if plot is not None:
            setting = ", ".join(e for e in extra if e)
            title = "urma eval " + " vs ".join(labels) + (f" ({setting})" if setting else "")
            out = plot_eval(summaries, plot, title=title)
            note.print(f"bar chart: {out}", highlight=False)
