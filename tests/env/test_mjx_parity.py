"""The MJX backend against the CPU backend on a real registry robot (unitree_a1, 2 envs).

Same robot, same initial state (randomisation off: the nominal pose lifted to the floor),
same commands and the same action sequence; the CPU env runs MuJoCo's C engine in float64,
the MJX env runs JAX on the CPU in float32. The model (elliptic friction cones, impratio 100,
condim-6 feet, Newton solver) is the registry's. Measured on this machine over 50 policy steps
(200 physics steps, the robot standing and sagging into its PD stance, feet in contact):

* zero actions:         joint positions agree to ~1.1e-3 rad, trunk position to ~5e-5 m;
* actions 0.5 sin(...): joint positions agree to ~1e-3 rad, trunk position to ~7e-5 m
  (float32 vs float64 differences grow through the contact solver, most in joint velocities).

Tolerances (about 10x the measured worst case, the robot models are still being tuned):
joint positions (and their observations) 1e-2 rad, trunk position 3e-3 m, general
observations 5e-2, rewards 1e-2; foot contact flags must agree. The episode returns (sums of
51 clipped rewards, ~0.1-0.6 here) differed by up to 1.5 % (0.6007 vs 0.6096) with the
sinusoidal actions after the commands became keyed by robot name (env/streams.py): 5 %.

A 51st step truncates both (episodes of 51 steps) and their ``final_obs`` must agree too.

Both run with the rate-limited tracking reward (``reward_command_slew`` 2) and reverse their
commands half-way: the rate-limited copy of the command must agree at every step (the
physics does not depend on it; the rewards do).
"""

from __future__ import annotations

import numpy as np
import pytest

from urma_cli.registry import load_robot, robot_names

ROBOT = "unitree_a1"
STEPS = 50
SLEW = 2.0   # reward_command_slew of both envs (per second; 0.04 per policy step)


def _need(name: str):
    names = robot_names()
    if name not in names:
        pytest.skip(f"robot '{name}' is not in the registry")
    return load_robot(name)


@pytest.fixture(scope="module")
def envs():
    from urma_cli.env import EnvConfig, MultiRobotEnv
    from urma_cli.env.mjx_env import MjxMultiRobotEnv

    robot = _need(ROBOT)
    # episodes of STEPS + 1 steps: the step after the compared ones truncates (final_obs check)
    cfg = EnvConfig.evaluation(envs_per_robot=2, command_resample_prob=0.0, threads=1, episode_steps=STEPS + 1,
                               reward_command_slew=SLEW)
    cpu = MultiRobotEnv([robot], cfg, seed=0)
    mjx = MjxMultiRobotEnv([robot], cfg, seed=0)
    yield cpu, mjx
    cpu.close()
    mjx.close()


def _mjx_q_pos(env):
    tr = env._trunk(env.state.robots)
    return np.asarray(tr["q"]), np.asarray(tr["pos"])


def _run(cpu, mjx, actions):
    """Reset both, align the commands (and the tracking reward's copy of them), step both,
    reversing the commands half-way; returns per-step max differences."""
    import jax.numpy as jnp

    o_cpu = cpu.reset()
    mjx.reset()
    mjx.set_commands(cpu.command)
    n = cpu.cfg.envs_per_robot
    mjx.state = mjx.state._replace(robots=tuple(
        rs._replace(tracked_command=jnp.asarray(cpu.tracked_command[i * n:(i + 1) * n], jnp.float32))
        for i, rs in enumerate(mjx.state.robots)))
    o_mjx = mjx.state.obs
    assert np.abs(o_cpu.joint_obs - np.asarray(o_mjx.joint_obs)).max() < 1e-5
    assert np.abs(o_cpu.general - np.asarray(o_mjx.general)).max() < 1e-5
    rows = []
    for k, a in enumerate(actions):
        if k == len(actions) // 2:
            reversed_ = -cpu.command
            cpu.set_commands(reversed_)
            mjx.set_commands(reversed_)
        r1, r2 = cpu.step(a), mjx.step(a)
        q, pos = _mjx_q_pos(mjx)
        rows.append({
            "q": np.abs(cpu.q - q).max(),
            "pos": np.abs(cpu.trunk_pos - pos).max(),
            "joint_pos_obs": np.abs(r1.obs.joint_obs[..., 0] - r2.obs.joint_obs[..., 0]).max(),
            "general": np.abs(r1.obs.general - r2.obs.general).max(),
            "critic": np.abs(r1.obs.critic_general - r2.obs.critic_general).max(),
            "reward": np.abs(r1.reward - r2.reward).max(),
            "terminated": bool((r1.terminated != r2.terminated).any()),
            "contact_mismatch": float(np.mean(r1.obs.foot_obs[..., 0] != r2.obs.foot_obs[..., 0])),
            "height": float(cpu.trunk_pos[:, 2].min()),
            "moved": float(np.abs(cpu.q - cpu.q_nominal).max()),
            "tracked": float(np.abs(cpu.tracked_command - mjx.tracked_command).max()),
            "lag": float(np.abs(cpu.tracked_command - cpu.command).max()),
        })
    # one more step: both truncate and return the pre-reset observation for bootstrapping
    a = actions[-1]
    r1, r2 = cpu.step(a), mjx.step(a)
    assert r1.truncated.all() and r2.truncated.all()
    f1, f2 = r1.info["final_obs"], r2.info["final_obs"]
    rows[-1]["final_joint_pos_obs"] = np.abs(f1.joint_obs[..., 0] - f2.joint_obs[..., 0]).max()
    rows[-1]["final_general"] = np.abs(f1.general - f2.general).max()
    np.testing.assert_array_equal(r1.info["episode_length"], r2.info["episode_length"])
    np.testing.assert_allclose(r1.info["episode_return"], r2.info["episode_return"], rtol=5e-2, atol=1e-3)
    return rows


def test_zero_actions_match_cpu_over_50_steps(envs):
    cpu, mjx = envs
    J = cpu.J_max
    rows = _run(cpu, mjx, [np.zeros((2, J), np.float32)] * STEPS)
    worst = {k: max(r[k] for r in rows) for k in ("q", "pos", "joint_pos_obs", "general", "critic", "reward")}
    print("zero actions, worst differences:", {k: float(v) for k, v in worst.items()})
    assert worst["q"] < 1e-2, worst
    assert worst["pos"] < 3e-3, worst
    assert worst["joint_pos_obs"] < 1e-2, worst
    assert worst["general"] < 5e-2, worst
    assert worst["reward"] < 1e-2, worst
    assert max(r["tracked"] for r in rows) < 1e-6            # the rate-limited command, float32 vs 64
    assert rows[STEPS // 2 - 1]["lag"] == 0 and rows[STEPS // 2]["lag"] > 0.5   # it lags after the reversal
    assert rows[-1]["final_joint_pos_obs"] < 1e-2 and rows[-1]["final_general"] < 5e-2, rows[-1]
    assert not any(r["terminated"] for r in rows)
    assert all(r["contact_mismatch"] == 0.0 for r in rows), [r["contact_mismatch"] for r in rows]
    # the robot really is standing on its feet (not a trivially frozen state)
    assert min(r["height"] for r in rows) > 0.1
    assert max(r["moved"] for r in rows) > 1e-3  # it sagged into its PD stance


def test_sinusoidal_actions_match_cpu_over_50_steps(envs):
    cpu, mjx = envs
    J = cpu.J_max
    phase = np.random.default_rng(0).uniform(0, 2 * np.pi, size=(2, J))
    actions = [(0.5 * np.sin(0.2 * k + phase)).astype(np.float32) for k in range(STEPS)]
    rows = _run(cpu, mjx, actions)
    worst_q = max(r["q"] for r in rows)
    worst_pos = max(r["pos"] for r in rows)
    print("sinusoidal actions, worst differences:", {"q": float(worst_q), "pos": float(worst_pos),
          "contact_mismatch": float(np.mean([r["contact_mismatch"] for r in rows]))})
    assert worst_q < 1e-2, [round(float(r["q"]), 5) for r in rows]
    assert worst_pos < 3e-3, [round(float(r["pos"]), 5) for r in rows]
    assert max(r["joint_pos_obs"] for r in rows) < 1e-2
    assert rows[-1]["final_joint_pos_obs"] < 1e-2, rows[-1]
    assert not any(r["terminated"] for r in rows)
    assert np.mean([r["contact_mismatch"] for r in rows]) < 0.05
    # the actions moved the joints well beyond the tolerance
    assert max(r["moved"] for r in rows) > 0.05


def test_randomised_model_fields_are_batched():
    """With randomisation on, the MJX model's randomised leaves carry a per-bank-entry axis
    holding the CPU sampler's values (gains, damping, armature, friction loss, ground
    friction, trunk mass, gravity), and the descriptions differ between entries."""
    import jax

    from urma_cli.env import EnvConfig
    from urma_cli.env.mjx_env import MjxConfig, MjxMultiRobotEnv

    robot = _need(ROBOT)
    env = MjxMultiRobotEnv([robot], EnvConfig(envs_per_robot=2), seed=1, mjx_cfg=MjxConfig(bank_size=8))
    part = env.parts[0]
    fb = part.field_bank
    for name in ("actuator_gainprm", "actuator_biasprm", "dof_damping", "dof_armature", "dof_frictionloss",
                 "geom_friction", "body_mass", "opt.gravity"):
        assert name in fb, sorted(fb)
        assert fb[name].shape[0] == 8
        v = np.asarray(fb[name])
        assert np.ptp(v, axis=0).max() > 0, name
    g = np.asarray(fb["opt.gravity"])[:, 2]
    assert (-g >= 8.81 - 1e-4).all() and (-g <= 10.81 + 1e-4).all()
    kp = np.asarray(fb["actuator_gainprm"])[:, part.act_ids, 0]
    assert np.all(kp > 0)
    desc = np.asarray(part.bank["joint_desc"])
    assert np.ptp(desc, axis=0).max() > 0
    # the batched leaves are what the vmapped model sees: one env's model equals its bank entry
    fields = {k: v[1] for k, v in fb.items()}
    m1 = part.mx.tree_replace(fields)
    np.testing.assert_allclose(np.asarray(m1.dof_damping), np.asarray(fb["dof_damping"][1]))
    assert jax.tree_util.tree_structure(m1) == jax.tree_util.tree_structure(part.mx)
