"""Visual meshes MuJoCo cannot read (COLLADA ``.dae`` and other formats trimesh decodes) as
cached STL files MuJoCo can, one part per material colour.

A robot folder never holds converted meshes: ``model.xml`` references the source file (as
``package://...`` or a relative path) and :func:`convert` turns it into binary STL parts in
the cache folder :func:`cache_dir` (``$URMA_CACHE_DIR/meshes``, else
``$XDG_CACHE_HOME/urma/meshes``, else ``~/.cache/urma/meshes``), one subfolder per source file
named by the SHA-256 of its bytes (and :data:`FORMAT`): ``parts.json`` (the parts, their
colours and triangle counts) and ``part<k>.stl``. The folder is written under a temporary name
and renamed into place, so a reader sees a complete folder or none; the next load finds it
and converts nothing (Go1's 38 MB and B1's 40 MB of COLLADA are decoded once per machine).

Decoding (chosen here): trimesh (pycollada for COLLADA) with the scene graph's transforms
applied; COLLADA ``<unit meter>`` and ``<up_axis>`` are applied as ROS viewers do (trimesh
applies neither; :func:`.onboarding.geometry.collada_frame`). Triangles are grouped by their
material's diffuse colour (RGBA rounded to 3 decimals; materials of one colour share a part),
in the order the file first uses them. A textured material takes the mean colour of its
texture sampled at the part's vertices (times its diffuse factor): MuJoCo gets one colour per
part, not the texture. Triangles without a material form a part without a colour (the geom
keeps its own ``rgba``). A COLLADA material that pycollada cannot load (a texture sampler
naming a missing surface: ANYmal B's foot) drops every geometry bound to it; such bindings are
removed and the file decoded again, so that geometry is kept, uncoloured.

Triangle budget (chosen here, measured): a file with more than :data:`RENDER_FACES`
triangles is simplified to that many by vertex clustering (:func:`simplify`). Rendering is
often software OpenGL (EGL/OSMesa on llvmpipe), where the frame time grows with the triangles
drawn. A 160x120 Go1 frame on this project's 2-core machine: 240-320 ms with collision
primitives, 1719 ms with its full COLLADA meshes (451k triangles), 860-915 ms at this budget
(79k); Go2 (39k, every file under the budget, so exact): 560-630 ms. Go1's, B1's and
ANYmal B's trunks (125k-351k triangles of CAD export) and their legs are simplified.

:func:`expand_spec` applies the parts to an MjSpec (``registry.load_spec(visual=True)``):
each mesh asset whose file needs converting points at part 0, further parts get their own
mesh assets (``<name>__part<k>``, same scale) and every geom using the mesh gets one sibling
geom per further part, in the same body with the same pose and visual attributes, each with
its part's colour as ``rgba`` (unless the source geom sets its own colour or material).

``urma cache`` lists the cache (:func:`cache_entries`) and removes what no load can reach any
more (:func:`prune_cache`: folders of another :data:`FORMAT`, incomplete or abandoned ones) or
all of it; nothing is removed on its own.

A file that cannot be decoded raises a one-line :class:`~.errors.UrmaError` naming it; ``urma
add-robot`` catches it and leaves that visual out with a note (:mod:`.onboarding.urdf`).
"""

from __future__ import annotations

import hashlib
import io
import json
import os
import shutil
import tempfile
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .errors import UrmaError, read_bytes

READABLE = (".stl", ".obj", ".msh")  # what MuJoCo's own mesh decoders read
FORMAT = "urma-visual-mesh-4"  # part of the cache key: changes when the conversion does
_MAX_FACES = 2_000_000  # per source file: a visual mesh, not a scan
RENDER_FACES = 16_000  # per source file after conversion (see the module docstring)
_DEFAULT_RGBA = (0.5, 0.5, 0.5, 1.0)  # MuJoCo's geom default


@dataclass(frozen=True)
class Part:
    """One converted part: an STL file in the cache and the colour of its material."""

    file: Path
    rgba: tuple[float, float, float, float] | None  # None: no material colour in the source
    faces: int


def needs_conversion(file: str | Path) -> bool:
    return Path(str(file)).suffix.lower() not in READABLE


def convertible(file: str | Path) -> bool:
    """Can :func:`convert` try this file (a format trimesh decodes)?"""
    import trimesh

    ext = Path(str(file)).suffix.lower().lstrip(".")
    return ext in trimesh.available_formats()


def cache_dir() -> Path:
    override = os.environ.get("URMA_CACHE_DIR", "").strip()
    if override:
        return Path(override).expanduser() / "meshes"
    xdg = os.environ.get("XDG_CACHE_HOME", "").strip()
    return (Path(xdg).expanduser() if xdg else Path.home() / ".cache") / "urma" / "meshes"


def content_key(data: bytes) -> str:
    return hashlib.sha256(FORMAT.encode() + b"\0" + data).hexdigest()[:32]


def cached_parts(folder: Path) -> list[Part] | None:
    """The parts of a complete cache folder, or None (absent, incomplete or unreadable)."""
    return _complete_parts(folder, _read_manifest(folder))


def _read_manifest(folder: Path) -> dict | None:
    """A cache folder's parts.json, or None (absent or unreadable)."""
    try:
        manifest = json.loads((folder / "parts.json").read_text())
    except (OSError, ValueError):
        return None
    return manifest if isinstance(manifest, dict) else None


def _complete_parts(folder: Path, manifest: dict | None) -> list[Part] | None:
    """The parts ``manifest`` lists, when every one of their files is in ``folder``."""
    if manifest is None:
        return None
    try:
        parts = [Part(folder / p["file"], None if p["rgba"] is None else tuple(float(x) for x in p["rgba"]),
                      int(p["faces"])) for p in manifest["parts"]]
    except (ValueError, KeyError, TypeError):
        return None
    if not parts or not all(p.file.is_file() for p in parts):
        return None
    return parts


def convert(file: str | Path) -> list[Part]:
    """STL parts of a visual mesh file MuJoCo cannot read, from the cache or converted now."""
    file = Path(file)
    data = read_bytes(file, "visual mesh")
    folder = cache_dir() / content_key(data)
    parts = cached_parts(folder)
    if parts is not None:
        return parts
    decoded = decode(file, data)
    return _write_cache(folder, decoded)


def decode(file: Path, data: bytes) -> list[tuple[np.ndarray, np.ndarray, tuple | None]]:
    """(vertices [n, 3] in the file's metres, Z up; faces [m, 3]; rgba or None) per colour."""
    ext = file.suffix.lower().lstrip(".")
    if not convertible(file):
        raise UrmaError(f"MuJoCo cannot read .{ext} meshes and trimesh cannot convert them", path=file)
    frame = np.eye(3)
    if ext == "dae":
        from .onboarding.geometry import collada_frame
        from .onboarding.xmlsafe import read_xml

        tree = read_xml(file, "COLLADA")  # defusedxml first: no entity expansion in pycollada/lxml
        if not _instances(tree):
            raise UrmaError("COLLADA file without geometry (no <instance_geometry> in its scene)", path=file)
        frame = collada_frame(file)
    scene = _load_scene(file, data, ext)
    if ext == "dae" and _instances(tree) > len(scene.graph.nodes_geometry):
        repaired = _without_broken_materials(file, data, tree)
        if repaired is not None:
            scene = _load_scene(file, repaired, ext)
    groups: dict[tuple | None, list[tuple[np.ndarray, np.ndarray]]] = {}
    nfaces = 0
    for node in scene.graph.nodes_geometry:
        T, gname = scene.graph[node]
        g = scene.geometry[gname]
        faces = np.asarray(getattr(g, "faces", np.zeros((0, 3))), dtype=np.int64)
        if faces.ndim != 2 or faces.shape[0] == 0 or faces.shape[1] != 3:
            continue  # lines, points
        verts = np.asarray(g.vertices, dtype=np.float64)
        verts = (verts @ T[:3, :3].T + T[:3, 3]) @ frame.T
        if not np.all(np.isfinite(verts)):
            raise UrmaError("visual mesh has NaN or infinite vertices", path=file)
        nfaces += faces.shape[0]
        if nfaces > _MAX_FACES:
            raise UrmaError(f"visual mesh has more than {_MAX_FACES} triangles", path=file)
        groups.setdefault(_colour(g), []).append((verts, faces))
    if not groups:
        raise UrmaError("visual mesh has no triangles", path=file)
    colours = list(groups)  # dicts keep the order of first use
    pieces = [(v, f, k) for k, c in enumerate(colours) for v, f in groups[c]]
    offsets = np.cumsum([0] + [v.shape[0] for v, _, _ in pieces[:-1]])
    verts = np.concatenate([v for v, _, _ in pieces])
    faces = np.concatenate([f + o for (_, f, _), o in zip(pieces, offsets)])
    label = np.concatenate([np.full(len(f), k) for _, f, k in pieces])
    verts, faces, label = simplify(verts, faces, label, RENDER_FACES)
    out = []
    for k, rgba in enumerate(colours):
        mine = faces[label == k]
        used, local = np.unique(mine, return_inverse=True)
        if used.size >= 4:  # MuJoCo wants at least 4 vertices per mesh
            out.append((verts[used], local.reshape(mine.shape), rgba))
    if not out:
        raise UrmaError("visual mesh has no triangles", path=file)
    return out


def simplify(verts: np.ndarray, faces: np.ndarray, label: np.ndarray, budget: int):
    """At most ``budget`` triangles by vertex clustering: vertices in one cell of a cubic grid
    merge into their mean, triangles that collapse are dropped (``label`` follows the faces).
    The grid is the finest whose result fits (found from the face count's ~cells^2 growth).
    Meshes within the budget are returned unchanged."""
    if len(faces) <= budget:
        return verts, faces, label
    lo = verts.min(axis=0)
    diag = max(float(np.linalg.norm(verts.max(axis=0) - lo)), 1e-12)

    def cluster(n: float):
        idx = np.floor((verts - lo) / (diag / n)).astype(np.int64)
        dims = idx.max(axis=0) + 1
        _, inv = np.unique((idx[:, 0] * dims[1] + idx[:, 1]) * dims[2] + idx[:, 2], return_inverse=True)
        f = inv.reshape(-1)[faces]
        keep = (f[:, 0] != f[:, 1]) & (f[:, 1] != f[:, 2]) & (f[:, 0] != f[:, 2])
        return inv.reshape(-1), f[keep], keep

    n = 256.0
    inv, f, keep = cluster(n)
    for _ in range(12):  # triangles grow ~ n^2: a few steps from the estimate
        if 0.85 * budget < len(f) <= budget:
            break
        ratio = np.sqrt(budget / max(len(f), 1))
        n = min(n * (0.97 * ratio if len(f) > budget else min(ratio, 2.0)), 1e5)
        inv, f, keep = cluster(n)
    while len(f) > budget:  # the estimate overshot: coarser until it fits
        n *= 0.9
        inv, f, keep = cluster(n)
    count = np.bincount(inv)
    merged = np.stack([np.bincount(inv, weights=verts[:, k]) for k in range(3)], axis=1) / count[:, None]
    return merged, f, label[keep]


def _load_scene(file: Path, data: bytes, ext: str):
    import trimesh
    from trimesh.exchange.load import mesh_loaders

    resolver = trimesh.resolvers.FilePathResolver(str(file.parent))
    try:
        loader = mesh_loaders.get(ext)
        if loader is None:
            return trimesh.load(io.BytesIO(data), file_type=ext, force="scene", process=False, resolver=resolver)
        kwargs = loader(file_obj=io.BytesIO(data), file_type=ext, resolver=resolver)
        # trimesh.load(process=False) does not reach a scene's meshes; merging B1's 560k
        # vertices would take a second and buy nothing here
        for g in (kwargs.get("geometry") or {}).values() if "geometry" in kwargs else [kwargs]:
            if isinstance(g, dict):
                g["process"] = False
        loaded = trimesh.load(kwargs)
        return loaded if isinstance(loaded, trimesh.Scene) else trimesh.Scene(loaded)
    except Exception as exc:  # pycollada / lxml / trimesh raise many kinds
        msg = str(exc).splitlines()[0] if str(exc) else type(exc).__name__
        raise UrmaError(f"cannot decode the visual mesh ({msg[:200]})", path=file) from None


_COLLADA_NS = "{http://www.collada.org/2005/11/COLLADASchema}"


def _instances(tree) -> int:
    return sum(1 for el in tree.iter() if el.tag.rsplit("}", 1)[-1] == "instance_geometry")


def _without_broken_materials(file: Path, data: bytes, tree) -> bytes | None:
    """The COLLADA text without the ``<instance_material>`` bindings of materials pycollada
    cannot load (their geometry is dropped otherwise); None when there are none."""
    import collada

    ignore = [collada.common.DaeError, collada.common.DaeIncompleteError, collada.common.DaeMalformedError,
              collada.common.DaeBrokenRefError, collada.common.DaeUnsupportedError]
    try:
        loaded = {m.id for m in collada.Collada(io.BytesIO(data), ignore=ignore).materials}
    except Exception:
        return None
    removed = 0
    for parent in tree.iter():
        for el in list(parent):
            if el.tag.rsplit("}", 1)[-1] == "instance_material" and el.get("target", "").lstrip("#") not in loaded:
                parent.remove(el)
                removed += 1
    if not removed:
        return None
    from xml.etree.ElementTree import register_namespace, tostring

    if tree.tag.startswith(_COLLADA_NS):
        register_namespace("", _COLLADA_NS[1:-1])
    return tostring(tree, encoding="utf-8")


def _colour(g) -> tuple[float, float, float, float] | None:
    """The diffuse colour of a trimesh geometry's material, RGBA in [0, 1] rounded to 3 decimals."""
    vis = getattr(g, "visual", None)
    if vis is None:
        return None
    rgba = None
    mat = getattr(vis, "material", None)
    if mat is not None:
        factor = getattr(mat, "baseColorFactor", None)
        if factor is None:
            factor = getattr(mat, "diffuse", None)
        factor = np.asarray(factor if factor is not None else (255, 255, 255, 255), dtype=np.float64) / 255.0
        if factor.size == 3:
            factor = np.append(factor, 1.0)
        texture = getattr(mat, "baseColorTexture", None)
        if texture is None:
            texture = getattr(mat, "image", None)
        rgba = factor
        if texture is not None and getattr(vis, "uv", None) is not None:
            try:
                sampled = np.asarray(vis.to_color().vertex_colors, dtype=np.float64)[:, :4] / 255.0
                rgba = factor * sampled.mean(axis=0)
            except Exception:
                pass  # an unreadable texture: the diffuse factor alone
    elif getattr(vis, "kind", None) in ("vertex", "face"):
        colours = vis.face_colors if vis.kind == "face" else vis.vertex_colors
        rgba = np.asarray(colours, dtype=np.float64)[:, :4].mean(axis=0) / 255.0
    if rgba is None or not np.all(np.isfinite(rgba)):
        return None
    return tuple(round(float(x), 3) for x in np.clip(rgba, 0.0, 1.0))


def _write_cache(folder: Path, decoded) -> list[Part]:
    import trimesh

    folder.parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(prefix=f".{folder.name}.", dir=folder.parent))
    try:
        manifest = []
        for k, (verts, faces, rgba) in enumerate(decoded):
            name = f"part{k}.stl"
            trimesh.Trimesh(verts, faces, process=False).export(str(tmp / name), file_type="stl")
            manifest.append({"file": name, "rgba": None if rgba is None else list(rgba), "faces": int(len(faces))})
        (tmp / "parts.json").write_text(json.dumps({"format": FORMAT, "parts": manifest}, indent=1) + "\n")
        try:
            os.rename(tmp, folder)
        except OSError:  # another process finished first: keep its folder
            if cached_parts(folder) is None:
                raise
    except OSError as exc:
        raise UrmaError(f"cannot write the mesh cache ({exc.strerror or exc})", path=folder) from None
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    parts = cached_parts(folder)
    if parts is None:
        raise UrmaError("the mesh cache folder is incomplete after writing it", path=folder)
    return parts


@dataclass(frozen=True)
class CacheEntry:
    """One folder of the mesh cache: a source file's parts (``format`` from its parts.json; None
    when the folder is incomplete, unreadable or a conversion's temporary folder)."""

    path: Path
    format: str | None
    bytes: int
    mtime: float

    @property
    def current(self) -> bool:
        """Can this version of urma use the folder? (Its :data:`FORMAT` is part of the key.)"""
        return self.format == FORMAT


def _folder_bytes(folder: Path) -> int:
    return sum(f.stat().st_size for f in folder.rglob("*") if f.is_file())


def cache_entries(root: Path | None = None) -> list[CacheEntry]:
    """Every folder of the mesh cache, oldest first (an absent cache has none)."""
    root = cache_dir() if root is None else root
    if not root.is_dir():
        return []
    entries = []
    for folder in root.iterdir():
        if not folder.is_dir():
            continue
        fmt = None
        if not folder.name.startswith("."):
            manifest = _read_manifest(folder)  # read once: complete? and of which format
            if _complete_parts(folder, manifest) is not None:
                fmt = manifest.get("format")
        try:
            size, mtime = _folder_bytes(folder), folder.stat().st_mtime
        except OSError:  # renamed or removed meanwhile (another process finishing a conversion)
            continue
        entries.append(CacheEntry(folder, fmt if isinstance(fmt, str) else None, size, mtime))
    return sorted(entries, key=lambda e: e.mtime)


TEMP_GRACE_S = 3600.0  # a temporary folder younger than this may be a conversion still running


def prune_cache(root: Path | None = None, *, everything: bool = False, now: float | None = None) -> list[CacheEntry]:
    """Remove the folders this version of urma cannot use: those of another :data:`FORMAT`
    (written by an older or newer urma: their key differs, so no load ever reaches them),
    incomplete ones, and conversions' temporary folders older than :data:`TEMP_GRACE_S`
    (a conversion that was killed). ``everything``: remove every folder. Returns the removed."""
    import time

    now = time.time() if now is None else now
    removed = []
    for e in cache_entries(root):
        if e.current and not everything:
            continue
        if not everything and e.path.name.startswith(".") and now - e.mtime < TEMP_GRACE_S:
            continue  # possibly another process converting right now
        try:
            shutil.rmtree(e.path)
        except FileNotFoundError:  # gone meanwhile
            continue
        except OSError as exc:
            raise UrmaError(f"cannot remove a mesh cache folder ({exc.strerror or exc})", path=e.path) from None
        removed.append(e)
    return removed


_GEOM_COPY = ("pos", "quat", "group", "contype", "conaffinity", "condim", "mass", "density", "margin", "gap",
              "priority", "friction", "solref", "solimp", "solmix", "typeinertia", "castshadow")


def expand_spec(spec) -> list[tuple[Path, list[Part]]]:
    """Point every mesh asset whose file MuJoCo cannot read at converted STL parts (mesh files
    must be resolved already); returns (source file, parts) per converted mesh."""
    import mujoco

    users: dict[str, list] = {}
    for g in spec.geoms:
        if g.type == mujoco.mjtGeom.mjGEOM_MESH:
            users.setdefault(g.meshname, []).append(g)
    done = []
    for mesh in list(spec.meshes):
        if not mesh.file or not needs_conversion(mesh.file):
            continue
        source = Path(os.path.normpath(mesh.file))
        parts = convert(source)
        name = mesh.name or source.stem
        mesh.file = str(parts[0].file)
        names = [name]
        for k, part in enumerate(parts[1:], start=1):
            extra = spec.add_mesh()
            extra.name = f"{name}__part{k}"
            extra.file = str(part.file)
            extra.scale = mesh.scale
            extra.inertia = mesh.inertia
            names.append(extra.name)
        for g in users.get(name, []):
            rgba = np.array(g.rgba)
            own = bool(g.material) or not np.allclose(rgba, _DEFAULT_RGBA)  # the source's own colour wins
            if parts[0].rgba is not None and not own:
                g.rgba = parts[0].rgba
            for k in range(1, len(parts)):
                ng = g.parent.add_geom()
                ng.type = mujoco.mjtGeom.mjGEOM_MESH
                ng.meshname = names[k]
                for attr in _GEOM_COPY:
                    setattr(ng, attr, getattr(g, attr))
                ng.material = g.material
                ng.rgba = rgba if own or parts[k].rgba is None else parts[k].rgba
                if g.name:
                    ng.name = f"{g.name}__part{k}"
        done.append((source, parts))
    return done
