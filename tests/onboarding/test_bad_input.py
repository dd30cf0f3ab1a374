"""Bad input to `urma add-robot`: one line naming the file and the problem, exit code 2,
no traceback, nothing written. Runs the real CLI entry point (urma_cli.main.main)."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from clitools import run_cli
from urma_cli.paths import registry_dir, resolve_uri

A1 = resolve_uri("package://a1_description/urdf/a1.urdf")
GO2 = resolve_uri("package://go2_description/urdf/go2.urdf")




def registry_snapshot() -> list[str]:
    root = registry_dir()
    return sorted(str(p.relative_to(root)) for p in root.rglob("*")) if root.is_dir() else []


def expect_refusal(args, monkeypatch, capsys, tmp_path: Path, pattern: str, names_file: str | None = None):
    out_dir = tmp_path / "out"
    out_dir.mkdir()
    before = registry_snapshot()
    code, out, err = run_cli(["add-robot", *args, "--out", str(out_dir)], monkeypatch, capsys)
    assert code == 2, (code, out, err)
    lines = [l for l in err.strip().splitlines() if l.strip()]
    assert len(lines) == 1, err
    assert "Traceback" not in err + out
    assert lines[0].startswith("urma: error:")
    assert re.search(pattern, lines[0], re.IGNORECASE), lines[0]
    if names_file:
        assert names_file in lines[0], lines[0]
    assert list(out_dir.iterdir()) == [], "something was written"
    assert registry_snapshot() == before
    return lines[0]


def write(tmp_path: Path, name: str, text: str | bytes) -> Path:
    p = tmp_path / name
    p.write_bytes(text.encode() if isinstance(text, str) else text)
    return p


def test_not_xml(tmp_path, monkeypatch, capsys):
    f = write(tmp_path, "robot.urdf", "this is not a robot\n")
    expect_refusal([str(f)], monkeypatch, capsys, tmp_path, r"not valid", str(f))


def test_empty_file(tmp_path, monkeypatch, capsys):
    f = write(tmp_path, "empty.urdf", "")
    expect_refusal([str(f)], monkeypatch, capsys, tmp_path, r"empty", str(f))


def test_truncated_file(tmp_path, monkeypatch, capsys):
    text = A1.read_text()
    f = write(tmp_path, "a1_cut.urdf", text[: len(text) // 2])
    expect_refusal([str(f)], monkeypatch, capsys, tmp_path, r"truncated", str(f))


def test_entity_expansion(tmp_path, monkeypatch, capsys):
    bomb = ('<?xml version="1.0"?>\n<!DOCTYPE robot [<!ENTITY a "aaaaaaaaaa">'
            '<!ENTITY b "&a;&a;&a;&a;&a;&a;&a;&a;&a;&a;"><!ENTITY c "&b;&b;&b;&b;&b;&b;&b;&b;&b;&b;">]>\n'
            '<robot name="&c;"><link name="base"/></robot>\n')
    f = write(tmp_path, "bomb.urdf", bomb)
    expect_refusal([str(f)], monkeypatch, capsys, tmp_path, r"entit", str(f))


def test_external_entity(tmp_path, monkeypatch, capsys):
    xxe = ('<?xml version="1.0"?>\n<!DOCTYPE robot [<!ENTITY x SYSTEM "file:///etc/passwd">]>\n'
           '<robot name="r"><link name="&x;"/></robot>\n')
    f = write(tmp_path, "xxe.urdf", xxe)
    expect_refusal([str(f)], monkeypatch, capsys, tmp_path, r"entit", str(f))


def test_missing_mesh(tmp_path, monkeypatch, capsys):
    text = GO2.read_text()
    first = re.search(r'filename="([^"]+\.(?:stl|STL|dae))"', text).group(1)
    f = write(tmp_path, "go2_missing.urdf", text.replace(first, "package://go2_description/meshes/no_such_mesh.stl", 1))
    line = expect_refusal([str(f)], monkeypatch, capsys, tmp_path, r"mesh file does not exist", str(f))
    assert "no_such_mesh.stl" in line


def test_no_movable_joints(tmp_path, monkeypatch, capsys):
    text = A1.read_text().replace('type="revolute"', 'type="fixed"')
    f = write(tmp_path, "a1_rigid.urdf", text)
    expect_refusal([str(f)], monkeypatch, capsys, tmp_path, r"no movable joints", str(f))


def test_no_floating_base_fixed_arm(tmp_path, monkeypatch, capsys):
    expect_refusal(["package://ur_description/urdf/ur5_robot.urdf"], monkeypatch, capsys, tmp_path,
                   r"no floating base", "ur5_robot.urdf")


@pytest.mark.parametrize("value,word", [("nan", "NaN"), ("inf", "infinite"), ("-2.5", "negative")])
def test_bad_mass(value, word, tmp_path, monkeypatch, capsys):
    text = A1.read_text()
    m = re.search(r'<mass value="([^"]+)"', text)
    f = write(tmp_path, f"a1_mass_{word}.urdf", text[: m.start(1)] + value + text[m.end(1):])
    expect_refusal([str(f)], monkeypatch, capsys, tmp_path, word, str(f))


def test_link_with_two_parents(tmp_path, monkeypatch, capsys):
    text = A1.read_text()
    extra = ('<joint name="extra_joint" type="fixed"><parent link="FL_hip"/><child link="FR_calf"/>'
             '</joint>\n</robot>')
    f = write(tmp_path, "a1_two_parents.urdf", text.replace("</robot>", extra))
    expect_refusal([str(f)], monkeypatch, capsys, tmp_path, r"two parents", str(f))


@pytest.mark.parametrize("jtype", ["floating", "planar", "ball"])
def test_unsupported_joint_type(jtype, tmp_path, monkeypatch, capsys):
    text = A1.read_text()
    text = re.sub(r'(<joint name="FL_calf_joint" type=")revolute"', rf'\g<1>{jtype}"', text)
    f = write(tmp_path, f"a1_{jtype}.urdf", text)
    line = expect_refusal([str(f)], monkeypatch, capsys, tmp_path, jtype, str(f))
    assert "FL_calf_joint" in line


def test_name_already_in_registry(tmp_path, monkeypatch, capsys):
    from urma_cli.registry import robot_names

    assert "unitree_a1" in robot_names()
    expect_refusal(["package://a1_description/urdf/a1.urdf", "--name", "unitree_a1"], monkeypatch, capsys,
                   tmp_path, r"already in the registry")


def test_existing_robot_without_force(tmp_path, monkeypatch, capsys):
    """An existing destination folder is never overwritten without --force."""
    out_dir = tmp_path / "out"
    (out_dir / "solo8").mkdir(parents=True)
    (out_dir / "solo8" / "robot.yaml").write_text("name: solo8\n")
    code, out, err = run_cli(["add-robot", "package://solo_description/robots/solo.urdf", "--name", "solo8",
                              "--out", str(out_dir)], monkeypatch, capsys)
    assert code == 2 and "already exists" in err and "--force" in err
    assert (out_dir / "solo8" / "robot.yaml").read_text() == "name: solo8\n"
    assert sorted(p.name for p in (out_dir / "solo8").iterdir()) == ["robot.yaml"]


def test_all_masses_zero(tmp_path, monkeypatch, capsys):
    import re as _re

    text = _re.sub(r'<mass value="[^"]+"', '<mass value="0"', A1.read_text())
    f = write(tmp_path, "a1_massless.urdf", text)
    expect_refusal([str(f)], monkeypatch, capsys, tmp_path, r"no link has a positive mass", str(f))


def test_unreadable_mesh_falls_back_to_capsule(tmp_path):
    """A collision mesh that exists but cannot be decoded: capsule along the link, and said so."""
    from urma_cli.onboarding.pipeline import AddRobotOptions, nominal_pose
    from urma_cli.onboarding.structure import build
    from urma_cli.onboarding.urdf import read_urdf
    from urma_cli.onboarding.xmlsafe import read_xml

    bad = write(tmp_path, "broken_thigh.stl", b"solid nonsense\nthis is not an STL\n")
    text = GO2.read_text()
    thigh = re.search(r'<link\s+name="FL_thigh"\s*>.*?</link>', text, re.S).group(0)
    mesh = re.search(r'<collision>.*?filename="([^"]+)"', thigh, re.S).group(1)
    f = write(tmp_path, "go2_broken.urdf", text.replace(thigh, thigh.replace(mesh, str(bad))))
    src = read_urdf(f, read_xml(f))
    nominal, _ = nominal_pose(src, AddRobotOptions(path=str(f)), [])
    st = build(src, nominal, [], None, None, None)
    assert any("FL_thigh" in n and "unreadable" in n and "capsule" in n for n in st.notes), st.notes
    thigh_body = next(b for b in st.bodies if "FL_thigh" in b.link_T)
    assert any(g.kind == "capsule" and g.link == "FL_thigh" for g in thigh_body.geoms)


# ---- hostile or odd files (issue 11) ------------------------------------------------------------

def chain_urdf(n: int) -> str:
    """A serial chain of ``n`` links (revolute joints), as a generator might write it."""
    inertial = ('<inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" '
                'iyz="0"/></inertial>')
    links = "".join(f'<link name="l{i}">{inertial}</link>' for i in range(n))
    joints = "".join(f'<joint name="j{i}" type="revolute"><parent link="l{i - 1}"/><child link="l{i}"/>'
                     f'<origin xyz="0 0 -0.01"/><axis xyz="0 1 0"/><limit lower="-1" upper="1" effort="1" '
                     f'velocity="1"/></joint>' for i in range(1, n))
    return f'<robot name="chain">{links}{joints}</robot>'


def test_ten_thousand_link_chain_refused_in_seconds(tmp_path, monkeypatch, capsys):
    import time

    f = write(tmp_path, "chain.urdf", chain_urdf(10_000))
    t0 = time.perf_counter()
    expect_refusal([str(f)], monkeypatch, capsys, tmp_path, r"9999 levels deep \(more than 256\)", str(f))
    # a guard against a hang (a walk per link over the whole tree), not a speed goal: about 3 s
    # alone, 26 s with the other test process beside it on 2 cores
    assert time.perf_counter() - t0 < 60


def test_deeply_nested_mjcf_refused(tmp_path, monkeypatch, capsys):
    body = '<body name="b{0}" pos="0 0 -0.01"><joint name="j{0}" axis="0 1 0"/><geom size="0.01"/>'
    text = ('<mujoco><worldbody><body name="root"><freejoint/><geom size="0.05"/>'
            + "".join(body.format(i) for i in range(300)) + "</body>" * 301 + "</worldbody></mujoco>")
    f = write(tmp_path, "deep.xml", text)
    expect_refusal([str(f)], monkeypatch, capsys, tmp_path, r"body tree is 301 levels deep", str(f))


def test_out_is_a_file(tmp_path, monkeypatch, capsys):
    target = write(tmp_path, "not_a_folder", "keep me\n")
    for out in (target, target / "sub"):
        code, stdout, err = run_cli(["add-robot", "package://solo_description/robots/solo.urdf", "--name", "solo8",
                                     "--out", str(out)], monkeypatch, capsys)
        assert code == 2 and "Traceback" not in err + stdout, err
        lines = err.strip().splitlines()
        assert len(lines) == 1 and "--out" in lines[0] and "is a file" in lines[0] and str(out) in lines[0], err
    assert target.read_text() == "keep me\n"


def test_empty_name_refused(tmp_path, monkeypatch, capsys):
    before = registry_snapshot()
    line = expect_refusal(["package://solo_description/robots/solo.urdf", "--name", ""], monkeypatch, capsys,
                          tmp_path, r"--name is empty")
    assert registry_snapshot() == before and line


def test_symlink_loop(tmp_path, monkeypatch, capsys):
    a, b = tmp_path / "a.urdf", tmp_path / "b.urdf"
    a.symlink_to(b)
    b.symlink_to(a)
    expect_refusal([str(a)], monkeypatch, capsys, tmp_path, r"symlink loop", str(a))


def test_dangling_symlink(tmp_path, monkeypatch, capsys):
    a = tmp_path / "robot.urdf"
    a.symlink_to(tmp_path / "gone.urdf")
    line = expect_refusal([str(a)], monkeypatch, capsys, tmp_path, r"dangling symlink", str(a))
    assert "gone.urdf" in line


def test_files_outside_the_source_tree_are_noted(tmp_path):
    """Meshes given by absolute paths or ../ outside the model's folder (and its package) are
    named in a note; files inside stay silent."""
    from mjcf_models import box_obj
    from urma_cli.onboarding.pipeline import _outside_notes
    from urma_cli.onboarding.urdf import read_urdf
    from urma_cli.onboarding.xmlsafe import read_xml

    model_dir, elsewhere = tmp_path / "robot", tmp_path / "elsewhere"
    (model_dir / "meshes").mkdir(parents=True)
    elsewhere.mkdir()
    for d in (model_dir / "meshes", elsewhere):
        (d / "part.obj").write_text(box_obj((0.05, 0.05, 0.05)))
    text = GO2.read_text()
    meshes = re.findall(r'filename="([^"]+)"', text)
    inside, absolute, up = "meshes/part.obj", str(elsewhere / "part.obj"), "../elsewhere/part.obj"
    for old, new in zip(meshes[:3], (inside, absolute, up)):
        text = text.replace(f'filename="{old}"', f'filename="{new}"', 1)
    f = write(model_dir, "go2_moved.urdf", text)
    notes = _outside_notes(read_urdf(f, read_xml(f)))
    assert len(notes) == 1 and "outside its folder" in notes[0]
    assert absolute in notes[0] and up in notes[0] and inside not in notes[0].replace(up, "")


def test_failed_run_leaves_no_output_folder(tmp_path, monkeypatch, capsys):
    """A failure late in the run (here: MJX refuses the model) leaves neither the robot folder
    nor the --out folders add-robot created."""
    from urma_cli.errors import UrmaError
    from urma_cli.onboarding import pipeline

    def refuse(path, mjx):
        raise UrmaError("MJX rejects the model: simulated", path=path)

    monkeypatch.setattr(pipeline, "_compile_checks", refuse)
    out = tmp_path / "new" / "nested"
    code, stdout, err = run_cli(["add-robot", "package://solo_description/robots/solo.urdf", "--name", "solo8",
                                 "--out", str(out)], monkeypatch, capsys)
    assert code == 2 and "MJX rejects" in err and "Traceback" not in err + stdout
    assert not (tmp_path / "new").exists()


MJCF_REFUSALS = {
    "weld": ("</actuator>", '</actuator><equality><weld name="glue" body1="FL_calf" body2="FR_calf"/></equality>',
             r"equality 'glue' is a weld constraint"),
    "tendon_actuator": ("</actuator>", '<motor name="tail_motor" tendon="t"/></actuator><tendon><fixed name="t">'
                        '<joint joint="FL_hip_joint" coef="1"/></fixed></tendon>',
                        r"actuator 'tail_motor' drives a tendon"),
    "planar_root": ('<freejoint name="root"/>', '<joint name="rootx" type="slide" axis="1 0 0"/>'
                    '<joint name="rootz" type="slide" axis="0 0 1"/>', r"root body 'base' has joint\(s\) rootx, rootz"),
    "ball_actuator": ('<joint name="FL_hip_joint" class="abduction"/>', '<joint name="FL_hip_joint" type="ball"/>',
                      r"actuator 'FL_hip' drives the ball joint 'FL_hip_joint'"),
}


@pytest.mark.parametrize("case", sorted(MJCF_REFUSALS))
def test_unsupported_mjcf_constructs_name_the_element(case, tmp_path, monkeypatch, capsys):
    from mjcf_models import write_go2

    scene = write_go2(tmp_path / "src", "motor" if case == "ball_actuator" else "position")  # (inheritrange: hinges)
    robot = scene.parent / "go2.xml"
    old, new, pattern = MJCF_REFUSALS[case]
    assert old in robot.read_text()
    text = robot.read_text().replace(old, new, 1)
    if case == "planar_root":  # the home keyframe has the free joint's 7 numbers
        text = re.sub(r"<keyframe>.*</keyframe>", "", text)
    robot.write_text(text)
    expect_refusal([str(scene)], monkeypatch, capsys, tmp_path, pattern, str(scene))


def test_mjcf_includes_are_parsed_safely_and_noted_when_outside(tmp_path, monkeypatch, capsys):
    """<include> files pass the same defusedxml check before MuJoCo reads them, and one from
    outside the model's folder is named in a note."""
    from mjcf_models import write_go2
    from urma_cli.onboarding.mjcf_in import read_mjcf
    from urma_cli.onboarding.pipeline import _outside_notes

    scene = write_go2(tmp_path / "src")
    shared = tmp_path / "shared"
    shared.mkdir()
    (scene.parent / "go2.xml").rename(shared / "go2.xml")
    scene.write_text(scene.read_text().replace('file="go2.xml"', 'file="../shared/go2.xml"'))
    notes = _outside_notes(read_mjcf(scene))
    assert len(notes) == 1 and "../shared/go2.xml" in notes[0]
    bomb = ('<?xml version="1.0"?>\n<!DOCTYPE mujoco [<!ENTITY a "aaaaaaaaaa"><!ENTITY b "&a;&a;&a;&a;&a;">]>\n'
            '<mujoco model="&b;"/>\n')
    (shared / "go2.xml").write_text(bomb)
    expect_refusal([str(scene)], monkeypatch, capsys, tmp_path, r"declares entities", "go2.xml")
