"""Evaluated Blender meshes → triangle lists for Cycles XML, after `create_mesh()` in
`intern/cycles/blender/mesh.cpp`.

Mirrored: the corner triangles (`loop_triangles`), the per-face material index clamped to the
slots, smooth = !sharp_face (all sharp when normals are face-domain), vertex normals (with the
corner normals written over them per vertex when the mesh has corner-domain normals, as
create_mesh() does: the caller gives such a mesh split by split_faces(), as object_to_mesh()
does, so that every vertex has one corner normal), and the active render UV map as the
standard UV attribute, with its tangents and their signs (`mikk_compute_tangents()`:
Blender's MikkTSpace, through `Mesh.calc_tangents()`) where a material needs them.

The XML reader gives a mesh element one shader and one smooth flag, so a mesh is split into one
part per (material slot, smooth) pair; the parts share positions and normals, which renders the
same. No `bpy` import (numpy only).
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Optional

import numpy as np


@dataclass
class MeshPart:
    slot: int                 # material slot index
    smooth: bool
    P: np.ndarray             # n×3 float, object space
    tris: np.ndarray          # m×3 int, indices into P
    N: Optional[np.ndarray]   # n×3 vertex normals (smooth parts only)
    UV: Optional[np.ndarray]  # m×3×2 per triangle corner
    T: Optional[np.ndarray] = None    # m×3×3 UV tangents per triangle corner
    TS: Optional[np.ndarray] = None   # m×3 their signs (the bitangent's)


def _get(collection: Any, attr: str, count: int, width: int, dtype) -> np.ndarray:
    buf = np.empty(count * width, dtype=dtype)
    collection.foreach_get(attr, buf)
    return buf.reshape(count, width) if width > 1 else buf


def _face_attribute(mesh: Any, name: str, dtype, default) -> np.ndarray:
    attr = mesh.attributes.get(name)
    n = len(mesh.polygons)
    if attr is None or attr.domain != "FACE":
        return np.full(n, default, dtype=dtype)
    buf = np.empty(n, dtype=dtype)
    attr.data.foreach_get("value", buf)
    return buf


class NoTangents(ValueError):
    """The tangents a normal map needs cannot be computed (why, in words)."""


def _tangents(mesh: Any, uv_layer: Any, tri_loops: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The active render UV map's tangents and signs per triangle corner. calc_tangents()
    takes triangles and quads only (Blender's sync runs MikkTSpace on its own faces)."""
    if uv_layer is None:
        raise NoTangents("it has no UV map")
    try:
        mesh.calc_tangents(uvmap=uv_layer.name)
    except RuntimeError:
        raise NoTangents("it has faces of more than four corners") from None
    n = len(mesh.loops)
    T = _get(mesh.loops, "tangent", n, 3, np.float32)[tri_loops]
    TS = _get(mesh.loops, "bitangent_sign", n, 1, np.float32)[tri_loops]
    return T, TS


def mesh_parts(mesh: Any, num_slots: int, tangents: bool = False) -> list[MeshPart]:
    """Split an evaluated mesh (with loop triangles computed) into exportable parts; with the
    tangents of its active render UV map (`tangents`), or NoTangents."""
    mesh.calc_loop_triangles()
    nv, nt = len(mesh.vertices), len(mesh.loop_triangles)
    if nt == 0:
        return []
    P = _get(mesh.vertices, "co", nv, 3, np.float32)
    tri_verts = _get(mesh.loop_triangles, "vertices", nt, 3, np.int32)
    tri_loops = _get(mesh.loop_triangles, "loops", nt, 3, np.int32)
    tri_face = _get(mesh.loop_triangles, "polygon_index", nt, 1, np.int32)

    material = _face_attribute(mesh, "material_index", np.int32, 0)[tri_face]
    material = np.clip(material, 0, max(num_slots - 1, 0))
    domain = mesh.normals_domain
    use_corner = domain == "CORNER"
    if use_corner:
        smooth = np.ones(nt, dtype=bool)
    elif mesh.attributes.get("sharp_face") is not None:
        smooth = ~_face_attribute(mesh, "sharp_face", bool, False)[tri_face]
    else:
        smooth = np.full(nt, domain != "FACE")

    N = _get(mesh.vertex_normals, "vector", nv, 3, np.float32)
    if use_corner:
        corner_N = _get(mesh.corner_normals, "vector", len(mesh.loops), 3, np.float32)
        # N[vert] = corner normal, triangle by triangle: the last write wins, as in create_mesh.
        N = N.copy()
        N[tri_verts.ravel()] = corner_N[tri_loops.ravel()]

    uv_layer = next((l for l in mesh.uv_layers if l.active_render), None)
    UV = None
    if uv_layer is not None:
        UV = _get(uv_layer.uv, "vector", len(mesh.loops), 2, np.float32)[tri_loops]
    T, TS = _tangents(mesh, uv_layer, tri_loops) if tangents else (None, None)

    parts = []
    for slot in np.unique(material):
        for flag in (False, True):
            sel = np.nonzero((material == slot) & (smooth == flag))[0]
            if sel.size == 0:
                continue
            used, inverse = np.unique(tri_verts[sel].ravel(), return_inverse=True)
            parts.append(MeshPart(int(slot), flag, P[used], inverse.reshape(-1, 3).astype(np.int32),
                                  N[used] if flag else None,
                                  UV[sel] if UV is not None else None,
                                  T[sel] if T is not None else None,
                                  TS[sel] if TS is not None else None))
    return parts
