"""An evaluated Blender depsgraph → one Cycles XML scene file, as `BlenderSync` would build it
for a final render (`sync_data()`/`sync_objects()` in intern/cycles/blender/object.cpp).

    result = export_depsgraph(depsgraph, Path("scene.xml"))
    result.warnings     # what could not be exported, naming the object / material / node
    result.light_kinds  # {"point", "mesh", "background", …}: what the variant toggles act on

Every object instance is visited (instances included: the XML reader has no instancing, so an
instance's triangles are written again under its own transform). Objects the XML cannot
express are named in a warning, never dropped silently. The pieces, each named for what it
exports: settings (integrator, film), camera, light_objects, mesh_objects, materials (material
and light shaders, through shaders.py), images, world. Needs `bpy` (images, paths).
"""
from __future__ import annotations

import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from . import camera as camera_mod
from . import compat, lights, settings
from .context import ExportContext
from .images import ImageFiles
from .light_objects import export_light
from .materials import Shaders
from .mesh_objects import MeshObjects
from .world import export_world
from .xml_writer import CyclesXML, write_text_atomic

_GEOMETRY_TYPES = {"MESH", "CURVE", "SURFACE", "FONT", "META"}
_NOT_EXPORTED = ("CURVES", "POINTCLOUD", "VOLUME", "GPENCIL", "GREASEPENCIL")


@dataclass
class ExportResult:
    path: Path
    width: int
    height: int
    samples: int
    light_kinds: set[str] = field(default_factory=set)
    warnings: list[str] = field(default_factory=list)


def _camera(ctx: ExportContext, depsgraph: Any, scene: Any, width: int, height: int) -> None:
    cam = scene.camera
    if cam is None:
        raise compat.Unsupported(f"scene '{scene.name}' has no camera: set one (Scene "
                                 f"properties ▸ Camera) to render it")
    matrix, cam_attrs = camera_mod.camera(scene, cam.evaluated_get(depsgraph)
                                          if hasattr(cam, "evaluated_get") else cam,
                                          width, height, ctx.warn)
    with ctx.doc.transform(matrix):
        ctx.doc.element("camera", **cam_attrs)
    if scene.render.use_simplify and (scene.cycles.use_camera_cull
                                      or scene.cycles.use_distance_cull):
        ctx.warn("camera/distance culling is not exported; culled objects are rendered")


def _has_hair_strands(ob: Any) -> bool:
    """object_has_particle_hair(): a hair particle system rendered as strands."""
    return any(ps.settings.type == "HAIR" and ps.settings.render_type == "PATH"
               for ps in getattr(ob, "particle_systems", ()))


def export_depsgraph(depsgraph: Any, path: os.PathLike | str) -> ExportResult:
    """Write the scene of an evaluated depsgraph as Cycles XML at `path` (atomically)."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    scene, view_layer = depsgraph.scene_eval, depsgraph.view_layer_eval
    ctx = ExportContext(CyclesXML(), path.parent)
    shaders = Shaders(ctx, ImageFiles(path.parent))
    meshes = MeshObjects(ctx, shaders, depsgraph)
    width, height = camera_mod.render_size(scene.render)
    ctx.doc.element("integrator", **settings.integrator(scene, ctx.warn))
    ctx.doc.element("film", **settings.film(scene, view_layer))
    _camera(ctx, depsgraph, scene, width, height)
    use_portal = False
    for inst in depsgraph.object_instances:
        ob = inst.object
        if inst.show_particles and _has_hair_strands(ob):
            ctx.warn(f"object '{ob.name}': hair strands of its particle systems are not "
                     f"exported (the XML exporter writes meshes only)")
        # sync_objects(): only what the instance shows of itself (an emitter whose particle
        # settings hide it, "Show Emitter" off, is not rendered).
        if not inst.show_self:
            continue
        if ob.type == "LIGHT":
            if ob.data.type in lights.LIGHT_TYPES:
                use_portal |= export_light(ctx, shaders, inst, ob)
        elif ob.type in _GEOMETRY_TYPES:
            meshes.export(inst, ob, inst.parent if inst.is_instance else None)
        elif ob.type in _NOT_EXPORTED:
            ctx.warn(f"object '{ob.name}' ({ob.type.lower()}) is not exported: the XML "
                     f"exporter writes meshes only")
    # After the lights: a portal makes the world a light too (sync_background_light()).
    export_world(ctx, shaders, scene, view_layer, use_portal)
    write_text_atomic(path, ctx.doc.tostring())
    if ctx.lights == 1 and "mesh" not in ctx.kinds:
        # The one emitter `light_tree_single_flat` samples without the tree (an emissive mesh
        # keeps the tree: its triangles are emitters).
        ctx.kinds.add("single_emitter")
    return ExportResult(path, width, height, scene.cycles.samples, ctx.kinds, ctx.warnings)
