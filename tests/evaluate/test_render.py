"""`urma render` writes a video of exactly seconds x fps frames (offscreen MuJoCo). Skipped, with
the reason, where no offscreen OpenGL backend (EGL or OSMesa) exists."""

from __future__ import annotations

import os
import subprocess
import sys

import pytest

from urma_cli.registry import robot_names

pytestmark = pytest.mark.skipif("unitree_go1" not in robot_names(), reason="registry robot unitree_go1 not onboarded")


@pytest.fixture(scope="module")
def backend():
    from urma_cli.evaluate.render import available_backend

    b = available_backend()
    if b is None:
        pytest.skip("no offscreen OpenGL backend (tried EGL and OSMesa): apt-get install -y libegl1 or libosmesa6")
    return b


@pytest.fixture(scope="module")
def run_dir(tiny_run):
    return tiny_run(("unitree_go1",), train=False)


def _render(run_dir, out, backend, *extra):
    # a fresh process: MuJoCo picks its GL platform when first imported
    env = dict(os.environ, MUJOCO_GL=backend)
    return subprocess.run([sys.executable, "-m", "urma_cli", "render", "--from", str(run_dir), "--robot", "unitree_go1",
                           "--out", str(out), *extra], env=env, capture_output=True, text=True, timeout=300)


@pytest.mark.parametrize("suffix,seconds,fps", [(".gif", 0.6, 10), (".mp4", 0.4, 25)])
def test_render_writes_seconds_times_fps_frames(run_dir, backend, tmp_path, suffix, seconds, fps):
    from urma_cli.evaluate.render import count_frames

    out = tmp_path / f"go1{suffix}"
    r = _render(run_dir, out, backend, "--seconds", str(seconds), "--fps", str(fps), "--width", "160",
                "--height", "120", "--command", "0.3,0,0")
    assert r.returncode == 0, r.stderr + r.stdout
    assert out.is_file() and out.stat().st_size > 0
    assert count_frames(out) == round(seconds * fps)
    if suffix == ".gif":  # the checker floor: the bottom quarter (time bar excluded) is far from uniform
        import imageio.v3 as iio

        for f in iio.imread(out, plugin="pillow", index=None)[..., :3]:
            assert f[-30:-3].astype(float).std(axis=(0, 1)).max() > 20


LOOK = """
import json, sys
import numpy as np
from urma_cli.evaluate.render import RenderScene
from urma_cli.registry import load_model, load_robot
import mujoco
r = load_robot("unitree_go1")
sc = RenderScene(r, 160, 120)
m = sc.model
q = m.qpos0.copy()
out = {"tracking": int(sc.cam.type) == int(mujoco.mjtCamera.mjCAMERA_TRACKING),
       "trackbody": mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_BODY, sc.cam.trackbodyid), "frames": []}
for dx in (0.0, 1.5, 3.0):  # the robot walks 3 m along x
    qq = q.copy(); qq[0] += dx
    rgb = sc.frame(qq)
    sc.renderer.enable_segmentation_rendering()
    seg = sc.renderer.render()
    sc.renderer.disable_segmentation_rendering()
    geom = (seg[..., 1] == int(mujoco.mjtObj.mjOBJ_GEOM)) & (seg[..., 0] >= 0)
    trunk = geom & (m.geom_bodyid[np.clip(seg[..., 0], 0, None)] == sc.trunk_id)
    ys, xs = np.nonzero(trunk)
    out["frames"].append({"std": float(rgb[90:].astype(float).std(axis=(0, 1)).max()),
                          "centre": [float(xs.mean()) / 160, float(ys.mean()) / 120], "pixels": int(len(xs)),
                          "again": bool((sc.frame(qq) == rgb).all())})
train = load_model(r.model_path)
out["train_materials"] = [train.material(i).name for i in range(train.nmat)]
out["train_lights"] = int(train.nlight)
print(json.dumps(out))
"""


def test_render_look_checker_floor_and_trunk_tracking(backend):
    import json

    r = subprocess.run([sys.executable, "-c", LOOK], env=dict(os.environ, MUJOCO_GL=backend), capture_output=True,
                       text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    res = json.loads(r.stdout.strip().splitlines()[-1])
    assert res["tracking"] and res["trackbody"] == "base"
    for f in res["frames"]:
        assert f["std"] > 20, f  # a checker floor, not one colour
        assert f["pixels"] > 50 and abs(f["centre"][0] - 0.5) < 0.15 and abs(f["centre"][1] - 0.5) < 0.2, f
        assert f["again"], f  # deterministic frames
    # the look is render-only: the training model has no floor texture and no light
    assert not any(n.startswith("urma_look") for n in res["train_materials"]) and res["train_lights"] == 0


def test_render_errors(run_dir, tmp_path):
    from typer.testing import CliRunner

    from urma_cli.errors import UrmaError
    from urma_cli.main import app

    def call(*args):  # these are refused before any rendering or model loading
        return CliRunner().invoke(app, ["render", "--from", str(run_dir), "--robot", "unitree_go1", *args])

    for args, msg in ((["--out", str(tmp_path / "x.avi")], ".mp4 or .gif"),
                      (["--out", str(tmp_path / "x.gif"), "--command", "1,2"], "three values"),
                      (["--out", str(tmp_path / "x.gif"), "--fps", "60"], "control rate"),
                      (["--out", str(tmp_path / "x.mp4"), "--width", "161"], "even"),
                      (["--out", str(tmp_path / "x.gif"), "--command", "0,0.5,0;0,-0.5,0"], "needs its start time"),
                      (["--out", str(tmp_path / "x.gif"), "--command", "0,0.5,0;0,-0.5,0@1;0,0,0@0.5"],
                       "not after the one before"),
                      (["--out", str(tmp_path / "x.gif"), "--command", "0,0.5,0@1"], "starts at 0 s"),
                      (["--out", str(tmp_path / "x.gif"), "--command", "0,0.5,0;0,x,0@1"], "numbers"),
                      (["--out", str(tmp_path / "x.gif"), "--command-slew", "-1"], ">= 0")):
        res = call(*args)
        assert isinstance(res.exception, UrmaError) and msg in str(res.exception), (args, res.output)


def test_frame_schedule():
    from urma_cli.evaluate.render import frame_steps

    assert frame_steps(1.0, 25) == list(range(0, 50, 2))
    assert len(frame_steps(2.0, 10)) == 20 and frame_steps(0.1, 50) == [0, 1, 2, 3, 4]


def test_command_schedule_steps_and_slew():
    import numpy as np

    from urma_cli.evaluate.render import command_table, describe_command, parse_command

    segs = parse_command("0,0.8,0; 0,-0.8,0.5@0.5")
    assert [t for t, _ in segs] == [0.0, 0.5]
    table = command_table(segs, 40)  # 50 Hz: the second segment from step 25
    assert np.allclose(table[:25], [0, 0.8, 0]) and np.allclose(table[25:], [0, -0.8, 0.5])
    slewed = command_table(segs, 200, slew=1.0)  # 1 per s = 0.02 per step: 1.6 m/s takes 80 steps
    assert np.allclose(slewed[:25], [0, 0.8, 0])
    assert np.allclose(np.diff(slewed[24:], axis=0)[:80, 1], -0.02)
    assert np.allclose(slewed[105:], [0, -0.8, 0.5]) and not np.allclose(slewed[100], [0, -0.8, 0.5])
    assert np.allclose(command_table(parse_command("0.3,0,0.1"), 5), [0.3, 0.0, 0.1])
    assert np.allclose(parse_command(None)[0][1], [0.5, 0.0, 0.0])
    assert describe_command(segs, 1.0) == ("commands 0, 0.8, 0 from 0 s; 0, -0.8, 0.5 from 0.5 s, "
                                           "followed at most 1 per s")


SCHEDULE = """
import json, sys
from pathlib import Path
from urma_cli.evaluate.policy import Policy
from urma_cli.evaluate.render import parse_command, render_video
from urma_cli.evaluate.runs import resolve_run
from urma_cli.registry import load_robot
seen = []
import urma_cli.evaluate.evaluation as ev
orig = ev.with_command
def spy(obs, command):
    seen.append([float(c) for c in command[0]])
    return orig(obs, command)
ev.with_command = spy
rep = render_video(Policy(resolve_run(Path(sys.argv[1]))), load_robot("unitree_go1"), Path(sys.argv[2]), seconds=0.4,
                   command=parse_command("0.3,0,0;0,-0.3,0@0.2"), fps=25, width=160, height=120, command_slew=1.0)
print(json.dumps({"seen": seen, "table": rep["commands"].tolist(), "frames": rep["frames"]}))
"""


def test_render_follows_the_command_schedule(run_dir, backend, tmp_path):
    import json

    import numpy as np

    from urma_cli.evaluate.render import command_table, parse_command

    r = subprocess.run([sys.executable, "-c", SCHEDULE, str(run_dir), str(tmp_path / "s.gif")],
                       env=dict(os.environ, MUJOCO_GL=backend), capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    res = json.loads(r.stdout.strip().splitlines()[-1])
    want = command_table(parse_command("0.3,0,0;0,-0.3,0@0.2"), 20, slew=1.0)
    assert res["frames"] == 10
    assert np.allclose(res["seen"], want[:len(res["seen"])], atol=1e-6) and len(res["seen"]) == 18
    # 50 Hz: step 10 (0.2 s) starts the second segment, approached by 0.02 per step
    assert np.allclose(res["seen"][9], [0.3, 0, 0]) and np.allclose(res["seen"][12], [0.3 - 0.06, -0.06, 0])
    assert np.allclose(res["table"], want[:18])
