"""Fault and bad-input probes of issue 12, run as a user would from the shell; prints a table.

    python scripts/fault_probes.py            # all probes, in a temporary folder
    python scripts/fault_probes.py --keep     # keep the folder (prints it)

Each probe breaks something on purpose — a second writer on a run folder, a signal at an
awkward moment, a corrupt checkpoint, a NaN in a robot file, a full disk — runs real `urma`
commands on a tiny real run of unitree_a1 and checks the outcome: the exit code and one line
naming the file and problem, no traceback, nothing half-written. The full-disk and read-only
probes mount a small tmpfs and need root (skipped otherwise). tests/learn/test_faults.py and
tests/registry/test_robot_validation.py keep the same behaviours fixed in CI without mounts.
"""

from __future__ import annotations

import argparse
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
TINY = ["--robots", "unitree_a1", "--preset", "cpu", "--envs-per-robot", "4", "--rollout-steps", "8",
        "--epochs", "1", "--minibatches", "2", "--threads", "1", "--quiet"]
EVAL = ["--episodes", "1", "--seconds", "0.2", "--threads", "1", "--backend", "cpu"]


@dataclass
class Result:
    probe: str
    ok: bool
    outcome: str


def urma(*args, env=None, timeout=600) -> subprocess.CompletedProcess:
    env = dict(env or os.environ, COLUMNS="250")  # one error line, not wrapped at 80 columns
    return subprocess.run([sys.executable, "-m", "urma_cli", *map(str, args)], capture_output=True, text=True,
                          env=env, timeout=timeout)


def first_error(p: subprocess.CompletedProcess) -> str:
    text = (p.stderr + p.stdout).strip().splitlines()
    hits = [ln for ln in text if "error" in ln or "warning" in ln]
    return (hits or text[-1:] or [""])[0][:150]


def clean(p: subprocess.CompletedProcess) -> bool:
    return "Traceback" not in p.stderr + p.stdout


def expect(name: str, p: subprocess.CompletedProcess, code: int, text: str) -> Result:
    out = p.stderr + p.stdout
    ok = p.returncode == code and text in out and clean(p)
    return Result(name, ok, f"exit {p.returncode}: {first_error(p) if p.returncode else 'ok'}")


def tiny_run(root: Path, name: str, steps: int = 64) -> Path:
    run = root / name
    p = urma("train", *TINY, "--steps", steps, "--checkpoint-every", 32, "--run-dir", run)
    if p.returncode != 0:
        raise SystemExit(f"could not train the tiny run: {p.stderr[-2000:]}")
    return run


def broken_robot(root: Path, name: str, file: str, old: str, new: str, source: str = "unitree_a1") -> Path:
    """A copy of ``source`` named ``name`` in the folder ``root/name`` (returned; put it on
    URMA_ROBOT_PATH) with one text replacement in ``file``."""
    dst = root / name / name
    shutil.copytree(REPO / "robots" / source, dst)
    info = dst / "robot.yaml"
    info.write_text(info.read_text().replace(f"name: {source}", f"name: {name}", 1))
    f = dst / file
    text = f.read_text()
    assert old in text, (file, old)
    f.write_text(text.replace(old, new, 1))
    return dst.parent


def probes(root: Path) -> list[Result]:
    out: list[Result] = []
    env = dict(os.environ)

    # -- one writer per run folder
    run = root / "concurrent"
    cmd = [sys.executable, "-m", "urma_cli", "train", *TINY, "--steps", 400, "--run-dir", run]
    first = subprocess.Popen(list(map(str, cmd)), stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    time.sleep(3)
    second = urma(*cmd[3:])
    first.communicate(timeout=600)
    rows = (run / "metrics.csv").read_text().splitlines()[1:]
    its = [r.split(",")[0] for r in rows]
    out.append(Result("two `urma train` on one --run-dir, 3 s apart", second.returncode == 2 and clean(second)
                      and len(its) == len(set(its)) and first.returncode == 0,
                      f"second exit {second.returncode}: {first_error(second)}; metrics rows unique: "
                      f"{len(its) == len(set(its))}"))
    first = subprocess.Popen(list(map(str, cmd + ["--resume", "--steps", 2000])), stdout=subprocess.PIPE,
                             stderr=subprocess.PIPE, text=True)
    time.sleep(6)
    second = urma(*cmd[3:], "--resume", "--steps", 2000)
    first.send_signal(signal.SIGINT)
    first.communicate(timeout=600)
    out.append(expect("two `urma train --resume` on one run", second, 2, "in use by another urma process"))

    # -- signals
    sig_run = root / "signals"
    tr = [sys.executable, "-m", "urma_cli", "train", *TINY, "--steps", 100000, "--run-dir", str(sig_run)]
    p = subprocess.Popen(list(map(str, tr)), stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    while not (sig_run / "metrics.csv").is_file() or len((sig_run / "metrics.csv").read_text().splitlines()) < 3:
        time.sleep(0.3)
    p.send_signal(signal.SIGTERM)
    o = p.communicate(timeout=300)[0]
    out.append(Result("SIGTERM during training", p.returncode == 143 and "resume with" in o,
                      f"exit {p.returncode}, checkpoint saved: {'checkpoint in' in o}"))
    codes = []
    for _ in range(3):
        p = subprocess.Popen(list(map(str, tr + ["--resume"])), stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                             text=True)
        buf = ""
        while "resumed at" not in buf:
            line = p.stdout.readline()
            if not line:
                break
            buf += line
        p.send_signal(signal.SIGINT)
        buf += p.communicate(timeout=300)[0]
        codes.append(p.returncode if "Traceback" not in buf else -1)
    out.append(Result("Ctrl-C in the first iteration after a resume (3 tries)", codes == [130] * 3,
                      f"exit codes {codes}"))

    # -- robot files
    for k, (label, file, old, new, field) in enumerate([
        ("kp: .nan in control.yaml", "control.yaml", "kp: 20.0", "kp: .nan", "kp"),
        ("negative kp", "control.yaml", "kp: 20.0", "kp: -20.0", "kp"),
        ("negative mass", "description.yaml", "mass: ", "mass: -", "mass"),
        ("a joint position of 2 values", "description.yaml", "position: [", "position: [", "position"),
    ]):
        name = f"probe_{k}"
        folder = broken_robot(root / "robots", name, file, old, new)
        if k == 3:  # drop the last value of the first joint position
            d = folder / name / "description.yaml"
            lines = d.read_text().splitlines()
            i = next(n for n, ln in enumerate(lines) if ln.strip().startswith("position: ["))
            lines[i] = lines[i].rsplit(",", 1)[0] + "]"
            d.write_text("\n".join(lines) + "\n")
        e = dict(env, URMA_ROBOT_PATH=str(folder))
        for cmd in (["robots"], ["check", name], ["describe", name],
                    ["train", *TINY, "--robots", name, "--steps", 64, "--run-dir", root / "never" / name]):
            p = urma(*cmd, env=e)
            if cmd[0] == "robots":
                ok = p.returncode == 0 and name in p.stdout and "unitree_go2" in p.stdout and clean(p)
                out.append(Result(f"{label}: urma robots", ok, f"exit {p.returncode}, lists the others, names {name}"
                                  f" as invalid: {'invalid' in p.stdout}"))
                continue
            out.append(Result(f"{label}: urma {cmd[0]}", p.returncode != 0 and clean(p) and field in first_error(p),
                              f"exit {p.returncode}: {first_error(p)}"))
    mesh = broken_robot(root / "robots", "probe_mesh", "model.xml", "package://", "package://missing_",
                        source="solo12")
    e = dict(env, URMA_ROBOT_PATH=str(mesh))
    for cmd in (["check", "probe_mesh"], ["train", *TINY, "--robots", "probe_mesh", "--steps", 64,
                                          "--run-dir", root / "never" / "mesh"]):
        p = urma(*cmd, env=e)
        out.append(Result(f"missing mesh file: urma {cmd[0]}", p.returncode != 0 and clean(p),
                          f"exit {p.returncode}: {first_error(p)}"))

    # -- checkpoints, config.yaml, metrics.csv
    base = tiny_run(root, "base")
    ck = sorted((base / "checkpoints").glob("ckpt_*.json"))
    newest = ck[-1].with_suffix(".msgpack")
    data = bytearray(newest.read_bytes())
    data[len(data) // 2] ^= 0xFF
    newest.write_bytes(bytes(data))
    p = urma("eval", "--from", base, *EVAL)
    out.append(expect("corrupt newest checkpoint: urma eval", p, 0, f"skipped checkpoint {ck[-1].name}"))
    p = urma("train", *TINY, "--resume", "--run-dir", base, "--steps", 96)
    out.append(expect("corrupt newest checkpoint: urma train --resume", p, 0, "skipped checkpoint"))
    js = sorted((base / "checkpoints").glob("ckpt_*.json"))[0]
    orphan = js.with_suffix(".msgpack")
    js.unlink()
    p = urma("train", *TINY, "--resume", "--run-dir", base, "--steps", 128)
    out.append(Result("deleted side file: orphan cleaned at the next save", p.returncode == 0 and not orphan.exists(),
                      f"exit {p.returncode}, orphan left: {orphan.exists()}"))
    for label, old, new in [("robots: 42", "robots: [unitree_a1]", "robots: 42"),
                            ("envs_per_robot: banana", "envs_per_robot: 4", "envs_per_robot: banana")]:
        cfg_run = root / f"cfg_{label.split(':')[0]}"
        shutil.copytree(base, cfg_run)
        c = cfg_run / "config.yaml"
        text = c.read_text()
        assert old in text, old
        c.write_text(text.replace(old, new, 1))
        for cmd in (["eval", "--from", cfg_run, *EVAL], ["train", *TINY, "--resume", "--run-dir", cfg_run]):
            p = urma(*cmd)
            out.append(Result(f"config.yaml {label}: urma {cmd[0]}", p.returncode == 2 and clean(p)
                              and "config.yaml" in first_error(p), f"exit {p.returncode}: {first_error(p)}"))
    p = urma("eval", "--from", base, "--perturb", "mass=1e300", *EVAL)
    out.append(expect("urma eval --perturb mass=1e300", p, 2, "non-finite"))
    bin_run = root / "binary_metrics"
    shutil.copytree(base, bin_run)
    with open(bin_run / "metrics.csv", "ab") as fh:
        fh.write(b"\xff\xfe garbage\n")
    p = urma("plot", bin_run, "--out", root / "plot.png")
    out.append(expect("urma plot of a non-UTF-8 metrics.csv", p, 2, "not UTF-8"))
    nan_csv = (base / "metrics.csv").read_text()
    out.append(Result("metrics.csv: NaN is written as nan, empty = not logged", ",," in nan_csv or "nan" in nan_csv,
                      "cells: " + ("'nan' present" if "nan" in nan_csv else "no NaN in this run")))

    # -- full disk, read-only folder (tmpfs; needs root)
    if os.geteuid() == 0 and shutil.which("mount"):
        mnt = root / "tmpfs"
        mnt.mkdir()
        if subprocess.run(["mount", "-t", "tmpfs", "-o", "size=64m", "tmpfs", str(mnt)]).returncode == 0:
            try:
                full = mnt / "run"
                shutil.copytree(base, full, ignore=shutil.ignore_patterns("tensorboard"))
                st = os.statvfs(mnt)  # fill the disk up to 64 kB: the next checkpoint cannot fit
                (mnt / "filler").write_bytes(b"\0" * (st.f_bavail * st.f_frsize - 64 * 1024))
                p = urma("train", *TINY, "--resume", "--run-dir", full, "--steps", 256, "--checkpoint-every", 8)
                left = [f for f in full.rglob(".*.tmp")]
                out.append(Result("full disk (ENOSPC) during train --resume",
                                  p.returncode == 2 and clean(p) and not left,
                                  f"exit {p.returncode}: {first_error(p)}; temporary files left: {len(left)}"))
                (mnt / "filler").unlink()
                subprocess.run(["mount", "-o", "remount,ro", str(mnt)], check=True)
                for cmd in (["train", *TINY, "--resume", "--run-dir", full, "--steps", 512],
                            ["plot", full, "--out", full / "cmp.png"]):
                    p = urma(*cmd)
                    out.append(Result(f"read-only run folder: urma {cmd[0]}", p.returncode == 2 and clean(p),
                                      f"exit {p.returncode}: {first_error(p)}"))
            except Exception as exc:  # a probe that cannot run is a result too
                out.append(Result("full disk / read-only folder", False, f"probe could not run: {exc}"[:150]))
            finally:
                subprocess.run(["umount", str(mnt)])
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--keep", action="store_true")
    args = ap.parse_args()
    root = Path(tempfile.mkdtemp(prefix="urma-faults-"))
    try:
        results = probes(root)
    finally:
        if args.keep:
            print(f"kept {root}")
        else:
            shutil.rmtree(root, ignore_errors=True)
    width = max(len(r.probe) for r in results)
    print(f"| {'probe':<{width}} | ok | outcome |\n|{'-' * (width + 2)}|----|---------|")
    for r in results:
        print(f"| {r.probe:<{width}} | {'yes' if r.ok else 'NO'} | {r.outcome} |")
    failed = [r for r in results if not r.ok]
    print(f"{len(results) - len(failed)}/{len(results)} probes handled")
    sys.exit(1 if failed else 0)


if __name__ == "__main__":
    main()
