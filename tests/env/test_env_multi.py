"""MultiRobotEnv on robots of the registry: shapes, padding, terminations, instability, noise,
dropout, determinism, curriculum and descriptions under randomisation."""

from __future__ import annotations

import numpy as np
import pytest

from urma_cli.env import EnvConfig, MultiRobotEnv
from urma_cli.env.config import GROUPS
from urma_cli.errors import UrmaError
from urma_cli.registry import load_robot, robot_names

KP_COL, TORQUE_COL = 16, 8   # columns of kp and torque limit in the 23-value joint description


def _only(*groups, **kw) -> EnvConfig:
    """Evaluation config with just ``groups`` switched on."""
    return EnvConfig.evaluation(**{g: True for g in groups}, **kw)


@pytest.fixture(scope="module")
def a1():
    return load_robot("unitree_a1")


@pytest.fixture(scope="module")
def other(a1):
    """A registry robot whose joint count differs from the A1's (padding)."""
    for name in robot_names():
        r = load_robot(name)
        if len(r.joints) != len(a1.joints) and not r.held_out:
            return r
    pytest.skip("the registry has no robot with a joint count other than 12 yet")


def _random_actions(env, rng, scale=0.5):
    return (rng.normal(size=(env.num_envs, env.J_max)) * scale).astype(np.float32)


def test_shapes_masks_and_padding(a1, other):
    n = 3
    with MultiRobotEnv([a1, other], EnvConfig(envs_per_robot=n), seed=0) as env:
        obs = env.reset()
        B, J, F = env.num_envs, env.J_max, env.F_max
        assert B == 2 * n and J == max(len(a1.joints), len(other.joints))
        assert obs.joint_obs.shape == (B, J, 3) and obs.joint_desc.shape == (B, J, 23)
        assert obs.foot_obs.shape == (B, F, 2) and obs.foot_desc.shape == (B, F, 10)
        assert obs.general.shape == (B, 16) and obs.critic_general.shape == (B, 20)
        np.testing.assert_array_equal(env.robot_index, [0] * n + [1] * n)
        np.testing.assert_array_equal(obs.joint_mask.sum(1), [len(a1.joints)] * n + [len(other.joints)] * n)
        rng = np.random.default_rng(0)
        for _ in range(3):
            res = env.step(_random_actions(env, rng))
        for o in (obs, res.obs):
            pad = ~o.joint_mask
            assert np.all(o.joint_obs[pad] == 0) and np.all(o.joint_desc[pad] == 0)
            assert np.all(o.foot_obs[~o.foot_mask] == 0) and np.all(o.foot_desc[~o.foot_mask] == 0)
            assert o.joint_obs.dtype == np.float32 and o.joint_mask.dtype == bool
        # real joints carry observations and descriptions
        assert np.abs(res.obs.joint_desc[res.obs.joint_mask]).sum(-1).min() > 0
        assert res.reward.shape == (B,) and res.terminated.dtype == bool
        assert set(res.info["reward_terms"]) >= {"xy_velocity", "symmetry"}


def test_padding_actions_are_ignored(a1, other):
    obs = []
    for pad_value in (0.0, 100.0):
        with MultiRobotEnv([a1, other], EnvConfig(envs_per_robot=2), seed=5) as env:
            env.reset()
            rng = np.random.default_rng(1)
            for _ in range(4):
                a = _random_actions(env, rng)
                a[~env.joint_mask] = pad_value
                o = env.step(a).obs
            obs.append(o)
    for x, y in zip(obs[0], obs[1]):
        np.testing.assert_array_equal(x, y)


def test_robot_without_foot_observations_has_false_mask(a1, tmp_path):
    """silver_badger-style robots (foot_observations: false): all-false foot mask, zero foot
    observations and descriptions; feet still count for the rewards. Uses such a registry robot,
    or else the A1 with the flag switched off."""
    import shutil

    from urma_cli.yamlio import load_yaml, write_yaml

    names = [n for n in robot_names() if not load_robot(n).info.foot_observations]
    if names:
        r = load_robot(names[0])
    else:
        folder = tmp_path / "a1_no_feet_obs"
        shutil.copytree(a1.path, folder)
        info = load_yaml(folder / "robot.yaml")
        info["foot_observations"] = False
        info["name"] = "a1_no_feet_obs"
        write_yaml(folder / "robot.yaml", info)
        r = load_robot(folder)
    with MultiRobotEnv([r, a1], EnvConfig(envs_per_robot=2), seed=0) as env:
        obs = env.reset()
        for _ in range(3):
            res = env.step(np.zeros((4, env.J_max), np.float32))
        for o in (obs, res.obs):
            assert not o.foot_mask[:2].any() and o.foot_mask[2:, :len(a1.feet)].all()
            assert np.all(o.foot_obs[:2] == 0) and np.all(o.foot_desc[:2] == 0)
            assert np.abs(o.foot_desc[2:, :len(a1.feet)]).sum() > 0


def test_determinism_same_seed_same_actions(a1):
    runs = []
    for threads in (1, 2):
        with MultiRobotEnv([a1], EnvConfig(envs_per_robot=6, threads=threads), seed=11) as env:
            seq = [env.reset()]
            rng = np.random.default_rng(3)
            rewards = []
            for _ in range(25):
                res = env.step(_random_actions(env, rng, 1.0))
                seq.append(res.obs)
                rewards.append(res.reward)
            runs.append((seq, rewards))
    for o1, o2 in zip(runs[0][0], runs[1][0]):
        for x, y in zip(o1, o2):
            np.testing.assert_array_equal(x, y)
    np.testing.assert_array_equal(np.array(runs[0][1]), np.array(runs[1][1]))
    with MultiRobotEnv([a1], EnvConfig(envs_per_robot=6), seed=12) as env:
        assert not np.array_equal(env.reset().joint_desc, runs[0][0][0].joint_desc)


def test_a_robot_sees_the_same_randomness_beside_any_other_robots(a1, other):
    """The random streams are keyed by robot name, not position: the A1's environments get the
    same randomised descriptions, commands, observations and rewards alone and behind another
    robot (so ``urma eval --robots unitree_a1`` matches its rows of ``--robots all``)."""
    J = len(a1.joints)
    results = []
    for robots in ([a1], [other, a1]):
        with MultiRobotEnv(robots, EnvConfig(envs_per_robot=3, threads=1), seed=5) as env:
            rows = np.nonzero(env.robot_index == robots.index(a1))[0]
            seq = [env.reset()]
            rng = np.random.default_rng(2)
            rewards = []
            for _ in range(30):
                a1_actions = rng.normal(size=(len(rows), J)).astype(np.float32)
                actions = np.zeros((env.num_envs, env.J_max), np.float32)
                actions[rows, :J] = a1_actions
                res = env.step(actions)
                seq.append(res.obs)
                rewards.append(res.reward[rows])
            results.append(([(o.joint_desc[rows, :J], o.joint_obs[rows, :J], o.general[rows]) for o in seq],
                            np.array(rewards), env.command[rows].copy()))
    (obs_alone, rew_alone, cmd_alone), (obs_mixed, rew_mixed, cmd_mixed) = results
    for a, b in zip(obs_alone, obs_mixed):
        for x, y in zip(a, b):
            np.testing.assert_array_equal(x, y)
    np.testing.assert_array_equal(rew_alone, rew_mixed)
    np.testing.assert_array_equal(cmd_alone, cmd_mixed)


def test_trunk_contact_terminates(a1):
    with MultiRobotEnv([a1], _only(envs_per_robot=2), seed=0) as env:
        env.reset()
        qpos, _ = env.physics_state(0)
        qpos[2] = 0.04
        qpos[3:7] = [0.0, 1.0, 0.0, 0.0]     # upside down, trunk on the floor
        env.set_physics_state(0, qpos=qpos)
        res = env.step(np.zeros((2, env.J_max), np.float32))
        np.testing.assert_array_equal(res.terminated, [True, False])
        assert res.info["done"][0] and res.info["episode_length"][0] == 1
        # T12 counts the trunk (a non-foot body on the floor); the standing row has none
        coef = float(a1.rewards.coefficients["collisions"])
        n_col = -res.info["reward_terms"]["collisions"] / (coef * env.dt)
        assert n_col[0] >= 1 and n_col[1] == 0
        assert env.episode_step[0] == 0 and env.episode_step[1] == 1   # row 0 was reset


def test_fall_penalty_and_signed_reward_change_only_the_training_reward(a1, tmp_path, monkeypatch):
    """``fall_penalty`` is taken from the reward of the step that falls (trunk on the floor), not
    from a standing row's nor from an unstable row's (reward 0, as always); ``reward_clip=False``
    gives the signed sum of the weighted terms where the paper's reward is clipped at 0."""
    monkeypatch.chdir(tmp_path)              # MuJoCo writes its warnings to ./MUJOCO_LOG.TXT

    def step(**kw):
        with MultiRobotEnv([a1], _only(envs_per_robot=3, **kw), seed=0) as env:
            env.reset()
            qpos, _ = env.physics_state(0)
            qpos[2] = 0.04
            qpos[3:7] = [0.0, 1.0, 0.0, 0.0]     # upside down, trunk on the floor
            env.set_physics_state(0, qpos=qpos)
            _, qvel = env.physics_state(2)
            qvel[6:] = 1e7                       # exploding joint velocities: unstable
            env.set_physics_state(2, qvel=qvel)
            res = env.step(np.zeros((3, env.J_max), np.float32))
            return res, sum(res.info["reward_terms"].values())

    (paper, signed_sum), (pen, _), (raw, _) = step(), step(fall_penalty=2.5), step(reward_clip=False)
    np.testing.assert_array_equal(paper.terminated, [True, False, True])
    assert paper.info["unstable"] == 1 and paper.reward[0] >= 0
    np.testing.assert_allclose(pen.reward, paper.reward - [2.5, 0.0, 0.0], rtol=1e-6)
    np.testing.assert_allclose(raw.reward[:2], signed_sum[:2], rtol=1e-5)
    assert raw.reward[0] < 0 and paper.reward[0] == 0 and raw.reward[2] == 0   # upside down: penalties win
    with pytest.raises(UrmaError, match="fall_penalty"):
        MultiRobotEnv([a1], _only(envs_per_robot=1, fall_penalty=-1.0), seed=0)


def test_reward_command_slew_scores_tracking_against_a_rate_limited_command(a1, tmp_path, monkeypatch):
    """``reward_command_slew`` R: after a command change the tracking terms follow a copy of the
    command that moves at most R per second per component (R * dt per policy step), while the
    observation and the reported xy/yaw errors keep the raw command and every penalty term is
    the paper's; a new episode starts the copy at its own command."""
    monkeypatch.chdir(tmp_path)              # MuJoCo writes its warnings to ./MUJOCO_LOG.TXT
    R, steps = 2.0, 8

    def run(rate):
        cfg = _only(envs_per_robot=2, command_resample_prob=0.0, threads=1, reward_command_slew=rate)
        with MultiRobotEnv([a1], cfg, seed=0) as env:
            env.reset()
            np.testing.assert_array_equal(env.tracked_command, env.command)   # reset: no lag
            start = env.command.copy()
            env.set_commands([[0.0, -1.0, 0.0], [0.9, 0.6, -1.0]])
            rows = []
            for _ in range(steps):
                r = env.step(np.zeros((2, env.J_max), np.float32))
                rows.append((r, env.tracked_command.copy(), env.command.copy()))
            qpos, _ = env.physics_state(0)
            qpos[2], qpos[3:7] = 0.04, [0.0, 1.0, 0.0, 0.0]   # upside down: row 0 falls and is reset
            env.set_physics_state(0, qpos=qpos)
            fell = env.step(np.zeros((2, env.J_max), np.float32))
            return start, rows, fell, env.tracked_command.copy(), env.command.copy()

    start, paper, _, _, _ = run(0.0)
    start2, slewed, fell, tracked_after, command_after = run(R)
    np.testing.assert_array_equal(start, start2)
    new = np.array([[0.0, -1.0, 0.0], [0.9, 0.6, -1.0]])
    dt = 0.02
    for k, ((r0, _, _), (r1, tracked, command)) in enumerate(zip(paper, slewed), start=1):
        np.testing.assert_allclose(tracked, start + np.clip(new - start, -k * R * dt, k * R * dt), atol=1e-12)
        np.testing.assert_array_equal(command, new)
        np.testing.assert_array_equal(r1.obs.general[:, 3:6], new.astype(np.float32))   # raw in the observation
        np.testing.assert_allclose(r1.info["xy_error"], r0.info["xy_error"])   # errors against the raw command
        for term in r0.info["reward_terms"]:
            if term not in ("xy_velocity", "yaw_rate"):
                np.testing.assert_allclose(r1.info["reward_terms"][term], r0.info["reward_terms"][term])
    # the lag shows in the tracking terms (the start commands are far from the new ones)
    assert not np.allclose(slewed[0][0].info["reward_terms"]["xy_velocity"],
                           paper[0][0].info["reward_terms"]["xy_velocity"])
    assert np.abs(slewed[-1][1] - new).max() > 0.5          # still on its way after 8 steps
    assert fell.terminated[0] and not fell.terminated[1]
    np.testing.assert_array_equal(tracked_after[0], command_after[0])   # the new episode: no lag
    assert np.abs(tracked_after[1] - new[1]).max() > 0      # the other row keeps following
    with pytest.raises(UrmaError, match="reward_command_slew"):
        MultiRobotEnv([a1], _only(envs_per_robot=1, reward_command_slew=-1.0), seed=0)


def test_standing_robot_feet_touch_and_nothing_else(a1):
    with MultiRobotEnv([a1], _only(envs_per_robot=2), seed=0) as env:
        env.reset()
        for _ in range(3):
            res = env.step(np.zeros((2, env.J_max), np.float32))
        assert (res.obs.foot_obs[:, :4, 0] == 1).all()          # contact flags of the 4 feet
        assert (res.obs.foot_obs[:, :4, 1] == 0).all()          # no time in the air
        assert (res.info["reward_terms"]["collisions"] == 0).all()
        assert not res.terminated.any()


def test_height_termination():
    names = [n for n in robot_names() if load_robot(n).info.termination.kind == "height"]
    if not names:
        pytest.skip("no robot with a height termination in the registry yet")
    r = load_robot(names[0])
    term = r.info.termination
    min_h = float(term.min_height if term.min_height is not None else 0.5 * r.info.nominal_height)
    with MultiRobotEnv([r], _only(envs_per_robot=2), seed=0) as env:
        env.reset()
        qpos, _ = env.physics_state(1)
        qpos[2] = 0.5 * min_h                # trunk well below the threshold
        env.set_physics_state(1, qpos=qpos)
        res = env.step(np.zeros((2, env.J_max), np.float32))
        assert res.terminated[1] and not res.terminated[0]


def test_unstable_environment_is_reset_and_counted(a1, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)              # MuJoCo writes its warnings to ./MUJOCO_LOG.TXT
    with MultiRobotEnv([a1], EnvConfig(envs_per_robot=4), seed=0) as env:
        env.reset()
        rng = np.random.default_rng(0)
        env.step(_random_actions(env, rng))
        qpos, qvel = env.physics_state(1)
        qvel[6:] = 1e7                       # exploding joint velocities
        env.set_physics_state(1, qvel=qvel)
        qpos, _ = env.physics_state(3)
        qpos[7] = np.nan                     # NaN in the state
        env.set_physics_state(3, qpos=qpos)
        res = env.step(_random_actions(env, rng))
        assert res.info["unstable"] == 2
        np.testing.assert_array_equal(res.info["unstable_mask"], [False, True, False, True])
        assert res.terminated[1] and res.terminated[3]
        assert res.reward[1] == 0 and res.reward[3] == 0
        for x in res.obs:
            assert np.isfinite(x).all()
        for k, v in res.info["reward_terms"].items():
            assert np.isfinite(v).all(), k
        assert env.episode_step[1] == 0 and env.episode_step[3] == 0
        qpos, qvel = env.physics_state(3)
        assert np.isfinite(qpos).all() and np.abs(qvel).max() < 10
        # the batch goes on
        for _ in range(3):
            res = env.step(_random_actions(env, rng))
            assert res.info["unstable"] == 0


def test_descriptions_follow_randomised_kp_and_torque_limit(a1):
    with MultiRobotEnv([a1], _only("control", "joints", envs_per_robot=8), seed=2) as env:
        obs = env.reset()
        models = env.slots[0].phys.models
        kp_model = np.array([m.actuator_gainprm[0, 0] for m in models])
        tl_model = np.array([m.actuator_forcerange[0, 1] for m in models])
        np.testing.assert_allclose(obs.joint_desc[:, 0, KP_COL], kp_model / 50.0 - 1.0, atol=1e-5)
        np.testing.assert_allclose(obs.joint_desc[:, 0, TORQUE_COL], tl_model / 500.0 - 1.0, atol=1e-5)
        kp_nom = float(a1.control.kp)
        assert np.ptp(kp_model) > 0.5 and np.all(np.abs(kp_model - kp_nom) <= 3.0 + 1e-9)
        np.testing.assert_allclose(obs.general[:, 9], kp_model / 50.0 - 1.0, atol=1e-5)
    with MultiRobotEnv([a1], EnvConfig.evaluation(envs_per_robot=2), seed=2) as env:
        obs = env.reset()
        np.testing.assert_allclose(obs.joint_desc[:, :, KP_COL], float(a1.control.kp) / 50.0 - 1.0, atol=1e-6)


def test_randomized_part_sends_the_seen_values_to_the_physics_or_to_the_descriptions_only(a1):
    """EnvConfig.randomized_part (`urma eval --randomize-part`): with the joints and control groups
    on and one seed, "physics" writes the same draws into the models as "both" while the
    descriptions show the nominal robot, "descriptions" shows the same descriptions as "both"
    while the models keep the nominal values; an unknown part is refused."""
    import dataclasses

    from urma_cli.env.types import general_columns

    def sample(part=None):
        cfg = _only("control", "joints", envs_per_robot=6) if part else EnvConfig.evaluation(envs_per_robot=6)
        if part:
            cfg = dataclasses.replace(cfg, randomized_part=part)
        with MultiRobotEnv([a1], cfg, seed=5) as env:
            obs = env.reset()
            phys = env.slots[0].phys
            models = phys.models if phys.per_env_models else [phys.model] * 6
            model = np.array([np.concatenate([m.dof_frictionloss[phys.dadr], m.actuator_gainprm[:, 0],
                                              m.actuator_forcerange[:, 1]]) for m in models])
            general = np.asarray(obs.general)[:, general_columns("general_vector")]
            return np.asarray(obs.joint_desc), general, model, env.q_nominal.copy()

    nominal, both, physics, descriptions = sample(), sample("both"), sample("physics"), sample("descriptions")
    assert np.ptp(both[2], axis=0).max() > 0.1 and np.abs(both[0] - nominal[0]).max() > 0.05  # randomised
    for got, desc_like, model_like in ((physics, nominal, both), (descriptions, both, nominal)):
        np.testing.assert_allclose(got[0], desc_like[0], atol=1e-6)   # joint descriptions
        np.testing.assert_allclose(got[1], desc_like[1], atol=1e-6)   # kp, kd, sigma_a, mass, size
        np.testing.assert_allclose(got[2], model_like[2], atol=1e-9)  # friction loss, kp, torque limit
        np.testing.assert_allclose(got[3], model_like[3], atol=1e-9)  # the PD targets' nominal pose
    with pytest.raises(UrmaError, match="randomized_part must be one of both, physics, descriptions"):
        MultiRobotEnv([a1], EnvConfig(envs_per_robot=1, randomized_part="desc"), seed=0)


def test_a_robot_altered_with_replace_reaches_the_env(a1):
    """Robot records are frozen; ``dataclasses.replace`` makes a variant (here kp 40 instead of
    the file's 20) whose values the env reads, and the loaded robot is left as it was."""
    import dataclasses

    with pytest.raises(dataclasses.FrozenInstanceError):
        a1.control.kp = 40.0  # type: ignore[misc]
    stiff = dataclasses.replace(a1, control=dataclasses.replace(a1.control, kp=40.0))
    assert (a1.control.kp, stiff.control.kp, stiff.info is a1.info) == (20.0, 40.0, True)
    for robot, kp in ((stiff, 40.0), (a1, 20.0)):
        with MultiRobotEnv([robot], EnvConfig.evaluation(envs_per_robot=1), seed=0) as env:
            obs = env.reset()
            np.testing.assert_allclose(obs.joint_desc[0, :, KP_COL], kp / 50.0 - 1.0, atol=1e-6)
            np.testing.assert_allclose(obs.general[0, 9], kp / 50.0 - 1.0, atol=1e-6)


def test_observation_noise_rates(a1):
    with MultiRobotEnv([a1], _only("observation_noise", envs_per_robot=32), seed=4) as env:
        env.reset()
        rng = np.random.default_rng(0)
        dq, dqd, dw = [], [], []
        for _ in range(30):
            o = env.step(_random_actions(env, rng)).obs
            dq.append(o.joint_obs[:, :, 0] - (env.q - env.q_nominal))
            dqd.append(o.joint_obs[:, :, 1] / 0.1 - env.qd)
            dw.append(o.general[:, :3] / 0.25 - env.ang_vel)
        dq, dqd, dw = np.concatenate(dq).ravel(), np.concatenate(dqd).ravel(), np.concatenate(dw).ravel()
        for d, amp in ((dq, 0.01), (dqd, 1.5), (dw, 0.2)):
            assert np.abs(d).max() <= amp * 1.001
            assert np.std(d) == pytest.approx(amp / np.sqrt(3), rel=0.08)   # uniform +-amp
            assert abs(np.mean(d)) < 0.05 * amp


def test_randomization_strength_moves_towards_the_nominal_robot(a1):
    """At strength s a sampled parameter is nominal + s * (draw - nominal) (the same draws: the
    deviations halve at s = 0.5, vanish at 0), the per-episode groups' ranges keep their
    midpoint and s times their width, and the env's observation noise follows
    set_randomization_strength."""
    from dataclasses import replace

    from urma_cli.env.randomization import RandomizationSpec, sample_parameters, scaled

    rec = a1.randomization
    assert scaled(rec, 1.0) is rec
    half = scaled(rec, 0.5)
    assert half.initial_state.yaw == pytest.approx((0.5 * rec.initial_state.yaw[0], 0.5 * rec.initial_state.yaw[1]))
    assert half.pushes.probability == pytest.approx(0.5 * rec.pushes.probability)
    assert half.pushes.modes == rec.pushes.modes and half.terrain == rec.terrain and half.joints == rec.joints
    with pytest.raises(ValueError, match="strength"):
        scaled(rec, 1.5)
    with MultiRobotEnv([a1], EnvConfig(envs_per_robot=1, threads=1), seed=0) as env:
        nominal = env.slots[0].table.nominal
    spec = RandomizationSpec.from_robot(a1, EnvConfig())
    off = sample_parameters(None, 64, nominal, replace(spec, active=dict.fromkeys(spec.active, False)))
    draws = {s: sample_parameters(np.random.default_rng(1), 64, nominal, replace(spec, strength=s))
             for s in (1.0, 0.5, 0.0)}
    for key in ("ground_friction", "torque_limit", "friction", "damping", "kp", "strength", "added_mass"):
        np.testing.assert_allclose(draws[0.5][key] - off[key], 0.5 * (draws[1.0][key] - off[key]), atol=1e-12)
        np.testing.assert_allclose(draws[0.0][key], off[key], atol=1e-12)
        assert np.ptp(draws[1.0][key]) > 0
    mid = 0.5 * sum(rec.terrain.contact_stiffness)
    np.testing.assert_allclose(draws[0.0]["contact_stiffness"], mid)
    assert set(draws[1.0]["delay"]) == {0, 1} and set(draws[0.0]["delay"]) == {0}
    amp = rec.observation_noise.joint_velocity
    with MultiRobotEnv([a1], _only("observation_noise", envs_per_robot=16, randomization_strength=0.5), seed=4) as env:
        env.reset()
        rng = np.random.default_rng(0)
        for strength, scale in ((0.5, 0.5), (1.0, 1.0), (0.0, 0.0)):
            env.set_randomization_strength(strength)
            d = np.concatenate([env.step(_random_actions(env, rng)).obs.joint_obs[:, :, 1] / 0.1 - env.qd
                                for _ in range(20)]).ravel()
            assert np.abs(d).max() <= scale * amp * 1.001 + 1e-3
            assert np.std(d) == pytest.approx(scale * amp / np.sqrt(3), rel=0.1, abs=1e-3)


def test_observation_dropout_rate(a1):
    with MultiRobotEnv([a1], _only("observation_dropout", envs_per_robot=32), seed=6) as env:
        env.reset()
        rng = np.random.default_rng(0)
        env.step(_random_actions(env, rng))
        zj, zf = [], []
        for _ in range(40):
            o = env.step(_random_actions(env, rng)).obs
            zj.append((o.joint_obs == 0).all(-1)[o.joint_mask])
            # a dropped foot is all zero; a foot in the air has time > 0, in contact flag 1
            zf.append((o.foot_obs == 0).all(-1)[o.foot_mask])
        assert np.mean(np.concatenate(zj)) == pytest.approx(0.05, abs=0.01)
        assert np.mean(np.concatenate(zf)) == pytest.approx(0.05, abs=0.02)
    with MultiRobotEnv([a1], EnvConfig.evaluation(envs_per_robot=8), seed=6) as env:
        env.reset()
        rng = np.random.default_rng(0)
        env.step(_random_actions(env, rng))
        o = env.step(_random_actions(env, rng)).obs
        assert not (o.joint_obs == 0).all(-1)[o.joint_mask].any()


def test_curriculum_scales_penalties(a1):
    T = float(a1.rewards.curriculum_steps)
    out = {}
    for frac in (0.5, 1.0):
        with MultiRobotEnv([a1], EnvConfig(envs_per_robot=4), seed=9) as env:
            env.set_global_step(frac * T)
            np.testing.assert_allclose(env.curriculum(), frac)
            env.reset()
            rng = np.random.default_rng(2)
            for _ in range(5):
                res = env.step(_random_actions(env, rng))
            out[frac] = res.info["reward_terms"]
    for name in ("z_velocity", "torque", "action_rate", "height", "joint_acc"):
        np.testing.assert_allclose(out[0.5][name], 0.5 * out[1.0][name], rtol=1e-5, atol=1e-9)
    np.testing.assert_allclose(out[0.5]["xy_velocity"], out[1.0]["xy_velocity"])
    assert (out[1.0]["torque"] < 0).all()


def test_curriculum_scale_shortens_the_ramp(a1):
    """EnvConfig.curriculum_scale (the cpu preset's 0.2) multiplies every robot's ramp length T."""
    T = float(a1.rewards.curriculum_steps)
    with MultiRobotEnv([a1], EnvConfig(envs_per_robot=2, curriculum_scale=0.2), seed=9) as env:
        env.set_global_step(0.1 * T)
        np.testing.assert_allclose(env.curriculum(), 0.5)
        env.set_global_step(0.2 * T)
        np.testing.assert_allclose(env.curriculum(), 1.0)


def test_rewards_match_coefficients(a1):
    """With the final coefficients, the reward is max(sum of weighted terms, 0) and terms are
    non-positive penalties / non-negative tracking values as the robot's file says."""
    with MultiRobotEnv([a1], EnvConfig.evaluation(envs_per_robot=4), seed=1) as env:
        env.reset()
        rng = np.random.default_rng(0)
        for _ in range(10):
            res = env.step(_random_actions(env, rng))
            total = sum(res.info["reward_terms"].values())
            np.testing.assert_allclose(res.reward, np.maximum(total, 0.0), rtol=1e-5, atol=1e-7)
        coefs = a1.rewards.coefficients
        for name in ("z_velocity", "torque", "height", "joint_acc", "action_rate"):
            assert (res.info["reward_terms"][name] <= 0).all()
            if coefs[name] > 0:
                assert (res.info["reward_terms"][name] < 0).any(), name


def test_groups_switch_off():
    cfg = EnvConfig.evaluation()
    assert not any(cfg.group_on(g) for g in GROUPS) and not cfg.curriculum
    assert all(EnvConfig().group_on(g) for g in GROUPS)


def test_every_registry_robot_steps_in_one_batch():
    robots = [load_robot(n) for n in robot_names()]
    with MultiRobotEnv(robots, EnvConfig(envs_per_robot=2), seed=0) as env:
        env.set_global_step(10**9)
        obs = env.reset()
        rng = np.random.default_rng(0)
        for _ in range(5):
            res = env.step(_random_actions(env, rng))
        for x in (*res.obs, res.reward):
            assert np.isfinite(x).all()
        for k, r in enumerate(robots):
            rows = env.robot_index == k
            assert obs.joint_mask[rows].sum(1).tolist() == [len(r.joints)] * 2, r.name
            assert obs.foot_mask[rows].sum(1).tolist() == [len(r.feet) if r.info.foot_observations else 0] * 2
            # morphology groups: 0 quadruped, 1 biped/humanoid, 2 hexapod/other
            expect = {"quadruped": 0, "biped": 1, "humanoid": 1}.get(r.morphology, 2)
            assert (obs.morph_group[rows] == expect).all()


def test_truncation_after_episode_steps_gives_final_obs(a1):
    with MultiRobotEnv([a1], EnvConfig.evaluation(envs_per_robot=2, episode_steps=5), seed=0) as env:
        env.reset()
        zero = np.zeros((2, env.J_max), np.float32)
        for _ in range(4):
            res = env.step(zero)
            assert not res.truncated.any() and "final_obs" not in res.info
        res = env.step(zero)
        assert res.truncated.all() and not res.terminated.any()
        np.testing.assert_array_equal(res.info["episode_length"], [5, 5])
        final = res.info["final_obs"]
        assert final.joint_obs.shape == res.obs.joint_obs.shape
        # the new episode starts at the nominal pose (evaluation: no random initial state)
        assert np.abs(res.obs.joint_obs[:, :, 0][res.obs.joint_mask]).max() < 1e-6
        assert np.abs(final.joint_obs[:, :, 0][final.joint_mask]).max() > 1e-4
        assert (env.episode_step == 0).all()


def test_bad_robot_files_raise_one_line_errors(a1, tmp_path):
    import shutil

    from urma_cli.errors import UrmaError
    from urma_cli.yamlio import load_yaml, write_yaml

    folder = tmp_path / "broken_a1"
    shutil.copytree(a1.path, folder)
    info = load_yaml(folder / "robot.yaml")
    info["feet"][0]["geom"] = "no_such_geom"
    write_yaml(folder / "robot.yaml", info)
    with pytest.raises(UrmaError, match="no_such_geom") as e:
        MultiRobotEnv([load_robot(folder)], EnvConfig(envs_per_robot=1))
    assert "model.xml" in str(e.value) and "\n" not in str(e.value)
    info["feet"][0]["geom"] = a1.feet[0].geom
    write_yaml(folder / "robot.yaml", info)
    rnd = load_yaml(folder / "randomization.yaml")
    rnd["terrain"]["friction"] = [2.0, 0.1]
    write_yaml(folder / "randomization.yaml", rnd)
    with pytest.raises(UrmaError, match="terrain.friction") as e:
        MultiRobotEnv([load_robot(folder)], EnvConfig(envs_per_robot=1))
    assert "randomization.yaml" in str(e.value)
