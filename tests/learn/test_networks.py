"""URMA masking/permutation properties and parameter budgets of the architectures (SPEC §4)."""

from __future__ import annotations

import jax
import jax.numpy as jnp
import numpy as np
import pytest

from urma_cli.learn.networks import ARCHS, ActorCritic, NetworkConfig, make_network, policy_param_count
from urma_cli.learn.synthetic import synthetic_observation

_CACHE: dict = {}


def _init(net, obs, seed=0):
    """Initialised parameters, cached per network and parameter shapes (initialising is the slow
    part on CPU: every initializer compiles; applying eagerly is fast)."""
    shapes = jax.tree_util.tree_map(lambda x: x.shape, jax.eval_shape(net.init, jax.random.key(seed), obs))
    k = (net, seed, str(shapes))
    if k not in _CACHE:
        _CACHE[k] = jax.jit(net.init)(jax.random.key(seed), obs)
    return _CACHE[k]


def _apply(net, params, obs):
    return net.apply(params, obs)


def _pad(obs, j_max, f_max):
    """Same robots with extra padding joints/feet holding garbage (masked out)."""
    B, J = obs.joint_mask.shape
    F = obs.foot_mask.shape[1]
    rng = np.random.default_rng(5)

    def grow(x, n_new, axis_len):
        extra = rng.normal(size=(B, n_new) + x.shape[2:]).astype(x.dtype) * 7.0 if x.dtype != np.bool_ else \
            np.zeros((B, n_new), bool)
        return np.concatenate([x, extra], axis=1)

    return obs._replace(
        joint_obs=grow(obs.joint_obs, j_max - J, J), joint_desc=grow(obs.joint_desc, j_max - J, J),
        joint_mask=grow(obs.joint_mask, j_max - J, J), foot_obs=grow(obs.foot_obs, f_max - F, F),
        foot_desc=grow(obs.foot_desc, f_max - F, F), foot_mask=grow(obs.foot_mask, f_max - F, F))


def _urma(j_max: int, contrast: bool):
    return ActorCritic(NetworkConfig(arch="urma", desc_contrast=contrast), j_max=j_max, num_robots=1)


@pytest.mark.parametrize("contrast", [False, True], ids=["paper", "desc_contrast"])
def test_urma_output_unchanged_by_padding(contrast):
    obs = synthetic_observation(6, 12, 4, joints=[12, 12, 8, 10, 12, 5], feet=[4, 4, 2, 4, 0, 3])
    net12 = _urma(12, contrast)
    params = _init(net12, obs)
    mean, log_std, value, temps = _apply(net12, params, obs)
    padded = _pad(obs, 24, 6)
    mean_p, log_std_p, value_p, _ = _apply(_urma(24, contrast), params, padded)
    real = np.asarray(obs.joint_mask)
    np.testing.assert_allclose(np.asarray(mean_p)[:, :12][real], np.asarray(mean)[real], rtol=1e-5, atol=1e-5)
    np.testing.assert_allclose(np.asarray(log_std_p)[:, :12][real], np.asarray(log_std)[real], rtol=1e-5, atol=1e-6)
    np.testing.assert_allclose(np.asarray(value_p), np.asarray(value), rtol=1e-5, atol=1e-5)
    # garbage in the padding slots of the 12-joint batch itself changes nothing either
    garbage = obs._replace(joint_obs=np.where(obs.joint_mask[..., None], obs.joint_obs, 9.0).astype(np.float32),
                           joint_desc=np.where(obs.joint_mask[..., None], obs.joint_desc, -3.0).astype(np.float32))
    mean_g, _, value_g, _ = _apply(net12, params, garbage)
    np.testing.assert_allclose(np.asarray(mean_g)[real], np.asarray(mean)[real], rtol=1e-5, atol=1e-5)
    np.testing.assert_allclose(np.asarray(value_g), np.asarray(value), rtol=1e-5, atol=1e-5)


def test_urma_joint_permutation_permutes_actions():
    obs = synthetic_observation(4, 12, 4, joints=[12, 12, 9, 12], seed=3)
    net = make_network("urma", 12, 1)
    params = _init(net, obs)
    # train a little so that the network is not at its symmetric init (log-std kernel is zero)
    rng = np.random.default_rng(2)
    params = jax.tree_util.tree_map(lambda x: np.asarray(x) + 0.05 * rng.normal(size=x.shape).astype(np.float32)
                                    if x.ndim else x, params)
    perm = np.random.default_rng(0).permutation(12)
    p_obs = obs._replace(joint_obs=obs.joint_obs[:, perm], joint_desc=obs.joint_desc[:, perm],
                         joint_mask=obs.joint_mask[:, perm])
    mean, log_std, value, _ = _apply(net, params, obs)
    mean_p, log_std_p, value_p, _ = _apply(net, params, p_obs)
    m = np.asarray(p_obs.joint_mask)
    np.testing.assert_allclose(np.asarray(mean_p)[m], np.asarray(mean)[:, perm][m], rtol=1e-4, atol=1e-5)
    np.testing.assert_allclose(np.asarray(log_std_p)[m], np.asarray(log_std)[:, perm][m], rtol=1e-4, atol=1e-6)
    np.testing.assert_allclose(np.asarray(value_p), np.asarray(value), rtol=1e-4, atol=1e-5)
    # and the actions really depend on the joint: not all the same
    assert np.std(np.asarray(mean)[0]) > 1e-4


def test_urma_initial_std_temperature_and_clipping():
    obs = synthetic_observation(3, 12, 4)
    net = make_network("urma", 12, 1)
    params = _init(net, obs)
    mean, log_std, value, temps = _apply(net, params, obs)
    # the authors' initialisation (SPEC §4): log-std Dense orthogonal 0.1, bias log 1.0, so the
    # std starts near 1; the mean's last layer orthogonal 0.01, so the means start near 0
    m = np.asarray(obs.joint_mask)
    std = np.exp(np.asarray(log_std))[m]
    assert abs(np.log(std).mean()) < 0.1 and 0.6 < std.min() and std.max() < 1.6
    assert np.abs(np.asarray(mean)[m]).max() < 0.1
    np.testing.assert_allclose(np.asarray(params["params"]["actor"]["log_std"]["bias"]), 0.0)
    np.testing.assert_allclose(np.asarray(temps), 1.0 + 0.015, rtol=1e-6)
    # a huge output bias is clipped to ±10, a huge log-std to log 2
    p = jax.tree_util.tree_map(lambda x: x, params)
    p["params"]["actor"]["mean_out"]["bias"] = jnp.array([1e3])
    p["params"]["actor"]["log_std"]["bias"] = jnp.array([50.0])
    mean, log_std, _, _ = _apply(net, p, obs)
    np.testing.assert_allclose(np.asarray(mean), 10.0)
    np.testing.assert_allclose(np.exp(np.asarray(log_std)), 2.0, rtol=1e-5)


def test_description_table_gives_the_same_outputs_and_gradients():
    """Networks fed a table of distinct descriptions + row index equal the per-sample ones."""
    from urma_cli.learn.descriptions import description_table

    one = synthetic_observation(3, 12, 4, joints=[12, 10, 12], feet=[4, 4, 2], num_robots=2)
    rep = np.array([0, 1, 2, 1, 0, 0, 2, 1])  # 8 samples, 3 distinct descriptions
    obs = jax.tree_util.tree_map(lambda x: x[rep], one)
    obs = obs._replace(joint_obs=synthetic_observation(8, 12, 4, seed=5).joint_obs * obs.joint_mask[..., None])
    index, jt, ft = description_table(obs.joint_desc, obs.foot_desc)
    assert jt.shape[0] == 8 and len(set(index.tolist())) == 3  # rows bucketed to >= 8
    np.testing.assert_array_equal(jt[index], obs.joint_desc)
    np.testing.assert_array_equal(ft[index], obs.foot_desc)
    for net in (make_network("urma", 12, 2), make_network("single", 12, 2),
                ActorCritic(NetworkConfig(arch="urma", desc_contrast=True), j_max=12, num_robots=2)):
        params = _init(net, obs)
        tabled, idx = obs._replace(joint_desc=jt, foot_desc=ft), index
        full = net.apply(params, obs)
        fast = net.apply(params, tabled, idx)
        for a, b in zip(full[:3], fast[:3]):
            np.testing.assert_allclose(np.asarray(a), np.asarray(b), rtol=1e-5, atol=1e-6)

        def loss(p, o, i=None, net=net):
            mean, log_std, value, _ = net.apply(p, o, i)
            return jnp.sum(jnp.where(o.joint_mask, mean * 1.3 + log_std, 0.0)) + jnp.sum(value)

        g_full = jax.grad(loss)(params, obs)
        g_fast = jax.grad(loss)(params, tabled, idx)
        for a, b in zip(jax.tree_util.tree_leaves(g_full), jax.tree_util.tree_leaves(g_fast)):
            np.testing.assert_allclose(np.asarray(a), np.asarray(b), rtol=1e-4, atol=1e-5)


def test_per_robot_advantage_normalisation():
    from urma_cli.learn.ppo import normalize_advantages

    adv = jnp.array([1.0, 3.0, 100.0, 300.0, 200.0])
    rid = jnp.array([0, 0, 1, 1, 1])
    out = np.asarray(normalize_advantages(adv, rid, 2))
    np.testing.assert_allclose(out[:2], [-1.0, 1.0], atol=1e-6)  # robot 0 on its own scale
    np.testing.assert_allclose(out[2:], np.array([-1.0, 1.0, 0.0]) * np.sqrt(1.5), atol=1e-5)
    whole = np.asarray(normalize_advantages(adv, rid, 1))
    np.testing.assert_allclose(whole.mean(), 0.0, atol=1e-6)
    assert abs(whole[0] - whole[1]) < 0.1  # over the batch robot 0's difference vanishes


def test_layer_norm_switch_removes_layer_norms():
    obs = synthetic_observation(2, 12, 4)
    with_ln = ActorCritic(NetworkConfig(arch="urma", layer_norm=True), j_max=12, num_robots=1)
    no_ln = ActorCritic(NetworkConfig(arch="urma", layer_norm=False), j_max=12, num_robots=1)
    names = lambda p: {"/".join(str(k.key) for k in path) for path, _ in jax.tree_util.tree_leaves_with_path(p)}  # noqa: E731
    a = names(jax.eval_shape(with_ln.init, jax.random.key(0), obs))
    b = names(jax.eval_shape(no_ln.init, jax.random.key(0), obs))
    assert any("_ln" in n for n in a) and not any("_ln" in n for n in b)


@pytest.mark.parametrize("arch", ["urma", "multi_head", "padding"])
def test_paper_parameter_budget(arch):
    """Paper table 4: 430k ± 10k policy parameters for every architecture, at the paper's
    dimensions (Talos 24 joints, hexapod 6 feet, 16 training robots)."""
    obs = synthetic_observation(2, 24, 6, num_robots=16)
    params = jax.eval_shape(lambda: make_network(arch, 24, 16).init(jax.random.key(0), obs))
    n = policy_param_count(params)
    assert 420_000 <= n <= 440_000, n
    if arch == "urma":
        # URMA's count does not depend on the number of joints or robots (one set of weights for all)
        small = jax.eval_shape(lambda: make_network(arch, 8, 1).init(jax.random.key(0),
                                                                      synthetic_observation(2, 8, 2)))
        assert policy_param_count(small) == n


def test_multi_head_routes_by_morphology_group():
    obs = synthetic_observation(6, 24, 6, num_robots=16)
    net = make_network("multi_head", 24, 16)
    params = _init(net, obs)
    mean, _, value, _ = _apply(net, params, obs)
    # the same observation through another group's head gives another action
    other = obs._replace(morph_group=(obs.morph_group + 1) % 3)
    mean_o, _, value_o, _ = _apply(net, params, other)
    assert not np.allclose(np.asarray(mean), np.asarray(mean_o))
    # zeroing a group's encoder kernel changes only that group's rows
    p = jax.tree_util.tree_map(lambda x: x, params)
    p["params"]["actor"]["enc_0"]["kernel"] = jnp.zeros_like(p["params"]["actor"]["enc_0"]["kernel"])
    mean_z, _, _, _ = _apply(net, p, obs)
    g = np.asarray(obs.morph_group)
    assert not np.allclose(np.asarray(mean_z)[g == 0], np.asarray(mean)[g == 0])
    np.testing.assert_allclose(np.asarray(mean_z)[g != 0], np.asarray(mean)[g != 0], rtol=1e-6)


def test_padding_baseline_sees_robot_id():
    obs = synthetic_observation(4, 24, 6, num_robots=16)
    net = make_network("padding", 24, 16)
    params = _init(net, obs)
    mean, _, _, _ = _apply(net, params, obs)
    mean2, _, _, _ = _apply(net, params, obs._replace(robot_id=(obs.robot_id + 5) % 16))
    assert not np.allclose(np.asarray(mean), np.asarray(mean2))


@pytest.mark.parametrize("arch", ARCHS)
def test_all_archs_shapes_and_finite(arch):
    obs = synthetic_observation(5, 24, 6, joints=[13, 12, 24, 8, 13], num_robots=16)
    net = make_network(arch, 24, 16)
    params = _init(net, obs)
    mean, log_std, value, temps = _apply(net, params, obs)
    assert mean.shape == (5, 24) and log_std.shape == (5, 24) and value.shape == (5,)
    assert np.isfinite(np.asarray(mean)).all() and np.isfinite(np.asarray(value)).all()
    assert temps.shape == ((2,) if arch == "urma" else (0,))


@pytest.mark.parametrize("arch", ["multi_head", "padding"])
def test_baselines_sized_to_urma_budget_for_any_robot_set(arch):
    """The baselines' first width follows the robot set (J_max, F_max, robots) so that they keep
    URMA's parameter budget, e.g. with a 29-joint humanoid in the set."""
    from urma_cli.learn.networks import URMA_POLICY_PARAMS, budget_config

    for j_max, f_max, n in ((29, 6, 16), (12, 4, 2)):
        obs = synthetic_observation(2, j_max, f_max, num_robots=n)
        cfg = budget_config(NetworkConfig(arch=arch), obs, j_max, n)
        net = ActorCritic(cfg, j_max=j_max, num_robots=n)
        count = policy_param_count(jax.eval_shape(net.init, jax.random.key(0), obs))
        assert abs(count - URMA_POLICY_PARAMS) <= 10_000, (j_max, count)


@pytest.mark.parametrize("arch", ["urma", "single", "padding"])
def test_actor_lin_vel_reads_the_trunk_velocity_only_when_asked(arch):
    """``--actor-lin-vel``: the actor reads the critic's lin_vel columns (and no other critic-only
    value); without it, the paper's actor does not see the velocity at all."""
    from urma_cli.env.types import critic_columns

    obs = synthetic_observation(3, 12, 4, seed=4)
    cg = np.asarray(obs.critic_general).copy()
    faster = cg.copy()
    faster[:, critic_columns("lin_vel")] += 0.7
    higher = cg.copy()
    higher[:, critic_columns("height")] += 0.3
    for lin_vel in (False, True):
        net = ActorCritic(NetworkConfig(arch=arch, actor_lin_vel=lin_vel), j_max=12, num_robots=1)
        params = _init(net, obs)
        mean = np.asarray(net.apply(params, obs, method="policy")[0])
        moved = np.asarray(net.apply(params, obs._replace(critic_general=faster), method="policy")[0])
        raised = np.asarray(net.apply(params, obs._replace(critic_general=higher), method="policy")[0])
        np.testing.assert_array_equal(raised, mean)
        if lin_vel:
            assert np.abs(moved - mean).max() > 1e-6
        else:
            np.testing.assert_array_equal(moved, mean)
    # three more inputs to the actor's first Dense, nothing else
    off = ActorCritic(NetworkConfig(arch=arch), j_max=12, num_robots=1)
    first = {"urma": off.cfg.core[0], "single": off.cfg.single_core[0], "padding": off.cfg.padding_core[0]}[arch]
    assert policy_param_count(_init(net, obs)) - policy_param_count(_init(off, obs)) == 3 * first
