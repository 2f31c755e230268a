"""A small COLLADA (.dae) triangle-mesh reader, so Baxter's meshes reach Rerun.

Rerun's ``Asset3D`` reads glTF/GLB, OBJ and STL but not COLLADA, and Baxter's
meshes in ``example-robot-data`` are all ``.DAE`` files.  This module reads only
what a robot visual mesh needs: the triangles (``<triangles>``, ``<polylist>``,
``<polygons>``; polygons are fan-triangulated), the scene nodes' transforms
(``<matrix>``, ``<translate>``, ``<rotate>``, ``<scale>``, nested nodes), the
``<unit meter=...>`` scale, and one diffuse colour per material.  Textures,
skinning and animation are ignored.

``<up_axis>`` is ignored by default, as ROS tools (RViz) ignore it for URDF meshes:
Baxter's ``torso/base_link.DAE`` says ``Y_UP`` (MeshLab's default) while its
vertices are Z up, matching its collision mesh.  Pass ``apply_up_axis=True`` for
files that mean it.

The output is an indexed mesh in the file's scene frame, metres (the frame a URDF
``<mesh>`` refers to).  Per-vertex normals are the area-weighted mean of the
adjacent faces' normals.
"""

from __future__ import annotations

import functools
import os
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from tgg_cli.errors import InputError

# Y_UP / X_UP scene frames -> Z_UP (rotations that take the file's up axis to +Z)
_UP_AXIS_TO_Z_UP = {
    "Z_UP": np.eye(3),
    "Y_UP": np.array([[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]]),
    "X_UP": np.array([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]]),
}


@dataclass
class TriangleMesh:
    """An indexed triangle mesh.

    vertices : array, shape (n_vertices, 3), float32, metres
    triangles : array, shape (n_triangles, 3), uint32, indices into ``vertices``
    normals : array, shape (n_vertices, 3), float32, unit length (zero where undefined)
    colour : (r, g, b, a) in 0..255 — the first material's diffuse colour — or None
    """

    vertices: np.ndarray
    triangles: np.ndarray
    normals: np.ndarray
    colour: tuple[int, int, int, int] | None = None

    @property
    def bounds(self) -> tuple[np.ndarray, np.ndarray]:
        """(min, max) corners, each shape (3,)."""
        if len(self.vertices) == 0:
            z = np.zeros(3, np.float32)
            return z, z
        return self.vertices.min(axis=0), self.vertices.max(axis=0)


def _local(tag: str) -> str:
    """Tag name without its XML namespace."""
    return tag.rsplit("}", 1)[-1]


def _children(el: ET.Element, name: str) -> list[ET.Element]:
    return [c for c in el if _local(c.tag) == name]


def _child(el: ET.Element, name: str) -> ET.Element | None:
    for c in el:
        if _local(c.tag) == name:
            return c
    return None


def _floats(text: str | None) -> np.ndarray:
    return np.array((text or "").split(), dtype=np.float64)


def _ints(text: str | None) -> np.ndarray:
    return np.array((text or "").split(), dtype=np.int64)


def _node_transform(node: ET.Element) -> np.ndarray:
    """4x4 parent <- node from the node's transform elements, applied in document order."""
    T = np.eye(4)
    for el in node:
        kind = _local(el.tag)
        v = _floats(el.text)
        M = np.eye(4)
        if kind == "matrix" and v.size == 16:
            M = v.reshape(4, 4)
        elif kind == "translate" and v.size == 3:
            M[:3, 3] = v
        elif kind == "scale" and v.size == 3:
            M[:3, :3] = np.diag(v)
        elif kind == "rotate" and v.size == 4:
            axis, angle = v[:3], np.radians(v[3])
            n = np.linalg.norm(axis)
            if n > 0:
                x, y, z = axis / n
                c, s = np.cos(angle), np.sin(angle)
                K = np.array([[0, -z, y], [z, 0, -x], [-y, x, 0]])
                M[:3, :3] = np.eye(3) + s * K + (1 - c) * K @ K
        else:
            continue
        T = T @ M
    return T


def _material_colours(root: ET.Element) -> dict[str, tuple[int, int, int, int]]:
    """material id -> diffuse RGBA (0..255), through material -> effect."""
    effects: dict[str, tuple[int, int, int, int]] = {}
    for eff in root.iter():
        if _local(eff.tag) != "effect":
            continue
        for d in eff.iter():
            if _local(d.tag) != "diffuse":
                continue
            col = _child(d, "color")
            if col is not None:
                v = _floats(col.text)
                if v.size >= 3:
                    rgba = np.clip(np.r_[v[:3], v[3] if v.size > 3 else 1.0], 0, 1)
                    effects[eff.get("id", "")] = tuple(int(round(255 * x)) for x in rgba)  # type: ignore[assignment]
            break
    colours: dict[str, tuple[int, int, int, int]] = {}
    for mat in root.iter():
        if _local(mat.tag) != "material":
            continue
        inst = _child(mat, "instance_effect")
        if inst is not None:
            eid = inst.get("url", "").lstrip("#")
            if eid in effects:
                colours[mat.get("id", "")] = effects[eid]
    return colours


def _fan(vcount: np.ndarray) -> np.ndarray:
    """Fan triangulation of consecutive polygons.

    vcount : array, shape (n_polygons,) — corners per polygon
    Returns corner indices, shape (n_triangles, 3), into the flat corner list.
    """
    vcount = vcount[vcount >= 3]
    if vcount.size == 0:
        return np.zeros((0, 3), np.int64)
    starts = np.concatenate([[0], np.cumsum(vcount)[:-1]])
    n_tri = vcount - 2
    first = np.repeat(starts, n_tri)
    k = np.arange(n_tri.sum()) - np.repeat(np.cumsum(n_tri) - n_tri, n_tri) + 1
    return np.stack([first, first + k, first + k + 1], axis=1)


def _geometry_triangles(geom: ET.Element) -> np.ndarray | None:
    """Positions of one <geometry>'s triangles, shape (n_triangles, 3, 3), or None."""
    mesh = _child(geom, "mesh")
    if mesh is None:
        return None
    sources = {}
    for src in _children(mesh, "source"):
        arr = _child(src, "float_array")
        if arr is None:
            continue
        stride = 3
        tc = _child(src, "technique_common")
        acc = _child(tc, "accessor") if tc is not None else None
        if acc is not None:
            stride = int(acc.get("stride", "3"))
        data = _floats(arr.text)
        if stride < 3 or data.size % stride:
            continue
        sources[src.get("id", "")] = data.reshape(-1, stride)[:, :3]
    vertices_map = {}
    for v in _children(mesh, "vertices"):
        for inp in _children(v, "input"):
            if inp.get("semantic") == "POSITION":
                vertices_map[v.get("id", "")] = inp.get("source", "").lstrip("#")
    tris = []
    for prim in mesh:
        kind = _local(prim.tag)
        if kind not in ("triangles", "polylist", "polygons"):
            continue
        inputs = _children(prim, "input")
        n_offsets = 1 + max((int(i.get("offset", "0")) for i in inputs), default=0)
        pos_offset, pos_src = None, None
        for inp in inputs:
            sem, src = inp.get("semantic"), inp.get("source", "").lstrip("#")
            if sem == "VERTEX":
                pos_offset, pos_src = int(inp.get("offset", "0")), vertices_map.get(src, src)
            elif sem == "POSITION" and pos_offset is None:
                pos_offset, pos_src = int(inp.get("offset", "0")), src
        if pos_offset is None or pos_src not in sources:
            continue
        positions = sources[pos_src]
        if kind == "polygons":
            ps = [_ints(p.text) for p in _children(prim, "p")]
            if not ps:
                continue
            idx = np.concatenate(ps)
            vcount = np.array([p.size // n_offsets for p in ps])
        else:
            p = _child(prim, "p")
            if p is None:
                continue
            idx = _ints(p.text)
            if kind == "triangles":
                vcount = np.full(idx.size // (3 * n_offsets), 3)
            else:
                vc = _child(prim, "vcount")
                vcount = _ints(vc.text if vc is not None else None)
        corners = idx[: (idx.size // n_offsets) * n_offsets].reshape(-1, n_offsets)[:, pos_offset]
        vcount = vcount[np.cumsum(vcount) <= corners.size]
        tri = corners[_fan(vcount)]
        if tri.size and tri.max() >= len(positions):
            raise InputError(f"COLLADA geometry {geom.get('id')!r}: index out of range")
        tris.append(positions[tri])
    return np.concatenate(tris) if tris else None


def _instances(root: ET.Element) -> list[tuple[str, np.ndarray]]:
    """(geometry id, 4x4 scene <- geometry) for every instanced geometry in the scene."""
    scenes = [s for s in root.iter() if _local(s.tag) == "visual_scene"]
    out: list[tuple[str, np.ndarray]] = []

    def walk(node: ET.Element, T: np.ndarray) -> None:
        T = T @ _node_transform(node)
        for c in node:
            kind = _local(c.tag)
            if kind == "instance_geometry":
                out.append((c.get("url", "").lstrip("#"), T))
            elif kind == "node":
                walk(c, T)

    for scene in scenes[:1]:
        for node in _children(scene, "node"):
            walk(node, np.eye(4))
    return out


def read_collada(path: str | Path, apply_up_axis: bool = False) -> TriangleMesh:
    """Read a COLLADA file's visible triangles into one indexed mesh (metres).

    apply_up_axis : rotate a ``Y_UP``/``X_UP`` scene to Z up (off: see the module doc)

    Raises InputError when the file is missing, not readable XML or holds no triangles.
    """
    path = Path(path)
    st = path.stat() if path.exists() else None
    if st is None:
        raise InputError(f"mesh not found: {path}")
    return _read_cached(str(path.resolve()), st.st_mtime_ns, st.st_size, apply_up_axis)


@functools.lru_cache(maxsize=64)
def _read_cached(path: str, _mtime_ns: int, _size: int, apply_up_axis: bool) -> TriangleMesh:
    try:
        root = ET.parse(path).getroot()
    except (ET.ParseError, OSError) as e:
        raise InputError(f"cannot read COLLADA mesh {os.path.basename(path)}: {e}") from e
    scale = 1.0
    up = "Z_UP"
    asset = _child(root, "asset")
    if asset is not None:
        unit = _child(asset, "unit")
        if unit is not None:
            scale = float(unit.get("meter", "1"))
        up_el = _child(asset, "up_axis")
        if up_el is not None and up_el.text:
            up = up_el.text.strip()
    geoms = {g.get("id", ""): g for g in root.iter() if _local(g.tag) == "geometry"}
    instances = _instances(root) or [(gid, np.eye(4)) for gid in geoms]
    R_up = _UP_AXIS_TO_Z_UP.get(up, np.eye(3)) if apply_up_axis else np.eye(3)
    parts = []
    for gid, T in instances:
        g = geoms.get(gid)
        if g is None:
            continue
        tri = _geometry_triangles(g)
        if tri is None or not len(tri):
            continue
        flat = tri.reshape(-1, 3) @ T[:3, :3].T + T[:3, 3]
        parts.append(flat)
    if not parts:
        raise InputError(f"COLLADA mesh {os.path.basename(path)} holds no triangles")
    corners = np.concatenate(parts) @ R_up.T * scale
    # weld identical corner positions into shared vertices
    vertices, inverse = np.unique(corners.astype(np.float32), axis=0, return_inverse=True)
    triangles = inverse.reshape(-1).reshape(-1, 3).astype(np.uint32)
    colours = _material_colours(root)
    colour = next(iter(colours.values()), None)
    return TriangleMesh(vertices, triangles, vertex_normals(vertices, triangles), colour)


def vertex_normals(vertices: np.ndarray, triangles: np.ndarray) -> np.ndarray:
    """Area-weighted vertex normals.

    vertices : array, shape (n_vertices, 3)
    triangles : array, shape (n_triangles, 3)
    Returns array, shape (n_vertices, 3), float32.
    """
    v = vertices.astype(np.float64)
    t = triangles.astype(np.int64)
    face = np.cross(v[t[:, 1]] - v[t[:, 0]], v[t[:, 2]] - v[t[:, 0]])
    n = np.zeros_like(v)
    for k in range(3):
        np.add.at(n, t[:, k], face)
    norm = np.linalg.norm(n, axis=1, keepdims=True)
    return np.divide(n, norm, out=np.zeros_like(n), where=norm > 0).astype(np.float32)


def simplify(mesh: TriangleMesh, cell: float) -> TriangleMesh:
    """Vertex-clustering simplification: snap vertices to a grid of ``cell`` metres,
    merge those in one cell (at their mean) and drop the triangles that collapse.

    Keeps the silhouette to within about one cell; Baxter's meshes shrink several-fold
    at 4 mm.  ``cell <= 0`` returns the mesh unchanged.
    """
    if cell <= 0 or len(mesh.triangles) == 0:
        return mesh
    keys = np.floor(mesh.vertices.astype(np.float64) / cell).astype(np.int64)
    _, cluster, counts = np.unique(keys, axis=0, return_inverse=True, return_counts=True)
    cluster = cluster.reshape(-1)
    centres = np.zeros((len(counts), 3))
    np.add.at(centres, cluster, mesh.vertices.astype(np.float64))
    centres /= counts[:, None]
    tri = cluster[mesh.triangles.astype(np.int64)]
    keep = (tri[:, 0] != tri[:, 1]) & (tri[:, 1] != tri[:, 2]) & (tri[:, 0] != tri[:, 2])
    tri = tri[keep]
    # one copy of each triangle (same corners in any rotation keep their winding)
    rot = np.argmin(tri, axis=1)
    canon = np.stack([tri[np.arange(len(tri)), (rot + k) % 3] for k in range(3)], axis=1)
    _, first = np.unique(canon, axis=0, return_index=True)
    tri = tri[np.sort(first)]
    used, tri = np.unique(tri, return_inverse=True)
    vertices = centres[used].astype(np.float32)
    triangles = tri.reshape(-1, 3).astype(np.uint32)
    return TriangleMesh(vertices, triangles, vertex_normals(vertices, triangles), mesh.colour)
