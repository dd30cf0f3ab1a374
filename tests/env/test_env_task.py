"""The env's task math (urma_cli.env.task) on crafted states, against values computed by hand."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from urma_cli.env import task
from urma_cli.registry import REWARD_TERMS

DT = 0.02


def _state(**over):
    """One environment (B=1), 2 joints + 1 padding joint, 4 feet (2 pairs), everything at rest."""
    s = dict(
        lin_vel=np.array([[0.0, 0.0, 0.0]]), ang_vel=np.array([[0.0, 0.0, 0.0]]),
        command=np.array([[0.0, 0.0, 0.0]]), rp=np.array([[0.0, 0.0]]),
        q=np.array([[0.1, -0.2, 0.0]]), q_nominal=np.array([[0.1, -0.2, 0.0]]),
        range_lo=np.array([[-1.0, -1.0, 0.0]]), range_hi=np.array([[1.0, 1.0, 0.0]]),
        qd=np.zeros((1, 3)), qd_prev=np.zeros((1, 3)), tau_sq=np.zeros((1, 3)),
        action=np.zeros((1, 3)), last_action=np.zeros((1, 3)),
        joint_mask=np.array([[True, True, False]]),
        height=np.array([0.3]), nominal_height=np.array([0.3]), n_collisions=np.array([0]),
        contact=np.array([[True, True, True, True]]), air_time_prev=np.zeros((1, 4)),
        foot_mask=np.array([[True, True, True, True]]),
        pair_left=np.array([[0, 2]]), pair_right=np.array([[1, 3]]), pair_mask=np.array([[True, True]]),
        dt=DT,
    )
    s.update(over)
    return s


def terms(**over):
    return {k: float(v[0]) for k, v in task.reward_terms(np, **_state(**over)).items()}


def test_terms_at_rest_are_perfect_tracking_and_only_the_stance_penalty():
    t = terms()
    assert set(t) == set(REWARD_TERMS)
    assert t["xy_velocity"] == pytest.approx(1.0)
    assert t["yaw_rate"] == pytest.approx(1.0)
    for name in REWARD_TERMS[2:]:
        if name != "air_time":
            assert t[name] == pytest.approx(0.0), name
    assert t["air_time"] == pytest.approx(-2.0)    # four feet standing: 0.5 each (SPEC §6)


def test_tracking_terms():
    t = terms(lin_vel=np.array([[0.5, -0.1, 0.3]]), command=np.array([[1.0, 0.2, 0.4]]),
              ang_vel=np.array([[0.0, 0.0, -0.1]]))
    assert t["xy_velocity"] == pytest.approx(math.exp(-(0.25 + 0.09) / 0.25))
    assert t["yaw_rate"] == pytest.approx(math.exp(-(0.5 ** 2) / 0.25))


def test_base_motion_penalties():
    t = terms(lin_vel=np.array([[0.0, 0.0, 0.3]]), ang_vel=np.array([[0.2, -0.4, 1.0]]),
              rp=np.array([[0.1, -0.3]]), height=np.array([0.25]))
    assert t["z_velocity"] == pytest.approx(-0.09)
    assert t["ang_vel_rp"] == pytest.approx(-(0.04 + 0.16))
    assert t["orientation"] == pytest.approx(-(0.01 + 0.09))
    assert t["height"] == pytest.approx(-(0.05 ** 2))


def test_joint_penalties_ignore_padding():
    t = terms(q=np.array([[0.4, 0.95, 7.0]]),           # padding joint value must not count
              qd=np.array([[1.0, -2.0, 5.0]]), qd_prev=np.array([[0.5, -1.0, 0.0]]),
              tau_sq=np.array([[4.0, 9.0, 100.0]]),
              action=np.array([[1.0, 0.5, 3.0]]), last_action=np.array([[0.0, 1.0, 0.0]]))
    assert t["nominal_pose"] == pytest.approx(-(0.3 ** 2 + 1.15 ** 2))
    # range [-1, 1]: 90 % band is [-0.9, 0.9]; 0.95 is outside, 0.4 inside
    assert t["joint_limits"] == pytest.approx(-1.0)
    assert t["joint_acc"] == pytest.approx(-((0.5 / DT) ** 2 + (1.0 / DT) ** 2))
    assert t["torque"] == pytest.approx(-13.0)
    assert t["action_rate"] == pytest.approx(-(1.0 + 0.25))


def test_joint_limit_band_is_centred_on_asymmetric_ranges():
    lo, hi = np.array([[0.0, -3.0, 0.0]]), np.array([[2.0, -1.0, 0.0]])
    # joint 0 range [0, 2]: band [0.1, 1.9]; joint 1 range [-3, -1]: band [-2.9, -1.1]
    assert terms(range_lo=lo, range_hi=hi, q=np.array([[0.05, -2.0, 0.0]]))["joint_limits"] == -1.0
    assert terms(range_lo=lo, range_hi=hi, q=np.array([[1.0, -1.05, 0.0]]))["joint_limits"] == -1.0
    assert terms(range_lo=lo, range_hi=hi, q=np.array([[1.0, -2.0, 0.0]]))["joint_limits"] == 0.0


def test_collisions_air_time_symmetry():
    t = terms(n_collisions=np.array([3]),
              contact=np.array([[True, False, False, False]]),
              air_time_prev=np.array([[0.8, 0.3, 0.1, 0.0]]))
    assert t["collisions"] == -3.0
    # authors' code (SPEC §6): each foot in contact costs 0.5 after its timer is reset to 0,
    # however long it was in the air; feet in the air cost nothing
    assert t["air_time"] == pytest.approx(-0.5)
    # pair (0, 1): 0 touches -> no violation; pair (2, 3): both up -> one
    assert t["symmetry"] == -1.0
    t = terms(contact=np.array([[True, True, True, False]]), air_time_prev=np.array([[0.2, 0.0, 0.4, 0.3]]))
    assert t["air_time"] == pytest.approx(-1.5)
    # standing on four feet costs more than trotting on two: the term pays for stepping
    stand = terms(contact=np.ones((1, 4), bool), air_time_prev=np.zeros((1, 4)))["air_time"]
    trot = terms(contact=np.array([[True, False, False, True]]), air_time_prev=np.zeros((1, 4)))["air_time"]
    assert stand == pytest.approx(-2.0) and trot == pytest.approx(-1.0)


def test_padding_feet_and_pairs_do_not_count():
    t = terms(contact=np.array([[False, False, True, False]]),
              foot_mask=np.array([[True, True, False, False]]),
              air_time_prev=np.array([[0.0, 0.0, 9.0, 0.0]]),
              pair_mask=np.array([[True, False]]))
    assert t["air_time"] == 0.0          # the only contact is on a padding foot
    assert t["symmetry"] == -1.0         # pair (0, 1) both up; pair 2 masked


def test_combine_rewards_weights_curriculum_dt_and_clip():
    B = 2
    raw = {name: np.array([1.0, 1.0]) for name in REWARD_TERMS}
    raw["z_velocity"] = np.array([-2.0, -500.0])
    coef = np.tile(np.arange(1, 15, dtype=float), (B, 1))
    cur = np.array([0.5, 1.0])
    total, wa = task.combine_rewards(np, raw, coef, cur, DT)
    w = {name: wa[:, i] for i, name in enumerate(REWARD_TERMS)}
    assert w["xy_velocity"][0] == pytest.approx(1 * DT)            # tracking: no curriculum
    assert w["yaw_rate"][0] == pytest.approx(2 * DT)
    assert w["z_velocity"][0] == pytest.approx(3 * 0.5 * DT * -2.0)
    assert w["symmetry"][0] == pytest.approx(14 * 0.5 * DT)
    expected0 = sum(w[k][0] for k in REWARD_TERMS)
    assert total[0] == pytest.approx(expected0)
    assert total[1] == 0.0                                          # sum < 0 is clipped
    signed, w_signed = task.combine_rewards(np, raw, coef, cur, DT, clip=False)  # --no-reward-clip
    np.testing.assert_allclose(signed, wa.sum(axis=1))
    assert signed[1] < 0 and signed[0] == pytest.approx(expected0)
    np.testing.assert_array_equal(w_signed, wa)


def test_curriculum_ramp():
    c = task.curriculum_factor(np, np.array([0, 3e6, 6e6, 12e6, 50e6, 7]), np.array([12e6] * 5 + [0]))
    np.testing.assert_allclose(c, [0.0, 0.25, 0.5, 1.0, 1.0, 1.0])


def test_terminations():
    out = task.terminations(np, height_kind=np.array([False, False, True, True]),
                            trunk_contact=np.array([True, False, True, False]),
                            height=np.array([0.01, 0.01, 0.9, 0.3]), min_height=np.array([0.0, 0.0, 0.5, 0.5]))
    np.testing.assert_array_equal(out, [True, False, False, True])
    np.testing.assert_array_equal(task.truncations(np, np.array([999, 1000]), 1000), [False, True])


def test_air_time_update():
    new, prev = task.update_air_time(np, np.array([[True, False]]), np.array([[0.4, 0.4]]), DT)
    np.testing.assert_allclose(new, [[0.0, 0.42]])
    np.testing.assert_allclose(prev, [[0.4, 0.4]])


def test_command_resampling_rate_and_range():
    rng = np.random.default_rng(0)
    B = 200_000
    cmd = np.full((B, 3), 5.0)
    out = task.resample_commands(np, cmd, rng.random(B), rng.random((B, 3)), 0.002)
    changed = (out != 5.0).all(axis=1)
    assert abs(changed.mean() - 0.002) < 0.0006
    assert np.all(np.abs(out[changed]) <= 1.0)


def test_geometry_matches_scipy():
    rng = np.random.default_rng(1)
    q = rng.normal(size=(20, 4))
    q /= np.linalg.norm(q, axis=1, keepdims=True)
    v = rng.normal(size=(20, 3))
    r = Rotation.from_quat(q[:, [1, 2, 3, 0]])
    np.testing.assert_allclose(task.quat_rotate_inverse(np, q, v), r.inv().apply(v), atol=1e-12)
    np.testing.assert_allclose(task.projected_gravity(np, q), r.inv().apply([0.0, 0.0, -1.0]), atol=1e-12)
    np.testing.assert_allclose(task.roll_pitch(np, q), r.as_euler("xyz")[:, :2], atol=1e-9)
    e = rng.uniform(-1, 1, size=(20, 3))
    qq = task.quat_from_euler(np, e[:, 0], e[:, 1], e[:, 2])
    np.testing.assert_allclose(qq, Rotation.from_euler("xyz", e).as_quat()[:, [3, 0, 1, 2]], atol=1e-12)


def test_observation_scaling_and_masks():
    jo = task.joint_observation(np, np.array([[0.3, 1.0]]), np.array([[5.0, 2.0]]), np.array([[0.1, 0.0]]),
                                np.array([[2.0, 4.0]]), np.array([[True, False]]))
    np.testing.assert_allclose(jo, [[[0.2, 0.5, 0.2], [0.0, 0.0, 0.0]]])
    fo = task.foot_observation(np, np.array([[True, False, False]]), np.array([[0.0, 0.3, 4.0]]),
                               np.array([[True, True, False]]))
    np.testing.assert_allclose(fo, [[[1.0, 0.0], [0.0, 0.3], [0.0, 0.0]]])
    g = task.general_observation(np, np.array([[4.0, 0.0, 0.0]]), np.array([[0.5, 0.0, -1.0]]),
                                 np.array([[0.0, 0.0, -1.0]]), np.zeros((1, 7)))
    assert g.shape == (1, 16) and g[0, 0] == 1.0 and g[0, 3] == 0.5 and g[0, 8] == -1.0
    c = task.critic_observation(np, np.array([[0.5, 0.0, 0.0]]), g, np.array([0.15]), np.array([0.3]))
    assert c.shape == (1, 20) and c[0, 0] == 0.5 and c[0, -1] == pytest.approx(-0.5)


def test_task_functions_run_under_jax():
    jnp = pytest.importorskip("jax.numpy")
    s = _state(lin_vel=np.array([[0.5, -0.1, 0.3]]), n_collisions=np.array([2]))
    js = {k: (jnp.asarray(v) if isinstance(v, np.ndarray) else v) for k, v in s.items()}
    a = task.reward_terms(np, **s)
    b = task.reward_terms(jnp, **js)
    for k in a:
        np.testing.assert_allclose(np.asarray(b[k]), a[k], rtol=1e-5, atol=1e-6)


def test_all_task_functions_agree_between_numpy_and_jax():
    jnp = pytest.importorskip("jax.numpy")
    rng = np.random.default_rng(3)
    B, J, F = 5, 4, 3
    q = rng.normal(size=(B, 4))
    q /= np.linalg.norm(q, axis=1, keepdims=True)
    v = rng.normal(size=(B, 3))
    mask = rng.random((B, J)) > 0.3
    fmask = rng.random((B, F)) > 0.3
    contact = rng.random((B, F)) > 0.5
    air = rng.random((B, F))
    cases = [
        (task.quat_rotate_inverse, (q, v)),
        (task.projected_gravity, (q,)),
        (task.roll_pitch, (q,)),
        (task.quat_from_euler, (v[:, 0], v[:, 1], v[:, 2])),
        (task.resample_commands, (v, rng.random(B), rng.random((B, 3)), 0.5)),
        (task.update_air_time, (contact, air, DT)),
        (task.joint_observation, (rng.normal(size=(B, J)), rng.normal(size=(B, J)), rng.normal(size=(B, J)),
                                  rng.normal(size=(B, J)), mask)),
        (task.foot_observation, (contact, air, fmask)),
        (task.general_observation, (v, v, v, rng.normal(size=(B, 7)))),
        (task.critic_observation, (v, rng.normal(size=(B, 16)), rng.random(B), rng.random(B) + 0.1)),
        (task.dropout, (rng.normal(size=(B, J, 3)), rng.random((B, J)), 0.3)),
        (task.curriculum_factor, (rng.random(B) * 10, np.full(B, 5.0))),
        (task.tracking_errors, (v, v[::-1], v * 0.5)),
    ]
    conv = lambda x: jnp.asarray(x) if isinstance(x, np.ndarray) else x  # noqa: E731
    for fn, args in cases:
        a = fn(np, *args)
        b = fn(jnp, *[conv(x) for x in args])
        for x, y in zip(a if isinstance(a, tuple) else (a,), b if isinstance(b, tuple) else (b,)):
            np.testing.assert_allclose(np.asarray(y), x, rtol=1e-5, atol=1e-6, err_msg=fn.__name__)
    terms = {name: rng.normal(size=B) for name in REWARD_TERMS}
    coef = rng.random((B, len(REWARD_TERMS)))
    cur = rng.random(B)
    ra, wa = task.combine_rewards(np, terms, coef, cur, DT)
    rb, wb = task.combine_rewards(jnp, {k: jnp.asarray(x) for k, x in terms.items()}, jnp.asarray(coef),
                                  jnp.asarray(cur), DT)
    np.testing.assert_allclose(np.asarray(rb), ra, rtol=1e-5, atol=1e-7)
    np.testing.assert_allclose(np.asarray(wb), wa, rtol=1e-5, atol=1e-7)
    out = task.terminations(jnp, height_kind=jnp.asarray([True, False]), trunk_contact=jnp.asarray([True, True]),
                            height=jnp.asarray([1.0, 0.0]), min_height=jnp.asarray([0.5, 0.5]))
    np.testing.assert_array_equal(np.asarray(out), [False, True])
