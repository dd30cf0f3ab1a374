"""`urma eval` on real registry robots: dropped observations, perturbed and shuffled
descriptions, fixed command schedules, the JSON schema, zero-shot robots, --compare, plots."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
from typer.testing import CliRunner

import descriptors
from urma_cli.errors import UrmaError
from urma_cli.registry import load_robot, robot_names

pytestmark = pytest.mark.skipif(not {"unitree_go1", "unitree_a1"} <= set(robot_names()),
                                reason="registry robots unitree_go1 and unitree_a1 not onboarded")

QUICK = ["--episodes", "2", "--seconds", "0.4", "--threads", "1"]


@pytest.fixture(scope="module")
def run_dir(tiny_run) -> Path:
    return tiny_run(("unitree_go1",), train=False)  # a real checkpoint (initial parameters)


@pytest.fixture(scope="module")
def env_obs():
    """Observations of a1 and go1 after 20 random-action steps with randomisation on (so that
    contacts, air times and descriptions are non-trivial)."""
    from urma_cli.env import EnvConfig, MultiRobotEnv

    robots = [load_robot("unitree_a1"), load_robot("unitree_go1")]
    env = MultiRobotEnv(robots, EnvConfig(envs_per_robot=3, threads=1), seed=3)
    rng = np.random.default_rng(0)
    obs = env.reset()
    for _ in range(20):
        obs = env.step(rng.normal(0, 0.5, (env.num_envs, env.J_max)).astype(np.float32)).obs
    yield robots, env, obs
    env.close()


def _invoke(*args):
    from urma_cli.main import app

    return CliRunner().invoke(app, list(args), catch_exceptions=True)


def _transform(robots, env, **kw):
    from urma_cli.evaluate.transforms import ObservationTransform, TransformConfig

    return ObservationTransform(robots, env.robot_index, env.J_max, env.F_max, TransformConfig(**kw))


def _same_except(a, b, changed: set[str]):
    for name in a._fields:
        x, y = np.asarray(getattr(a, name)), np.asarray(getattr(b, name))
        if name in changed:
            continue
        assert np.array_equal(x, y), f"{name} changed"


def test_drop_feet_sets_every_foot_observation_missing_and_nothing_else(env_obs):
    from urma_cli.env import MISSING

    robots, env, obs = env_obs
    assert np.asarray(obs.foot_obs)[np.asarray(obs.foot_mask)].any(), "no foot contact observed: weak test"
    out = _transform(robots, env, drop=("feet",))(obs)
    _same_except(obs, out, {"foot_obs"})
    for r_i, r in enumerate(robots):
        rows = env.robot_index == r_i
        F = len(r.feet)
        assert np.all(np.asarray(out.foot_obs)[rows, :F] == MISSING)
        assert np.array_equal(np.asarray(out.foot_obs)[rows, F:], np.asarray(obs.foot_obs)[rows, F:])


def test_drop_named_joint_and_joints(env_obs):
    from urma_cli.env import MISSING

    robots, env, obs = env_obs
    out = _transform(robots, env, drop=("FR_calf_joint",))(obs)
    _same_except(obs, out, {"joint_obs"})
    jo, ji = np.asarray(out.joint_obs), np.asarray(obs.joint_obs)
    for r_i, r in enumerate(robots):
        rows = env.robot_index == r_i
        k = r.joints.index("FR_calf_joint")
        assert np.all(jo[rows, k] == MISSING)
        others = [j for j in range(env.J_max) if j != k]
        assert np.array_equal(jo[rows][:, others], ji[rows][:, others])
    allj = _transform(robots, env, drop=("joints",))(obs)
    _same_except(obs, allj, {"joint_obs"})
    assert np.all(np.asarray(allj.joint_obs)[np.asarray(obs.joint_mask)] == MISSING)
    with pytest.raises(UrmaError, match="matches no joint or foot"):
        _transform(robots, env, drop=("no_such_joint",))


@pytest.mark.parametrize("attr,factor", [("kp", 3.0), ("armature", 0.333), ("friction", 3.0), ("gains", 1 / 3)])
def test_perturbation_changes_only_the_named_attribute(env_obs, attr, factor):
    from urma_cli.evaluate.transforms import decode_joint_descriptions, description_columns

    robots, env, obs = env_obs
    out = _transform(robots, env, perturb=((attr, factor),))(obs)
    _same_except(obs, out, {"joint_desc"})
    cols = description_columns(attr)
    mask = np.asarray(obs.joint_mask)
    before, after = np.asarray(obs.joint_desc), np.asarray(out.joint_desc)
    rest = [c for c in range(descriptors.JOINT_DIM) if c not in cols]
    assert np.array_equal(before[..., rest], after[..., rest])
    assert np.array_equal(before[~mask], after[~mask])
    # the raw value behind the named columns is multiplied by the factor
    bmin = np.stack([np.asarray(robots[i].description.bbox.min) for i in env.robot_index])
    bmax = np.stack([np.asarray(robots[i].description.bbox.max) for i in env.robot_index])
    raw0 = decode_joint_descriptions(before, bmin, bmax - bmin)
    raw1 = decode_joint_descriptions(after, bmin, bmax - bmin)
    keys = {"kp": ["kp"], "armature": ["armature"], "friction": ["friction"], "gains": ["kp", "kd", "sigma_a"]}[attr]
    for k in keys:
        np.testing.assert_allclose(raw1[k], raw0[k] * factor, rtol=1e-4, atol=1e-6)
    if attr == "kp":  # against the registry's control.yaml directly: (3 kp) / 50 - 1
        for r_i, r in enumerate(robots):
            rows = env.robot_index == r_i
            kp = float(r.control.kp)
            # randomisation moves kp by at most +-3 (SPEC §7): the description shows the sample
            col = after[rows, 0, cols[0]]
            assert np.all(np.abs((col + 1) * 50 / 3 - kp) <= 3.0 + 1e-3)
    assert not np.array_equal(before[..., cols][mask], after[..., cols][mask])


def test_shuffle_permutes_descriptions_across_joints(env_obs):
    robots, env, obs = env_obs
    out = _transform(robots, env, shuffle_descriptions=True, seed=1)(obs)
    _same_except(obs, out, {"joint_desc"})
    b, a = np.asarray(obs.joint_desc), np.asarray(out.joint_desc)
    for r_i, r in enumerate(robots):
        row = int(np.flatnonzero(env.robot_index == r_i)[0])
        J = len(r.joints)
        assert not np.array_equal(a[row, :J], b[row, :J])
        assert sorted(map(tuple, a[row, :J])) == sorted(map(tuple, b[row, :J]))


def test_command_schedule_is_fixed_per_seed():
    from urma_cli.evaluate.evaluation import command_schedule

    a, b = command_schedule(5, 3, 1000), command_schedule(5, 3, 1000)
    assert np.array_equal(a, b)
    assert not np.array_equal(a, command_schedule(6, 3, 1000))
    assert a.shape == (3, 1000, 3) and np.all(np.abs(a) <= 1.0)
    assert np.array_equal(command_schedule(5, 2, 1000), a[:2])


def test_eval_json_schema_zero_shot_and_determinism(run_dir):
    args = ["eval", "--from", str(run_dir), "--robots", "unitree_go1,unitree_a1", "--json", *QUICK]
    res = _invoke(*args)
    assert res.exit_code == 0, res.output
    rows = json.loads(res.stdout)
    assert [r["robot"] for r in rows] == ["unitree_go1", "unitree_a1"]
    keys = {"robot", "run", "episodes", "mean_return", "std_return", "mean_episode_length", "fall_rate", "xy_error",
            "yaw_error", "mean_abs_action", "seed", "seconds", "randomize", "drop", "perturb",
            "shuffle_descriptions", "zero_shot", "checkpoint", "falls", "fall_rate_ci95", "fall_episodes",
            "falls_after_command_change"}
    for r in rows:
        assert keys <= set(r)
        assert r["episodes"] == 2
        assert 1 <= r["mean_episode_length"] <= 20  # 0.4 s = 20 policy steps
        assert 0.0 <= r["fall_rate"] <= 1.0 and r["mean_abs_action"] > 0 and r["xy_error"] >= 0
    assert rows[0]["zero_shot"] is False and rows[1]["zero_shot"] is True  # trained on go1 only
    again = json.loads(_invoke(*args).stdout)
    assert again == rows  # deterministic: same seed, same commands, same numbers
    dropped = json.loads(_invoke(*args, "--drop", "feet").stdout)
    assert dropped[0]["drop"] == ["feet"]
    assert [d["mean_abs_action"] for d in dropped] != [r["mean_abs_action"] for r in rows]


def test_falls_are_reported_with_their_interval_step_and_command(run_dir):
    """talos cannot stand (robot.yaml can_stand: false): it falls in under 1 s with an untrained
    policy (measured: step 33 of 50). Each fall is listed with the step it fell at and the
    command of the eval's schedule at that step; the fall rate comes with its 95 % Wilson
    interval."""
    from urma_cli.evaluate.evaluation import command_schedule

    args = ["--from", str(run_dir), "--robots", "talos", "--episodes", "3", "--seconds", "1", "--threads", "1",
            "--seed", "4"]
    res = _invoke("eval", *args, "--json")
    assert res.exit_code == 0, res.output
    row, = json.loads(res.stdout)
    falls = row["fall_episodes"]
    assert row["falls"] == len(falls) == round(row["fall_rate"] * 3) >= 1
    lo, hi = row["fall_rate_ci95"]
    assert 0.0 < lo <= row["fall_rate"] <= hi <= 1.0 and hi - lo > 0.3  # 3 episodes say little
    sched = command_schedule(4, 3, 50)
    for f in falls:
        assert 1 <= f["step"] < 50
        assert np.allclose(f["command"], sched[f["episode"], f["step"] - 1], atol=1e-3)
    table = _invoke("eval", *args)
    assert f"{row['falls']}/3 ({100 * lo:.0f}-{hi:.0%})" in table.stdout
    after = sum(f["steps_since_command_change"] is not None and f["steps_since_command_change"] < 200 for f in falls)
    assert row["falls_after_command_change"] == after
    assert f"after a mid-episode command change: talos {after} of {row['falls']}" in table.stdout


def test_falls_are_timed_from_the_last_command_change():
    """Each fall records the steps since the last mid-episode command change and its size
    (none while the episode still follows its first command); the summary counts the falls
    within 4 s (200 steps) of a change."""
    from urma_cli.evaluate.evaluation import RobotResult, command_changes

    sched = np.zeros((3, 400, 3))
    sched[0, 3:] = [1.0, 0.0, 0.5]       # a change of 1 m/s at step 3 ...
    sched[0, 7:] = [1.0, -1.0, 0.5]      # ... and of 1 m/s at step 7 (the yaw part does not count)
    sched[1, 150:, 2] = 1.0              # a yaw-only change: size 0 m/s in xy
    sched[2, 100:] = [0.6, 0.8, 0.0]     # 1 m/s at step 100
    since, size = command_changes(sched, np.array([8, 5, 399]))
    assert since.tolist() == [1, -1, 299] and np.allclose(size, [1.0, 0.0, 1.0])
    since, size = command_changes(sched, np.array([5, 160, 99]))
    assert since.tolist() == [2, 10, -1] and np.allclose(size, [1.0, 0.0, 0.0])
    n = 3
    r = RobotResult("a1", "run", n, np.zeros(n), np.array([6.0, 161.0, 100.0]), np.array([True, True, True]),
                    np.zeros(n), np.zeros(n), np.zeros(n), {}, since_change=since, change_xy=size)
    assert r.falls_after_command_change() == 2 and r.falls_after_command_change(window=5) == 1
    first, second, third = r.summary()["fall_episodes"]
    assert first["steps_since_command_change"] == 2 and first["command_change_xy"] == 1.0
    assert third["steps_since_command_change"] is None and third["command_change_xy"] is None
    assert r.summary()["falls_after_command_change"] == 2


def test_command_slew_limits_the_command_the_policy_sees(run_dir):
    """``slew_limited`` moves each component at most rate * dt per step toward the schedule;
    ``urma eval --command-slew`` feeds that to the policy and records it, while returns and
    errors stay measured against the schedule's command: a limit that never binds gives the
    default's numbers exactly, and a binding one changes them. A negative rate is refused."""
    from urma_cli.evaluate.evaluation import slew_limited

    sched = np.zeros((1, 14, 3))
    sched[0, 2:, 0] = 1.0
    sched[0, 2:, 2] = -0.05
    out = slew_limited(sched, 5.0)  # 0.1 per 20 ms step
    assert np.allclose(out[0, :, 0], [0, 0, .1, .2, .3, .4, .5, .6, .7, .8, .9, 1, 1, 1])
    assert np.allclose(out[0, 2:, 2], -0.05) and slew_limited(sched, 0.0) is sched
    base = ["--from", str(run_dir), "--robots", "unitree_go1", "--json", "--episodes", "2", "--seconds", "0.4",
            "--threads", "1", "--seed", "26"]  # seed 26: episode 0's command changes at step 1 (by 1.3 m/s)
    plain = json.loads(_invoke("eval", *base).stdout)[0]
    loose = json.loads(_invoke("eval", *base, "--command-slew", "1000").stdout)[0]
    tight = json.loads(_invoke("eval", *base, "--command-slew", "0.5").stdout)[0]
    assert plain["command_slew"] == 0.0 and loose["command_slew"] == 1000.0 and plain["command_resample_prob"] == 0.002
    assert {k: v for k, v in loose.items() if k != "command_slew"} == {k: v for k, v in plain.items()
                                                                       if k != "command_slew"}
    assert tight["mean_abs_action"] != plain["mean_abs_action"]
    res = _invoke("eval", *base, "--command-slew", "-1")
    assert isinstance(res.exception, UrmaError) and "--command-slew must be >= 0" in str(res.exception)


def test_the_fall_interval_is_wilsons():
    from urma_cli.evaluate.evaluation import RobotResult

    def result(falls):
        n = len(falls)
        return RobotResult("a1", "run", n, np.zeros(n), np.full(n, 1000.0), np.array(falls, bool), np.zeros(n),
                           np.zeros(n), np.zeros(n), {})

    lo, hi = result([False] * 16).fall_interval()
    assert lo == 0.0 and abs(hi - 0.1936) < 1e-3   # 0 of 16 still allows 19 %
    lo, hi = result([True] + [False] * 63).fall_interval()
    assert abs(lo - 0.0028) < 1e-3 and abs(hi - 0.0833) < 1e-3
    assert result([True, False]).summary()["fall_episodes"] == [{"episode": 0, "step": 1000}]


@pytest.mark.parametrize("randomize", [False, True])
def test_a_robot_scores_the_same_alone_and_beside_others(run_dir, randomize):
    """A robot's row does not depend on which robots are evaluated with it (nor on their joint
    counts): its environments draw from streams keyed by its name, and the policy acts on its
    rows cut to its own joints and feet."""
    extra = ["--randomize"] if randomize else []
    alone = json.loads(_invoke("eval", "--from", str(run_dir), "--robots", "unitree_a1", "--json", *QUICK,
                               *extra).stdout)
    mixed = json.loads(_invoke("eval", "--from", str(run_dir), "--robots", "bolt,unitree_go1,unitree_a1", "--json",
                               *QUICK, *extra).stdout)
    assert [r["robot"] for r in mixed] == ["bolt", "unitree_go1", "unitree_a1"]
    assert mixed[2] == alone[0]


def test_randomize_only_switches_on_the_named_groups(run_dir):
    """--randomize-only GROUPS randomises just those groups (recorded in the JSON): the joints
    group changes the joint descriptions the policy sees, and so its actions; an unknown group
    is a one-line error."""
    base = ["eval", "--from", str(run_dir), "--robots", "unitree_a1", "--json", *QUICK]
    plain = json.loads(_invoke(*base).stdout)[0]
    joints = json.loads(_invoke(*base, "--randomize-only", "joints").stdout)[0]
    assert (plain["randomize"], plain["randomize_groups"]) == (False, [])
    assert (joints["randomize"], joints["randomize_groups"]) == (True, ["joints"])
    assert joints["mean_abs_action"] != plain["mean_abs_action"]
    res = _invoke(*base, "--randomize-only", "joints,gravity_well")
    assert res.exit_code != 0 and isinstance(res.exception, UrmaError)
    assert "unknown group 'gravity_well'" in str(res.exception)
    # its help names every group there is
    from urma_cli.env import GROUPS

    help_text = _invoke("eval", "--help").stdout
    assert all(g in help_text for g in GROUPS)


def test_randomize_strength_moves_the_randomised_robot_toward_the_nominal(run_dir):
    """--randomize-strength S moves every randomised value toward the nominal robot: at 0 the
    joints and control groups (parameters nominal + S x (draw - nominal)) give the nominal
    robot's episode, at 1 they do not; S is recorded in the JSON; outside [0, 1] or without
    randomisation it is a one-line error."""
    base = ["eval", "--from", str(run_dir), "--robots", "unitree_a1", "--json", *QUICK]
    groups = ["--randomize-only", "joints,control"]
    plain = json.loads(_invoke(*base).stdout)[0]
    zero = json.loads(_invoke(*base, *groups, "--randomize-strength", "0").stdout)[0]
    full = json.loads(_invoke(*base, *groups).stdout)[0]
    assert (plain["randomize_strength"], zero["randomize_strength"], full["randomize_strength"]) == (None, 0.0, 1.0)
    for key in ("mean_abs_action", "mean_return", "xy_error"):
        assert zero[key] == pytest.approx(plain[key], rel=1e-5, abs=1e-7), key
    assert full["mean_abs_action"] != pytest.approx(plain["mean_abs_action"], rel=1e-5)
    for args, message in ((["--randomize", "--randomize-strength", "1.5"], "must be in [0, 1] (got 1.5)"),
                          (["--randomize-strength", "0.5"], "needs --randomize or --randomize-only")):
        res = _invoke(*base, *args)
        assert res.exit_code != 0 and isinstance(res.exception, UrmaError), res.output
        assert message in str(res.exception)


def test_randomize_part_is_recorded_and_checked(run_dir):
    """--randomize-part descriptions: the policy sees the sampled joints and control values while
    the physics stays nominal, so its actions differ from the nominal episode's; the part is
    recorded in the JSON (null unrandomised); a bad part or one without randomisation is a
    one-line error (the env's split: tests/env/test_env_multi.py)."""
    base = ["eval", "--from", str(run_dir), "--robots", "unitree_a1", "--json", *QUICK]
    plain = json.loads(_invoke(*base).stdout)[0]
    groups = ["--randomize-only", "joints,control"]
    seen = json.loads(_invoke(*base, *groups, "--randomize-part", "descriptions").stdout)[0]
    assert (plain["randomize_part"], seen["randomize_part"]) == (None, "descriptions")
    assert seen["mean_abs_action"] != pytest.approx(plain["mean_abs_action"], rel=1e-5)
    for args, message in ((["--randomize", "--randomize-part", "desc"], "must be one of both, physics, descriptions"),
                          (["--randomize-part", "physics"], "--randomize-part needs --randomize or --randomize-only")):
        res = _invoke(*base, *args)
        assert res.exit_code != 0 and isinstance(res.exception, UrmaError), res.output
        assert message in str(res.exception)


def test_eval_compare_plot_and_table(run_dir, tmp_path):
    png = tmp_path / "eval.png"
    res = _invoke("eval", "--from", str(run_dir), "--compare", str(run_dir), "--perturb", "kp=3",
                  "--plot", str(png), *QUICK)
    assert res.exit_code == 0, res.output
    assert "unitree_go1" in res.stdout and "B-A" in res.stdout and "falls" in res.stdout
    assert png.is_file() and png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_eval_uses_newest_run_and_errors(run_dir, tmp_path, monkeypatch):
    monkeypatch.chdir(run_dir.parent.parent)  # holds runs/<run>
    res = _invoke("eval", "--json", *QUICK)
    assert res.exit_code == 0, res.output
    assert json.loads(res.stdout)[0]["run"] == run_dir.name
    monkeypatch.chdir(tmp_path)
    res = _invoke("eval", *QUICK)
    assert isinstance(res.exception, UrmaError) and "no run" in str(res.exception)
    res = _invoke("eval", "--from", str(run_dir), "--perturb", "colour=3", *QUICK)
    assert isinstance(res.exception, UrmaError) and "unknown description attribute" in str(res.exception)


def test_padding_baseline_refuses_robots_it_has_no_id_for(tiny_run):
    from urma_cli.evaluate.evaluation import EvalConfig, evaluate
    from urma_cli.evaluate.policy import Policy
    from urma_cli.evaluate.runs import resolve_run

    policy = Policy(resolve_run(tiny_run(("unitree_go1",), "padding", train=False)))
    with pytest.raises(UrmaError, match="one-hot robot id"):
        evaluate(policy, [load_robot("unitree_a1")], EvalConfig(episodes=1, seconds=0.1, threads=1))
    res = evaluate(policy, [load_robot("unitree_go1")], EvalConfig(episodes=1, seconds=0.1, threads=1))
    assert res[0].robot == "unitree_go1" and res[0].lengths[0] >= 1


def test_checkpoint_picks_another_checkpoint_than_the_newest(run_dir, tiny_run, tmp_path):
    """``--checkpoint N`` evaluates the run's checkpoint of iteration N, ``--checkpoint FILE``
    a checkpoint kept elsewhere (same numbers as by iteration); an iteration the run lacks, a
    checkpoint of another architecture or robot set and a corrupt one are refused in one line;
    finetune's parent is the chosen checkpoint."""
    import shutil

    from urma_cli.evaluate.finetune import plan_finetune
    from urma_cli.evaluate.runs import resolve_run

    trained = tiny_run(("unitree_go1",), iterations=2)  # newest: after 2 PPO iterations
    run = tmp_path / "run"
    shutil.copytree(trained, run)
    (initial,) = sorted((run_dir / "checkpoints").glob("ckpt_*.json"))  # the initial parameters
    kept = tmp_path / "kept"
    kept.mkdir()
    for f in (initial, initial.with_suffix(".msgpack")):
        shutil.copy(f, run / "checkpoints")
        shutil.copy(f, kept)
    newest = sorted((run / "checkpoints").glob("ckpt_*.json"))[-1]
    assert newest.name != initial.name
    iteration = str(int(initial.stem.split("_")[1]))

    def rows(*extra):
        res = _invoke("eval", "--from", str(run), "--json", *extra, *QUICK)
        assert res.exit_code == 0, res.output
        return json.loads(res.stdout)

    default, by_iteration = rows(), rows("--checkpoint", iteration)
    by_file = rows("--checkpoint", str(kept / initial.with_suffix(".msgpack").name))
    assert default[0]["checkpoint"] == newest.name and by_iteration[0]["checkpoint"] == initial.name
    assert by_iteration[0]["mean_abs_action"] != default[0]["mean_abs_action"]
    assert {k: v for k, v in by_file[0].items() if k != "checkpoint_path"} == \
        {k: v for k, v in by_iteration[0].items() if k != "checkpoint_path"}
    assert by_file[0]["checkpoint_path"] == str(kept / initial.name)

    res = _invoke("eval", "--from", str(run), "--checkpoint", "999", *QUICK)
    assert isinstance(res.exception, UrmaError) and "no checkpoint of that iteration" in str(res.exception)
    assert f"it has: {iteration}, {int(newest.stem.split('_')[1])}" in str(res.exception)
    other = sorted((tiny_run(("unitree_go1",), arch="single", train=False) / "checkpoints").glob("*.json"))[-1]
    res = _invoke("eval", "--from", str(run), "--checkpoint", str(other), *QUICK)
    assert isinstance(res.exception, UrmaError) and "is a 'single' checkpoint" in str(res.exception)
    elsewhere = sorted((tiny_run(("unitree_a1",), train=False) / "checkpoints").glob("*.json"))[-1]
    res = _invoke("eval", "--from", str(run), "--checkpoint", str(elsewhere), *QUICK)
    assert isinstance(res.exception, UrmaError) and "was trained on unitree_a1" in str(res.exception)
    (kept / initial.with_suffix(".msgpack").name).write_bytes(b"not the weights")
    res = _invoke("eval", "--from", str(run), "--checkpoint", str(kept / initial.name), *QUICK)
    assert isinstance(res.exception, UrmaError) and "checksum" in str(res.exception)

    _, record = plan_finetune(resolve_run(run, checkpoint=iteration), ["unitree_go1"])
    assert record["parent_checkpoint"] == initial.name
    res = _invoke("finetune", "--resume", "--run-dir", str(run), "--checkpoint", iteration)
    assert isinstance(res.exception, UrmaError) and "--checkpoint picks the parent" in str(res.exception)
    res = _invoke("finetune", "--resume", "--run-dir", str(run), "--lr-divisor", "1")
    assert isinstance(res.exception, UrmaError) and "--resume keeps the run's" in str(res.exception)
    res = _invoke("eval", "--from", str(run), "--checkpoint", "\u00b2", *QUICK)  # a digit, not an iteration
    assert isinstance(res.exception, UrmaError) and "give an iteration number" in str(res.exception)
