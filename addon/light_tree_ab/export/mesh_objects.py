"""Geometry objects → Cycles XML objects and meshes (`sync_object()` in blender/object.cpp,
`create_mesh()` in blender/mesh.cpp): ray visibility with the instancer's, holdout and
indirect-only, the object sockets, one mesh element per (material slot, smooth) part under the
instance's world matrix, each evaluated mesh converted once. An emissive material makes the
mesh a light ("mesh"; "mesh_textured" when its emission is not a constant). No `bpy`.
"""
from __future__ import annotations

from typing import Any

from . import compat, geometry
from .context import ExportContext, rows
from .materials import Shaders

_RAY_BITS = {"visible_camera": 1 << 0, "visible_transmission": 1 << 2,
             "visible_diffuse": 1 << 3, "visible_glossy": 1 << 4,
             "visible_volume_scatter": 1 << 7, "visible_shadow": (1 << 9) | (1 << 10)}
_ALL_VISIBILITY = (1 << 11) - 1   # PATH_RAY_ALL_VISIBILITY


def _visibility(ob: Any) -> int:
    return sum(bit for prop, bit in _RAY_BITS.items() if getattr(ob, prop))


class MeshObjects:
    def __init__(self, ctx: ExportContext, shaders: Shaders, depsgraph: Any) -> None:
        self.ctx = ctx
        self.shaders = shaders
        self.depsgraph = depsgraph
        self._meshes: dict[tuple[int, bool], list[geometry.MeshPart]] = {}
        self._object_names: set[str] = set()

    def export(self, inst: Any, ob: Any, parent: Any) -> None:
        """One geometry instance (`parent`: its instancer, or None)."""
        visibility = _visibility(ob) & _ALL_VISIBILITY
        if parent is not None and parent != ob:
            visibility &= _visibility(parent)
        holder = parent if parent is not None else ob
        layer = self.depsgraph.view_layer
        holdout = holder.original.holdout_get(view_layer=layer)
        if not holdout and holder.original.indirect_only_get(view_layer=layer):
            visibility &= ~1
        if visibility == 0:
            return
        slots = [slot.material for slot in ob.material_slots]
        shaders = [self.shaders.material(m) if m is not None else None for m in slots]
        # A tangent-space normal map needs the UV map's tangents (shader_nodes.cpp: the
        # node's attributes; Blender's sync then computes them, mesh.cpp).
        tangents = any(m is not None and self.shaders.graph(m).needs_tangents for m in slots)
        try:
            parts = self._mesh_parts(ob, tangents)
        except geometry.NoTangents as e:
            self.ctx.warn(f"object '{ob.name}': the tangents its normal map needs cannot be "
                          f"computed ({e}); the normal is left unperturbed")
            parts = self._mesh_parts(ob, False)
        if not parts:
            return
        cob = ob.cycles
        compat.audit(ob, f"object '{ob.name}'", self.ctx.warn)
        shading_offset, geometry_offset = compat.shadow_terminator(ob)
        object_attrs = {"visibility": visibility, "use_holdout": holdout,
                        "is_shadow_catcher": ob.is_shadow_catcher or
                        (parent is not None and parent.is_shadow_catcher),
                        "shadow_terminator_shading_offset": shading_offset,
                        "shadow_terminator_geometry_offset": geometry_offset,
                        "ao_distance": cob.ao_distance,
                        "is_caustics_caster": cob.is_caustics_caster,
                        "is_caustics_receiver": cob.is_caustics_receiver,
                        "pass_id": ob.pass_index, "color": list(ob.color)[:3],
                        "alpha": ob.color[3]}
        if ob.lightgroup:
            object_attrs["lightgroup"] = ob.lightgroup
        link = getattr(ob, "light_linking", None)
        if link is not None and (link.receiver_collection or link.blocker_collection):
            self.ctx.warn(f"object '{ob.name}': light linking is not exported")
        doc = self.ctx.doc
        with doc.transform(rows(inst.matrix_world)):
            for part in parts:
                shader = shaders[part.slot] if part.slot < len(shaders) else None
                if shader is not None and self._emissive(slots[part.slot]):
                    self.ctx.kinds.add("mesh")
                    if self.shaders.graph(slots[part.slot]).emission_varies:
                        self.ctx.kinds.add("mesh_textured")
                interpolation = "smooth" if part.smooth else "flat"
                name = self._object_name(f"{ob.name}.{part.slot}.{interpolation}")
                doc.element("object", name=name, **object_attrs)
                state: dict[str, Any] = {"object": name, "interpolation": interpolation}
                if shader is not None:
                    state["shader"] = shader
                with doc.state(**state):
                    extra: dict[str, Any] = {}
                    if part.N is not None:
                        extra["N"] = part.N.ravel().tolist()
                    if part.UV is not None:
                        extra["UV"] = part.UV.ravel().tolist()
                    if part.T is not None:   # the reader's standard attribute names
                        extra["tangent"] = part.T.ravel().tolist()
                        extra["tangent_sign"] = part.TS.ravel().tolist()
                    doc.mesh(part.P.tolist(), part.tris.tolist(), **extra)

    def _emissive(self, mat: Any) -> bool:
        if mat is None or mat.cycles.emission_sampling == "NONE":
            return False
        return self.shaders.graph(mat).emissive

    def _object_name(self, wanted: str) -> str:
        name, i = wanted, 1
        while name in self._object_names:
            i += 1
            name = f"{wanted}.{i}"
        self._object_names.add(name)
        return name

    def _mesh_parts(self, ob: Any, tangents: bool) -> list[geometry.MeshPart]:
        """object_to_mesh() in blender/util.h: the evaluated mesh as is, or a copy (non-mesh
        geometry, or corner-domain normals, whose copy gets split_faces() so that per-vertex
        normals can carry the corner normals)."""
        key = (ob.data.as_pointer() if ob.type == "MESH" else ob.as_pointer(), tangents)
        if key in self._meshes:
            return self._meshes[key]
        slots = len(ob.material_slots)
        if ob.type == "MESH" and ob.data.normals_domain != "CORNER":
            self._meshes[key] = geometry.mesh_parts(ob.data, slots, tangents)
            return self._meshes[key]
        mesh = ob.to_mesh()
        try:
            if mesh is None:
                self._meshes[key] = []
            else:
                if mesh.normals_domain == "CORNER":
                    mesh.split_faces()
                self._meshes[key] = geometry.mesh_parts(mesh, slots, tangents)
        finally:
            ob.to_mesh_clear()
        return self._meshes[key]
