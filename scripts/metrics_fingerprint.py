"""Fixed-seed training fingerprint: proves a refactor left behaviour unchanged.

Runs a few short, fixed-seed `urma train` runs (CPU backend: URMA on two robots with
randomisation from the first step, the single MLP on one; MJX backend: URMA on one robot) and
writes every non-timing column of their metrics.csv to a JSON file. `--compare OLD.json`
then reports each column that moved by more than the tolerance.

    python scripts/metrics_fingerprint.py --out /tmp/before.json            # on the old commit
    python scripts/metrics_fingerprint.py --out /tmp/after.json --compare /tmp/before.json

Exit status: 0 when every value matches (or no --compare), 1 when one differs.
"""

from __future__ import annotations

import argparse
import csv
import json
import math
import subprocess
import sys
import tempfile
from pathlib import Path

# Columns that measure the machine, not the learner.
TIMING = {"wall_time", "steps_per_second", "rollout_seconds", "update_seconds",
          "iteration_seconds", "env_seconds", "inference_seconds"}

RUNS = {
    "cpu_urma_2robots_randomised": ["--robots", "unitree_go2,anymal_c", "--arch", "urma",
                                    "--preset", "cpu", "--randomize-after", "0"],
    "cpu_single_go2": ["--robots", "unitree_go2", "--arch", "single", "--preset", "cpu"],
    "mjx_urma_go2": ["--robots", "unitree_go2", "--arch", "urma", "--preset", "cpu",
                     "--backend", "mjx"],
}
COMMON = ["--envs-per-robot", "8", "--rollout-steps", "32", "--max-iterations", "3",
          "--seed", "3", "--quiet"]


def run_one(args: list[str], folder: Path) -> dict[str, list[float]]:
    cmd = [sys.executable, "-m", "urma_cli", "train", *args, *COMMON, "--run-dir", str(folder)]
    done = subprocess.run(cmd, capture_output=True, text=True)
    if done.returncode != 0:
        raise SystemExit(f"{' '.join(cmd)} failed:\n{done.stdout}\n{done.stderr}")
    with open(folder / "metrics.csv", encoding="utf-8") as f:
        rows = list(csv.DictReader(f))
    columns = [c for c in rows[0] if c not in TIMING]
    return {c: [float(r[c]) if r[c] not in ("", None) else math.nan for r in rows] for c in columns}


def differences(old: dict, new: dict, rtol: float, atol: float) -> list[str]:
    out = []
    for run, cols in old.items():
        if run not in new:
            out.append(f"{run}: missing")
            continue
        for col, values in cols.items():
            other = new[run].get(col)
            if other is None:
                out.append(f"{run}/{col}: column missing")
                continue
            for i, (a, b) in enumerate(zip(values, other)):
                same = (math.isnan(a) and math.isnan(b)) or abs(a - b) <= atol + rtol * abs(a)
                if not same:
                    out.append(f"{run}/{col}[{i}]: {a!r} -> {b!r}")
                    break
        for col in set(new[run]) - set(cols):
            out.append(f"{run}/{col}: new column")
    return out


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", type=Path, required=True)
    ap.add_argument("--compare", type=Path)
    ap.add_argument("--runs", default=",".join(RUNS), help="comma-separated subset of " + ",".join(RUNS))
    ap.add_argument("--rtol", type=float, default=1e-4)
    ap.add_argument("--atol", type=float, default=1e-6)
    a = ap.parse_args()
    result = {}
    with tempfile.TemporaryDirectory() as tmp:
        for name in a.runs.split(","):
            print(f"running {name} ...", flush=True)
            result[name] = run_one(RUNS[name], Path(tmp) / name)
    a.out.write_text(json.dumps(result, indent=1), encoding="utf-8")
    print(f"wrote {a.out}: {sum(len(c) for c in result.values())} columns over {len(result)} runs")
    if a.compare is None:
        return 0
    old = json.loads(a.compare.read_text(encoding="utf-8"))
    old = {run: cols for run, cols in old.items() if run in result}  # only the runs asked for (--runs)
    diffs = differences(old, result, a.rtol, a.atol)
    for d in diffs:
        print("DIFF", d)
    print("identical to tolerance" if not diffs else f"{len(diffs)} differences")
    return 1 if diffs else 0


if __name__ == "__main__":
    raise SystemExit(main())
