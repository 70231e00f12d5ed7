"""An evaluated Blender depsgraph → one Cycles XML scene file, as `BlenderSync` would build it
for a final render (`sync_data()`/`sync_objects()` in intern/cycles/blender/object.cpp).

    result = export_depsgraph(depsgraph, Path("scene.xml"))
    result.warnings     # what could not be exported, naming the object / material / node
    result.light_kinds  # {"point", "mesh", "background", …}: what the variant toggles act on

Every object instance is visited (instances included: the XML reader has no instancing, so an
instance's triangles are written again under its own transform). Objects the XML cannot
express are named in a warning, never dropped silently. Needs `bpy` (images, paths).
"""
from __future__ import annotations

import math
import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Optional

from . import camera as camera_mod
from . import geometry, lights, settings
from .shaders import Graph, ShaderGraphExporter, enum_name
from .xml_writer import CyclesXML, unique_name, write_text_atomic

_GEOMETRY_TYPES = {"MESH", "CURVE", "SURFACE", "FONT", "META"}
_RAY_BITS = {"visible_camera": 1 << 0, "visible_transmission": 1 << 2,
             "visible_diffuse": 1 << 3, "visible_glossy": 1 << 4,
             "visible_volume_scatter": 1 << 7, "visible_shadow": (1 << 9) | (1 << 10)}
_ALL_VISIBILITY = (1 << 11) - 1   # PATH_RAY_ALL_VISIBILITY


@dataclass
class ExportResult:
    path: Path
    width: int
    height: int
    samples: int
    light_kinds: set[str] = field(default_factory=set)
    warnings: list[str] = field(default_factory=list)


def _require_finite(what: str, attrs: dict[str, Any]) -> None:
    """Blender holds NaN and inf in float properties (e.g. a light's power); the patched reader
    refuses them too, but only the exporter can name the object."""
    for key, value in attrs.items():
        values = value if isinstance(value, (list, tuple)) else [value]
        for v in values:
            if isinstance(v, float) and not math.isfinite(v):
                raise ValueError(f"{what}: {key} is {v}, not a finite number; numbers must be "
                                 f"finite")


def guided_sky_sun(graph: Graph) -> bool:
    """Whether Cycles samples the world's sky-texture sun on its own and leaves it out of the
    importance map (light.cpp, device_update_background): exactly one Nishita sky with its sun
    disc, Vector unlinked or linked straight from Texture Coordinate ▸ Generated. `exact`
    counts that disc by its irradiance in the world's tree energy."""
    suns = [name for kind, name, attrs in graph.nodes
            if kind == "sky_texture" and attrs.get("sky_type") == "nishita_improved"
            and attrs.get("sun_disc")]
    if len(suns) != 1:
        return False
    types = {name: kind for kind, name, _ in graph.nodes}
    for src, dst in graph.links:
        if dst == f"{suns[0]} vector":
            node, _, output = src.partition(" ")
            return types.get(node) == "texture_coordinate" and output == "generated"
    return True


def _rows(matrix: Any) -> list[list[float]]:
    return [[float(v) for v in row] for row in matrix]


def _visibility(ob: Any) -> int:
    return sum(bit for prop, bit in _RAY_BITS.items() if getattr(ob, prop))


class _Exporter:
    def __init__(self, depsgraph: Any, path: Path) -> None:
        self.depsgraph = depsgraph
        self.scene = depsgraph.scene_eval
        self.view_layer = depsgraph.view_layer_eval
        self.path = path
        self.folder = path.parent
        self.doc = CyclesXML()
        self.warnings: list[str] = []
        self.kinds: set[str] = set()
        self._shaders: dict[int, tuple[str, Graph]] = {}   # datablock pointer → (name, graph)
        self._shader_names: set[str] = set()
        self._images: dict[int, Optional[str]] = {}
        self._meshes: dict[int, list[geometry.MeshPart]] = {}
        self._object_names: set[str] = set()

    def warn(self, text: str) -> None:
        if text not in self.warnings:
            self.warnings.append(text)

    # -- images ------------------------------------------------------------------------------
    def image_path(self, image: Any, node: str) -> Optional[str]:
        key = image.as_pointer()
        if key not in self._images:
            self._images[key] = self._image_file(image)
        return self._images[key]

    def _image_file(self, image: Any) -> Optional[str]:
        import bpy
        if image.source == "FILE" and image.packed_file is None:
            path = bpy.path.abspath(image.filepath, library=image.library)
            if os.path.isfile(path):
                return os.path.relpath(path, self.folder)
        if image.source not in ("FILE", "GENERATED"):
            return None
        # Packed or generated: write the pixels next to the scene, float as EXR.
        ext, fmt = (".exr", "OPEN_EXR") if image.is_float else (".png", "PNG")
        name = "".join(c if c.isalnum() else "_" for c in image.name) + ext
        target = self.folder / "images" / name
        target.parent.mkdir(parents=True, exist_ok=True)
        copy = image.copy()
        try:
            copy.filepath_raw = str(target)
            copy.file_format = fmt
            copy.save()
        except RuntimeError:
            return None
        finally:
            bpy.data.images.remove(copy)
        return os.path.relpath(target, self.folder)

    # -- shaders -----------------------------------------------------------------------------
    def _shader_name(self, prefix: str, name: str) -> str:
        return unique_name(f"{prefix}/{name}", self._shader_names)

    def material(self, mat: Any) -> str:
        key = mat.as_pointer()
        if key in self._shaders:
            return self._shaders[key][0]
        name = self._shader_name("material", mat.name)
        exporter = ShaderGraphExporter(f"material '{mat.name}'", self.image_path, self.warnings,
                                       _rows)
        if mat.use_nodes and mat.node_tree:
            graph = exporter.export_tree(mat.node_tree)
        else:
            graph = Graph([("diffuse_bsdf", "diffuse", {"color": list(mat.diffuse_color)[:3]})],
                          [("diffuse bsdf", "output surface")])
        cmat = mat.cycles
        attrs = {
            "emission_sampling_method": cmat.emission_sampling.lower(),
            "use_transparent_shadow": mat.use_transparent_shadow,
            "use_bump_map_correction": cmat.use_bump_map_correction,
            "heterogeneous_volume": not cmat.homogeneous_volume,
            "volume_sampling_method": cmat.volume_sampling.lower(),
            "volume_interpolation_method": cmat.volume_interpolation.lower(),
            "volume_step_rate": cmat.volume_step_rate,
            "displacement_method": enum_name(mat, "displacement_method",
                                             ("bump", "true", "both"), self.warn),
            "pass_id": mat.pass_index,
        }
        self.doc.shader(name, graph.nodes, graph.links, **attrs)
        self._shaders[key] = (name, graph)
        return name

    def light_shader(self, light: Any) -> str:
        key = light.as_pointer()
        if key in self._shaders:
            return self._shaders[key][0]
        name = self._shader_name("light", light.name)
        if light.use_nodes and light.node_tree:
            graph = ShaderGraphExporter(f"light '{light.name}'", self.image_path, self.warnings,
                                        _rows).export_tree(light.node_tree)
        else:
            graph = Graph([("emission", "emission", {"color": [1.0, 1.0, 1.0], "strength": 1.0})],
                          [("emission emission", "output surface")])
        self.doc.shader(name, graph.nodes, graph.links)
        self._shaders[key] = (name, graph)
        return name

    def world(self, use_portal: bool) -> None:
        """sync_world() and sync_background_light()."""
        world = self.scene.world
        graph = Graph()
        if world is not None and world.use_nodes and world.node_tree:
            graph = ShaderGraphExporter(f"world '{world.name}'", self.image_path, self.warnings,
                                        _rows).export_tree(world.node_tree)
        elif world is not None:
            graph = Graph([("background_shader", "background",
                            {"color": list(world.color), "strength": 1.0})],
                          [("background background", "output surface")])
        self.doc.background(graph.nodes, graph.links, **settings.background(self.scene,
                                                                            self.view_layer))
        light = lights.world_light_sockets(world, use_portal)
        if light is not None:
            with self.doc.state(shader="default_background"):
                self.doc.light("background", [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]], **light)
            # Cycles drops the world's importance map and tree light unless the world shader
            # varies in space (light.cpp: has_surface_spatial_varying); only then can the
            # background variants act on it.
            if graph.spatially_varying and light["use_mis"]:
                self.kinds.add("background")
                if guided_sky_sun(graph):
                    self.kinds.add("sky_sun")

    # -- objects -----------------------------------------------------------------------------
    def light_object(self, inst: Any, ob: Any) -> bool:
        data = ob.data
        ltype, kind = lights.LIGHT_TYPES[data.type]
        attrs = lights.light_sockets(data)
        attrs.update(lights.object_visibility_sockets(ob))
        if ob.lightgroup:
            attrs["lightgroup"] = ob.lightgroup
        link = getattr(ob, "light_linking", None)
        if link is not None and (link.receiver_collection or link.blocker_collection):
            self.warn(f"object '{ob.name}': light linking is not exported; it lights everything")
        tfm = _rows(inst.matrix_world)[:3]
        _require_finite(f"light '{data.name}' of object '{ob.name}'",
                        {**attrs, "matrix_world": [v for row in tfm for v in row]})
        with self.doc.state(shader=self.light_shader(data)):
            self.doc.light(ltype, tfm, **attrs)
        if kind == "area" and data.spread < math.pi - 1e-6:
            kind = "area_spread"   # the variants table's kind for a narrowed area light
        if kind == "point" and "point" in self.kinds:
            self.kinds.add("point_cluster")  # two or more: the tree may group them
        self.kinds.add(kind)
        return bool(attrs["is_portal"])

    def geometry_object(self, inst: Any, ob: Any, parent: Any) -> None:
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
        parts = self._mesh_parts(ob)
        if not parts:
            return
        slots = [slot.material for slot in ob.material_slots]
        shaders = [self.material(m) if m is not None else None for m in slots]
        cob = ob.cycles
        object_attrs = {"visibility": visibility, "use_holdout": holdout,
                        "is_shadow_catcher": ob.is_shadow_catcher or
                        (parent is not None and parent.is_shadow_catcher),
                        "shadow_terminator_shading_offset": cob.shadow_terminator_offset,
                        "shadow_terminator_geometry_offset": cob.shadow_terminator_geometry_offset,
                        "ao_distance": cob.ao_distance,
                        "is_caustics_caster": cob.is_caustics_caster,
                        "is_caustics_receiver": cob.is_caustics_receiver,
                        "pass_id": ob.pass_index, "color": list(ob.color)[:3],
                        "alpha": ob.color[3]}
        if ob.lightgroup:
            object_attrs["lightgroup"] = ob.lightgroup
        link = getattr(ob, "light_linking", None)
        if link is not None and (link.receiver_collection or link.blocker_collection):
            self.warn(f"object '{ob.name}': light linking is not exported")
        with self.doc.transform(_rows(inst.matrix_world)):
            for part in parts:
                shader = shaders[part.slot] if part.slot < len(shaders) else None
                if shader is not None and self._shaders_emissive(slots[part.slot]):
                    self.kinds.add("mesh")
                    if self._shaders[slots[part.slot].as_pointer()][1].emission_varies:
                        self.kinds.add("mesh_textured")
                name = self._object_name(f"{ob.name}.{part.slot}.{'smooth' if part.smooth else 'flat'}")
                self.doc.element("object", name=name, **object_attrs)
                state: dict[str, Any] = {"object": name,
                                         "interpolation": "smooth" if part.smooth else "flat"}
                if shader is not None:
                    state["shader"] = shader
                with self.doc.state(**state):
                    extra: dict[str, Any] = {}
                    if part.N is not None:
                        extra["N"] = part.N.ravel().tolist()
                    if part.UV is not None:
                        extra["UV"] = part.UV.ravel().tolist()
                    self.doc.mesh(part.P.tolist(), part.tris.tolist(), **extra)

    def _shaders_emissive(self, mat: Any) -> bool:
        if mat is None or mat.cycles.emission_sampling == "NONE":
            return False
        return self._shaders[mat.as_pointer()][1].emissive

    def _object_name(self, wanted: str) -> str:
        name, i = wanted, 1
        while name in self._object_names:
            i += 1
            name = f"{wanted}.{i}"
        self._object_names.add(name)
        return name

    def _mesh_parts(self, ob: Any) -> list[geometry.MeshPart]:
        """object_to_mesh() in blender/util.h: the evaluated mesh as is, or a copy (non-mesh
        geometry, or corner-domain normals, whose copy gets split_faces() so that per-vertex
        normals can carry the corner normals)."""
        key = ob.data.as_pointer() if ob.type == "MESH" else ob.as_pointer()
        if key in self._meshes:
            return self._meshes[key]
        slots = len(ob.material_slots)
        if ob.type == "MESH" and ob.data.normals_domain != "CORNER":
            self._meshes[key] = geometry.mesh_parts(ob.data, slots)
            return self._meshes[key]
        mesh = ob.to_mesh()
        try:
            if mesh is None:
                self._meshes[key] = []
            else:
                if mesh.normals_domain == "CORNER":
                    mesh.split_faces()
                self._meshes[key] = geometry.mesh_parts(mesh, slots)
        finally:
            ob.to_mesh_clear()
        return self._meshes[key]

    # -- whole scene -------------------------------------------------------------------------
    def run(self) -> ExportResult:
        scene = self.scene
        width, height = camera_mod.render_size(scene.render)
        self.doc.element("integrator", **settings.integrator(scene, self.warn))
        self.doc.element("film", **settings.film(scene, self.view_layer))
        cam = scene.camera
        if cam is None:
            raise ValueError(f"scene '{scene.name}' has no camera")
        matrix, cam_attrs = camera_mod.camera(scene, cam.evaluated_get(self.depsgraph)
                                              if hasattr(cam, "evaluated_get") else cam,
                                              width, height, self.warn)
        with self.doc.transform(matrix):
            self.doc.element("camera", **cam_attrs)
        if scene.render.use_simplify and (scene.cycles.use_camera_cull
                                          or scene.cycles.use_distance_cull):
            self.warn("camera/distance culling is not exported; culled objects are rendered")
        use_portal = False
        for inst in self.depsgraph.object_instances:
            ob = inst.object
            if ob.type == "LIGHT":
                if ob.data.type in lights.LIGHT_TYPES:
                    use_portal |= self.light_object(inst, ob)
            elif ob.type in _GEOMETRY_TYPES:
                self.geometry_object(inst, ob, inst.parent if inst.is_instance else None)
            elif ob.type in ("CURVES", "POINTCLOUD", "VOLUME", "GPENCIL", "GREASEPENCIL"):
                self.warn(f"object '{ob.name}' ({ob.type.lower()}) is not exported: the XML "
                          f"exporter writes meshes only")
        # After the lights: a portal makes the world a light too (sync_background_light()).
        self.world(use_portal)
        write_text_atomic(self.path, self.doc.tostring())
        return ExportResult(self.path, width, height, scene.cycles.samples, self.kinds,
                            self.warnings)


def export_depsgraph(depsgraph: Any, path: os.PathLike | str) -> ExportResult:
    """Write the scene of an evaluated depsgraph as Cycles XML at `path` (atomically)."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    return _Exporter(depsgraph, path).run()
