"""`urma finetune` on real registry robots: lr exactly a third of the source run's, the new run
folder records its parent and starts from its parameters, the newest run is the default, a
target new to the parent gets the restarted curriculum and action std 1 unless told otherwise,
and the padding baseline is refused on robots outside its one-hot."""

from __future__ import annotations

import csv
import dataclasses

import jax
import numpy as np
import pytest
from typer.testing import CliRunner

from urma_cli.errors import UrmaError
from urma_cli.registry import robot_names
from urma_cli.yamlio import load_yaml

pytestmark = pytest.mark.skipif(not {"unitree_go1", "unitree_a1"} <= set(robot_names()),
                                reason="registry robots unitree_go1 and unitree_a1 not onboarded")

SMALL = ["--steps", "64", "--envs-per-robot", "4", "--rollout-steps", "16", "--threads", "1", "--quiet"]


@pytest.fixture(scope="module")
def parent(tiny_run):
    from urma_cli.evaluate.runs import resolve_run

    return resolve_run(tiny_run(("unitree_go1",), train=False))


def _invoke(*args):
    from urma_cli.main import app

    return CliRunner().invoke(app, list(args), catch_exceptions=True)


def test_plan_divides_the_learning_rate_by_exactly_three(parent):
    from urma_cli.evaluate.finetune import DEFAULT_STEPS, plan_finetune
    from urma_cli.learn.config import TrainConfig

    src = TrainConfig.from_dict(parent.train)
    cfg, rec = plan_finetune(parent, ["unitree_a1"])
    assert cfg.ppo.learning_rate == src.ppo.learning_rate / 3
    assert cfg.robots == ("unitree_a1",) and cfg.steps == DEFAULT_STEPS["cpu"]
    assert rec["unseen_targets"] == ["unitree_a1"] and rec["parent_robots"] == ["unitree_go1"]
    assert rec["parent_learning_rate"] == src.ppo.learning_rate
    # a target new to the source run gets the measured recipe by default ...
    assert (rec["curriculum"], rec["curriculum_offset"], rec["init_std"]) == ("restart", 0, 1.0)
    assert rec["auto"] == ["curriculum", "init_std", "lr_scale"]
    # ... one it trained on the paper's fine-tuning; both choices can be given explicitly
    _, own = plan_finetune(parent, ["unitree_go1"])
    assert (own["curriculum"], own["init_std"], own["unseen_targets"]) == ("continue", None, [])
    assert own["curriculum_offset"] == own["parent_steps_per_robot"]
    _, mine = plan_finetune(parent, ["unitree_a1"], curriculum="continue", init_std=None, lr_scale="fresh")
    assert (mine["curriculum"], mine["init_std"], mine["auto"]) == ("continue", None, [])
    with pytest.raises(UrmaError, match="--init-std 'wide'"):
        plan_finetune(parent, ["unitree_a1"], init_std="wide")
    # the reward options are the parent's unless given (None: keep)
    assert (cfg.reward_clip, cfg.fall_penalty) == (src.reward_clip, src.fall_penalty) == (True, 0.0)
    signed, _ = plan_finetune(parent, ["unitree_go1"], reward_clip=False, fall_penalty=None)
    assert (signed.reward_clip, signed.fall_penalty) == (False, 0.0)
    assert cfg.reward_command_slew == src.reward_command_slew == 0.0
    slewed, _ = plan_finetune(parent, ["unitree_go1"], reward_command_slew=2.0)
    assert slewed.reward_command_slew == 2.0 and slewed.reward_clip == src.reward_clip
    with pytest.raises(UrmaError, match="--reward-command-slew must be a finite number >= 0"):
        plan_finetune(parent, ["unitree_go1"], reward_command_slew=float("inf"))
    # so is GAE's lambda; the learning rate stays the parent's / 3 whatever PPO option is given
    assert cfg.ppo.gae_lambda == src.ppo.gae_lambda
    longer, _ = plan_finetune(parent, ["unitree_go1"], gae_lambda=0.95)
    assert longer.ppo.gae_lambda == 0.95 and longer.ppo.learning_rate == src.ppo.learning_rate / 3
    with pytest.raises(UrmaError, match="--gae-lambda must be in"):
        plan_finetune(parent, ["unitree_go1"], gae_lambda=1.5)
    # --lr-divisor D: the parent's / D instead (recorded, so that a resume keeps it)
    same, rec1 = plan_finetune(parent, ["unitree_go1"], lr_divisor=1.0)
    assert same.ppo.learning_rate == src.ppo.learning_rate and rec1["learning_rate_divisor"] == 1.0
    assert rec["learning_rate_divisor"] == 3.0
    for bad in (0.0, -3.0, float("nan")):
        with pytest.raises(UrmaError, match="--lr-divisor must be a finite number > 0"):
            plan_finetune(parent, ["unitree_go1"], lr_divisor=bad)
    # and the randomisation groups (--randomize-only): the parent's, every group, unless given
    assert cfg.randomize_groups == src.randomize_groups == ()
    joints, _ = plan_finetune(parent, ["unitree_go1"], randomize_after=0, randomize_groups=("joints",))
    switches = joints.randomized_env_options()
    assert joints.randomize_groups == ("joints",) and switches["joints"]
    assert not any(on for g, on in switches.items() if g not in ("joints", "randomized_part"))
    # and where the sampled values go (--randomize-part): the parent's, "both", unless given
    assert cfg.randomize_part == src.randomize_part == "both" and switches["randomized_part"] == "both"
    physics, _ = plan_finetune(parent, ["unitree_go1"], randomize_part="physics")
    assert physics.randomize_part == "physics" and physics.randomized_env_options()["randomized_part"] == "physics"
    with pytest.raises(UrmaError, match="--randomize-part must be one of both, physics, descriptions"):
        plan_finetune(parent, ["unitree_go1"], randomize_part="trunk")
    with pytest.raises(UrmaError, match="--randomize-only: unknown group 'friction'"):
        plan_finetune(parent, ["unitree_go1"], randomize_groups=("friction",))
    from urma_cli.commands.finetune import parse_init_std

    assert [parse_init_std(t) for t in ("auto", "Parent", "0.5")] == ["auto", None, 0.5]
    with pytest.raises(UrmaError, match="--init-std 'one'"):
        parse_init_std("one")


def test_finetune_starts_from_the_parent_parameters(parent, tmp_path):
    from urma_cli.evaluate.finetune import plan_finetune, start_finetune
    from urma_cli.evaluate.policy import load_params

    cfg, rec = plan_finetune(parent, ["unitree_a1"], steps=64, envs_per_robot=2, rollout_steps=16, env_threads=1,
                             init_std=None)  # (the parent's std: every parameter the parent's)
    trainer = start_finetune(parent, cfg, rec, tmp_path / "ft")
    try:
        want = load_params(parent.checkpoint)
        got = jax.device_get(trainer.state.params)
        eq = jax.tree_util.tree_map(lambda a, b: bool(np.array_equal(np.asarray(a), np.asarray(b))), got, want)
        assert all(jax.tree_util.tree_leaves(eq))
        assert trainer.cfg.ppo.learning_rate == rec["parent_learning_rate"] / 3
        assert load_yaml(tmp_path / "ft" / "config.yaml")["finetune"]["parent_run"] == str(parent.path.resolve())
    finally:
        trainer.close()


@pytest.mark.slow
def test_finetune_cli_new_run_records_parent_and_lr(parent, tmp_path, monkeypatch):
    monkeypatch.chdir(parent.path.parent.parent)  # holds runs/<parent>: --from left out
    out = tmp_path / "ft_cli"
    res = _invoke("finetune", "--target", "unitree_a1", "--run-dir", str(out), "--no-reward-clip", *SMALL)
    assert res.exit_code == 0, res.output
    assert "using the newest run" in res.stdout and "/ 3 =" in res.stdout
    auto = "(auto: a target is new to the source run)"  # unitree_a1: the parent trained on unitree_go1
    text = " ".join(res.stdout.split())  # (rich wraps long lines at the runner's 80 columns)
    assert f"penalty curriculum: restarts at zero (the targets' own ramp) {auto}" in text
    assert f"action std: reset to 1 on every joint {auto}" in text
    assert "training reward: signed (not clipped at 0)" in text and "(the parent's)" not in text
    conf = load_yaml(out / "config.yaml")
    ft, train = conf["finetune"], conf["train"]
    assert (ft["curriculum"], ft["init_std"], ft["auto"]) == ("restart", 1.0, ["curriculum", "init_std", "lr_scale"])
    assert ft["parent_run"] == str(parent.path.resolve()) and ft["parent_checkpoint"] == parent.checkpoint.name
    assert train["robots"] == ["unitree_a1"] and train["steps"] == 64
    assert train["reward_clip"] is False and conf["env"]["reward_clip"] is False
    assert train["ppo"]["learning_rate"] == pytest.approx(ft["parent_learning_rate"] / 3, rel=1e-5)
    with open(out / "metrics.csv", newline="") as fh:
        rows = list(csv.DictReader(fh))
    assert len(rows) == 1  # 64 steps per robot = 1 iteration of 4 envs x 16 steps
    # the first update of a fine-tuning run uses lr_parent / 3 (annealing starts at the new run's 0)
    assert float(rows[0]["learning_rate"]) == pytest.approx(ft["parent_learning_rate"] / 3, rel=1e-5)
    assert list((out / "checkpoints").glob("ckpt_*.json"))
    # urma plot on the fine-tuned run and its parent
    png = tmp_path / "curves.png"
    res = _invoke("plot", str(out), "--out", str(png))
    assert res.exit_code == 0, res.output
    assert png.read_bytes()[:4] == b"\x89PNG"


@pytest.mark.slow
def test_finetune_errors(tiny_run, parent, tmp_path, monkeypatch):
    from urma_cli.evaluate.finetune import plan_finetune
    from urma_cli.evaluate.runs import resolve_run

    pad = resolve_run(tiny_run(("unitree_go1",), "padding", train=False))
    with pytest.raises(UrmaError, match="one-hot robot id"):
        plan_finetune(pad, ["unitree_a1"])
    cfg, _ = plan_finetune(pad, ["unitree_go1"])  # its own training robots: a plain lr/3 continuation
    assert cfg.robots == ("unitree_go1",)
    monkeypatch.chdir(tmp_path)
    res = _invoke("finetune", "--target", "unitree_a1", *SMALL)
    assert isinstance(res.exception, UrmaError) and "no run" in str(res.exception)
    res = _invoke("finetune", "--from", str(parent.path), *SMALL)
    assert isinstance(res.exception, UrmaError) and "--target" in str(res.exception)


def test_finetuning_continues_the_parents_randomisation_schedule(parent, tmp_path):
    """The tiny parent ran 2 iterations of the cpu preset (randomize_after 3M): it was never
    randomised, so its fine-tune is not either, for what is left of the 3M; an explicit
    randomize_after=0 randomises from the first step, as does a randomised parent."""
    from dataclasses import replace

    from urma_cli.evaluate.finetune import plan_finetune, start_finetune
    from urma_cli.learn.config import TrainConfig

    src = TrainConfig.from_dict(parent.train)
    small = dict(steps=64, envs_per_robot=2, rollout_steps=16, env_threads=1)
    cfg, rec = plan_finetune(parent, ["unitree_a1"], **small)
    assert 0 < cfg.randomize_after == rec["randomize_after"] <= src.randomize_after
    cfg0, _ = plan_finetune(parent, ["unitree_a1"], randomize_after=0, **small)
    assert cfg0.randomize_after == 0
    randomised = replace(parent, config=dict(parent.config, train=dict(parent.train, randomize_after=0)))
    assert plan_finetune(randomised, ["unitree_a1"], **small)[0].randomize_after == 0
    for c, want in ((cfg, False), (cfg0, True)):
        trainer = start_finetune(parent, c, rec, tmp_path / f"ft{int(want)}")
        try:
            assert trainer.randomized is want
            # the env really is (un)randomised: per-environment models with sampled physics, or one shared model
            phys = trainer.env.inner.slots[0].phys
            assert any(m is not phys.model for m in phys.models) is want
        finally:
            trainer.close()


def test_kl_adaptive_lr_factor_starts_at_the_parents_on_its_own_robots(parent, tmp_path):
    """--lr-scale: on robots the source run trained on (auto) the KL-adaptive learning-rate
    factor starts at the parent's, read from its checkpoint; a target new to it, or ``fresh``,
    starts at 1; the trainer starts with the recorded factor."""
    import json
    import shutil

    from urma_cli.evaluate.finetune import plan_finetune, start_finetune
    from urma_cli.evaluate.runs import resolve_run

    src = tmp_path / "src"
    shutil.copytree(parent.path, src)
    side = src / "checkpoints" / parent.checkpoint.name
    meta = json.loads(side.read_text())
    meta["lr_scale"] = 0.25          # as a KL-adaptive parent ends (the shipped one: 0.039)
    side.write_text(json.dumps(meta))
    src_run = resolve_run(src)
    small = dict(steps=64, envs_per_robot=2, rollout_steps=16, env_threads=1)
    cfg, rec = plan_finetune(src_run, ["unitree_go1"], **small)
    assert (rec["lr_scale"], rec["parent_lr_scale"], rec["lr_scale_start"]) == ("parent", 0.25, 0.25)
    assert "lr_scale" in rec["auto"]
    _, new = plan_finetune(src_run, ["unitree_a1"], **small)
    assert (new["lr_scale"], new["lr_scale_start"]) == ("fresh", 1.0)
    _, fresh = plan_finetune(src_run, ["unitree_go1"], lr_scale="fresh", **small)
    assert fresh["lr_scale_start"] == 1.0 and "lr_scale" not in fresh["auto"]
    with pytest.raises(UrmaError, match="unknown --lr-scale 'half'"):
        plan_finetune(src_run, ["unitree_go1"], lr_scale="half", **small)
    trainer = start_finetune(src_run, cfg, rec, tmp_path / "ft")
    try:
        assert trainer.lr_scale == 0.25
        assert load_yaml(tmp_path / "ft" / "config.yaml")["finetune"]["lr_scale_start"] == 0.25
    finally:
        trainer.close()


def test_finetuning_continues_or_restarts_the_penalty_curriculum(tiny_run, tmp_path):
    """--curriculum continue: the fine-tune's penalties start where the parent's stopped (the
    env is told the parent's steps per robot); restart starts them at zero, as from scratch."""
    from urma_cli.evaluate.finetune import plan_finetune, start_finetune
    from urma_cli.evaluate.runs import resolve_run

    parent = resolve_run(tiny_run(("unitree_go1",)))  # trained: 2 iterations, 128 steps per robot
    small = dict(steps=64, envs_per_robot=2, rollout_steps=16, env_threads=1)
    parent_steps = plan_finetune(parent, ["unitree_a1"], **small)[1]["parent_steps_per_robot"]
    assert parent_steps > 0
    with pytest.raises(UrmaError, match="--curriculum"):
        plan_finetune(parent, ["unitree_a1"], curriculum="again", **small)
    for mode, offset in (("continue", parent_steps), ("restart", 0)):
        cfg, rec = plan_finetune(parent, ["unitree_a1"], curriculum=mode, **small)
        assert rec["curriculum"] == mode and rec["curriculum_offset"] == offset
        trainer = start_finetune(parent, cfg, rec, tmp_path / mode)
        try:
            inner = trainer.env.inner
            np.testing.assert_allclose(inner.global_step, offset)
            np.testing.assert_allclose(trainer.env.curriculum(), np.minimum(offset / inner.curriculum_steps, 1.0))
            assert load_yaml(tmp_path / mode / "config.yaml")["finetune"]["curriculum"] == mode
        finally:
            trainer.close()
    # a parent that is itself a fine-tune (its config.yaml's finetune record says its curriculum
    # began at 1000 steps per robot): the new fine-tune continues where that chain stands
    child = dataclasses.replace(parent, config={**parent.config, "finetune": {"curriculum_offset": 1000}})
    _, rec = plan_finetune(child, ["unitree_a1"], curriculum="continue", **small)
    assert rec["parent_steps_per_robot"] == parent_steps and rec["curriculum_offset"] == parent_steps + 1000


def test_init_std_resets_the_exploration_noise_and_keeps_the_mean(parent, tmp_path):
    """--init-std: every joint of the target starts at that action std, the parent's mean action
    is unchanged and the record says so (without it the parameters are the parent's: above)."""
    from urma_cli.evaluate.finetune import plan_finetune, start_finetune
    from urma_cli.evaluate.policy import load_params

    small = dict(steps=64, envs_per_robot=2, rollout_steps=16, env_threads=1)
    cfg, rec = plan_finetune(parent, ["unitree_a1"], init_std=0.6, **small)
    trainer = start_finetune(parent, cfg, rec, tmp_path / "ft")
    try:
        obs, mask = trainer.obs, np.asarray(trainer.obs.joint_mask, bool)
        mean, log_std, _, _ = trainer.net.apply(trainer.state.params, obs)
        pmean, plog_std, _, _ = trainer.net.apply(load_params(parent.checkpoint), obs)
    finally:
        trainer.close()
    np.testing.assert_allclose(np.asarray(mean), np.asarray(pmean), atol=1e-6)
    np.testing.assert_allclose(np.exp(np.asarray(log_std)[mask]), 0.6, rtol=1e-5)
    assert not np.allclose(np.exp(np.asarray(plog_std)[mask]), 0.6, rtol=1e-2)  # the parent's std was another
    assert load_yaml(tmp_path / "ft" / "config.yaml")["finetune"]["init_std"] == 0.6
    with pytest.raises(UrmaError, match="--init-std"):
        plan_finetune(parent, ["unitree_a1"], init_std=5.0, **small)


def test_init_std_fills_the_baselines_log_std_vector(tiny_run):
    from urma_cli.evaluate.policy import Policy, zero_observation
    from urma_cli.evaluate.runs import resolve_run
    from urma_cli.learn.networks import reset_action_std

    # (the single-robot run of tests/learn/test_distill.py: made once per session)
    policy = Policy(resolve_run(tiny_run(("unitree_a1",), "single", iterations=2)))
    obs = zero_observation(2, policy.j_max, policy.f_max)
    mean, _, _, _ = policy.net.apply(policy.params, obs)
    new_mean, log_std, _, _ = policy.net.apply(reset_action_std(policy.params, 0.3), obs)
    np.testing.assert_allclose(np.asarray(new_mean), np.asarray(mean))
    np.testing.assert_allclose(np.exp(np.asarray(log_std)), 0.3, rtol=1e-5)
