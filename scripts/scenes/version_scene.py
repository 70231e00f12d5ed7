#!/usr/bin/env python3
"""A .blend that uses every setting export/compat.py translates exactly where the running
Blender has it, for the fidelity test on each version (tests/test_fidelity.py): lights with
exposure, a temperature and `normalize` off (4.5+), shadow terminator offsets (on the object
since 4.5), a Nishita sky (4.x only: 5.0's sky is another model, approximated), a material
whose use_nodes is off but whose node tree renders (5.0+: use_nodes is ignored; for lights
5.2+), and the random walk that 5.2 calls legacy. Everything here must render as the version's own Cycles renders it.

    python scripts/scenes/version_scene.py OUT.blend        (with the bpy module)
"""
from __future__ import annotations

import math
import sys
from pathlib import Path

import bpy


def _has(owner, prop: str) -> bool:
    return prop in owner.bl_rna.properties


def _items(owner, prop: str) -> set[str]:
    return {i.identifier for i in owner.bl_rna.properties[prop].enum_items}


def _object(scene, name: str, data, location, rotation=(0.0, 0.0, 0.0)):
    ob = bpy.data.objects.new(name, data)
    ob.location, ob.rotation_euler = location, rotation
    scene.collection.objects.link(ob)
    return ob


def _mesh(name: str, verts, faces) -> bpy.types.Mesh:
    mesh = bpy.data.meshes.new(name)
    mesh.from_pydata(verts, [], faces)
    return mesh


def _material(name: str, color, *, subsurface: bool = False) -> bpy.types.Material:
    mat = bpy.data.materials.new(name)
    mat.use_nodes = True
    bsdf = next(n for n in mat.node_tree.nodes if n.bl_idname == "ShaderNodeBsdfPrincipled")
    bsdf.inputs["Base Color"].default_value = (*color, 1.0)
    bsdf.inputs["Roughness"].default_value = 0.6
    if subsurface:
        weight = "Subsurface Weight" if "Subsurface Weight" in bsdf.inputs else "Subsurface"
        bsdf.inputs[weight].default_value = 1.0
        bsdf.inputs["Subsurface Radius"].default_value = (0.3, 0.15, 0.1)
        if "Subsurface Scale" in bsdf.inputs:
            bsdf.inputs["Subsurface Scale"].default_value = 0.2
        legacy = "RANDOM_WALK_LEGACY" in _items(bsdf, "subsurface_method")
        bsdf.subsurface_method = "RANDOM_WALK_LEGACY" if legacy else "RANDOM_WALK"
    return mat


def build() -> bpy.types.Scene:
    bpy.ops.wm.read_factory_settings(use_empty=True)
    scene = bpy.context.scene
    scene.render.engine = "CYCLES"
    scene.render.resolution_x, scene.render.resolution_y = 320, 240
    scene.cycles.use_denoising = False
    scene.cycles.sample_clamp_indirect = 0.0

    cam = _object(scene, "Camera", bpy.data.cameras.new("Camera"), (0.0, -7.0, 2.2),
                  (math.radians(78), 0.0, 0.0))
    scene.camera = cam

    floor = _object(scene, "Floor", _mesh("Floor", [(-6, -6, 0), (6, -6, 0), (6, 6, 0),
                                                    (-6, 6, 0)], [(0, 1, 2, 3)]), (0, 0, 0))
    floor.data.materials.append(_material("Floor", (0.6, 0.6, 0.6)))
    # A low-poly sphere-ish block with shading offsets (the terminator shows on coarse meshes).
    bpy.ops.mesh.primitive_uv_sphere_add(segments=10, ring_count=6, radius=0.9,
                                         location=(-1.2, 0.5, 0.9))
    ball = bpy.context.active_object
    ball.name = "Ball"
    ball.data.materials.append(_material("Skin", (0.8, 0.5, 0.4), subsurface=True))
    if _has(ball, "shadow_terminator_shading_offset"):
        ball.shadow_terminator_shading_offset = 0.3
        ball.shadow_terminator_geometry_offset = 0.6
    else:
        ball.cycles.shadow_terminator_offset = 0.3
        ball.cycles.shadow_terminator_geometry_offset = 0.6
    block = _object(scene, "Block", _mesh("Block", [(-.6, -.6, 0), (.6, -.6, 0), (.6, .6, 0),
                                                    (-.6, .6, 0), (-.6, -.6, 1.4),
                                                    (.6, -.6, 1.4), (.6, .6, 1.4),
                                                    (-.6, .6, 1.4)],
                                                   [(0, 1, 5, 4), (1, 2, 6, 5), (2, 3, 7, 6),
                                                    (3, 0, 4, 7), (4, 5, 6, 7)]), (1.4, 0.6, 0))
    node_off = _material("NodesOff", (0.2, 0.4, 0.8))
    if bpy.app.version < (5, 0):
        node_off.use_nodes = True   # 4.x renders the tree only with use_nodes on
    else:
        node_off.use_nodes = False  # 5.0+ ignores it: the tree renders all the same
    block.data.materials.append(node_off)

    lights = []
    for kind, loc, rot in (("POINT", (-2.5, -1.5, 2.5), (0, 0, 0)),
                           ("SPOT", (2.5, -2.0, 3.5), (math.radians(35), 0, math.radians(35))),
                           ("AREA", (0.0, -1.0, 3.8), (math.radians(10), 0, 0)),
                           ("SUN", (0, 0, 5), (math.radians(50), 0, math.radians(-30)))):
        light = bpy.data.lights.new(kind.title(), kind)
        light.energy = {"POINT": 120.0, "SPOT": 300.0, "AREA": 80.0, "SUN": 1.5}[kind]
        if kind == "AREA":
            light.shape, light.size, light.size_y = "RECTANGLE", 1.5, 0.8
        lights.append(_object(scene, kind.title(), light, loc, rot).data)
    # A light's node tree: rendered with use_nodes on, and since 5.2 whatever use_nodes says.
    spot = lights[1]
    spot.use_nodes = True
    emission = next(n for n in spot.node_tree.nodes if n.bl_idname == "ShaderNodeEmission")
    emission.inputs["Strength"].default_value = 2.0
    if bpy.app.version >= (5, 2):
        spot.use_nodes = False
    if _has(lights[0], "exposure"):
        lights[0].exposure = 1.0                          # × 2
        lights[1].use_temperature, lights[1].temperature = True, 3200.0
        lights[2].exposure = -0.5
        lights[2].normalize = False                        # strength not divided by the area
        lights[2].energy = 30.0
        lights[3].use_temperature, lights[3].temperature = True, 8000.0

    world = scene.world = bpy.data.worlds.new("World")
    world.use_nodes = True
    nodes = world.node_tree.nodes
    background = next(n for n in nodes if n.bl_idname == "ShaderNodeBackground")
    background.inputs["Strength"].default_value = 0.3
    if bpy.app.version < (5, 0):
        # 4.x's Nishita sky is 4.3's; 5.0 replaced it (a warning: export/compat.py), so 5.x
        # renders a plain world here.
        sky = nodes.new("ShaderNodeTexSky")
        sky.sky_type, sky.dust_density = "NISHITA", 2.0
        sky.sun_elevation, sky.sun_rotation = math.radians(25), math.radians(40)
        sky.sun_disc = False
        world.node_tree.links.new(sky.outputs[0], background.inputs["Color"])
    else:
        background.inputs["Color"].default_value = (0.4, 0.5, 0.7, 1.0)
    return scene


def main(argv: list[str]) -> int:
    if len(argv) != 1 or argv[0] in ("-h", "--help"):
        print(__doc__)
        return 0 if argv[:1] in (["-h"], ["--help"]) else 2
    build()
    out = Path(argv[0]).resolve()
    out.parent.mkdir(parents=True, exist_ok=True)
    bpy.ops.wm.save_as_mainfile(filepath=str(out))
    print(f"version_scene: Blender {bpy.app.version_string} → {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
