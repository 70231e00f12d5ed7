"""The world → the Cycles XML background shader and, where Blender makes one, the background
light (`sync_world()` and `sync_background_light()` in blender/shader.cpp and light.cpp). No
`bpy`.
"""
from __future__ import annotations

from typing import Any

from . import compat, lights, settings
from .context import ExportContext
from .materials import Shaders
from .shaders import Graph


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


def export_world(ctx: ExportContext, shaders: Shaders, scene: Any, view_layer: Any,
                 use_portal: bool) -> None:
    """After the lights: a portal makes the world a light too."""
    world = scene.world
    graph = Graph()
    if world is not None:
        compat.audit(world, f"world '{world.name}'", ctx.warn)
        compat.audit(world.cycles, f"world '{world.name}'", ctx.warn)
    if world is not None and compat.uses_nodes(world):
        graph = shaders.graph_exporter(f"world '{world.name}'").export_tree(world.node_tree)
    elif world is not None:
        graph = Graph([("background_shader", "background",
                        {"color": list(world.color), "strength": 1.0})],
                      [("background background", "output surface")])
    ctx.doc.background(graph.nodes, graph.links, **settings.background(scene, view_layer))
    light = lights.world_light_sockets(world, use_portal)
    if light is not None:
        with ctx.doc.state(shader="default_background"):
            ctx.doc.light("background", [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]], **light)
        # The world is a tree emitter where it varies in space, or where a portal lets it in.
        ctx.lights += light["use_mis"] and (graph.spatially_varying or use_portal)
        # Cycles drops the world's importance map and tree light unless the world shader
        # varies in space (light.cpp: has_surface_spatial_varying); only then can the
        # background variants act on it.
        if graph.spatially_varying and light["use_mis"]:
            ctx.kinds.add("background")
            if guided_sky_sun(graph):
                ctx.kinds.add("sky_sun")
