"""Scaffolding of control / rewards / randomisation / termination from similar robots."""

from __future__ import annotations

import math

import pytest

from urma_cli.errors import UrmaError
from urma_cli.onboarding import scaffold as sc
from urma_cli.paths import templates_dir
from urma_cli.registry import MORPHOLOGIES, REWARD_TERMS, load_robot, robot_names
from urma_cli.yamlio import dump_yaml, load_yaml, write_yaml

PAPER = load_yaml(templates_dir() / "paper_robots.yaml")["robots"]
PAPER_16 = [n for n, r in PAPER.items() if r["source"] == "paper"]


def features(name, row=None, **over):
    row = PAPER[row or name]
    f = {"name": name, "morphology": row["morphology"], "joints": row["joints"], "mass": row["mass"],
         "size": list(row["size"]), "nominal_height": 0.8 * row["size"][2]}
    f.update(over)
    return f


def test_paper_table_is_complete():
    assert len(PAPER_16) == 16 and "honey_badger" in PAPER and PAPER["honey_badger"]["source"] == "chosen"
    for name, r in PAPER.items():
        assert r["morphology"] in MORPHOLOGIES and list(r["rewards"]) == list(REWARD_TERMS), name
        assert len(r["size"]) == 3 and isinstance(r["curriculum_steps"], int)
    # SPEC §6 quotes the A1 row of table 3
    a1 = PAPER["unitree_a1"]
    assert list(a1["rewards"].values()) == [2.0, 1.0, 2.0, 0.05, 0.2, 0.0, 10.0, 2.5e-7, 2e-4, 0.01, 30.0, 1.0,
                                            0.1, 0.5]
    assert a1["curriculum_steps"] == 12_000_000
    assert (PAPER["talos"]["joints"], PAPER["talos"]["mass"], PAPER["talos"]["curriculum_steps"]) == (
        24, 93.3, 80_000_000)
    assert PAPER["op3"]["rewards"]["joint_acc"] == 1.2e-6 and PAPER["nao_v5"]["rewards"]["nominal_pose"] == 0.15
    assert PAPER["silver_badger"]["joints"] == 13 and PAPER["honey_badger"]["joints"] == 12


@pytest.mark.parametrize("name", list(PAPER))
def test_paper_robots_get_the_paper_numbers(name):
    row = PAPER[name]
    # the features a model gives never match the table exactly: the name decides
    res = sc.scaffold(features(name, mass=row["mass"] * 1.07))
    assert (res.chosen, res.distance, res.scaled) == (name, 0.0, {})
    assert res.control == {"kp": row["kp"], "kd": row["kd"], "sigma_a": row["sigma_a"]}
    assert res.rewards["coefficients"] == row["rewards"]
    assert list(res.rewards["coefficients"]) == list(REWARD_TERMS)
    assert res.rewards["curriculum_steps"] == row["curriculum_steps"]
    assert res.rewards["scaffolded_from"] == name


def test_small_quadruped_scaffolds_from_a_small_quadruped():
    for f in (features("my_go2", "unitree_go2"),
              features("my_dog", "unitree_go2", mass=13.8, size=[0.70, 0.41, 0.46])):
        res = sc.scaffold(f)
        assert res.chosen in {"unitree_go2", "unitree_go1", "unitree_a1"}, res.chosen
        assert 0.0 <= res.distance < 0.5
        assert 15.0 <= res.control["kp"] <= 25.0 and res.termination == {"kind": "trunk_contact"}
        assert set(res.scaled) == {"kp", "kd", "joint_acc", "torque"}
    # the renamed Go2 has the Go2's features: distance 0, factors 1, the Go2's numbers
    res = sc.scaffold(features("my_go2", "unitree_go2"))
    assert res.chosen == "unitree_go2" and res.distance == 0.0
    assert res.control == {"kp": 20.0, "kd": 0.5, "sigma_a": 0.3}
    assert all(v == 1.0 for v in res.scaled.values())


def test_like_forces_the_source():
    f = features("my_go2", "unitree_go2")
    res = sc.scaffold(f, like="anymal_c")
    assert res.chosen == "anymal_c" and res.rewards["scaffolded_from"] == "anymal_c"
    assert res.rewards["curriculum_steps"] == PAPER["anymal_c"]["curriculum_steps"]
    assert res.control["kp"] < 80.0 and res.control["sigma_a"] == 0.5  # lighter robot, softer gains
    assert res.distance > 0
    assert sc.scaffold(f, like="cassie").chosen == "cassie"  # any morphology, if asked for
    with pytest.raises(UrmaError, match="unknown robot 'no_such_robot'"):
        sc.scaffold(f, like="no_such_robot")
    # like= the robot itself: the paper's numbers
    assert sc.scaffold(features("unitree_a1"), like="unitree_a1").scaled == {}


@pytest.mark.parametrize("morph", MORPHOLOGIES)
def test_a_different_morphology_never_wins(morph):
    """Whatever the joint count, mass and size, a robot of the same morphology is chosen
    when one exists; otherwise biped and humanoid prefer each other."""
    candidates = sc.known_robots(exclude="probe")  # the paper's robots and the registry's
    known = {k.morphology for k in candidates.values()}
    for row in PAPER:
        res = sc.scaffold(features("probe", row, morphology=morph))
        got = candidates[res.chosen].morphology
        if morph in known:
            assert got == morph, (row, res.chosen)
        elif morph == "other":
            assert res.distance >= sc.MORPHOLOGY_PENALTY
    # two-legged preference: with Cassie's features a humanoid still picks a humanoid
    assert candidates[sc.scaffold(features("probe", "cassie", morphology="humanoid")).chosen].morphology == "humanoid"


def test_ranking_is_deterministic_and_sorted():
    f = features("probe", "unitree_a1", mass=20.0)
    r1, r2 = sc.rank(f), sc.rank(f)
    assert r1 == r2 and [d for _, d in r1] == sorted(d for _, d in r1)
    assert sc.scaffold(f) == sc.scaffold(f)


def test_scaling_is_monotone_in_mass():
    masses = [1.0, 3.0, 6.0, 10.0, 12.5, 16.0, 25.0, 40.0, 80.0]
    results = [sc.scaffold(features("probe", "unitree_a1", mass=m), like="unitree_a1") for m in masses]
    kp = [r.control["kp"] for r in results]
    kd = [r.control["kd"] for r in results]
    tau = [r.rewards["coefficients"]["torque"] for r in results]
    assert kp == sorted(kp) and kd == sorted(kd) and tau == sorted(tau, reverse=True)
    assert kp[0] < 20.0 < kp[-1] and tau[0] > 2e-4 > tau[-1]
    assert results[masses.index(12.5)].control["kp"] == pytest.approx(20.0)  # A1's own mass
    assert all(r.control["sigma_a"] == 0.25 for r in results)
    # clipped to the documented bounds
    lo, hi = sc.GAIN_FACTOR_BOUNDS
    assert all(20.0 * lo - 1e-9 <= k <= 20.0 * hi + 1e-9 for k in kp)
    # joint_acc follows the joint count only
    r = sc.scaffold(features("probe", "unitree_a1", joints=24), like="unitree_a1")
    assert r.rewards["coefficients"]["joint_acc"] == pytest.approx(2.5e-7 / 2)
    # the other coefficients are copied
    for t in REWARD_TERMS:
        if t not in ("joint_acc", "torque"):
            assert r.rewards["coefficients"][t] == PAPER["unitree_a1"]["rewards"][t]


def test_termination_and_templates():
    hum = sc.scaffold(features("probe", "unitree_h1", nominal_height=1.0))
    ratio = load_yaml(templates_dir() / "humanoid.yaml")["termination"]["min_height_ratio"]
    assert hum.termination == {"kind": "height", "min_height": pytest.approx(ratio * 1.0)}
    assert sc.scaffold(features("probe", "hexapod")).termination == {"kind": "trunk_contact"}
    assert sc.scaffold(features("probe", "cassie", nominal_height=0.9)).termination["min_height"] == pytest.approx(
        load_yaml(templates_dir() / "biped.yaml")["termination"]["min_height_ratio"] * 0.9)
    rand = {m: load_yaml(templates_dir() / f"{m}.yaml")["randomization"] for m in MORPHOLOGIES}
    r = rand["quadruped"]
    assert all(rand[m] == r for m in MORPHOLOGIES)
    assert r["resample_probability"] == 0.002
    for group in ("terrain", "trunk", "feet", "joints", "control", "control_unseen", "delay", "pushes",
                  "initial_state", "observation_noise", "observation_dropout"):
        assert r[group]["enabled"] is True, group
    assert r["terrain"]["friction"] == [0.001, 2.0] and r["terrain"]["gravity"] == [8.81, 10.81]
    assert r["terrain"]["contact_stiffness"] == [500.0, 1500.0] and r["terrain"]["contact_damping"] == [30.0, 130.0]
    assert r["trunk"]["added_mass"] == [-0.8, 0.8] and r["control_unseen"]["trunk_mass_scale"] == [0.75, 1.25]
    assert r["joints"]["armature"] == [0.009, 0.02] and r["joints"]["torque_limit_scale"] == [0.5, 1.5]
    assert r["control"]["kp_offset"] == [-3.0, 3.0] and r["delay"]["action_delay_steps"] == [0, 1]
    assert r["initial_state"]["roll_pitch"][1] == pytest.approx(math.pi / 16, abs=1e-5)
    assert r["observation_noise"]["joint_velocity"] == 1.5 and r["observation_dropout"]["joint_probability"] == 0.05
    # the result is YAML-safe and the randomisation is a copy (callers may edit it)
    res = sc.scaffold(features("probe", "unitree_a1"))
    dump_yaml(res.files())
    res.randomization["terrain"]["friction"][0] = 9.0
    assert sc.scaffold(features("probe", "unitree_a1")).randomization["terrain"]["friction"][0] == 0.001


def test_bad_input_is_a_user_error():
    with pytest.raises(UrmaError, match="unknown morphology"):
        sc.scaffold(features("probe", "unitree_a1", morphology="snake"))
    with pytest.raises(UrmaError, match="mass > 0"):
        sc.scaffold(features("probe", "unitree_a1", mass=0.0))
    with pytest.raises(UrmaError, match="needs name"):
        sc.scaffold({"name": "probe"})


def _write_robot(root, name, morphology, joints, mass, size, kp):
    """A minimal robot folder that passes load_robot's validation (urma_cli/robot_schema.py)."""
    d = root / name
    d.mkdir()
    names = [f"j{i}" for i in range(joints)]
    (d / "model.xml").write_text(
        "<mujoco><worldbody><body name='trunk'><freejoint/>"
        + "".join(f"<joint name='{j}' axis='0 1 0'/>" for j in names)
        + "</body></worldbody><actuator>" + "".join(f"<position name='{j}' joint='{j}'/>" for j in names)
        + "</actuator></mujoco>\n")
    write_yaml(d / "robot.yaml", {"name": name, "morphology": morphology, "joints": names, "trunk": "trunk",
                                  "nominal_pose": {j: 0.0 for j in names}, "nominal_height": 0.1})
    joint = {"position": [0.0, 0.0, 0.0], "axis": [0.0, 1.0, 0.0], "child_joints": 0, "nominal": 0.0,
             "torque_limit": 1.0, "velocity_limit": 1.0, "damping": 0.0, "armature": 0.0, "stiffness": 0.0,
             "friction": 0.0, "range": [-1.0, 1.0]}
    write_yaml(d / "description.yaml", {"mass": mass, "size": size, "bbox": {"min": [0, 0, 0], "max": size},
                                        "joints": [{"name": j, **joint} for j in names]})
    res = sc.scaffold({"name": name, "morphology": morphology, "joints": joints, "mass": mass, "size": size},
                      like="bittle")
    write_yaml(d / "control.yaml", {**res.control, "kp": kp})
    write_yaml(d / "rewards.yaml", res.rewards)
    write_yaml(d / "randomization.yaml", res.randomization)


def test_registry_robots_are_candidates(tmp_path, monkeypatch):
    monkeypatch.setenv("URMA_ROBOT_PATH", str(tmp_path))
    _write_robot(tmp_path, "tiny_quad", "quadruped", 8, 0.3, [0.2, 0.13, 0.13], kp=11.0)
    (tmp_path / "broken").mkdir()
    (tmp_path / "broken" / "robot.yaml").write_text("name: broken\n")  # skipped, not fatal
    assert "tiny_quad" in sc.known_robots()
    res = sc.scaffold({"name": "tiny_quad_2", "morphology": "quadruped", "joints": 8, "mass": 0.3,
                       "size": [0.2, 0.13, 0.13]})
    assert res.chosen == "tiny_quad" and res.distance == 0.0 and res.control["kp"] == 11.0
    # a robot is never its own source
    again = sc.scaffold({"name": "tiny_quad", "morphology": "quadruped", "joints": 8, "mass": 0.3,
                         "size": [0.2, 0.13, 0.13]})
    assert again.chosen == "bittle"
    assert sc.scaffold(features("probe", "bittle"), like="tiny_quad").chosen == "tiny_quad"


def test_registry_robots_of_the_paper_keep_the_paper_numbers():
    names = [n for n in robot_names() if n in PAPER]
    if not names:
        pytest.skip("no paper robot in the registry yet")
    for n in names:
        r = load_robot(n)
        res = sc.scaffold({"name": n, "morphology": r.morphology, "joints": len(r.joints), "mass": r.mass,
                           "size": r.size, "nominal_height": r.info.nominal_height})
        assert res.control == {k: PAPER[n][k] for k in ("kp", "kd", "sigma_a")}
        assert res.rewards["coefficients"] == PAPER[n]["rewards"]


def test_gravity_floor_rule():
    assert sc.gravity_kp_floor(30.0) == pytest.approx(30.0 / sc.SAG_MAX)
    ctl = {"kp": 50.0, "kd": 1.25, "sigma_a": 0.5}
    raised, f = sc.apply_gravity_floor(ctl, 30.0)
    assert raised["kp"] == pytest.approx(200.0) and f == pytest.approx(4.0)
    assert raised["kd"] / raised["kp"] == pytest.approx(ctl["kd"] / ctl["kp"])  # time constant kept
    assert raised["sigma_a"] == 0.5 and ctl["kp"] == 50.0  # input not modified
    same, f1 = sc.apply_gravity_floor(ctl, 5.0)  # 5 N m / 0.15 rad = 33 < 50: unchanged
    assert same == ctl and f1 == 1.0
    capped, _ = sc.apply_gravity_floor(ctl, 1000.0)
    assert capped["kp"] == sc.GRAVITY_KP_MAX and capped["kd"] <= sc.KD_BOUNDS[1]
    with pytest.raises(ValueError):
        sc.gravity_kp_floor(-1.0)


@pytest.mark.parametrize("name", ["unitree_b1", "hyq", "unitree_a1", "anymal_c"])
def test_gravity_floor_in_the_registry(name):
    """Robots outside the paper get kp >= max|tau_ff| / SAG_MAX (static sag <= 0.15 rad, the
    feed-forward of `urma check`); the paper's robots keep the paper's gains even where they sag
    more (A1: about 0.33 rad)."""
    from urma_cli.check import compute_feedforward
    from urma_cli.registry import load_model

    if name not in robot_names():
        pytest.skip(f"{name} not in the registry")
    r = load_robot(name)
    ff = compute_feedforward(r, load_model(r.model_path))
    sag = float(max(abs(ff.delta_q)))
    if name in PAPER:
        assert r.control.to_dict() == {"kp": PAPER[name]["kp"], "kd": PAPER[name]["kd"],
                                       "sigma_a": PAPER[name]["sigma_a"]}
        assert sag > sc.SAG_MAX  # the rule would have changed them: it is really not applied
    else:
        assert sag <= sc.SAG_MAX + 1e-3, sag
        assert any("kp raised" in n for n in r.info.notes)
        assert r.info.can_stand is True
