"""Materials and light node trees → named Cycles XML shaders (`sync_materials()` and
`sync_lights()` in blender/shader.cpp), each datablock once; the exported graph is kept, since
whether a mesh is a light (and a textured one) depends on its material's graph. No `bpy`.
"""
from __future__ import annotations

from typing import Any

from . import compat
from .context import ExportContext, rows
from .images import ImageFiles
from .shaders import Graph, ShaderGraphExporter
from .sockets import enum_name
from .xml_writer import unique_name


class Shaders:
    def __init__(self, ctx: ExportContext, images: ImageFiles) -> None:
        self.ctx = ctx
        self.images = images
        self._shaders: dict[int, tuple[str, Graph]] = {}   # datablock pointer → (name, graph)
        self._names: set[str] = set()

    def graph_exporter(self, owner: str) -> ShaderGraphExporter:
        return ShaderGraphExporter(owner, self.images.image_path, self.ctx.warnings, rows)

    def graph(self, datablock: Any) -> Graph:
        """The exported graph of a material or light already written."""
        return self._shaders[datablock.as_pointer()][1]

    def _name(self, prefix: str, name: str) -> str:
        return unique_name(f"{prefix}/{name}", self._names)

    def material(self, mat: Any) -> str:
        key = mat.as_pointer()
        if key in self._shaders:
            return self._shaders[key][0]
        name = self._name("material", mat.name)
        label = f"material '{mat.name}'"
        exporter = self.graph_exporter(label)
        compat.audit(mat, label, self.ctx.warn)
        compat.audit(mat.cycles, label, self.ctx.warn)
        if compat.uses_nodes(mat):
            graph = exporter.export_tree(mat.node_tree)
        else:
            graph = Graph([("diffuse_bsdf", "diffuse", {"color": list(mat.diffuse_color)[:3]})],
                          [("diffuse bsdf", "output surface")])
        cmat = mat.cycles
        attrs = {
            "emission_sampling_method": cmat.emission_sampling.lower(),
            "use_transparent_shadow": mat.use_transparent_shadow,
            "use_bump_map_correction": cmat.use_bump_map_correction,
            "heterogeneous_volume": compat.heterogeneous_volume(cmat),
            "volume_sampling_method": cmat.volume_sampling.lower(),
            "volume_interpolation_method": cmat.volume_interpolation.lower(),
            "volume_step_rate": cmat.volume_step_rate,
            "displacement_method": enum_name(mat, "displacement_method",
                                             ("bump", "true", "both"), self.ctx.warn),
            "pass_id": mat.pass_index,
        }
        self.ctx.doc.shader(name, graph.nodes, graph.links, **attrs)
        self._shaders[key] = (name, graph)
        compat.volume_warning(graph, label, self.ctx.warn)
        if graph.reads_generated and any(dst == "output surface" for _, dst in graph.links):
            # svm_node_attr: without ATTR_STD_GENERATED Cycles reads object coordinates.
            self.ctx.warn(f"{label}: reads Generated texture coordinates (Texture Coordinate ▸ "
                          f"Generated, or a texture's unlinked Vector); the XML carries no "
                          f"texture space, so Cycles 4.3.2 reads object coordinates instead")
        return name

    def light(self, light: Any) -> str:
        key = light.as_pointer()
        if key in self._shaders:
            return self._shaders[key][0]
        name = self._name("light", light.name)
        compat.audit(light, f"light '{light.name}'", self.ctx.warn)
        compat.audit(light.cycles, f"light '{light.name}'", self.ctx.warn)
        if compat.uses_nodes(light):
            graph = self.graph_exporter(f"light '{light.name}'").export_tree(light.node_tree)
        else:
            graph = Graph([("emission", "emission", {"color": [1.0, 1.0, 1.0], "strength": 1.0})],
                          [("emission emission", "output surface")])
        self.ctx.doc.shader(name, graph.nodes, graph.links)
        self._shaders[key] = (name, graph)
        return name
