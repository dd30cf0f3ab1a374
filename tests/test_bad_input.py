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
