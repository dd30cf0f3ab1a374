"""scripts/fall_timing.py and urma_cli/evaluate/fall_timing.py: an evaluation's falls placed
against the command changes of its seeded schedule."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from urma_cli.evaluate.fall_timing import episodes_of, hazard_by_time_since_change, risk_per_change

ROOT = Path(__file__).resolve().parents[2]
# seed 1, 3 episodes of 1,000 steps: episode 0's command changes at step 245 (|dvy| 1.01),
# episode 1's first change is at 242, episode 2's at 378 (|dvy| 0.41), 452 (0.72), 996 (0.98)
ROW = {"robot": "unitree_a1", "seed": 1, "episodes": 3, "seconds": 20.0,
       "fall_episodes": [{"episode": 0, "step": 300}, {"episode": 1, "step": 100}]}


def test_falls_are_placed_against_the_seeded_command_changes():
    episodes = episodes_of([ROW])
    assert [e.fell for e in episodes] == [True, True, False] and [e.length for e in episodes] == [300, 100, 1000]
    h = hazard_by_time_since_change(episodes)
    # episode 0 fell 54 steps after its change; episode 1 on its first command
    assert h["first_falls"] == 1 and h["falls"] == [0, 0, 1, 0, 0, 0, 0]
    assert h["first_steps"] == 245 + 100 + 378 and sum(h["steps"]) == (300 - 245) + (1000 - 378)
    vy = risk_per_change(episodes, "vy")
    assert vy["changes"] == [1, 2, 1, 0] and vy["falls"] == [0, 0, 1, 0]
    # its last step was 54 steps after the change: outside a 50-step window
    assert risk_per_change(episodes, "vy", window=50)["falls"] == [0, 0, 0, 0]
    with pytest.raises(ValueError, match="component"):
        risk_per_change(episodes, "roll")


def test_the_schedule_follows_the_rows_resampling_chance():
    """A row that records ``command_resample_prob`` (urma eval --json does) is rebuilt with it;
    an older row without it with eval's 0.002."""
    assert [len(e.commands) for e in episodes_of([ROW])] == [1000] * 3
    never = episodes_of([{**ROW, "command_resample_prob": 0.0}])
    assert all((e.commands == e.commands[0]).all() for e in never)  # one command per episode
    explicit = episodes_of([{**ROW, "command_resample_prob": 0.002}])
    assert all((a.commands == b.commands).all() for a, b in zip(explicit, episodes_of([ROW])))
    assert hazard_by_time_since_change(never)["first_falls"] == 2


def test_the_script_prints_the_tables_and_draws_them(tmp_path):
    ev = tmp_path / "ev.json"
    ev.write_text(json.dumps([ROW]))
    png = tmp_path / "timing.png"
    res = subprocess.run([sys.executable, str(ROOT / "scripts" / "fall_timing.py"), str(ev), "--out", str(png)],
                         capture_output=True, text=True, cwd=ROOT)
    assert res.returncode == 0, res.stderr
    assert "3 episodes, 2 falls (unitree_a1)" in res.stdout
    assert "on the first command:  1.383" in res.stdout  # 1 fall in 723 steps
    assert "|dvy|: 0-0.5  0.0% (0/1), 0.5-1  0.0% (0/2), 1-1.5 100.0% (1/1)" in res.stdout
    assert png.stat().st_size > 10_000
    bad = tmp_path / "bad.json"
    bad.write_text('{"robot": 1}')
    res = subprocess.run([sys.executable, str(ROOT / "scripts" / "fall_timing.py"), str(bad)],
                         capture_output=True, text=True, cwd=ROOT)
    assert res.returncode == 1 and "bad.json: not an `urma eval --json` file" in res.stderr
    assert "Traceback" not in res.stderr
    rowless = tmp_path / "rowless.json"  # a list, but its row has no seed: named, not the first file
    rowless.write_text('[{"robot": "a1", "episodes": 2}]')
    res = subprocess.run([sys.executable, str(ROOT / "scripts" / "fall_timing.py"), str(ev), str(rowless)],
                         capture_output=True, text=True, cwd=ROOT)
    assert res.returncode == 1 and "rowless.json: not an `urma eval --json` file" in res.stderr
    assert "'seed'" in res.stderr and "Traceback" not in res.stderr


def test_compare_falls_puts_policies_side_by_side(tmp_path):
    """scripts/compare_falls.py: the files of one label are pooled, falls counted per robot and
    in all; a malformed argument or file is one line, exit 1, no traceback."""
    script = str(ROOT / "scripts" / "compare_falls.py")
    a, b = tmp_path / "a.json", tmp_path / "b.json"
    a.write_text(json.dumps([ROW]))
    b.write_text(json.dumps([{**ROW, "robot": "anymal_c", "fall_episodes": []}]))
    png = tmp_path / "cmp.png"
    res = subprocess.run([sys.executable, script, f"one={a},{b}", f"two={a}", "--out", str(png)],
                         capture_output=True, text=True, cwd=ROOT)
    assert res.returncode == 0, res.stderr
    assert "one: anymal_c 0, unitree_a1 2; all 2 of 6 episodes" in res.stdout
    assert "two: anymal_c 0, unitree_a1 2; all 2 of 3 episodes" in res.stdout
    assert png.stat().st_size > 10_000
    for arg, msg in (("nolabel", "give LABEL=FILE"), (f"x={tmp_path / 'missing.json'}", "missing.json")):
        res = subprocess.run([sys.executable, script, arg], capture_output=True, text=True, cwd=ROOT)
        assert res.returncode == 1 and msg in res.stderr and "Traceback" not in res.stderr


def test_falls_along_training_pool_the_seeds_of_each_checkpoint(tmp_path):
    """scripts/falls_vs_steps.py: the rows of one checkpoint and robot are pooled over files
    (seeds), placed at the checkpoint's steps per robot (read from its side file), ordered by
    steps; rows written without ``checkpoint_path`` are refused in one line naming the file."""
    sides = {}
    for it, steps in ((874, 3_579_904), (1804, 7_389_184)):
        sides[it] = tmp_path / f"ckpt_{it:08d}.json"
        sides[it].write_text(json.dumps({"steps_per_robot": steps}))

    def row(it, seed, falls, xy):
        return {"run": "go2_long", "robot": "unitree_go2", "checkpoint_path": str(sides[it]), "seed": seed,
                "episodes": 64, "falls": falls, "xy_error": xy}

    files = []
    for name, rows in {"late_s1": [row(1804, 1, 2, 0.12)], "early_s1": [row(874, 1, 9, 0.17)],
                       "early_s2": [row(874, 2, 7, 0.18)], "late_s2": [row(1804, 2, 1, 0.13)]}.items():
        files.append(tmp_path / f"{name}.json")
        files[-1].write_text(json.dumps(rows))
    from urma_cli.evaluate.fall_timing import falls_by_checkpoint

    groups = falls_by_checkpoint([r for f in files for r in json.loads(f.read_text())],
                                 lambda r: json.loads(Path(r["checkpoint_path"]).read_text())["steps_per_robot"])
    assert [(g.steps_per_robot, g.falls, g.episodes) for g in groups] == [(3_579_904, 16, 128), (7_389_184, 3, 128)]
    lo, hi = groups[1].fall_interval()
    assert lo < 3 / 128 < hi and 0 < lo and hi < 0.07
    png = tmp_path / "falls.png"
    script = str(ROOT / "scripts" / "falls_vs_steps.py")
    res = subprocess.run([sys.executable, script, *map(str, files), "--out", str(png)],
                         capture_output=True, text=True, cwd=ROOT)
    assert res.returncode == 0, res.stderr
    lines = [ln for ln in res.stdout.splitlines() if ln.startswith("go2_long")]
    assert len(lines) == 2 and "3,579,904" in lines[0] and "16/128" in lines[0] and "0.170-0.180" in lines[0]
    assert "7,389,184" in lines[1] and "3/128" in lines[1]
    assert png.stat().st_size > 10_000
    # a fine-tune's checkpoint sits at its parent's steps plus its own
    run = tmp_path / "ft"
    run.mkdir()
    (run / "config.yaml").write_text("finetune: {parent_steps_per_robot: 3702784}\n")
    ft = tmp_path / "ft.json"
    ft.write_text(json.dumps([{**row(874, 1, 2, 0.2), "run": "ft", "run_path": str(run)}]))
    res = subprocess.run([sys.executable, script, str(ft)], capture_output=True, text=True, cwd=ROOT)
    assert res.returncode == 0, res.stderr
    assert f"{3_579_904 + 3_702_784:,}" in res.stdout
    old = tmp_path / "old.json"
    old.write_text(json.dumps([{k: v for k, v in row(874, 3, 1, 0.2).items() if k != "checkpoint_path"}]))
    res = subprocess.run([sys.executable, script, str(old)], capture_output=True, text=True, cwd=ROOT)
    assert res.returncode == 1 and "old.json: rows without checkpoint_path" in res.stderr
    assert "Traceback" not in res.stderr
