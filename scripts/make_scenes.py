#!/usr/bin/env python3
"""Make the .blend scene suite in blend_files/ (with the `bpy` module or inside Blender).

    python scripts/make_scenes.py [--out blend_files] [NAME ...]
    blender -b -P scripts/make_scenes.py -- [--out blend_files] [NAME ...]

Every scene shares one room (floor, back wall, three blocks with Principled, Diffuse, Glossy,
Mix/Add Shader and a UV-mapped checker material) and differs in its lights: one scene per light
type, an emissive-mesh scene, a textured world (a packed equirectangular image) and the design
note's Figure-1-like mix of all of them. Render settings are the A/B's: Cycles on the CPU, fixed
sample counts (no adaptive sampling, no denoising), small resolution.
"""
from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path
from typing import Callable

import bpy
import numpy as np

REPO = Path(__file__).resolve().parents[1]


def _arguments() -> list[str]:
    if bpy.app.binary_path:
        return sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    return sys.argv[1:]


# -- materials ---------------------------------------------------------------------------------
def _material(name: str) -> tuple[bpy.types.Material, bpy.types.NodeTree]:
    mat = bpy.data.materials.new(name)
    mat.use_nodes = True
    tree = mat.node_tree
    tree.nodes.clear()
    out = tree.nodes.new("ShaderNodeOutputMaterial")
    out.name = "Output"
    return mat, tree


def principled(name: str, color, roughness: float = 0.6) -> bpy.types.Material:
    mat, tree = _material(name)
    bsdf = tree.nodes.new("ShaderNodeBsdfPrincipled")
    bsdf.inputs["Base Color"].default_value = (*color, 1.0)
    bsdf.inputs["Roughness"].default_value = roughness
    tree.links.new(bsdf.outputs["BSDF"], tree.nodes["Output"].inputs["Surface"])
    return mat


def diffuse(name: str, color) -> bpy.types.Material:
    mat, tree = _material(name)
    d = tree.nodes.new("ShaderNodeBsdfDiffuse")
    d.inputs["Color"].default_value = (*color, 1.0)
    tree.links.new(d.outputs["BSDF"], tree.nodes["Output"].inputs["Surface"])
    return mat


def glossy_mix(name: str) -> bpy.types.Material:
    """Mix Shader of Diffuse and Glossy, the factor from Layer Weight: a coated look."""
    mat, tree = _material(name)
    d = tree.nodes.new("ShaderNodeBsdfDiffuse")
    d.inputs["Color"].default_value = (0.2, 0.35, 0.6, 1.0)
    g = tree.nodes.new("ShaderNodeBsdfAnisotropic")
    g.distribution = "GGX"
    g.inputs["Roughness"].default_value = 0.35
    mix = tree.nodes.new("ShaderNodeMixShader")
    mix.inputs["Fac"].default_value = 0.3
    tree.links.new(d.outputs["BSDF"], mix.inputs[1])
    tree.links.new(g.outputs["BSDF"], mix.inputs[2])
    tree.links.new(mix.outputs["Shader"], tree.nodes["Output"].inputs["Surface"])
    return mat


def checker(name: str) -> bpy.types.Material:
    """Texture Coordinate ▸ UV ▸ Mapping ▸ Checker ▸ Principled, plus a faint Add Shader."""
    mat, tree = _material(name)
    coord = tree.nodes.new("ShaderNodeTexCoord")
    mapping = tree.nodes.new("ShaderNodeMapping")
    mapping.inputs["Scale"].default_value = (6.0, 6.0, 1.0)
    tex = tree.nodes.new("ShaderNodeTexChecker")
    tex.inputs["Color1"].default_value = (0.8, 0.8, 0.75, 1.0)
    tex.inputs["Color2"].default_value = (0.25, 0.25, 0.25, 1.0)
    bsdf = tree.nodes.new("ShaderNodeBsdfPrincipled")
    bsdf.inputs["Roughness"].default_value = 0.7
    tree.links.new(coord.outputs["UV"], mapping.inputs["Vector"])
    tree.links.new(mapping.outputs["Vector"], tex.inputs["Vector"])
    tree.links.new(tex.outputs["Color"], bsdf.inputs["Base Color"])
    tree.links.new(bsdf.outputs["BSDF"], tree.nodes["Output"].inputs["Surface"])
    return mat


def emission(name: str, temperature: float, strength: float) -> bpy.types.Material:
    """Blackbody-coloured Emission added to a dark Diffuse (Add Shader): a mesh light."""
    mat, tree = _material(name)
    bb = tree.nodes.new("ShaderNodeBlackbody")
    bb.inputs["Temperature"].default_value = temperature
    em = tree.nodes.new("ShaderNodeEmission")
    em.inputs["Strength"].default_value = strength
    d = tree.nodes.new("ShaderNodeBsdfDiffuse")
    d.inputs["Color"].default_value = (0.05, 0.05, 0.05, 1.0)
    add = tree.nodes.new("ShaderNodeAddShader")
    tree.links.new(bb.outputs["Color"], em.inputs["Color"])
    tree.links.new(em.outputs["Emission"], add.inputs[0])
    tree.links.new(d.outputs["BSDF"], add.inputs[1])
    tree.links.new(add.outputs["Shader"], tree.nodes["Output"].inputs["Surface"])
    return mat


# -- objects -----------------------------------------------------------------------------------
def _link(ob: bpy.types.Object) -> bpy.types.Object:
    bpy.context.scene.collection.objects.link(ob)
    return ob


def box(name: str, location, size, mat: bpy.types.Material, smooth: bool = False,
        bevel: bool = False) -> bpy.types.Object:
    import bmesh
    me = bpy.data.meshes.new(name)
    bm = bmesh.new()
    bmesh.ops.create_cube(bm, size=1.0, calc_uvs=True)
    if bevel:
        bmesh.ops.bevel(bm, geom=bm.edges[:] + bm.verts[:], offset=0.15, segments=3,
                        affect="EDGES")
    bm.to_mesh(me)
    bm.free()
    for poly in me.polygons:
        poly.use_smooth = smooth
    ob = _link(bpy.data.objects.new(name, me))
    ob.location, ob.scale = location, size
    me.materials.append(mat)
    return ob


def plane(name: str, location, size, rotation, mat: bpy.types.Material) -> bpy.types.Object:
    me = bpy.data.meshes.new(name)
    sx, sy = size
    me.from_pydata([(-sx, -sy, 0), (sx, -sy, 0), (sx, sy, 0), (-sx, sy, 0)], [],
                   [(0, 1, 2, 3)])
    me.uv_layers.new(name="UVMap")
    for loop, uv in zip(me.uv_layers[0].data, ((0, 0), (1, 0), (1, 1), (0, 1))):
        loop.uv = uv
    ob = _link(bpy.data.objects.new(name, me))
    ob.location, ob.rotation_euler = location, rotation
    me.materials.append(mat)
    return ob


def light(name: str, kind: str, location, rotation=(0.0, 0.0, 0.0), energy: float = 100.0,
          color=(1.0, 1.0, 1.0), **props) -> bpy.types.Object:
    data = bpy.data.lights.new(name, kind)
    data.energy, data.color = energy, color
    for key, value in props.items():
        setattr(data, key, value)
    ob = _link(bpy.data.objects.new(name, data))
    ob.location, ob.rotation_euler = location, rotation
    return ob


def falloff_nodes(ob: bpy.types.Object) -> None:
    """A light shader: Light Falloff (quadratic) ▸ Emission strength, as a node tree."""
    data = ob.data
    data.use_nodes = True
    tree = data.node_tree
    em = tree.nodes.get("Emission")
    fall = tree.nodes.new("ShaderNodeLightFalloff")
    fall.inputs["Strength"].default_value = 1.0
    fall.inputs["Smooth"].default_value = 0.2
    tree.links.new(fall.outputs["Quadratic"], em.inputs["Strength"])


def room() -> None:
    floor = checker("Floor")
    wall = diffuse("Wall", (0.7, 0.55, 0.4))
    plane("Floor", (0, 0, 0), (6, 6), (0, 0, 0), floor)
    plane("Wall", (0, 3, 2.5), (6, 2.5), (math.pi / 2, 0, 0), wall)
    box("Block", (-2.2, 0.5, 1.4), (0.7, 0.7, 1.4), principled("Clay", (0.7, 0.3, 0.25)))
    box("Coated", (0.0, 1.0, 0.9), (0.9, 0.9, 0.9), glossy_mix("Coated"), smooth=True,
        bevel=True)
    box("Pillar", (2.2, 0.2, 2.0), (0.6, 0.6, 2.0), principled("Stone", (0.6, 0.6, 0.6), 0.4))


def camera(scene: bpy.types.Scene) -> None:
    cam = _link(bpy.data.objects.new("Camera", bpy.data.cameras.new("Camera")))
    cam.location = (0.0, -7.0, 3.2)
    direction = np.array([0.0, 7.0, -2.4])
    # Point −Z at the target: pitch up from straight down by the angle to the horizon.
    cam.rotation_euler = (math.pi / 2 - math.atan2(-direction[2], direction[1]), 0.0, 0.0)
    cam.data.lens = 32.0
    scene.camera = cam


def world_color(scene: bpy.types.Scene, color=(0.02, 0.02, 0.025)) -> None:
    world = bpy.data.worlds.new("World")
    world.use_nodes = True
    world.node_tree.nodes["Background"].inputs["Color"].default_value = (*color, 1.0)
    scene.world = world


def world_sky(scene: bpy.types.Scene, strength: float = 0.5) -> None:
    """Sky Texture (Hosek-Wilkie) with Texture Coordinate ▸ Generated linked: a spatially
    varying world, so Cycles keeps its importance map and tree light."""
    world = bpy.data.worlds.new("Sky")
    world.use_nodes = True
    tree = world.node_tree
    sky = tree.nodes.new("ShaderNodeTexSky")
    sky.sky_type = "HOSEK_WILKIE"
    sky.sun_direction = (0.4, -0.3, 0.25)
    sky.turbidity = 3.0
    coord = tree.nodes.new("ShaderNodeTexCoord")
    bg = tree.nodes["Background"]
    bg.inputs["Strength"].default_value = strength
    tree.links.new(coord.outputs["Generated"], sky.inputs["Vector"])
    tree.links.new(sky.outputs["Color"], bg.inputs["Color"])
    scene.world = world


def world_image(scene: bpy.types.Scene) -> None:
    """Environment Texture of a packed float equirectangular image: bright sky band, a warm
    'sun' spot, dark ground, rotated by a Mapping node."""
    w, h = 128, 64
    u = (np.arange(w) + 0.5) / w
    v = (np.arange(h) + 0.5) / h
    phi, theta = np.meshgrid(u * 2 * np.pi, v * np.pi)       # theta from the bottom row up
    elev = theta - np.pi / 2                                   # −π/2 (down) … π/2 (up)
    sky = np.where(elev[..., None] > 0, np.array([0.35, 0.5, 0.9]) * (0.3 + 0.7 * np.cos(elev[..., None])),
                   np.array([0.05, 0.04, 0.03]))
    sun = np.exp(-(((phi - 2.0) ** 2) + ((elev - 0.5) ** 2)) / 0.01)[..., None]
    rgb = sky + sun * np.array([40.0, 30.0, 18.0])
    img = bpy.data.images.new("Environment", w, h, alpha=True, float_buffer=True)
    img.pixels.foreach_set(np.concatenate([rgb, np.ones((h, w, 1))], axis=2).astype(np.float32)
                           .ravel())
    img.pack()
    world = bpy.data.worlds.new("Environment")
    world.use_nodes = True
    tree = world.node_tree
    env = tree.nodes.new("ShaderNodeTexEnvironment")
    env.image = img
    coord = tree.nodes.new("ShaderNodeTexCoord")
    mapping = tree.nodes.new("ShaderNodeMapping")
    mapping.inputs["Rotation"].default_value = (0.0, 0.0, 0.6)
    tree.links.new(coord.outputs["Generated"], mapping.inputs["Vector"])
    tree.links.new(mapping.outputs["Vector"], env.inputs["Vector"])
    tree.links.new(env.outputs["Color"], tree.nodes["Background"].inputs["Color"])
    world.cycles.sampling_method = "MANUAL"
    world.cycles.sample_map_resolution = 128
    scene.world = world


# -- the scenes --------------------------------------------------------------------------------
def s_point() -> None:
    light("Point.warm", "POINT", (-2.5, -1.5, 2.5), energy=300, color=(1.0, 0.8, 0.6),
          shadow_soft_size=0.3)
    light("Point.small", "POINT", (1.2, -0.5, 0.6), energy=15, shadow_soft_size=0.05)
    p = light("Point.falloff", "POINT", (2.8, 1.8, 3.8), energy=400, color=(0.6, 0.7, 1.0),
              shadow_soft_size=0.6, use_soft_falloff=False)
    falloff_nodes(p)


def s_spot() -> None:
    light("Spot.key", "SPOT", (-2.0, -2.5, 4.0), (0.7, 0.0, -0.6), energy=800,
          spot_size=math.radians(45), spot_blend=0.3, shadow_soft_size=0.2)
    s = light("Spot.oval", "SPOT", (2.5, -1.0, 3.0), (0.5, 0.4, 0.3), energy=500,
              color=(0.7, 0.8, 1.0), spot_size=math.radians(70), spot_blend=0.8,
              shadow_soft_size=0.1)
    s.scale = (1.0, 0.5, 1.0)   # an elliptic cone through the object scale
    light("Spot.narrow", "SPOT", (0.0, -3.0, 1.5), (1.45, 0.0, 0.0), energy=200,
          spot_size=math.radians(20), spot_blend=0.1, shadow_soft_size=0.0)


def s_area() -> None:
    light("Area.square", "AREA", (-2.5, -1.0, 3.5), (0.3, -0.4, 0.0), energy=300, size=1.0)
    light("Area.rect", "AREA", (2.5, -1.5, 3.0), (0.5, 0.5, 0.0), energy=250, shape="RECTANGLE",
          size=2.0, size_y=0.5, color=(1.0, 0.85, 0.7))
    light("Area.disk", "AREA", (0.0, -2.0, 4.5), (0.2, 0.0, 0.0), energy=200, shape="DISK",
          size=1.0, spread=math.radians(60))
    light("Area.ellipse", "AREA", (0.5, 2.5, 1.2), (-1.3, 0.0, 0.0), energy=80, shape="ELLIPSE",
          size=1.5, size_y=0.6, color=(0.6, 0.8, 1.0))


def s_sun() -> None:
    light("Sun", "SUN", (0, 0, 5), (0.6, 0.2, -0.8), energy=3.0, angle=math.radians(3.0),
          color=(1.0, 0.95, 0.85))


def s_mesh_light() -> None:
    plane("Panel.big", (-1.5, 2.9, 3.3), (1.2, 0.4), (math.pi / 2, 0, 0),
          emission("Panel.warm", 3200.0, 6.0))
    plane("Panel.small", (2.4, 1.4, 0.25), (0.15, 0.15), (math.radians(60), 0, 0),
          emission("Panel.hot", 6500.0, 80.0))
    plane("Strip", (0.0, -1.5, 4.0), (2.0, 0.05), (math.pi, 0, 0),
          emission("Strip.cool", 9000.0, 10.0))


def s_world_texture() -> None:
    pass   # the environment image is the only light


def s_figure1() -> None:
    """The design note's Figure 1 setting: many lights of every kind at once, from a dim
    background fill to small bright emitters, so that the tree's energy terms matter."""
    light("Point.warm", "POINT", (-2.5, -1.5, 2.5), energy=150, color=(1.0, 0.8, 0.6),
          shadow_soft_size=0.3)
    light("Point.small", "POINT", (1.2, -0.5, 0.6), energy=10, shadow_soft_size=0.05)
    light("Spot.key", "SPOT", (-2.0, -2.5, 4.0), (0.7, 0.0, -0.6), energy=400,
          spot_size=math.radians(45), spot_blend=0.3, shadow_soft_size=0.2)
    light("Area.rect", "AREA", (2.5, -1.5, 3.0), (0.5, 0.5, 0.0), energy=150, shape="RECTANGLE",
          size=2.0, size_y=0.5, color=(1.0, 0.85, 0.7))
    light("Sun", "SUN", (0, 0, 5), (0.6, 0.2, -0.8), energy=0.8, angle=math.radians(3.0))
    plane("Panel.small", (2.4, 1.4, 0.25), (0.15, 0.15), (math.radians(60), 0, 0),
          emission("Panel.hot", 6500.0, 60.0))


SCENES: dict[str, tuple[Callable[[], None], Callable[[bpy.types.Scene], None]]] = {
    "point": (s_point, world_color),
    "spot": (s_spot, world_color),
    "area": (s_area, world_color),
    "sun": (s_sun, world_color),
    "mesh_light": (s_mesh_light, world_color),
    "world_texture": (s_world_texture, world_image),
    "figure1": (s_figure1, world_sky),
}


def settings(scene: bpy.types.Scene) -> None:
    scene.render.engine = "CYCLES"
    scene.cycles.device = "CPU"
    scene.render.resolution_x, scene.render.resolution_y = 320, 240
    scene.render.resolution_percentage = 100
    scene.cycles.samples = 64
    scene.cycles.use_adaptive_sampling = False
    scene.cycles.use_denoising = False
    scene.cycles.max_bounces = 4
    scene.cycles.diffuse_bounces = 2
    scene.cycles.glossy_bounces = 2
    scene.cycles.transmission_bounces = 2
    scene.cycles.transparent_max_bounces = 4
    scene.render.use_compositing = False
    scene.render.use_sequencer = False


def make(name: str, out: Path) -> Path:
    bpy.ops.wm.read_factory_settings(use_empty=True)
    scene = bpy.context.scene
    build, world = SCENES[name]
    settings(scene)
    room()
    camera(scene)
    build()
    world(scene)
    path = out / f"{name}.blend"
    tmp = out / f".{name}.tmp.blend"
    bpy.ops.wm.save_as_mainfile(filepath=str(tmp), compress=True, check_existing=False)
    tmp.replace(path)
    return path


def main(argv: list[str]) -> int:
    ap = argparse.ArgumentParser(prog="make_scenes.py", description=__doc__.splitlines()[0])
    ap.add_argument("--out", type=Path, default=REPO / "blend_files")
    ap.add_argument("names", nargs="*", help=f"scenes to make (default all: {', '.join(SCENES)})")
    args = ap.parse_args(argv)
    unknown = [n for n in args.names if n not in SCENES]
    if unknown:
        print(f"make_scenes: unknown scene {unknown[0]!r}; allowed: {', '.join(SCENES)}",
              file=sys.stderr)
        return 1
    args.out.mkdir(parents=True, exist_ok=True)
    for name in args.names or SCENES:
        print(f"make_scenes: {make(name, args.out.resolve())}")
    return 0


if __name__ == "__main__":
    sys.exit(main(_arguments()))
