"""Robots that look like themselves: COLLADA visual meshes (MuJoCo reads STL/OBJ only) are
converted once into cached STL parts, one geom per material colour, for rendering; training
models never see them; a broken visual is left out of add-robot with a note and named in one
line when a model that references it is loaded for rendering."""

from __future__ import annotations

import json
import re
from pathlib import Path

import mujoco
import numpy as np
import pytest

from clitools import run_cli
from urma_cli import meshes
from urma_cli.errors import UrmaError
from urma_cli.onboarding.xmlsafe import read_xml
from urma_cli.paths import resolve_uri
from urma_cli.registry import load_model, load_robot

RED, BLUE = (0.8, 0.2, 0.2, 1.0), (0.2, 0.4, 1.0, 1.0)  # exact in 8 bits, as trimesh keeps colours


def box_dae(half=(50.0, 20.0, 10.0), up: str = "Z", meter: float = 1.0) -> str:
    """A box in a COLLADA file: its +x/-x faces in a red material, the other four in blue."""
    hx, hy, hz = half
    v = [(sx * hx, sy * hy, sz * hz) for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)]
    quads = {"red": [(0, 1, 3, 2), (4, 6, 7, 5)],
             "blue": [(0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4), (1, 5, 7, 3)]}
    tris = {k: [i for a, b, c, d in q for i in (a, b, c, a, c, d)] for k, q in quads.items()}
    effects = "".join(
        f'<effect id="{k}-fx"><profile_COMMON><technique sid="common"><phong><diffuse><color>'
        f'{" ".join(map(str, rgba))}</color></diffuse></phong></technique></profile_COMMON></effect>'
        for k, rgba in (("red", RED), ("blue", BLUE)))
    materials = "".join(f'<material id="{k}-mat"><instance_effect url="#{k}-fx"/></material>' for k in ("red", "blue"))
    prims = "".join(
        f'<triangles material="{k}" count="{len(t) // 3}"><input semantic="VERTEX" source="#box-v" offset="0"/>'
        f'<p>{" ".join(map(str, t))}</p></triangles>' for k, t in tris.items())
    binds = "".join(f'<instance_material symbol="{k}" target="#{k}-mat"/>' for k in ("red", "blue"))
    return f"""<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
<asset><unit name="u" meter="{meter}"/><up_axis>{up}_UP</up_axis></asset>
<library_effects>{effects}</library_effects><library_materials>{materials}</library_materials>
<library_geometries><geometry id="box"><mesh>
<source id="box-p"><float_array id="box-pa" count="24">{" ".join(f"{x:g}" for p in v for x in p)}</float_array>
<technique_common><accessor source="#box-pa" count="8" stride="3"><param name="X" type="float"/>
<param name="Y" type="float"/><param name="Z" type="float"/></accessor></technique_common></source>
<vertices id="box-v"><input semantic="POSITION" source="#box-p"/></vertices>{prims}</mesh></geometry>
</library_geometries>
<library_visual_scenes><visual_scene id="s"><node id="n"><instance_geometry url="#box"><bind_material>
<technique_common>{binds}</technique_common></bind_material></instance_geometry></node></visual_scene>
</library_visual_scenes><scene><instance_visual_scene url="#s"/></scene></COLLADA>
"""


@pytest.fixture(scope="module")
def cache(tmp_path_factory):
    """One mesh cache for the module (so the Go2 and A1 files are converted once here)."""
    return tmp_path_factory.mktemp("mesh_cache")


@pytest.fixture(autouse=True)
def _cache_env(cache, monkeypatch):
    monkeypatch.setenv("URMA_CACHE_DIR", str(cache))


def mesh_geoms(m: mujoco.MjModel) -> list[int]:
    return [g for g in range(m.ngeom) if m.geom_type[g] == mujoco.mjtGeom.mjGEOM_MESH]


def colour(m: mujoco.MjModel, g: int) -> tuple[float, ...]:
    return tuple(round(float(x), 3) for x in m.geom_rgba[g])  # float32 in the model


def test_go2_renders_with_the_colours_of_its_dae_materials(cache):
    robot = load_robot("unitree_go2")
    root = read_xml(robot.model_path, "MJCF")
    dae = {m.get("name"): m.get("file") for m in root.iter("mesh")}
    assert dae and all(f.endswith(".dae") for f in dae.values())  # referenced, not copied
    uses = [g.get("mesh") for g in root.iter("geom") if g.get("type") == "mesh"]
    m = load_model(robot.model_path, visual=True)
    geoms = mesh_geoms(m)
    parts = {name: meshes.convert(resolve_uri(f)) for name, f in dae.items()}
    assert len(geoms) == sum(len(parts[u]) for u in uses) > len(uses)  # one geom per material part
    assert all(m.geom_group[g] == 2 and m.geom_contype[g] == 0 and m.geom_conaffinity[g] == 0 for g in geoms)
    rgba = {colour(m, g) for g in geoms}
    assert rgba == {p.rgba for ps in parts.values() for p in ps}
    assert (0.671, 0.694, 0.773, 1.0) in rgba  # the Go2's light grey-blue shell (base.dae)
    assert sum(p.faces for p in parts["base"]) == 15584  # every triangle (under the budget: exact)
    assert (0.5, 0.5, 0.5, 1.0) not in rgba and len(rgba) >= 5
    # the parts of the base sit where the base mesh sits: all on the trunk body
    trunk = m.body(robot.info.trunk).id
    assert sum(m.geom_bodyid[g] == trunk for g in geoms) == len(parts["base"])
    # training: no mesh at all, the same joints and actuators
    train = load_model(robot.model_path, visual=False)
    assert not mesh_geoms(train) and train.nmesh == 0
    assert (train.nq, train.nv, train.nu, train.nbody) == (m.nq, m.nv, m.nu, m.nbody)
    assert not any(p.suffix in (".stl", ".obj", ".dae") for p in robot.path.iterdir())


def test_second_load_converts_nothing(cache, monkeypatch):
    robot = load_robot("unitree_go2")
    first = load_model(robot.model_path, visual=True)
    listing = {p: p.stat().st_mtime_ns for p in cache.rglob("*")}

    def boom(*args, **kwargs):
        raise AssertionError("converted again")

    monkeypatch.setattr(meshes, "decode", boom)
    again = load_model(robot.model_path, visual=True)
    np.testing.assert_array_equal(again.geom_rgba, first.geom_rgba)
    assert {p: p.stat().st_mtime_ns for p in cache.rglob("*")} == listing


def test_collada_units_up_axis_and_materials(tmp_path):
    f = tmp_path / "box_mm_yup.dae"
    f.write_text(box_dae(half=(50.0, 20.0, 10.0), up="Y", meter=0.001))
    parts = meshes.convert(f)
    assert [(p.rgba, p.faces) for p in parts] == [(RED, 4), (BLUE, 8)]
    import trimesh

    verts = np.concatenate([trimesh.load(p.file).vertices for p in parts])
    # millimetres -> metres; Y up -> Z up: (x, y, z) -> (x, -z, y)
    np.testing.assert_allclose(verts.max(axis=0), [0.05, 0.01, 0.02], atol=1e-7)
    assert meshes.convert(f) == parts  # the same cache folder


def test_dense_meshes_are_simplified_to_the_triangle_budget():
    """Go1's and B1's trunks are 250k-351k triangles of CAD export: drawn as they are, a
    software-GL frame takes seconds; files over the budget are simplified, others kept exact."""
    import trimesh

    sphere = trimesh.creation.icosphere(subdivisions=6, radius=0.2)  # 81920 triangles
    faces = np.asarray(sphere.faces)
    label = (sphere.triangles_center[:, 2] > 0).astype(int)  # two colours: upper and lower half
    verts, small, lab = meshes.simplify(np.asarray(sphere.vertices), faces, label, 16_000)
    assert 0.5 * 16_000 < len(small) <= 16_000 and len(lab) == len(small)
    radius = np.linalg.norm(verts[np.unique(small)], axis=1)
    assert np.abs(radius - 0.2).max() < 0.004  # still the sphere, within a grid cell
    assert 0.4 < lab.mean() < 0.6  # both colours kept, about half each
    same = meshes.simplify(np.asarray(sphere.vertices), faces[:9000], label[:9000], 16_000)
    assert np.array_equal(same[1], faces[:9000])


def a1_with_user_visuals(folder: Path) -> Path:
    """A1's URDF with its trunk visual replaced by a local two-material box.dae and the front
    left hip's by a broken.dae, as a user's robot folder would have them (A1's own visuals
    dropped: nothing else to convert)."""
    folder.mkdir(parents=True)
    (folder / "box.dae").write_text(box_dae(half=(0.12, 0.05, 0.04)))
    (folder / "broken.dae").write_text(box_dae()[:900])  # truncated mid-file
    text = resolve_uri("package://a1_description/urdf/a1.urdf").read_text()
    meshes_dir = "package://example-robot-data/robots/a1_description/meshes"
    trunk, hip = f"{meshes_dir}/trunk.dae", f"{meshes_dir}/hip.dae"
    assert text.count(trunk) == 1 and text.count(hip) == 4
    text = text.replace(trunk, "box.dae").replace(hip, "broken.dae", 1)
    text = re.sub(r"<visual>(?:(?!</visual>).)*package://.*?</visual>", "", text, flags=re.S)  # the others
    src = folder / "a1_user.urdf"
    src.write_text(text)
    return src


def test_user_robot_with_a_broken_dae(tmp_path, monkeypatch, capsys):
    src = a1_with_user_visuals(tmp_path / "src")
    code, out, err = run_cli(["add-robot", str(src), "--out", str(tmp_path / "out"), "--json"], monkeypatch, capsys)
    assert code == 0, err
    report = json.loads(out)
    folder = tmp_path / "out" / "a1_user"
    notes = report["notes"]
    left_out = [n for n in notes if "broken.dae" in n]
    assert len(left_out) == 1 and "left out: not valid COLLADA" in left_out[0] and "\n" not in left_out[0]
    converted = [n for n in notes if "converted to STL for rendering" in n]
    assert len(converted) == 1 and converted[0].startswith("1 DAE visual mesh file(s)")
    assert converted[0].endswith(": box.dae (2)")  # its two material colours
    files = {m.get("file") for m in read_xml(folder / "model.xml", "MJCF").iter("mesh")}
    assert "../../src/box.dae" in files and not any("broken" in f for f in files)
    assert sum(p.stat().st_size for p in folder.iterdir()) < 100_000  # no mesh copied in
    m = load_model(folder / "model.xml", visual=True)
    trunk = m.body(load_robot(folder).info.trunk).id
    colours = {colour(m, g) for g in mesh_geoms(m) if m.geom_bodyid[g] == trunk}
    assert colours == {RED, BLUE}
    # the file breaks after onboarding: one line naming it when the visual model is loaded
    (tmp_path / "src" / "box.dae").write_text("<COLLADA>not really</COLLADA>")
    with pytest.raises(UrmaError) as exc:
        load_model(folder / "model.xml", visual=True)
    msg = str(exc.value)
    assert msg == f"{tmp_path / 'src' / 'box.dae'}: COLLADA file without geometry (no <instance_geometry> in its scene)"
    assert load_model(folder / "model.xml", visual=False).nu == 12  # training never reads it


def test_urma_cache_prunes_what_no_load_reaches_and_clears(tmp_path, monkeypatch, capsys):
    """`urma cache`: the folder's size; --prune removes other formats' folders, incomplete ones
    and abandoned temporary ones, keeps this version's and a conversion still running; --clear
    removes the rest, and the next load converts again."""
    import os
    import time

    monkeypatch.setenv("URMA_CACHE_DIR", str(tmp_path / "c"))
    f = tmp_path / "box.dae"
    f.write_text(box_dae())
    parts = meshes.convert(f)  # one folder of the current format
    root = meshes.cache_dir()
    old = root / ("0" * 32)
    old.mkdir()
    (old / "part0.stl").write_bytes(parts[0].file.read_bytes())
    (old / "parts.json").write_text(json.dumps({"format": "urma-visual-mesh-3", "parts": [
        {"file": "part0.stl", "rgba": None, "faces": 4}]}))
    broken = root / ("1" * 32)
    broken.mkdir()
    (broken / "parts.json").write_text("{")
    abandoned, running = root / ".abc.killed", root / ".def.running"
    for d in (abandoned, running):
        d.mkdir()
        (d / "part0.stl").write_bytes(b"x" * 100)
    hour_ago = time.time() - 2 * meshes.TEMP_GRACE_S
    os.utime(abandoned, (hour_ago, hour_ago))

    code, out, err = run_cli(["cache", "--json"], monkeypatch, capsys)
    info = json.loads(out)
    assert code == 0 and (info["entries"], info["current"], info["unusable"], info["removed"]) == (5, 1, 4, 0)
    assert info["bytes"] > info["unusable_bytes"] > 0 and info["path"] == str(root)

    code, out, err = run_cli(["cache", "--prune"], monkeypatch, capsys)
    assert code == 0 and "removed 3 folders" in out
    assert sorted(p.name for p in root.iterdir()) == sorted([parts[0].file.parent.name, running.name])
    assert meshes.convert(f) == parts  # still served from the cache

    code, out, err = run_cli(["cache", "--prune", "--clear"], monkeypatch, capsys)
    assert code == 2 and "exclude each other" in err and "Traceback" not in err
    code, out, err = run_cli(["cache", "--clear"], monkeypatch, capsys)
    assert code == 0 and "removed 2 folders" in out and "empty" in out and not list(root.iterdir())
    assert [p.rgba for p in meshes.convert(f)] == [p.rgba for p in parts]  # converted again
