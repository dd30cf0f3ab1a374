"""Robot folders and run configurations are validated when loaded (the records of
urma_cli/robot_records.py with the rules of urma_cli/robot_schema.py, TrainConfig.from_dict):
every refusal is one line naming the file and the field, from the library and from the CLI
(exit code 2, no traceback)."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import pytest
import yaml

from clitools import run_cli
from urma_cli.errors import UrmaError
from urma_cli.paths import registry_dir
from urma_cli.registry import load_robot, robot_names


def copy_robot(tmp_path: Path, source: str = "unitree_a1", name: str = "broken_a1") -> Path:
    """A copy of a shipped robot folder under ``tmp_path/robots/<name>`` (robot.yaml renamed)."""
    d = tmp_path / "robots" / name
    shutil.copytree(registry_dir() / source, d)
    edit_yaml(d / "robot.yaml", lambda info: info.update(name=name))
    return d


def edit_yaml(path: Path, mutate) -> None:
    data = yaml.safe_load(path.read_text())
    mutate(data)
    path.write_text(yaml.safe_dump(data, sort_keys=False))


def one_error_line(code: int, out: str, err: str) -> str:
    assert code == 2, (code, out, err)
    assert "Traceback" not in out + err
    lines = [x for x in err.splitlines() if x.strip()]
    assert len(lines) == 1, err
    assert lines[0].startswith("urma: error:")
    return lines[0]


def test_every_shipped_robot_loads():
    names = robot_names()
    assert len(names) >= 17
    for name in names:
        r = load_robot(name)
        assert r.joints and r.mass > 0, name


def _joint(key, value):
    return lambda d: d["joints"][2].update({key: value})


def _add_joint(info):  # listed in robot.yaml (with a nominal pose) but not in description.yaml
    info["joints"].append("extra_joint")
    info["nominal_pose"]["extra_joint"] = 0.0


J = "description.yaml: joints['FR_calf_joint']"  # the third joint of unitree_a1

# case: (file to corrupt, mutation of its YAML, the error's start after the folder: "<file>: <field>")
CORRUPTIONS = {
    "kp_negative": ("control.yaml", lambda c: c.update(kp=-1), "control.yaml: kp"),
    "kd_inf": ("control.yaml", lambda c: c.update(kd=float("inf")), "control.yaml: kd"),
    "sigma_a_string": ("control.yaml", lambda c: c.update(sigma_a="big"), "control.yaml: sigma_a"),
    "mass_negative": ("description.yaml", lambda d: d.update(mass=-13.7), "description.yaml: mass"),
    "size_two_values": ("description.yaml", lambda d: d.update(size=[0.5, 0.3]), "description.yaml: size"),
    "bbox_unordered": ("description.yaml", lambda d: d["bbox"].update(min=[1.0, 1.0, 1.0]), "description.yaml: bbox"),
    "joint_position_2_values": ("description.yaml", _joint("position", [0.1, 0.2]), f"{J}.position"),
    "joint_range_unordered": ("description.yaml", _joint("range", [1.0, -1.0]), f"{J}.range"),
    "joint_axis_zero": ("description.yaml", _joint("axis", [0, 0, 0]), f"{J}.axis"),
    "joint_torque_limit_zero": ("description.yaml", _joint("torque_limit", 0), f"{J}.torque_limit"),
    "joint_damping_negative": ("description.yaml", _joint("damping", -0.1), f"{J}.damping"),
    "joint_child_joints_float": ("description.yaml", _joint("child_joints", 1.5), f"{J}.child_joints"),
    "joint_nominal_nan": ("description.yaml", _joint("nominal", float("nan")), f"{J}.nominal"),
    "morphology_unknown": ("robot.yaml", lambda i: i.update(morphology="octopod"), "robot.yaml: morphology"),
    "foot_geom_missing": ("robot.yaml", lambda i: i["feet"][1].update(geom="no_such_geom"),
                          "robot.yaml: feet['FL_foot'].geom"),
    "joint_not_in_description": ("robot.yaml", _add_joint, "description.yaml: joints"),
    "joints_duplicate": ("robot.yaml", lambda i: i["joints"].__setitem__(1, i["joints"][0]), "robot.yaml: joints"),
    "nominal_pose_missing_joint": ("robot.yaml", lambda i: i["nominal_pose"].pop("FL_calf_joint"),
                                   "robot.yaml: nominal_pose.FL_calf_joint"),
    "nominal_height_zero": ("robot.yaml", lambda i: i.update(nominal_height=0), "robot.yaml: nominal_height"),
    "reward_coefficient_nan": ("rewards.yaml", lambda r: r["coefficients"].update(torque=float("nan")),
                               "rewards.yaml: coefficients.torque"),
    "reward_term_unknown": ("rewards.yaml", lambda r: r["coefficients"].update(speed=1.0),
                            "rewards.yaml: coefficients.speed"),
    "curriculum_negative": ("rewards.yaml", lambda r: r.update(curriculum_steps=-5), "rewards.yaml: curriculum_steps"),
    "randomization_unordered": ("randomization.yaml", lambda r: r["terrain"].update(friction=[2.0, 0.1]),
                                "randomization.yaml: terrain.friction"),
    "randomization_nan": ("randomization.yaml", lambda r: r["trunk"].update(added_mass=[float("nan"), 0.8]),
                          "randomization.yaml: trunk.added_mass"),
    # keys the records do not declare (a typo was silently ignored before the records)
    "robot_key_typo": ("robot.yaml", lambda i: i.update(foot_observation=False), "robot.yaml: foot_observation"),
    "foot_key_unknown": ("robot.yaml", lambda i: i["feet"][0].update(radius=0.02),
                         "robot.yaml: feet['FR_foot'].radius"),
    "randomization_key_typo": ("randomization.yaml", lambda r: r["terrain"].update(frictoin=[0.1, 1.0]),
                               "randomization.yaml: terrain.frictoin"),
    "randomization_group_unknown": ("randomization.yaml", lambda r: r.update(wind={"enabled": True}),
                                    "randomization.yaml: wind"),
    "randomization_range_scalar": ("randomization.yaml", lambda r: r["terrain"].update(friction=0.5),
                                   "randomization.yaml: terrain.friction"),
    "push_mode_unknown": ("randomization.yaml", lambda r: r["pushes"].update(modes=["shove"]),
                          "randomization.yaml: pushes.modes"),
    "symmetry_pair_unknown_foot": ("robot.yaml", lambda i: i["symmetry_pairs"][0].__setitem__(0, "tail"),
                                   "robot.yaml: symmetry_pairs[0]"),
    "termination_kind_unknown": ("robot.yaml", lambda i: i["termination"].update(kind="tilt"),
                                 "robot.yaml: termination.kind"),
    "notes_not_strings": ("robot.yaml", lambda i: i.update(notes=[1, 2]), "robot.yaml: notes"),
}


def test_records_give_every_shipped_file_back():
    """The records hold every field of the five YAML files: to_dict() is the loaded file (keys in
    the file's order) and dumps to the file's bytes, so nothing is dropped or retyped on load."""
    from urma_cli.yamlio import dump_yaml, load_yaml

    for name in robot_names():
        r = load_robot(name)
        records = {"robot.yaml": r.info, "description.yaml": r.description, "control.yaml": r.control,
                   "rewards.yaml": r.rewards, "randomization.yaml": r.randomization}
        for file, record in records.items():
            raw, back = load_yaml(r.path / file), record.to_dict()
            assert back == raw and list(back) == list(raw), (name, file)
            assert dump_yaml(back) == (r.path / file).read_text(), (name, file)


def test_missing_optional_fields_take_their_defaults(tmp_path):
    """A robot.yaml with only the required fields and a randomization.yaml missing a group and
    keys load with the defaults the env assumes (SPEC §7 ranges), and the env runs on them."""
    import numpy as np

    from urma_cli.env import EnvConfig, MultiRobotEnv
    from urma_cli.env.randomization import RandomizationSpec

    d = copy_robot(tmp_path)
    required = ("morphology", "joints", "feet", "nominal_pose", "nominal_height")
    edit_yaml(d / "robot.yaml", lambda i: [i.pop(k) for k in list(i) if k not in required])
    edit_yaml(d / "randomization.yaml", lambda r: (r.pop("terrain"), r.pop("resample_probability"),
                                                   r["pushes"].pop("modes"), r["trunk"].update(enabled=False)))
    r = load_robot(d)
    assert (r.name, r.display_name, r.held_out, r.info.trunk, r.info.source) == ("broken_a1", "broken_a1", False,
                                                                               None, None)
    assert (r.info.foot_observations, r.info.can_stand, r.info.termination.kind, r.info.symmetry_pairs) == (
        True, True, "trunk_contact", ())
    assert r.randomization.terrain.friction == (0.001, 2.0) and r.randomization.pushes.modes == ("set", "add")
    cfg = EnvConfig(envs_per_robot=2, threads=1)
    spec = RandomizationSpec.from_robot(r, cfg)
    assert spec.resample_probability == cfg.randomization_resample_prob
    assert spec.on("terrain") and not spec.on("trunk")
    with MultiRobotEnv([r], cfg, seed=0) as env:
        env.reset()
        res = env.step(np.zeros((env.num_envs, env.J_max), np.float32))
        assert np.isfinite(res.reward).all()
    back = r.info.to_dict()  # absent optional fields (None) stay out; defaulted ones are written
    assert "name" not in back and "trunk" not in back and back["held_out"] is False


@pytest.mark.parametrize("case", sorted(CORRUPTIONS))
def test_corrupt_field_is_refused(case, tmp_path):
    file, mutate, named = CORRUPTIONS[case]
    d = copy_robot(tmp_path)
    edit_yaml(d / file, mutate)
    with pytest.raises(UrmaError) as exc:
        load_robot(d)
    msg = str(exc.value)
    assert msg.startswith(f"{d}/{named}"), msg
    assert "\n" not in msg


def test_yaml_nan_literal_is_refused(tmp_path):
    d = copy_robot(tmp_path)
    text = (d / "control.yaml").read_text()
    assert "kp: 20.0" in text
    (d / "control.yaml").write_text(text.replace("kp: 20.0", "kp: .nan"))
    with pytest.raises(UrmaError, match=r"control\.yaml: kp: must be a finite number > 0 \(got nan\)"):
        load_robot(d)


@pytest.mark.parametrize("case", ["kp_negative", "mass_negative", "joint_position_2_values", "foot_geom_missing"])
@pytest.mark.parametrize("command", ["check", "describe"])
def test_cli_refuses_a_broken_robot(case, command, tmp_path, monkeypatch, capsys):
    file, mutate, named = CORRUPTIONS[case]
    d = copy_robot(tmp_path)
    edit_yaml(d / file, mutate)
    monkeypatch.setenv("URMA_ROBOT_PATH", str(d.parent))
    line = one_error_line(*run_cli([command, "broken_a1"], monkeypatch, capsys))
    assert f"{d}/{named}" in line, line


def test_robots_lists_the_others_and_names_the_broken_one(tmp_path, monkeypatch, capsys):
    d = copy_robot(tmp_path)
    (d / "control.yaml").write_text((d / "control.yaml").read_text().replace("kp: 20.0", "kp: .nan"))
    monkeypatch.setenv("URMA_ROBOT_PATH", str(d.parent))
    monkeypatch.setenv("COLUMNS", "200")
    code, out, err = run_cli(["robots"], monkeypatch, capsys)
    assert code == 0 and "Traceback" not in out + err, err
    assert "unitree_a1" in out and "talos" in out
    broken = [x for x in out.splitlines() if "broken_a1" in x]
    assert len(broken) == 1 and "invalid" in broken[0] and f"{d / 'control.yaml'}: kp:" in broken[0], out
    code, out, err = run_cli(["robots", "--json"], monkeypatch, capsys)
    rows = {r["name"]: r for r in json.loads(out)}
    assert code == 0 and sorted(rows) == robot_names()
    assert rows["unitree_a1"]["error"] is None and "kp: must be a finite number" in rows["broken_a1"]["error"]


def test_missing_mesh_is_refused_by_check_and_train(tmp_path, monkeypatch, capsys):
    """Training drops mesh geoms, so only the validation of model.xml stops a missing mesh there."""
    d = copy_robot(tmp_path, "solo12", "broken_solo")
    text = (d / "model.xml").read_text()
    mesh = "solo12_hip_fe_fl.stl"
    assert mesh in text
    (d / "model.xml").write_text(text.replace(mesh, "no_such_mesh.stl", 1))
    monkeypatch.setenv("URMA_ROBOT_PATH", str(d.parent))
    for args in (["check", "broken_solo"],
                 ["train", "--robots", "broken_solo", "--preset", "cpu", "--steps", "64", "--envs-per-robot", "2",
                  "--rollout-steps", "16", "--run-dir", str(tmp_path / "run")]):
        line = one_error_line(*run_cli(args, monkeypatch, capsys))
        assert f"{d / 'model.xml'}: mesh['solo12_hip_fe_fl'].file: file not found" in line, line
        assert "no_such_mesh.stl" in line, line
    assert not (tmp_path / "run").exists()
    # a machine that only trains (URMA_REQUIRE_VISUAL_MESHES=0): the robot loads and simulates
    # without its meshes; rendering it fails in one line naming the missing file
    from urma_cli.registry import load_robot

    monkeypatch.setenv("URMA_REQUIRE_VISUAL_MESHES", "0")
    robot = load_robot("broken_solo")
    assert robot.load_model(visual=False).nu == len(robot.info.joints) == 12
    code, out, err = run_cli(["render", "--from", "pretrained", "--robot", "broken_solo", "--seconds", "0.1", "--out",
                              str(tmp_path / "v.gif")], monkeypatch, capsys)
    line = one_error_line(code, out, err)
    assert "no_such_mesh.stl" in line and not (tmp_path / "v.gif").exists(), line


# ---- a run's config.yaml ---------------------------------------------------------------------

@pytest.fixture(scope="module")
def tiny(tiny_run):
    return tiny_run(("unitree_go1",), train=False)  # a real run folder with a checkpoint


def _run_copy(tiny: Path, tmp_path: Path, mutate) -> Path:
    run = tmp_path / "run"
    shutil.copytree(tiny, run)
    edit_yaml(run / "config.yaml", lambda c: mutate(c["train"]))
    return run


CONFIG_CORRUPTIONS = {
    "robots_int": (lambda t: t.update(robots=42), "train.robots"),
    "robots_unknown": (lambda t: t.update(robots=["no_such_robot"]), "train.robots"),
    "envs_per_robot_string": (lambda t: t.update(envs_per_robot="banana"), "train.envs_per_robot"),
    "envs_per_robot_zero": (lambda t: t.update(envs_per_robot=0), "train.envs_per_robot"),
    "layer_norm_int": (lambda t: t.update(layer_norm=1), "train.layer_norm"),
    "steps_bool": (lambda t: t.update(steps=True), "train.steps"),
    "unknown_key": (lambda t: t.update(envs_per_robto=8), "train.envs_per_robto"),
    "arch_unknown": (lambda t: t.update(arch="transformer"), "train.arch"),
    "ppo_lr_nan": (lambda t: t["ppo"].update(learning_rate=float("nan")), "train.ppo.learning_rate"),
    "ppo_unknown_key": (lambda t: t["ppo"].update(lr=0.1), "train.ppo.lr"),
}


def test_written_config_reads_back(tiny):
    from urma_cli.learn.config import TrainConfig
    from urma_cli.learn.trainer import load_run_config

    cfg = load_run_config(tiny)
    assert cfg.robots == ("unitree_go1",) and TrainConfig.from_dict(cfg.to_dict()) == cfg


@pytest.mark.parametrize("case", sorted(CONFIG_CORRUPTIONS))
def test_bad_run_config_is_refused(case, tiny, tmp_path):
    from urma_cli.evaluate.runs import resolve_run

    mutate, field = CONFIG_CORRUPTIONS[case]
    run = _run_copy(tiny, tmp_path, mutate)
    with pytest.raises(UrmaError) as exc:
        resolve_run(run)
    msg = str(exc.value)
    assert msg.startswith(f"{run / 'config.yaml'}: {field}"), msg
    assert "\n" not in msg


@pytest.mark.parametrize("case", ["robots_int", "envs_per_robot_string", "unknown_key"])
def test_eval_and_resume_refuse_a_bad_run_config(case, tiny, tmp_path, monkeypatch, capsys):
    mutate, field = CONFIG_CORRUPTIONS[case]
    run = _run_copy(tiny, tmp_path, mutate)
    line = one_error_line(*run_cli(["eval", "--from", str(run), "--episodes", "1", "--seconds", "0.1"],
                                   monkeypatch, capsys))
    assert f"{run / 'config.yaml'}: {field}" in line, line
    line = one_error_line(*run_cli(["train", "--resume", "--run-dir", str(run)], monkeypatch, capsys))
    assert f"config.yaml: {field}" in line, line
