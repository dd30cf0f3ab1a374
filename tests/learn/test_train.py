"""`urma train` end to end on two registry robots (quadruped + biped): run folder, checkpoint,
resume (counters and parameters continue), Ctrl-C, and the user errors."""

from __future__ import annotations

import csv
import json
from pathlib import Path

import flax.serialization
import jax
import numpy as np
import pytest
from typer.testing import CliRunner

from urma_cli.errors import UrmaError
from urma_cli.learn.checkpoint import list_checkpoints, save_checkpoint
from urma_cli.learn.config import preset_config, with_overrides
from urma_cli.learn.trainer import Trainer, load_run_config
from urma_cli.main import app
from urma_cli.registry import load_robot, robot_names

ROBOTS = "unitree_go2,bolt"
SMALL = ["--envs-per-robot", "4", "--rollout-steps", "32", "--epochs", "2", "--minibatches", "2",
         "--checkpoint-every", "128", "--quiet"]

pytestmark = pytest.mark.skipif(not {"unitree_go2", "bolt"} <= set(robot_names()),
                                reason="registry robots unitree_go2 and bolt not onboarded")


def _invoke(*args):
    return CliRunner().invoke(app, ["train", *args], catch_exceptions=True)


def _rows(run: Path):
    with open(run / "metrics.csv", newline="") as fh:
        return list(csv.DictReader(fh))


def _params(js: Path):
    return flax.serialization.msgpack_restore(js.with_suffix(".msgpack").read_bytes())["params"]


@pytest.mark.slow
def test_train_checkpoint_and_resume(tmp_path):
    run = tmp_path / "run"
    res = _invoke("--robots", ROBOTS, "--steps", "256", "--run-dir", str(run), *SMALL)
    assert res.exit_code == 0, res.output + repr(res.exception)
    # the run folder
    for f in ("config.yaml", "metrics.csv", "curves.png"):
        assert (run / f).is_file(), f
    assert list((run / "tensorboard").glob("events.out.tfevents.*"))
    rows = _rows(run)
    assert [int(r["iteration"]) for r in rows] == [1, 2]
    assert int(rows[-1]["steps_per_robot"]) == 256 and int(rows[-1]["global_step"]) == 512
    for col in ("return/unitree_go2", "episode_length/bolt", "xy_tracking_fraction/bolt", "approx_kl",
                "clip_fraction", "explained_variance", "action_std", "learning_rate", "temperature_joints"):
        assert col in rows[0]
    assert float(rows[0]["learning_rate"]) == pytest.approx(4e-4)
    assert float(rows[1]["learning_rate"]) == pytest.approx(2e-4)
    ckpts = list_checkpoints(run / "checkpoints")
    assert [p.name for p in ckpts] == ["ckpt_00000001.json", "ckpt_00000002.json"]
    meta = json.loads(ckpts[-1].read_text())
    assert meta["global_step"] == 512 and meta["robots"] == ["unitree_go2", "bolt"] and meta["arch"] == "urma"
    assert meta["numpy_rng"]["bit_generator"] == "PCG64" and len(meta["jax_key"]) == 2
    first = _params(ckpts[-1])

    # an existing run folder needs --resume
    res = _invoke("--robots", ROBOTS, "--steps", "256", "--run-dir", str(run), *SMALL)
    assert res.exit_code != 0 and isinstance(res.exception, UrmaError) and "--resume" in str(res.exception)
    # the architecture must match
    res = _invoke("--resume", "--run-dir", str(run), "--arch", "padding")
    assert isinstance(res.exception, UrmaError) and "architecture" in str(res.exception)

    # resume in-process: exactly the checkpoint's parameters and counters
    cfg = with_overrides(preset_config("cpu", ["unitree_go2", "bolt"]), steps=384, envs_per_robot=4,
                         rollout_steps=32, epochs=2, minibatches=2, checkpoint_every=128)
    tr = Trainer(cfg, run, resume=True)
    assert (tr.iteration, tr.global_step, tr.steps_per_robot) == (2, 512, 256)
    # the cpu preset's shortened penalty ramp reaches the env (go2 and bolt: their T x 0.2)
    T = [float(load_robot(n).rewards.curriculum_steps) for n in ("unitree_go2", "bolt")]
    assert cfg.curriculum_scale == 0.2
    np.testing.assert_allclose(sorted(set(tr.env.curriculum_steps)), sorted(0.2 * t for t in set(T)))
    restored = flax.serialization.to_state_dict(tr.state.params)
    jax.tree_util.tree_map(np.testing.assert_array_equal, restored, first)
    # PPO sanity on real env data: with lr 0 the first minibatch ratio is exactly 1
    batch, _ = tr.collect()
    _, m = tr.update(tr.state, batch, 0.0, jax.random.key(0))
    assert abs(float(m["approx_kl"])) < 1e-5 and float(m["clip_fraction"]) == 0.0
    tr.close()

    # resume through the CLI to 384 steps per robot: counters continue, parameters change
    res = _invoke("--resume", "--run-dir", str(run), "--steps", "384", "--quiet")
    assert res.exit_code == 0, res.output + repr(res.exception)
    rows = _rows(run)
    assert [int(r["iteration"]) for r in rows] == [1, 2, 3]
    meta = json.loads(list_checkpoints(run / "checkpoints")[-1].read_text())
    assert meta["iteration"] == 3 and meta["global_step"] == 768
    after = _params(list_checkpoints(run / "checkpoints")[-1])
    diffs = jax.tree_util.tree_leaves(jax.tree_util.tree_map(lambda a, b: float(np.abs(a - b).max()), after, first))
    assert max(diffs) > 0


def test_interrupt_saves_checkpoint(tmp_path):
    # same robots and sizes as above, so the compiled learner functions are reused
    cfg = with_overrides(preset_config("cpu", ["unitree_go2", "bolt"]), steps=10_000, envs_per_robot=4,
                         rollout_steps=32, epochs=2, minibatches=2, checkpoint_every=10_000)
    tr = Trainer(cfg, tmp_path / "run")

    def ctrl_c(trainer, row):
        raise KeyboardInterrupt

    assert tr.train(ctrl_c) == "interrupted"
    tr.close()
    ckpts = list_checkpoints(tmp_path / "run" / "checkpoints")
    assert len(ckpts) == 1 and json.loads(ckpts[0].read_text())["steps_per_robot"] == 128


def test_randomization_starts_after_randomize_after(tmp_path):
    """The cpu preset trains its first steps unrandomised; the env is rebuilt with every
    randomisation group on once ``randomize_after`` steps per robot are done, and a resumed run
    past that point starts randomised."""
    from urma_cli.env.config import GROUPS

    assert preset_config("cpu", ["unitree_go2"]).randomize_after == 3_000_000
    assert preset_config("paper", ["unitree_go2"]).randomize_after == 0
    # same robots and sizes as above, so the compiled learner functions are reused
    cfg = with_overrides(preset_config("cpu", ["unitree_go2", "bolt"]), steps=384, envs_per_robot=4,
                         rollout_steps=32, epochs=2, minibatches=2, checkpoint_every=128, randomize_after=256)
    tr = Trainer(cfg, tmp_path / "run")
    assert not tr.randomized and not any(tr.env.cfg.group_on(g) for g in GROUPS)
    tr.train(max_iterations=1)
    assert tr.steps_per_robot == 128 and not tr.randomized
    tr.train(max_iterations=1)
    assert tr.steps_per_robot == 256 and tr.randomized and all(tr.env.cfg.group_on(g) for g in GROUPS)
    tr.train(max_iterations=1)
    tr.close()
    # each row says whether its iteration's data was randomised
    assert [float(r["randomized"]) for r in _rows(tmp_path / "run")] == [0, 0, 1]
    tr = Trainer(cfg, tmp_path / "run", resume=True)
    assert tr.randomized and all(tr.env.cfg.group_on(g) for g in GROUPS)
    tr.close()
    with pytest.raises(UrmaError, match="randomize-after"):
        with_overrides(cfg, randomize_after=-1)
    # --randomize-only: once randomised, only the named groups are on (the unrandomised phase
    # keeps every group off), and config.yaml carries them into a resume
    # (and --randomize-part: the sampled values go into the physics only, the descriptions
    # keep the nominal robot's; the first runs above randomised both, as the paper)
    assert tr.env.cfg.randomized_part == "both"
    only = with_overrides(cfg, randomize_groups=("joints", "pushes"), randomize_part="physics")
    tr = Trainer(only, tmp_path / "only")
    assert not tr.randomized and not any(tr.env.cfg.group_on(g) for g in GROUPS)
    tr.train(max_iterations=2)
    assert tr.randomized and [g for g in GROUPS if tr.env.cfg.group_on(g)] == ["joints", "pushes"]
    assert tr.env.cfg.randomized_part == "physics"
    tr.close()
    assert load_run_config(tmp_path / "only").randomize_groups == ("joints", "pushes")
    tr = Trainer(load_run_config(tmp_path / "only"), tmp_path / "only", resume=True)
    assert [g for g in GROUPS if tr.env.cfg.group_on(g)] == ["joints", "pushes"]
    assert tr.env.cfg.randomized_part == "physics"
    tr.close()
    with pytest.raises(UrmaError, match="--randomize-part must be one of both, physics, descriptions"):
        with_overrides(cfg, randomize_part="trunk")
    with pytest.raises(UrmaError, match="--randomize-only: unknown group 'joint' "):
        with_overrides(cfg, randomize_groups=("joint",))
    # the options' help names every group (read from robot_records, without importing the env)
    from urma_cli.commands.train import RANDOMIZE_ONLY_HELP

    assert all(g in RANDOMIZE_ONLY_HELP for g in GROUPS)


def test_randomize_ramp_widens_the_ranges_step_by_step(tmp_path):
    """With ``randomize_ramp`` the env is rebuilt at ``randomize_after`` at strength 0 (the
    nominal robot); the strength then grows linearly to 1 over the ramp's steps,
    metrics.csv's ``randomized`` column gives each iteration's strength, and a resumed run
    rebuilds its env at the strength of its step count."""
    cfg = with_overrides(preset_config("cpu", ["unitree_go2", "bolt"]), steps=512, envs_per_robot=4,
                         rollout_steps=32, epochs=2, minibatches=2, checkpoint_every=128, randomize_after=128,
                         randomize_ramp=256)
    tr = Trainer(cfg, tmp_path / "run")
    tr.train(max_iterations=1)
    assert tr.randomized and tr.env.cfg.randomization_strength == 0.0
    tr.train(max_iterations=1)
    assert tr.env.cfg.randomization_strength == 0.5
    noise = tr.env.slots[0].spec.ranges.observation_noise.joint_velocity
    assert noise == pytest.approx(0.5 * load_robot("unitree_go2").randomization.observation_noise.joint_velocity)
    tr.close()
    # iteration 1 unrandomised, 2 at strength 0 (nominal), 3 at 0.5, 4 at 1
    tr = Trainer(cfg, tmp_path / "run", resume=True)
    assert tr.steps_per_robot == 256 and tr.env.cfg.randomization_strength == 0.5
    tr.train(max_iterations=2)
    assert tr.env.cfg.randomization_strength == 1.0
    tr.close()
    assert [float(r["randomized"]) for r in _rows(tmp_path / "run")] == [0, 0, 0.5, 1]
    with pytest.raises(UrmaError, match="randomize-ramp"):
        with_overrides(cfg, randomize_ramp=-1)


def test_user_errors(tmp_path):
    res = _invoke("--robots", "no_such_robot", "--run-dir", str(tmp_path / "a"), *SMALL)
    assert isinstance(res.exception, UrmaError) and "unknown robot" in str(res.exception)
    res = _invoke("--robots", "bolt", "--exclude", "bolt", "--run-dir", str(tmp_path / "b"), *SMALL)
    assert isinstance(res.exception, UrmaError) and "empty" in str(res.exception)
    res = _invoke("--robots", "bolt,unitree_go2", "--arch", "single", "--run-dir", str(tmp_path / "c"), *SMALL)
    assert isinstance(res.exception, UrmaError) and "single" in str(res.exception)
    res = _invoke("--resume", "--run-dir", str(tmp_path / "nothing"))
    assert isinstance(res.exception, UrmaError)


def test_incomplete_checkpoints_are_ignored(tmp_path):
    from urma_cli.learn.ppo import TrainState

    state = TrainState({"w": np.zeros(3)}, {"m": np.ones(2)})
    save_checkpoint(tmp_path, 1, state, {"arch": "urma"})
    # a kill -9 while writing checkpoint 2: weights written, side file not (or only its temp file)
    (tmp_path / "ckpt_00000002.msgpack").write_bytes(b"partial")
    (tmp_path / ".ckpt_00000002.json.tmp").write_text("{")
    assert [p.name for p in list_checkpoints(tmp_path)] == ["ckpt_00000001.json"]


def test_actor_lin_vel_is_recorded_resumed_and_read_by_the_policy(tmp_path):
    """``urma train --actor-lin-vel``: config.yaml records it (train and network), a resumed run
    keeps it, and the run's policy acts on the trunk velocity of real observations."""
    from urma_cli.env.types import critic_columns
    from urma_cli.evaluate.policy import Policy
    from urma_cli.evaluate.runs import resolve_run

    run = tmp_path / "run"
    res = _invoke("--robots", "unitree_go2", "--arch", "single", "--run-dir", str(run), "--actor-lin-vel",
                  "--max-iterations", "1", *SMALL)
    assert res.exit_code == 0, res.output
    assert (run / "config.yaml").read_text().count("actor_lin_vel: true") == 2
    tr = Trainer(load_run_config(run), run, resume=True)
    assert tr.net_cfg.actor_lin_vel and tr.cfg.actor_lin_vel
    obs = tr.env.reset()
    tr.close()
    pol = Policy(resolve_run(run))
    assert pol.net.cfg.actor_lin_vel
    pol.bind(["unitree_go2"], obs.joint_obs.shape[1], obs.foot_obs.shape[1])
    cg = np.asarray(obs.critic_general).copy()
    cg[:, critic_columns("lin_vel")] += 0.5
    assert np.abs(pol(obs._replace(critic_general=cg)) - pol(obs)).max() > 1e-6


def test_command_resample_prob_sets_how_often_the_training_command_changes(tmp_path):
    """``urma train --command-resample-prob P`` is recorded in config.yaml (train and env), the
    training env draws a new command with that chance per env and step (1: every step, 0:
    never between resets), a resumed run keeps it unless ``--resume`` gives a new one (so does
    ``--randomize-after``; options a resume cannot change are refused when they differ), and a
    value outside [0, 1] is refused."""
    run = tmp_path / "run"
    # (the reward options ride along: recorded like it and given to the training env)
    res = _invoke("--robots", "unitree_go2", "--run-dir", str(run), "--command-resample-prob", "1",
                  "--no-reward-clip", "--fall-penalty", "3", "--reward-command-slew", "2", "--gae-lambda", "0.95",
                  "--randomize-only", "joints, terrain", "--randomize-part", "physics", "--max-iterations", "1", *SMALL)
    assert res.exit_code == 0, res.output
    text = (run / "config.yaml").read_text()
    assert "command_resample_prob: 1.0" in text and text.count("command_resample_prob: 1.0") == 2
    assert text.count("reward_clip: false") == 2 and text.count("fall_penalty: 3.0") == 2
    assert text.count("reward_command_slew: 2.0") == 2
    assert "gae_lambda: 0.95" in text and "randomize_groups: [joints, terrain]" in text
    assert "randomize_part: physics" in text
    tr = Trainer(load_run_config(run), run, resume=True)
    assert tr.cfg.ppo.gae_lambda == 0.95
    assert tr.env.cfg.command_resample_prob == 1.0
    assert tr.env.cfg.reward_clip is False and tr.env.cfg.fall_penalty == 3.0
    assert tr.env.cfg.reward_command_slew == 2.0
    before = tr.env.command.copy()
    tr.train(max_iterations=1)
    assert np.all(tr.env.command != before)  # redrawn every step: no env keeps its command
    tr.close()
    # a resume refuses the options it would not use when they differ from the run's (the same
    # values, as in a repeated command line, are accepted)
    res = _invoke("--resume", "--run-dir", str(run), "--gae-lambda", "0.9", "--robots", "unitree_a1",
                  "--no-reward-clip", "--epochs", "2", "-q")
    assert isinstance(res.exception, UrmaError), res.output
    assert str(res.exception) == (f"{run / 'config.yaml'}: --resume keeps the run's settings: --robots unitree_a1 "
                                  "(the run's: unitree_go2); --gae-lambda 0.9 (the run's: 0.95)")
    res = _invoke("--resume", "--run-dir", str(run), "--reward-clip", "--no-layer-norm", "-q")
    assert isinstance(res.exception, UrmaError), res.output  # on/off options read as their flags
    assert str(res.exception) == (f"{run / 'config.yaml'}: --resume keeps the run's settings: --no-layer-norm "
                                  "(the run's: layer norm on); --reward-clip (the run's: --no-reward-clip)")
    res = _invoke("--resume", "--run-dir", str(run), "--command-resample-prob", "0", "--randomize-after", "123456",
                  "--reward-command-slew", "0.5", "--randomize-only", "", "--randomize-part", "both",
                  "--robots", "unitree_go2", "--no-reward-clip", "--max-iterations", "1", "-q")
    assert res.exit_code == 0, res.output  # a resume may change these: config.yaml records the new values
    resumed = load_run_config(run)
    assert resumed.command_resample_prob == 0.0 and "command_resample_prob: 0.0" in (run / "config.yaml").read_text()
    assert resumed.randomize_after == 123456 and resumed.ppo.gae_lambda == 0.95
    assert resumed.reward_command_slew == 0.5 and resumed.randomize_groups == ()  # "": every group again
    assert resumed.randomize_part == "both"
    assert (run / "config.yaml").read_text().count("reward_command_slew: 0.5") == 2
    # (SMALL's sizes: the learner compiled for the CLI runs above is reused)
    cfg = with_overrides(preset_config("cpu", ["unitree_go2"]), envs_per_robot=4, rollout_steps=32, epochs=2,
                         minibatches=2, command_resample_prob=0.0)
    tr = Trainer(cfg, tmp_path / "never")
    before = tr.env.command.copy()
    tr.train(max_iterations=1)
    kept = tr.env.episode_step >= 32  # not reset during the iteration
    assert kept.any() and np.array_equal(tr.env.command[kept], before[kept])
    tr.close()
    res = _invoke("--robots", "unitree_go2", "--run-dir", str(tmp_path / "bad"), "--command-resample-prob", "1.5",
                  *SMALL)
    assert isinstance(res.exception, UrmaError) and "--command-resample-prob must be in [0, 1]" in str(res.exception)
    res = _invoke("--robots", "unitree_go2", "--run-dir", str(tmp_path / "bad2"), "--gae-lambda", "-0.1", *SMALL)
    assert isinstance(res.exception, UrmaError) and "--gae-lambda must be in [0, 1]" in str(res.exception)
    res = _invoke("--robots", "unitree_go2", "--run-dir", str(tmp_path / "bad3"), "--randomize-only", "joints,wind",
                  *SMALL)
    assert isinstance(res.exception, UrmaError) and "unknown group 'wind'" in str(res.exception)
    res = _invoke("--robots", "unitree_go2", "--run-dir", str(tmp_path / "bad4"), "--randomize-part", "trunk",
                  *SMALL)
    assert isinstance(res.exception, UrmaError) and "--randomize-part must be one of" in str(res.exception)
    assert not (tmp_path / "bad4").exists()
    assert not (tmp_path / "bad3").exists()


def test_every_env_field_of_a_train_config_reaches_both_backends_envs():
    """A field TrainConfig and EnvConfig share by name is a training option of the env: it is in
    ``TrainConfig.env_options()``, which the CPU trainer's and the MJX trainer's env factories
    both pass on (so a new option cannot reach one backend and not the other)."""
    from dataclasses import fields, replace

    from urma_cli.env.config import EnvConfig
    from urma_cli.learn.config import TrainConfig

    shared = {f.name for f in fields(TrainConfig)} & {f.name for f in fields(EnvConfig)}
    cfg = with_overrides(preset_config("cpu", ["unitree_go2"]), envs_per_robot=3, command_resample_prob=0.25,
                         reward_clip=False, fall_penalty=2.0, reward_command_slew=3.0)
    options = cfg.env_options()
    assert set(options) == shared
    env_cfg = replace(EnvConfig(), **options)  # the MJX trainer's factory
    assert all(getattr(env_cfg, k) == getattr(cfg, k) for k in shared)
