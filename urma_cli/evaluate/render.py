"""``urma render``: an offscreen MuJoCo video of a policy driving one robot.

The policy acts in the ordinary (collision-only) environment with randomisation off and a
constant command, or a schedule of them (``--command 'VX,VY,YAW;VX,VY,YAW@T'``, optionally
rate-limited by ``--command-slew`` as in ``urma eval``); after every policy step the
simulated ``qpos`` is copied into the robot's *visual* model (``load_spec(visual=True)``: the
same joints plus the package meshes) with a render-only look added (:func:`add_look`:
checker floor, gradient sky, a shadow-casting sun-like spot light that follows the trunk;
never in a training model), and frames are rendered from a MuJoCo tracking camera
(``mjCAMERA_TRACKING`` on the trunk body), so the robot stays in frame as it walks across the
floor. A model without visual meshes is drawn with its collision primitives (geom group 3,
hidden otherwise). A fall resets the robot as in training.
``seconds * fps`` frames are written (fps at most the 50 Hz control rate; frame ``i`` shows the
state after ``floor(i * 50 / fps)`` policy steps).

OpenGL: MuJoCo picks its backend from ``MUJOCO_GL`` when it is first imported. When the
variable is unset, EGL is tried first and OSMesa second, each in a short subprocess, and the
first that can create a renderer is used; with neither, a clear error names the Debian/Ubuntu
packages (``apt-get install -y libegl1`` or ``libosmesa6``).
"""

from __future__ import annotations

import math
import os
import subprocess
import sys
from pathlib import Path

import numpy as np

from ..errors import UrmaError
from ..registry import load_spec
from .command_rate import CONTROL_HZ, check_command_slew, slew_limited

BACKENDS = ("egl", "osmesa")
_PROBE = ("import mujoco\n"
          "m = mujoco.MjModel.from_xml_string("
          "'<mujoco><worldbody><geom type=\"sphere\" size=\".1\"/></worldbody></mujoco>')\n"
          "r = mujoco.Renderer(m, 16, 16)\nd = mujoco.MjData(m)\nr.update_scene(d)\nr.render()\nr.close()\n")


def probe_backend(backend: str, timeout: float = 60.0) -> bool:
    """Can MuJoCo render offscreen with ``MUJOCO_GL=backend`` here? (subprocess)"""
    env = dict(os.environ, MUJOCO_GL=backend)
    if backend == "osmesa":
        env.setdefault("PYOPENGL_PLATFORM", "osmesa")
    try:
        r = subprocess.run([sys.executable, "-c", _PROBE], env=env, capture_output=True, timeout=timeout)
    except (OSError, subprocess.TimeoutExpired):
        return False
    return r.returncode == 0


def available_backend() -> str | None:
    """The offscreen backend to use: ``MUJOCO_GL`` if set, else the first of EGL, OSMesa that works."""
    if os.environ.get("MUJOCO_GL"):
        return os.environ["MUJOCO_GL"]
    for b in BACKENDS:
        if probe_backend(b):
            return b
    return None


def select_backend() -> str:
    """Set ``MUJOCO_GL`` (before MuJoCo is imported) or raise a UrmaError naming the packages."""
    b = available_backend()
    if b is None:
        raise UrmaError("no offscreen OpenGL backend works here (tried EGL and OSMesa); install one, e.g. "
                        "`apt-get install -y libegl1` (EGL) or `apt-get install -y libosmesa6` (OSMesa)")
    os.environ["MUJOCO_GL"] = b
    if b == "osmesa":
        os.environ.setdefault("PYOPENGL_PLATFORM", "osmesa")
    return b


DEFAULT_COMMAND = (0.5, 0.0, 0.0)


def parse_command(text: str | None) -> list[tuple[float, np.ndarray]]:
    """``--command``: one ``VX,VY,YAW`` held for the whole video, or segments separated by ``;``
    each from its start time in seconds, ``VX,VY,YAW;VX,VY,YAW@T;...`` (the first starts at 0).
    Returns [(start_s, command [3]), ...] with increasing start times."""
    if not text or not text.strip():
        return [(0.0, np.array(DEFAULT_COMMAND))]
    segments: list[tuple[float, np.ndarray]] = []
    for i, part in enumerate(text.split(";")):
        vec, at, start = part.strip(), None, 0.0
        if "@" in vec:
            vec, at = (v.strip() for v in vec.split("@", 1))
        try:
            vals = [float(v) for v in vec.split(",")]
            if at is not None:
                start = float(at)
        except ValueError:
            raise UrmaError(f"--command expects VX,VY,YAW numbers (segments: VX,VY,YAW@SECONDS;...), "
                            f"got '{part.strip()}'") from None
        if len(vals) != 3:
            raise UrmaError(f"--command expects three values VX,VY,YAW, got {len(vals)} in '{part.strip()}'")
        if not all(math.isfinite(v) for v in [*vals, start]):
            raise UrmaError(f"--command values must be finite numbers, got '{part.strip()}'")
        if i == 0 and start != 0.0:
            raise UrmaError("--command: the first segment starts at 0 s (give it no @SECONDS)")
        if i > 0:
            if at is None:
                raise UrmaError(f"--command: segment {i + 1} '{part.strip()}' needs its start time, "
                                "VX,VY,YAW@SECONDS")
            if start <= segments[-1][0]:
                raise UrmaError(f"--command: segment {i + 1} starts at {start:g} s, not after the one before "
                                f"({segments[-1][0]:g} s)")
        segments.append((start, np.array(vals)))
    return segments


def command_table(segments: list[tuple[float, np.ndarray]], steps: int, slew: float = 0.0) -> np.ndarray:
    """The command [steps, 3] of each policy step ``t`` (at t / 50 s) for :func:`parse_command`'s
    segments: the last segment started by then, followed at most ``slew`` per second per
    component when ``slew`` > 0 (as ``urma eval --command-slew``)."""
    t = np.arange(steps) / CONTROL_HZ
    starts = np.array([s for s, _ in segments])
    which = np.searchsorted(starts, t + 1e-9, side="right") - 1
    table = np.stack([c for _, c in segments]).astype(np.float64)[which]
    return slew_limited(table[None], slew)[0]


def describe_command(segments, slew: float = 0.0) -> str:
    """'command 0.5, 0, 0' or 'commands 0, 0.8, 0 from 0 s; 0, -0.8, 0 from 2.5 s' (+ the slew)."""
    fmt = [", ".join(f"{c:g}" for c in cmd) for _, cmd in segments]
    text = (f"command {fmt[0]}" if len(segments) == 1 else
            "commands " + "; ".join(f"{f} from {s:g} s" for f, (s, _) in zip(fmt, segments)))
    return text + (f", followed at most {slew:g} per s" if slew > 0 else "")


def frame_steps(seconds: float, fps: int) -> list[int]:
    """Policy step after which each frame is taken: ``floor(i * 50 / fps)`` for i < seconds*fps."""
    n = int(round(seconds * fps))
    return [int(math.floor(i * CONTROL_HZ / fps)) for i in range(n)]


def validate_video(out: Path, seconds: float, fps: int, width: int, height: int) -> None:
    kind = Path(out).suffix.lower()
    if kind not in (".mp4", ".gif"):
        raise UrmaError("the video file must end in .mp4 or .gif", path=out)
    if not 1 <= fps <= CONTROL_HZ:
        raise UrmaError(f"--fps must be between 1 and the control rate {CONTROL_HZ}")
    if seconds <= 0 or width < 16 or height < 16:
        raise UrmaError("--seconds must be positive and --width/--height at least 16")
    if kind == ".mp4" and (width % 2 or height % 2):
        raise UrmaError("mp4 (H.264) needs an even --width and --height")
    if not frame_steps(seconds, fps):
        raise UrmaError("--seconds x --fps gives no frame")


# The render-only look (never part of a training model): a checker floor, a gradient sky, a
# shadow-casting sun-like spot light that follows the trunk, and a trunk-tracking camera.
FLOOR_SQUARE_M = 0.25  # side of one checker square
SKY_RGB = ((0.62, 0.76, 0.92), (0.12, 0.16, 0.26))
CHECKER_RGB = ((0.86, 0.86, 0.83), (0.42, 0.47, 0.53))


def add_look(spec, trunk: str | None = None) -> None:
    """Add the render look to a robot's MjSpec in place (textures, floor material, light).

    The first plane geom of the world body gets the checker material (one is added, collision
    free, when there is none); the light is a child of the trunk body with ``mode=trackcom`` so
    its shadow map stays centred on the robot however far it walks. Nothing here adds a degree
    of freedom: ``qpos`` keeps the simulation's layout.
    """
    import mujoco

    names = {t.name for t in spec.textures} | {m.name for m in spec.materials}
    tag = "urma_look"
    while any(n.startswith(tag) for n in names):
        tag += "_"
    spec.add_texture(name=f"{tag}_sky", type=mujoco.mjtTexture.mjTEXTURE_SKYBOX,
                     builtin=mujoco.mjtBuiltin.mjBUILTIN_GRADIENT, rgb1=list(SKY_RGB[0]), rgb2=list(SKY_RGB[1]),
                     width=256, height=1536)
    spec.add_texture(name=f"{tag}_checker", type=mujoco.mjtTexture.mjTEXTURE_2D,
                     builtin=mujoco.mjtBuiltin.mjBUILTIN_CHECKER, rgb1=list(CHECKER_RGB[0]),
                     rgb2=list(CHECKER_RGB[1]), mark=mujoco.mjtMark.mjMARK_EDGE, markrgb=[0.3, 0.32, 0.35],
                     width=256, height=256)
    mat = spec.add_material(name=f"{tag}_floor", texuniform=True, reflectance=0.05, rgba=[1, 1, 1, 1])
    reps = 1.0 / (2 * FLOOR_SQUARE_M)  # a checker texture holds 2 x 2 squares
    mat.texrepeat = [reps, reps]
    mat.textures[mujoco.mjtTextureRole.mjTEXROLE_RGB] = f"{tag}_checker"
    floor = next((g for g in spec.worldbody.geoms if g.type == mujoco.mjtGeom.mjGEOM_PLANE), None)
    if floor is None:
        floor = spec.worldbody.add_geom(type=mujoco.mjtGeom.mjGEOM_PLANE, size=[0, 0, 0.05], contype=0,
                                        conaffinity=0)
    floor.material = f"{tag}_floor"
    floor.rgba = [1, 1, 1, 1]
    body = spec.body(trunk) if trunk else None
    parent = body if body is not None else spec.worldbody
    # a high spot light aimed at the trunk stands in for the sun: MuJoCo's directional-light
    # shadow map is fitted to the model's extent, which leaves a walking robot without a shadow
    sun = np.array([1.2, 0.9, 4.0])
    parent.add_light(name=f"{tag}_sun", type=mujoco.mjtLightType.mjLIGHT_SPOT, castshadow=True,
                     mode=mujoco.mjtCamLight.mjCAMLIGHT_TRACKCOM if body is not None else
                     mujoco.mjtCamLight.mjCAMLIGHT_FIXED,
                     pos=sun.tolist(), dir=(-sun / np.linalg.norm(sun)).tolist(), cutoff=50.0, exponent=1.0,
                     attenuation=[1, 0, 0], diffuse=[0.7, 0.7, 0.66], specular=[0.25, 0.25, 0.25],
                     ambient=[0.1, 0.1, 0.1])


class RenderScene:
    """The robot's visual model with the render look, an offscreen renderer and the tracking camera.

    ``frame(qpos)`` returns one RGB frame (height x width x 3 uint8) of the robot in that pose;
    the same qpos always gives the same frame."""

    def __init__(self, robot, width: int, height: int, backend: str | None = None):
        import mujoco

        trunk = robot.info.trunk
        spec = load_spec(robot.model_path, visual=True)
        add_look(spec, trunk)
        try:
            model = spec.compile()
        except Exception as exc:
            raise UrmaError(f"MuJoCo cannot compile the model: {str(exc).splitlines()[0]}",
                            path=robot.model_path) from None
        model.vis.global_.offwidth = max(int(model.vis.global_.offwidth), width)
        model.vis.global_.offheight = max(int(model.vis.global_.offheight), height)
        model.vis.headlight.ambient[:] = (0.35, 0.35, 0.35)  # a fill light; the sun casts the shadows
        model.vis.headlight.diffuse[:] = (0.35, 0.35, 0.35)
        model.vis.headlight.specular[:] = (0.1, 0.1, 0.1)
        model.vis.quality.shadowsize = 4096
        model.vis.map.zfar = 80.0  # let the floor run to the horizon
        self.model, self.data = model, mujoco.MjData(model)
        try:
            self.renderer = mujoco.Renderer(model, height=height, width=width)
        except Exception as exc:
            raise UrmaError(f"MuJoCo cannot render offscreen with MUJOCO_GL={backend or os.environ.get('MUJOCO_GL')}: "
                            f"{str(exc).splitlines()[0] if str(exc) else type(exc).__name__}") from None
        cam = mujoco.MjvCamera()
        cam.type = mujoco.mjtCamera.mjCAMERA_TRACKING
        self.trunk_id = max(mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, trunk), 1) if trunk else 1
        cam.trackbodyid = self.trunk_id
        cam.distance = 2.2 * max(max(robot.size), 0.3)
        cam.elevation, cam.azimuth = -20.0, 135.0
        self.cam = cam
        self.opt = mujoco.MjvOption()
        visual = [g for g in range(model.ngeom) if model.geom_type[g] == mujoco.mjtGeom.mjGEOM_MESH
                  and model.geom_group[g] < 3 and model.geom_bodyid[g] > 0]
        if not visual:  # no visual meshes in this model: show the collision primitives instead
            self.opt.geomgroup[:] = 1

    def pose(self, qpos) -> None:
        import mujoco

        self.data.qpos[:] = qpos
        mujoco.mj_forward(self.model, self.data)
        # twice: MuJoCo lays out an infinite plane's tiles around the camera of the *previous*
        # scene update, so one update would make a frame depend on the frame before it
        for _ in range(2):
            self.renderer.update_scene(self.data, camera=self.cam, scene_option=self.opt)

    def frame(self, qpos) -> np.ndarray:
        self.pose(qpos)
        return self.renderer.render().copy()

    def close(self) -> None:
        self.renderer.close()


def render_video(policy, robot, out: Path, seconds: float = 5.0, command: list[tuple[float, np.ndarray]] | None = None,
                 fps: int = 25, width: int = 640, height: int = 480, seed: int = 0, progress=None,
                 command_slew: float = 0.0) -> dict:
    """Write the video; ``command`` is :func:`parse_command`'s segments (None: DEFAULT_COMMAND
    throughout), the policy's command at each step :func:`command_table`'s. Returns the file,
    frame count, falls and the per-step commands the policy saw."""
    out = Path(out)
    if command is None:
        command = parse_command(None)
    validate_video(out, seconds, fps, width, height)
    check_command_slew(command_slew)
    backend = select_backend()
    # MuJoCo reads MUJOCO_GL when first imported: the env (which imports it) only after select_backend
    from ..env import EnvConfig, MultiRobotEnv
    from .evaluation import with_command

    steps_at = frame_steps(seconds, fps)
    total = steps_at[-1]
    commands = command_table(command, total + 1, command_slew)
    env = MultiRobotEnv([robot], EnvConfig.evaluation(envs_per_robot=1, threads=1, episode_steps=total + 10,
                                                      command_resample_prob=0.0), seed=seed)
    scene = None
    try:
        scene = RenderScene(robot, width, height, backend=backend)
        nq = len(env.physics_state(0)[0])
        if nq != scene.model.nq:
            raise UrmaError(f"visual model has {scene.model.nq} qpos values, the simulation {nq}",
                            path=robot.model_path)
        policy.bind([robot.name], env.J_max, env.F_max)
        frames = []
        obs = env.reset()
        falls = 0
        step = 0

        def snap():
            frames.append(scene.frame(env.physics_state(0)[0]))
            if progress is not None:
                progress(len(frames), len(steps_at))

        k = 0
        while k < len(steps_at):
            while k < len(steps_at) and steps_at[k] == step:
                snap()
                k += 1
            if k >= len(steps_at):
                break
            cmd = commands[step]
            env.command[:] = cmd
            obs = with_command(obs, np.broadcast_to(cmd, (1, 3)))
            res = env.step(policy(obs))
            falls += int(np.asarray(res.terminated).sum())
            obs = res.obs
            step += 1
    finally:
        if scene is not None:
            scene.close()
        env.close()
    out.parent.mkdir(parents=True, exist_ok=True)
    _write(out, frames, fps)
    return {"path": out, "frames": len(frames), "fps": fps, "seconds": seconds, "falls": falls, "backend": backend,
            "width": width, "height": height, "commands": commands[:total]}


def time_bar(frames: np.ndarray) -> np.ndarray:
    """A 3-pixel time bar along the bottom of each frame (GIF only). GIF writers merge identical
    consecutive frames (a robot standing still), which would change the frame count; the bar
    (whose last pixel also alternates) makes every frame distinct and shows playback time."""
    frames = frames.copy()
    n, h, w = frames.shape[:3]
    for i in range(n):
        length = max(1, int(round((i + 1) / n * w)))
        frames[i, h - 3:, :length] = (230, 120, 30)
        frames[i, h - 3:, length - 1] = (255, 255, 255) if i % 2 else (0, 0, 0)
    return frames


def _write(out: Path, frames: list[np.ndarray], fps: int) -> None:
    try:
        import imageio.v3 as iio
    except ImportError:
        raise UrmaError("imageio is not installed (pip install imageio imageio-ffmpeg)") from None
    tmp = out.with_name(f".{out.stem}.tmp{out.suffix}")
    if out.suffix.lower() == ".gif":
        iio.imwrite(tmp, time_bar(np.stack(frames)), plugin="pillow", duration=1000.0 / fps, loop=0)
    else:
        try:
            import imageio_ffmpeg  # noqa: F401
        except ImportError:
            raise UrmaError("mp4 needs imageio-ffmpeg (pip install imageio-ffmpeg), or write a .gif") from None
        import warnings

        import imageio.v2 as iio2

        with warnings.catch_warnings():  # ffmpeg is fork+exec'd at once: JAX's fork warning does not apply
            warnings.filterwarnings("ignore", message=r"os\.fork\(\) was called", category=RuntimeWarning)
            w = iio2.get_writer(str(tmp), format="FFMPEG", fps=fps, codec="libx264", quality=7, macro_block_size=1,
                                pixelformat="yuv420p")
        try:
            for f in frames:
                w.append_data(f)
        finally:
            w.close()
    os.replace(tmp, out)


def count_frames(path: Path) -> int:
    """Frames in a written video (tests, reports)."""
    import imageio.v3 as iio

    path = Path(path)
    if path.suffix.lower() == ".gif":
        from PIL import Image

        with Image.open(path) as im:
            return int(getattr(im, "n_frames", 1))
    return sum(1 for _ in iio.imiter(path, plugin="pyav")) if _has_pyav() else _ffmpeg_count(path)


def _has_pyav() -> bool:
    try:
        import av  # noqa: F401
    except ImportError:
        return False
    return True


def _ffmpeg_count(path: Path) -> int:
    import warnings

    import imageio.v2 as iio2

    with warnings.catch_warnings():
        warnings.filterwarnings("ignore", message=r"os\.fork\(\) was called", category=RuntimeWarning)
        r = iio2.get_reader(str(path), format="FFMPEG")
    try:
        return sum(1 for _ in r)
    finally:
        r.close()
