"""Time `urma add-robot` for every registry robot in scripts/build_registry.sh (goal: < 10 s each).

Each robot is onboarded in a fresh `urma` process (what a user waits for, imports included:
about 2-3 s of it is importing JAX for the MJX check, trimesh and Pinocchio) into a temporary
--out folder, with the exact options of scripts/build_registry.sh (example-robot-data packages
and sources/). Prints robot | seconds | stands (add-robot's `can_stand` verdict) with the CPU
time, then the maximum and whether every robot is under 10 s. A benchmark: figures, no asserts.

    python benchmarks/bench_add_robot.py [--robots unitree_a1,talos] [--repeat 1]
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import shlex
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from rich.console import Console
from rich.table import Table

ROOT = Path(__file__).resolve().parent.parent
GOAL_S = 10.0


def registry_commands() -> dict[str, list[str]]:
    """name -> add-robot arguments, parsed from scripts/build_registry.sh."""
    out = {}
    for line in (ROOT / "scripts" / "build_registry.sh").read_text().splitlines():
        if not line.startswith("urma add-robot "):
            continue
        args = shlex.split(line.replace('"${OPTS[@]}"', ""))[2:]
        out[args[args.index("--name") + 1]] = args
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--robots", default="", help="comma-separated subset (default: all)")
    ap.add_argument("--repeat", type=int, default=1)
    a = ap.parse_args()
    cmds = registry_commands()
    wanted = [r for r in a.robots.split(",") if r] or list(cmds)
    unknown = [r for r in wanted if r not in cmds]
    if unknown:
        raise SystemExit(f"not in scripts/build_registry.sh: {', '.join(unknown)} (known: {', '.join(cmds)})")
    t = Table(title=f"urma add-robot wall time (fresh process each, goal < {GOAL_S:g} s)")
    for col in ("robot", "seconds", "stands", "joints", "mean s", "cpu s", "goal"):
        t.add_column(col, justify="right" if col != "robot" else "left")
    worst = 0.0
    with tempfile.TemporaryDirectory() as tmp:
        for name in wanted:
            times, cpus = [], []
            for _ in range(a.repeat):
                ru = resource.getrusage(resource.RUSAGE_CHILDREN)
                cmd = [sys.executable, "-m", "urma_cli", "add-robot", *cmds[name], "--out", tmp, "--force", "--json"]
                t0 = time.perf_counter()
                proc = subprocess.run(cmd, capture_output=True, text=True, cwd=ROOT)
                times.append(time.perf_counter() - t0)
                ru2 = resource.getrusage(resource.RUSAGE_CHILDREN)
                cpus.append(ru2.ru_utime + ru2.ru_stime - ru.ru_utime - ru.ru_stime)
                if proc.returncode != 0:
                    break
            if proc.returncode != 0:  # a figure, not a verdict: show the failure and go on
                err = (proc.stderr.strip().splitlines() or ["?"])[-1]
                t.add_row(name, f"{times[-1]:.2f}", "failed", "-", "-", "-", f"[red]{err[:60]}[/]")
                worst = max(worst, times[-1])
                continue
            res = json.loads(proc.stdout)
            best, mean = min(times), sum(times) / len(times)
            worst = max(worst, best)
            t.add_row(name, f"{best:.2f}", "yes" if res.get("can_stand") else "no", str(len(res["joints"])),
                      f"{mean:.2f}", f"{min(cpus):.2f}",
                      "[green]ok[/]" if best < GOAL_S else "[red]slow[/]")
    Console().print(t)
    print(f"maximum: {worst:.2f} s wall; every robot under {GOAL_S:g} s: {'yes' if worst < GOAL_S else 'no'}")
    print(f"load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} CPUs "
          "(wall times grow with the load; cpu s is the process's own CPU time)")


if __name__ == "__main__":
    main()
