#!/usr/bin/env python3
"""Make the .blend scene suite in blend_files/ (with the `bpy` module or inside Blender).

    python scripts/make_scenes.py [--out blend_files] [NAME ...]
    blender -b -P scripts/make_scenes.py -- [--out blend_files] [NAME ...]

Every scene shares one room (floor, back wall, three blocks with Principled, Diffuse, Glossy,
Mix/Add Shader and a UV-mapped checker material) and differs in its lights. The first seven
cover one light type each (`point`, `spot`, `area`, `sun`, `mesh_light`, `world_texture`) and the
design note's Figure-1-like mix of all of them (`figure1`); the benchmark suite's scenes
(`scripts/bench.py`'s default run) add what stresses the tree: `points1000`, `mesh_dense`
(26 496 emissive triangles, one mesh textured), `spot_array`, `narrow_spread`, `sun_env` (an
HDR-like world with bright regions near the horizon and the zenith), `instanced` (scaled and
instanced lights), `interior` (sky through a portal window and lamps) and `sun_lamps` (a weak
sun, a dusk sky, street lamps and lit windows); `demo` (`make demo`'s) is the Figure-1 mix plus
something every variant socket acts on. Each scene function's
docstring says what it stresses. Deterministic: closed-form patterns, no random numbers.
Render settings are the A/B's: Cycles on the CPU, fixed sample counts (no adaptive sampling,
no denoising), small resolution.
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


def _packed_image_world(scene: bpy.types.Scene, name: str, rgb: np.ndarray, map_resolution: int,
                        rotation_z: float | None = None) -> None:
    """A world of one Environment Texture: `rgb` (rows bottom-up) as a packed float image, fed
    by Texture Coordinate ▸ Generated (through a Mapping rotated about z when given), with a
    Manual importance map. Cycles keeps a world light (and its map) only for a world shader
    that varies in space; a texture's Vector counts linked or not (Cycles links an unlinked one
    to default coordinates, ShaderGraph::default_inputs)."""
    h, w = rgb.shape[:2]
    img = bpy.data.images.new(name, w, h, alpha=True, float_buffer=True)
    img.pixels.foreach_set(np.concatenate([rgb, np.ones((h, w, 1))], axis=2).astype(np.float32)
                           .ravel())
    img.pack()
    world = bpy.data.worlds.new(name)
    world.use_nodes = True
    tree = world.node_tree
    env = tree.nodes.new("ShaderNodeTexEnvironment")
    env.image = img
    coord = tree.nodes.new("ShaderNodeTexCoord")
    vector = coord.outputs["Generated"]
    if rotation_z is not None:
        mapping = tree.nodes.new("ShaderNodeMapping")
        mapping.inputs["Rotation"].default_value = (0.0, 0.0, rotation_z)
        tree.links.new(vector, mapping.inputs["Vector"])
        vector = mapping.outputs["Vector"]
    tree.links.new(vector, env.inputs["Vector"])
    tree.links.new(env.outputs["Color"], tree.nodes["Background"].inputs["Color"])
    world.cycles.sampling_method = "MANUAL"
    world.cycles.sample_map_resolution = map_resolution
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
    _packed_image_world(scene, "Environment", rgb, 128, rotation_z=0.6)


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


# -- the benchmark suite's scenes (issue 5): each stresses one part of the light tree --------
def _aim(ob: bpy.types.Object, target) -> None:
    """Point the light's −Z axis at `target` (Blender lights shine along −Z)."""
    from mathutils import Vector
    ob.rotation_euler = (Vector(target) - ob.location).to_track_quat("-Z", "Y").to_euler()


def _hash01(n: int, mod: int = 1009) -> float:
    """A deterministic spread in [0, 1) (Knuth's multiplicative hash), no random numbers."""
    return (n * 2654435761 % mod) / mod


def s_points1000() -> None:
    """1000 small point lights in a 10×10×10 lattice above the room and a dim sun: a deep tree
    of point clusters (the realignment's case, and `unscaled` against a sun)."""
    for i in range(10):
        for j in range(10):
            for k in range(10):
                h = _hash01(i * 100 + j * 10 + k)
                light(f"P.{i}{j}{k}", "POINT", (-4.5 + i, -4.0 + 0.7 * j, 1.2 + 0.35 * k),
                      energy=1.0, color=(0.2 + 1.6 * h, 0.2 + 1.2 * (1 - h), 0.3 + 0.8 * h * h),
                      shadow_soft_size=0.03)
    light("Sun.fill", "SUN", (0, 0, 6), (0.7, 0.0, 2.2), energy=0.2, angle=math.radians(5.0))


def _grid_mesh(name: str, n: int, point: Callable[[np.ndarray, np.ndarray], np.ndarray],
               mat: bpy.types.Material) -> bpy.types.Object:
    """An n×n-vertex grid ((n−1)² quads, 2(n−1)² triangles) through point(u, v), with UVs."""
    u = np.linspace(0.0, 1.0, n)
    gu, gv = np.meshgrid(u, u)
    verts = point(gu, gv).reshape(-1, 3)
    idx = np.arange(n * n).reshape(n, n)
    quads = np.stack([idx[:-1, :-1], idx[:-1, 1:], idx[1:, 1:], idx[1:, :-1]], -1).reshape(-1, 4)
    me = bpy.data.meshes.new(name)
    me.from_pydata(verts.tolist(), [], quads.tolist())
    uv = me.uv_layers.new(name="UVMap")
    uvs = np.stack([gu, gv], -1).reshape(-1, 2)[quads.ravel()]
    uv.data.foreach_set("uv", uvs.astype(np.float32).ravel())
    me.materials.append(mat)
    return _link(bpy.data.objects.new(name, me))


def textured_emission(name: str, strength: float) -> bpy.types.Material:
    """Emission whose colour is a Checker texture (warm cells and nearly black ones): the tree
    sees only the shader-wide emission estimate, not the texture."""
    mat, tree = _material(name)
    coord = tree.nodes.new("ShaderNodeTexCoord")
    tex = tree.nodes.new("ShaderNodeTexChecker")
    tex.inputs["Color1"].default_value = (1.0, 0.85, 0.6, 1.0)
    tex.inputs["Color2"].default_value = (0.01, 0.01, 0.02, 1.0)
    tex.inputs["Scale"].default_value = 6.0
    em = tree.nodes.new("ShaderNodeEmission")
    em.inputs["Strength"].default_value = strength
    tree.links.new(coord.outputs["UV"], tex.inputs["Vector"])
    tree.links.new(tex.outputs["Color"], em.inputs["Color"])
    tree.links.new(em.outputs["Emission"], tree.nodes["Output"].inputs["Surface"])
    return mat


def s_mesh_dense() -> None:
    """Mesh lights with many triangles: a curved panel of 72×72 quads (10 368 triangles) with a
    checker-textured emission, a glowing UV sphere of 128×64 segments (16 128 triangles) with a
    plain one, and a point light: 26 496 emissive triangles in the tree."""
    def panel(gu, gv):
        ang = gv * (math.pi / 2)     # a quarter cylinder above the back, facing floor and camera
        return np.stack([-3.0 + 6.0 * gu, 2.8 - 1.5 * np.sin(ang),
                         4.5 - 1.5 * (1 - np.cos(ang))], -1)
    _grid_mesh("Panel.checker", 73, panel, textured_emission("Panel.checker", 6.0))
    me = bpy.data.meshes.new("Glow")
    import bmesh
    bm = bmesh.new()
    bmesh.ops.create_uvsphere(bm, u_segments=128, v_segments=64, radius=0.35)
    bm.to_mesh(me)
    bm.free()
    me.materials.append(emission("Glow", 4500.0, 3.0))
    ob = _link(bpy.data.objects.new("Glow", me))
    ob.location = (1.0, -1.2, 0.35)
    light("Point.fill", "POINT", (-2.5, -2.0, 2.0), energy=20.0, shadow_soft_size=0.1)


def s_spot_array() -> None:
    """A 6×4 array of spots (15–60° cones, blends 0–1, one with a non-uniform scale) aimed at
    the floor and the wall, plus a dim area fill: cone bounds of many narrow emitters."""
    for i in range(6):
        for j in range(4):
            n = i * 4 + j
            s = light(f"Spot.{n:02d}", "SPOT", (-3.75 + 1.5 * i, -3.0 + 1.2 * j, 4.2),
                      energy=40.0 + 60.0 * ((n * 11) % 24) / 23.0, color=(1.0, 0.9, 0.8),
                      spot_size=math.radians(15.0 + 45.0 * ((n * 7) % 24) / 23.0),
                      spot_blend=((n * 5) % 24) / 23.0, shadow_soft_size=0.05)
            x, y = s.location.x, s.location.y
            _aim(s, (0.8 * x, 2.9 if j == 3 else y + 0.8, 0.0 if j < 3 else 1.5))
            if n == 9:
                s.scale = (1.0, 0.4, 1.0)   # an elliptic cone
    fill = light("Area.fill", "AREA", (0.0, -3.0, 4.5), energy=8.0, shape="RECTANGLE",
                 size=2.0, size_y=1.0, color=(0.8, 0.8, 1.0))
    _aim(fill, (0.0, -2.6, 3.5))


def s_narrow_spread() -> None:
    """Area lights with spreads of 5–20° (square, disk and ellipse) aimed at spots on the floor
    and the wall, a point light and a sun: issue 3's scene, where a spread-blind area energy
    undersamples most."""
    for n, (pos, target, spread, energy, shape) in enumerate((
            ((-3.0, -2.0, 4.0), (-2.5, -1.0, 0.0), 5.0, 40.0, "SQUARE"),
            ((-1.0, -2.5, 4.5), (-0.5, -0.5, 0.0), 10.0, 60.0, "DISK"),
            ((1.0, -3.0, 4.0), (1.5, 3.0, 1.5), 15.0, 80.0, "SQUARE"),
            ((3.0, -1.5, 4.5), (2.5, -1.0, 0.0), 20.0, 100.0, "ELLIPSE"))):
        a = light(f"Area.spread{spread:.0f}", "AREA", pos, energy=energy, shape=shape, size=0.5,
                  size_y=0.35, spread=math.radians(spread))
        _aim(a, target)
    light("Point", "POINT", (0.0, -1.0, 2.0), energy=30.0, color=(1.0, 0.83, 0.67),
          shadow_soft_size=0.1)
    light("Sun", "SUN", (0, 0, 6), (0.7, 0.0, 2.2), energy=0.4, angle=math.radians(5.0))


def s_demo() -> None:
    """`make demo`'s scene: one where every variant socket acts. The Figure-1 mix of
    `s_figure1` (at 0.3 of its strength), plus nine large narrow-spread area lights (5–15°)
    whose beams tile the visible floor and the wall (`exact`'s spread peak), a
    checker-textured emissive panel on the wall (`exact`'s per-triangle mean), a tight
    cluster of four small point lights (the point realignment's cluster) and, from
    `world_nishita`, a Nishita sky whose sun disc lights the wall (`exact`'s sun irradiance,
    the world sockets)."""
    s_figure1()
    # The mix at 0.3 of its strength, so that with the beams and the sun the image stays about
    # in display range (the A/B's pictures clamp at 1).
    for ob in bpy.context.scene.objects:
        if ob.type == "LIGHT":
            ob.data.energy *= 0.3
    panel = bpy.data.materials["Panel.hot"].node_tree.nodes["Emission"].inputs["Strength"]
    panel.default_value *= 0.3
    # Large square lights (2.2 m) with narrow spreads: each beam's core, where the whole spread
    # cone sees the light, is most of its footprint. Six tile the visible floor, three the wall.
    beams = [((x, y, 4.6), (x, y, 0.0)) for y in (-2.2, 0.6) for x in (-2.8, 0.0, 2.8)]
    beams += [((x, -1.6, 4.0), (x, 2.95, 2.2)) for x in (-2.8, 0.0, 2.8)]
    for n, (pos, target) in enumerate(beams):
        spread = 5.0 + 10.0 * ((n * 5) % 9) / 8.0          # 5° to 15°, mixed over the tiles
        a = light(f"Area.spread{n}", "AREA", pos, energy=12.0, shape="SQUARE", size=2.2,
                  spread=math.radians(spread), color=(1.0, 0.95, 0.9))
        _aim(a, target)
    _grid_mesh("Panel.checker", 25,
               lambda gu, gv: np.stack([-3.5 + 2.0 * gu, 2.95 + 0.0 * gu, 3.2 + 1.2 * gv], -1),
               textured_emission("Panel.checker", 8.0))
    for n, (dx, dy) in enumerate(((-0.15, 0.0), (0.15, 0.0), (0.0, -0.15), (0.0, 0.15))):
        light(f"Point.cluster{n}", "POINT", (1.6 + dx, -0.6 + dy, 1.6), energy=6.0,
              color=(0.7, 0.85, 1.0), shadow_soft_size=0.03)


def world_nishita(scene: bpy.types.Scene) -> None:
    """A Nishita sky with its sun disc, 20° up behind the camera's left, lighting the wall,
    dimmed to the lamps' level by the Background strength. Its Vector is unlinked (Blender
    offers none while the sun disc is on): Cycles links it to Generated coordinates, keeps the
    world's importance map and tree light, and samples the disc on its own
    (export.world.guided_sky_sun)."""
    world = bpy.data.worlds.new("Nishita")
    world.use_nodes = True
    tree = world.node_tree
    sky = tree.nodes.new("ShaderNodeTexSky")
    sky.sky_type = "NISHITA"
    sky.sun_disc = True
    sky.sun_size = math.radians(2.0)
    sky.sun_elevation = math.radians(20.0)
    sky.sun_rotation = math.radians(215.0)
    bg = tree.nodes["Background"]
    bg.inputs["Strength"].default_value = 0.018
    tree.links.new(sky.outputs["Color"], bg.inputs["Color"])
    scene.world = world


def world_hdr(scene: bpy.types.Scene) -> None:
    """An HDR-like equirectangular world (a packed float image): a dim blue sky, a bright warm
    region 5° above the horizon and a cool one 10° from the zenith, a dark ground; Manual
    importance map. Stresses the world's sin θ weight (`background_energy`)."""
    w, h = 256, 128
    elev = ((np.arange(h) + 0.5) / h - 0.5) * np.pi         # image rows bottom-up: −π/2 … π/2
    phi = (np.arange(w) + 0.5) / w * 2 * np.pi
    el, ph = np.meshgrid(elev, phi, indexing="ij")
    rgb = np.where(el[..., None] > 0, np.array([0.15, 0.2, 0.35]), np.array([0.003, 0.003, 0.004]))
    d = np.stack([np.cos(el) * np.cos(ph), np.cos(el) * np.sin(ph), np.sin(el)], -1)
    for el0, ph0, radius, colour in ((5.0, 100.0, 4.0, (120.0, 90.0, 45.0)),
                                     (80.0, 250.0, 5.0, (45.0, 60.0, 90.0))):
        e0, p0 = math.radians(el0), math.radians(ph0)
        c = np.array([math.cos(e0) * math.cos(p0), math.cos(e0) * math.sin(p0), math.sin(e0)])
        ang = np.arccos(np.clip(d @ c, -1.0, 1.0))
        rgb = rgb + np.exp(-(ang / math.radians(radius)) ** 2)[..., None] * np.asarray(colour)
    _packed_image_world(scene, "HDR", rgb, 256)


def s_sun_env() -> None:
    """A sharp sun (1°) and the HDR-like world of `world_hdr`: the sun against a world whose
    energy sits near the horizon and near the pole, where the sin θ weight differs most."""
    light("Sun", "SUN", (0, 0, 6), (0.9, 0.0, 2.6), energy=2.0, angle=math.radians(1.0),
          color=(1.0, 0.95, 0.85))


def world_dusk(scene: bpy.types.Scene) -> None:
    """A dusk sky as an equirectangular world (a packed float image): orange at the horizon
    fading to a deep blue zenith, a glow around the low sun's direction, a dark ground; Manual
    importance map."""
    w, h = 256, 128
    elev = ((np.arange(h) + 0.5) / h - 0.5) * np.pi         # image rows bottom-up: −π/2 … π/2
    phi = (np.arange(w) + 0.5) / w * 2 * np.pi
    el, ph = np.meshgrid(elev, phi, indexing="ij")
    t = np.clip(el / (np.pi / 2), 0.0, 1.0)[..., None] ** 0.5
    sky = (1 - t) * np.array([0.25, 0.11, 0.04]) + t * np.array([0.01, 0.015, 0.05])
    rgb = np.where(el[..., None] > 0, sky, np.array([0.01, 0.008, 0.006]))
    d = np.stack([np.cos(el) * np.cos(ph), np.cos(el) * np.sin(ph), np.sin(el)], -1)
    # Image column u holds world azimuth −2πu (Blender's equirectangular mapping), so the glow
    # drawn at 160° is around azimuth 200°, where `s_sun_lamps` puts its sun.
    e0, p0 = math.radians(4.0), math.radians(160.0)
    c = np.array([math.cos(e0) * math.cos(p0), math.cos(e0) * math.sin(p0), math.sin(e0)])
    ang = np.arccos(np.clip(d @ c, -1.0, 1.0))
    rgb = rgb + np.exp(-(ang / math.radians(12.0)) ** 2)[..., None] * np.array([0.8, 0.4, 0.12])
    _packed_image_world(scene, "Dusk", rgb, 256)


def s_sun_lamps() -> None:
    """An exterior at dusk (issue 14's scene): a weak low sun, the dusk sky of `world_dusk`, and
    the lights of a building front (the suite's back wall): two street lamps, a spot over a
    door and four lit windows (emissive planes). Sky, sun and lamps each light part of it: the
    tree must weigh the world and the sun against a few local lights."""
    # −Z toward the scene from elevation 4°, azimuth 200° (from −x, in front of the wall).
    sun_dir = (math.radians(90.0 - 4.0), 0.0, math.radians(200.0 + 90.0))
    light("Sun.dusk", "SUN", (0, 0, 6), sun_dir, energy=0.3, angle=math.radians(1.5),
          color=(1.0, 0.6, 0.35))
    light("Street.left", "POINT", (-3.2, 1.5, 3.0), energy=50.0, color=(1.0, 0.7, 0.4),
          shadow_soft_size=0.1)
    light("Street.right", "POINT", (3.6, 0.5, 3.0), energy=50.0, color=(1.0, 0.7, 0.4),
          shadow_soft_size=0.1)
    spot = light("Door", "SPOT", (0.8, 2.7, 2.6), energy=80.0, spot_size=math.radians(70),
                 spot_blend=0.6, shadow_soft_size=0.05, color=(1.0, 0.85, 0.7))
    _aim(spot, (0.8, 1.5, 0.0))
    for n, (x, z) in enumerate(((-3.5, 3.6), (-1.2, 3.6), (1.8, 3.6), (4.0, 1.6))):
        plane(f"Window.{n}", (x, 2.98, z), (0.5, 0.4), (math.pi / 2, 0, 0),
              emission(f"Window.{n}", 2800.0, 4.0))


def s_instanced() -> None:
    """Scaled and instanced lights: a 'fixture' collection (a point light, a spot with a
    non-uniform scale, a scaled area light and a small emissive cube) instanced five times
    with different transforms and uniform scales, plus a directly non-uniformly scaled area
    light: the light transforms the tree must read through instancing and scale."""
    fixture = bpy.data.collections.new("Fixture")
    objs = [light("F.point", "POINT", (0.0, 0.0, 0.0), energy=40.0, color=(1.0, 0.8, 0.6),
                  shadow_soft_size=0.1),
            light("F.spot", "SPOT", (0.0, 0.0, -0.2), energy=150.0, spot_size=math.radians(40),
                  spot_blend=0.4, shadow_soft_size=0.05),
            light("F.area", "AREA", (0.4, 0.0, 0.1), (0.0, 1.2, 0.0), energy=30.0, size=0.4,
                  color=(0.7, 0.8, 1.0))]
    objs[1].scale = (1.0, 0.5, 1.0)
    objs[2].scale = (2.0, 1.0, 1.0)
    objs.append(box("F.glow", (-0.4, 0.0, 0.0), (0.08, 0.08, 0.08),
                    emission("F.glow", 2500.0, 40.0)))
    scene_coll = bpy.context.scene.collection
    for ob in objs:
        scene_coll.objects.unlink(ob)
        fixture.objects.link(ob)
    for n, (loc, rot_z, scale) in enumerate((((-3.0, -1.5, 3.5), 0.0, 1.0),
                                              ((-1.2, 0.5, 3.0), 0.8, 0.7),
                                              ((0.8, -2.0, 3.8), -0.5, 1.3),
                                              ((2.6, 1.0, 3.2), 1.6, 0.9),
                                              ((3.2, -2.5, 2.4), 2.4, 0.5))):
        inst = _link(bpy.data.objects.new(f"Fixture.{n}", None))
        inst.instance_type = "COLLECTION"
        inst.instance_collection = fixture
        inst.location, inst.rotation_euler, inst.scale = loc, (0.0, 0.0, rot_z), (scale,) * 3
    wide = light("Area.scaled", "AREA", (0.0, -3.5, 2.5), energy=60.0, size=0.5,
                 color=(1.0, 0.9, 0.9))
    _aim(wide, (0.0, 1.0, 0.5))
    wide.scale = (3.0, 0.4, 1.0)


def s_interior() -> None:
    """An interior: a closed room (the camera inside) lit through a window in its left wall by
    a Hosek-Wilkie sky with its sun (the window is a light portal) and by two lamps inside (a
    warm point light and a spot over the table): sky and lamps compete for the tree."""
    wall = diffuse("Interior", (0.75, 0.72, 0.68))
    # The room: x ∈ [−4, 4], y ∈ [−4, 3] (the suite's back wall), z ∈ [0, 4]. The left wall
    # (x = −4) has a window y ∈ [−1, 1.5], z ∈ [1, 3], made of four panels around it.
    plane("Ceiling", (0, -0.5, 4.0), (4.0, 3.5), (math.pi, 0, 0), wall)
    plane("Right", (4.0, -0.5, 2.0), (2.0, 3.5), (0, -math.pi / 2, 0), wall)
    plane("Front", (0, -4.0, 2.0), (4.0, 2.0), (-math.pi / 2, 0, 0), wall)
    for name, (y0, y1, z0, z1) in (("Left.low", (-4.0, 3.0, 0.0, 1.0)),
                                   ("Left.high", (-4.0, 3.0, 3.0, 4.0)),
                                   ("Left.front", (-4.0, -1.0, 1.0, 3.0)),
                                   ("Left.back", (1.5, 3.0, 1.0, 3.0))):
        plane(name, (-4.0, (y0 + y1) / 2, (z0 + z1) / 2), ((z1 - z0) / 2, (y1 - y0) / 2),
              (0, math.pi / 2, 0), wall)
    # The portal fills the window just outside it; its −Z (the emitting side) points into the
    # room (+x), its size along z and size_y along y.
    portal = light("Window", "AREA", (-4.02, 0.25, 2.0), (0.0, -math.pi / 2, 0.0),
                   shape="RECTANGLE", size=2.0, size_y=2.5)
    portal.data.cycles.is_portal = True
    cam = bpy.context.scene.camera
    cam.location = (2.8, -3.6, 2.2)
    _aim(cam, (-1.5, 1.0, 1.3))
    cam.data.lens = 16.0
    light("Lamp", "POINT", (2.5, 2.0, 3.2), energy=60.0, color=(1.0, 0.75, 0.5),
          shadow_soft_size=0.15)
    spot = light("Spot.table", "SPOT", (0.0, 1.0, 3.9), energy=120.0,
                 spot_size=math.radians(50), spot_blend=0.5, shadow_soft_size=0.05)
    _aim(spot, (0.0, 1.0, 0.0))


def world_interior_sky(scene: bpy.types.Scene) -> None:
    """The interior's world: a Hosek-Wilkie sky, low sun from the window's side."""
    world_sky(scene, strength=2.0)
    sky = next(n for n in scene.world.node_tree.nodes if n.bl_idname == "ShaderNodeTexSky")
    sky.sun_direction = (-0.8, 0.1, 0.45)


SCENES: dict[str, tuple[Callable[[], None], Callable[[bpy.types.Scene], None]]] = {
    "point": (s_point, world_color),
    "spot": (s_spot, world_color),
    "area": (s_area, world_color),
    "sun": (s_sun, world_color),
    "mesh_light": (s_mesh_light, world_color),
    "world_texture": (s_world_texture, world_image),
    "figure1": (s_figure1, world_sky),
    "points1000": (s_points1000, world_color),
    "mesh_dense": (s_mesh_dense, world_color),
    "spot_array": (s_spot_array, world_color),
    "narrow_spread": (s_narrow_spread, world_color),
    "sun_env": (s_sun_env, world_hdr),
    "instanced": (s_instanced, world_color),
    "interior": (s_interior, world_interior_sky),
    "sun_lamps": (s_sun_lamps, world_dusk),
    "demo": (s_demo, world_nishita),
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
