"""Cycles XML scenes written by the project, for the demo and the build's tests.

Each scene is a function of the resolution that fills a `CyclesXML` document. They share one
room (floor, back wall, three blocks) and differ in their lights, so that each variant can be
shown to change the scenes with the lights it affects and to leave the others bit-identical.
Lights are invisible to the camera, as Blender's are (Cycles XML lights are visible by default).
"""
from __future__ import annotations

import math
from pathlib import Path
from typing import Callable

from light_tree_ab.export.xml_writer import CyclesXML, camera_look_at, light_tfm, translate, matmul, scale

# The light kinds each scene contains (matches `variants.Socket.affects`).
SceneBuilder = Callable[[CyclesXML], None]


def _emission_shader(doc: CyclesXML, name: str, color=(1.0, 1.0, 1.0), strength=1.0) -> None:
    doc.shader(name, [("emission", "e", {"color": color, "strength": strength})],
               [("e emission", "output surface")])


def _room(doc: CyclesXML, width: int, height: int, bounces: int = 2,
          wall: bool = True) -> None:
    """A floor, a back wall (with `wall`) and three boxes, seen from the front; `bounces` for
    every kind of bounce."""
    doc.element("integrator", max_bounce=bounces, max_diffuse_bounce=bounces,
                max_glossy_bounce=bounces, max_transmission_bounce=bounces, max_volume_bounce=0,
                transparent_max_bounce=bounces, use_adaptive_sampling=False, filter_glossy=0.0)
    doc.element("film", filter_width=1.5)
    with doc.transform(camera_look_at((0.0, -7.0, 3.2), (0.0, 0.0, 0.8))):
        doc.element("camera", type="perspective", fov=math.radians(50.0), width=width,
                    height=height, nearclip=0.1, farclip=100.0)
    doc.shader("floor", [("diffuse_bsdf", "d", {"color": (0.6, 0.6, 0.6)})],
               [("d bsdf", "output surface")])
    doc.shader("wall", [("diffuse_bsdf", "d", {"color": (0.7, 0.55, 0.4)})],
               [("d bsdf", "output surface")])
    doc.shader("glossy", [("glossy_bsdf", "g", {"color": (0.8, 0.8, 0.8), "roughness": 0.25})],
               [("g bsdf", "output surface")])
    with doc.state(shader="floor", interpolation="flat"):
        doc.mesh([(-6, -6, 0), (6, -6, 0), (6, 6, 0), (-6, 6, 0)], [(0, 1, 2, 3)])
    if wall:
        with doc.state(shader="wall", interpolation="flat"):
            doc.mesh([(-6, 3, 0), (6, 3, 0), (6, 3, 5), (-6, 3, 5)], [(0, 1, 2, 3)])
    for (x, y, sx, sy, sz, shader) in ((-2.2, 0.5, 0.7, 0.7, 1.4, "wall"),
                                       (0.0, 1.0, 0.9, 0.9, 0.9, "glossy"),
                                       (2.2, 0.2, 0.6, 0.6, 2.0, "floor")):
        with doc.transform(matmul(translate(x, y, sz), scale(sx, sy, sz))):
            with doc.state(shader=shader, interpolation="flat"):
                _box(doc)


def _box(doc: CyclesXML) -> None:
    """A unit-half-size box (outward-facing quads)."""
    P = [(-1, -1, -1), (1, -1, -1), (1, 1, -1), (-1, 1, -1),
         (-1, -1, 1), (1, -1, 1), (1, 1, 1), (-1, 1, 1)]
    faces = [(0, 3, 2, 1), (4, 5, 6, 7), (0, 1, 5, 4), (1, 2, 6, 5), (2, 3, 7, 6), (3, 0, 4, 7)]
    doc.mesh(P, faces)


def _lamp(doc: CyclesXML, light_type: str, tfm, strength, **attrs) -> None:
    with doc.state(shader="lamp"):
        doc.light(light_type, tfm, strength=strength, use_camera=False, use_mis=True, **attrs)


def _sky_world(doc: CyclesXML, strength: float = 0.6) -> None:
    """An analytic sky: bright toward the horizon and the sun, a dark lower half — far from
    constant in θ, so the sin θ weight of the background average matters."""
    # The explicit Generated coordinates matter: an unlinked sky texture does not count as
    # spatially varying, and Cycles then disables the world's importance map and tree light.
    doc.background([("texture_coordinate", "coord", {}),
                    ("sky_texture", "sky", {"sky_type": "hosek_wilkie",
                                            "sun_direction": (0.4, -0.3, 0.25),
                                            "turbidity": 3.0}),
                    ("background", "bg", {"strength": strength})],
                   [("coord generated", "sky vector"), ("sky color", "bg color"),
                    ("bg background", "output surface")])
    with doc.state(shader="default_background"):
        doc.light("background", [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]], use_mis=True,
                  map_resolution=256)


def _black_world(doc: CyclesXML) -> None:
    doc.background([("background", "bg", {"color": (0.0, 0.0, 0.0), "strength": 0.0})],
                   [("bg background", "output surface")])


def _mesh_light(doc: CyclesXML, center, size, strength) -> None:
    """An emissive quad facing down, plus a small emissive box: two triangle sizes."""
    _emission_shader(doc, "glow", (1.0, 0.8, 0.5), strength)
    cx, cy, cz = center
    with doc.state(shader="glow", interpolation="flat"):
        doc.mesh([(cx - size, cy - size, cz), (cx - size, cy + size, cz),
                  (cx + size, cy + size, cz), (cx + size, cy - size, cz)], [(0, 1, 2, 3)])
    with doc.transform(matmul(translate(-0.9, -1.5, 0.15), scale(0.15, 0.15, 0.15))):
        with doc.state(shader="glow", interpolation="flat"):
            _box(doc)


def figure1(doc: CyclesXML, width: int, height: int) -> None:
    """Every light kind together, like the design note's Figure 1."""
    _room(doc, width, height)
    _emission_shader(doc, "lamp")
    _lamp(doc, "point", light_tfm((-2.5, -1.5, 2.5)), (40.0, 30.0, 20.0), size=0.1)
    _lamp(doc, "spot", light_tfm((2.5, -2.0, 4.0), (-0.3, 0.6, -1.0)), (200.0, 200.0, 260.0),
          size=0.05, spot_angle=math.radians(40.0), spot_smooth=0.3)
    _lamp(doc, "area", light_tfm((0.0, -1.0, 4.2), (0.0, 0.0, -1.0)), (60.0, 60.0, 60.0),
          size=1.0, sizeu=1.2, sizev=0.6)
    _lamp(doc, "distant", light_tfm((0, 0, 0), (0.5, 0.8, -0.6)), (1.5, 1.4, 1.2),
          angle=math.radians(3.0))
    _mesh_light(doc, (1.2, -0.5, 3.0), 0.25, 6.0)
    _sky_world(doc)


def lamps(doc: CyclesXML, width: int, height: int) -> None:
    """Point, spot and sun lights, black world."""
    _room(doc, width, height)
    _emission_shader(doc, "lamp")
    _lamp(doc, "point", light_tfm((-2.5, -1.5, 2.5)), (60.0, 40.0, 30.0), size=0.2)
    _lamp(doc, "point", light_tfm((1.5, -2.5, 1.0)), (10.0, 10.0, 20.0), size=0.0)
    _lamp(doc, "spot", light_tfm((2.5, -2.0, 4.0), (-0.3, 0.6, -1.0)), (300.0, 300.0, 300.0),
          size=0.1, spot_angle=math.radians(30.0), spot_smooth=0.5)
    _lamp(doc, "distant", light_tfm((0, 0, 0), (-0.6, 0.3, -0.5)), (0.3, 0.3, 0.4),
          angle=math.radians(5.0))
    _black_world(doc)


def point_spot(doc: CyclesXML, width: int, height: int) -> None:
    """Point and spot lights only, black world: one energy class for every variant."""
    _room(doc, width, height)
    _emission_shader(doc, "lamp")
    _lamp(doc, "point", light_tfm((-2.5, -1.5, 2.5)), (60.0, 40.0, 30.0), size=0.2)
    _lamp(doc, "spot", light_tfm((2.5, -2.0, 4.0), (-0.3, 0.6, -1.0)), (300.0, 300.0, 300.0),
          size=0.1, spot_angle=math.radians(30.0), spot_smooth=0.5)
    _black_world(doc)


def area_mesh(doc: CyclesXML, width: int, height: int) -> None:
    """An area light and an emissive mesh, black world."""
    _room(doc, width, height)
    _emission_shader(doc, "lamp")
    _lamp(doc, "area", light_tfm((-1.0, -1.0, 4.0), (0.2, 0.0, -1.0)), (80.0, 70.0, 60.0),
          size=1.0, sizeu=1.0, sizev=1.0, ellipse=True)
    _mesh_light(doc, (1.5, -0.5, 3.0), 0.3, 5.0)
    _black_world(doc)


def sun_sky(doc: CyclesXML, width: int, height: int) -> None:
    """A sun, a weak point light and the sky world: the background toggle's scene."""
    _room(doc, width, height)
    _emission_shader(doc, "lamp")
    _lamp(doc, "distant", light_tfm((0, 0, 0), (0.5, 0.8, -0.6)), (2.0, 1.9, 1.7),
          angle=math.radians(2.0))
    _lamp(doc, "point", light_tfm((-2.0, -2.0, 1.5)), (15.0, 15.0, 15.0), size=0.1)
    _sky_world(doc, strength=0.8)


def sun_single(doc: CyclesXML, width: int, height: int) -> None:
    """One sun, black world: the scene's only emitter (what `light_tree_single_flat` acts on)."""
    _room(doc, width, height)
    _emission_shader(doc, "lamp")
    _lamp(doc, "distant", light_tfm((0, 0, 0), (0.5, 0.8, -0.6)), (2.0, 1.9, 1.7),
          angle=math.radians(2.0))
    _black_world(doc)


def sun_only(doc: CyclesXML, width: int, height: int) -> None:
    """Two suns, black world: no light whose energy any variant changes."""
    sun_single(doc, width, height)
    _lamp(doc, "distant", light_tfm((0, 0, 0), (-0.6, 0.3, -0.5)), (0.5, 0.6, 0.9),
          angle=math.radians(10.0))


def narrow_spread(doc: CyclesXML, width: int, height: int) -> None:
    """Four area lights with spreads of 5–20° aimed at spots on the floor and the wall, a point
    light and a sun: the scene where the tree's spread-blind area energy undersamples most."""
    _room(doc, width, height)
    _emission_shader(doc, "lamp")
    for (pos, target, spread, strength) in (((-3.0, -2.0, 4.0), (-2.5, -1.0, 0.0), 5.0, 40.0),
                                            ((-1.0, -2.5, 4.5), (-0.5, -0.5, 0.0), 10.0, 60.0),
                                            ((1.0, -3.0, 4.0), (1.5, 3.0, 1.5), 15.0, 80.0),
                                            ((3.0, -1.5, 4.5), (2.5, -1.0, 0.0), 20.0, 100.0)):
        direction = [t - p for t, p in zip(target, pos)]
        _lamp(doc, "area", light_tfm(pos, direction), (strength, strength, strength), size=1.0,
              sizeu=0.5, sizev=0.5, spread=math.radians(spread))
    _lamp(doc, "point", light_tfm((0.0, -1.0, 2.0)), (30.0, 25.0, 20.0), size=0.1)
    _lamp(doc, "distant", light_tfm((0, 0, 0), (-0.6, 0.3, -0.5)), (0.4, 0.4, 0.5),
          angle=math.radians(5.0))
    _black_world(doc)


def points_grid(doc: CyclesXML, width: int, height: int) -> None:
    """64 small point lights of varied strength in a grid above the room, black world: many
    clusters of point lights only (the realignment's case)."""
    _room(doc, width, height)
    _emission_shader(doc, "lamp")
    for i in range(8):
        for j in range(8):
            k = (i * 8 + j) * 2654435761 % 997 / 997.0  # deterministic spread of strengths
            _lamp(doc, "point", light_tfm((-4.2 + 1.2 * i, -3.5 + 0.9 * j, 0.6 + 0.5 * (i % 3))),
                  (1.0 + 6.0 * k, 1.0 + 5.0 * k, 1.0 + 4.0 * (1 - k)), size=0.05)
    _black_world(doc)


def unnormalized(doc: CyclesXML, width: int, height: int) -> None:
    """Lights with `normalize` off (a 0.5 m point light, a 30° spot, a 2 m area light) beside
    a normalized point light: `exact`'s build-time-only terms (S·r² and S·A/π instead of the
    normalized S/(4π) and S/π) change the estimator, and the kernel does no extra work."""
    _room(doc, width, height)
    _emission_shader(doc, "lamp")
    _lamp(doc, "point", light_tfm((-2.5, -1.5, 2.5)), (40.0, 32.0, 25.0), size=0.5,
          normalize=False)
    _lamp(doc, "spot", light_tfm((2.0, -2.0, 3.5), (-0.3, 0.5, -1.0)), (150.0, 150.0, 180.0),
          size=0.1, spot_angle=math.radians(30.0), spot_smooth=0.2, normalize=False)
    _lamp(doc, "area", light_tfm((0.5, -2.5, 4.0), (0.0, 0.3, -1.0)), (25.0, 25.0, 25.0),
          size=1.0, sizeu=2.0, sizev=1.0, normalize=False)
    _lamp(doc, "point", light_tfm((1.2, -0.5, 0.6)), (10.0, 10.0, 10.0), size=0.05)
    _black_world(doc)


def sky_sun_lamps(doc: CyclesXML, width: int, height: int) -> None:
    """A Nishita sky with its sun disc low over the back wall (the disc sampled on its own,
    Generated coordinates), and lamps: a point light in front of the wall, a spot on the floor
    and a small point light near the glossy box. `exact` counts the disc by its irradiance."""
    _room(doc, width, height)
    _emission_shader(doc, "lamp")
    _lamp(doc, "point", light_tfm((-1.5, 2.0, 1.2)), (60.0, 45.0, 30.0), size=0.1)
    _lamp(doc, "spot", light_tfm((2.5, -2.5, 3.5), (-0.4, 0.6, -1.0)), (300.0, 280.0, 250.0),
          size=0.1, spot_angle=math.radians(35.0), spot_smooth=0.3)
    _lamp(doc, "point", light_tfm((0.9, -0.2, 0.4)), (8.0, 8.0, 10.0), size=0.05)
    doc.background([("texture_coordinate", "coord", {}),
                    ("sky_texture", "sky", {"sky_type": "nishita_improved", "sun_disc": True,
                                            "sun_size": math.radians(2.0),
                                            "sun_elevation": math.radians(12.0),
                                            "sun_rotation": math.radians(200.0),
                                            "sun_intensity": 1.0}),
                    ("background", "bg", {"strength": 0.02})],
                   [("coord generated", "sky vector"), ("sky color", "bg color"),
                    ("bg background", "output surface")])
    with doc.state(shader="default_background"):
        doc.light("background", [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]], use_mis=True,
                  map_resolution=0)


def _lamps_over_a_floor(doc: CyclesXML, width: int, height: int) -> None:
    """The room without its wall, 3 bounces, and a handful of local lamps: a point light, a
    spot and a 0.5 m area light, each lighting its own part of the floor."""
    _room(doc, width, height, bounces=3, wall=False)
    _emission_shader(doc, "lamp")
    _lamp(doc, "point", light_tfm((-3.0, -1.5, 1.2)), (20.0, 16.0, 12.0), size=0.1)
    _lamp(doc, "spot", light_tfm((1.0, -2.0, 3.0), (0.2, 0.3, -1.0)), (120.0, 120.0, 150.0),
          size=0.1, spot_angle=math.radians(35.0), spot_smooth=0.3)
    _lamp(doc, "area", light_tfm((3.5, -1.0, 1.5), (0.0, 0.0, -1.0)), (15.0, 15.0, 15.0),
          size=0.5)
    _lamp(doc, "point", light_tfm((0.5, -0.8, 0.3)), (3.0, 3.0, 4.0), size=0.05)


def weak_sun_grey(doc: CyclesXML, width: int, height: int) -> None:
    """Local lamps over a floor under a weak sun and a constant grey world (3 bounces). A
    constant world is no light of the tree (only BSDF samples find it), so the tree chooses
    between the sun, whose bound is the same everywhere, and the lamps by their bounds."""
    _lamps_over_a_floor(doc, width, height)
    _lamp(doc, "distant", light_tfm((0, 0, 0), (-0.4, 0.5, -0.6)), (0.4, 0.38, 0.35),
          angle=math.radians(2.0))
    doc.background([("background", "bg", {"color": (0.5, 0.5, 0.5), "strength": 0.3})],
                   [("bg background", "output surface")])
    with doc.state(shader="default_background"):
        doc.light("background", [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]], use_mis=True,
                  map_resolution=0)


def dusk_lamps(doc: CyclesXML, width: int, height: int) -> None:
    """The same lamps over a floor at dusk: a dim sky, no sun (3 bounces)."""
    _lamps_over_a_floor(doc, width, height)
    _sky_world(doc, strength=0.15)


# name -> (builder, light kinds present)
SCENES: dict[str, tuple[Callable[[CyclesXML, int, int], None], frozenset[str]]] = {
    "figure1": (figure1, frozenset({"point", "spot", "area", "sun", "mesh", "background"})),
    "lamps": (lamps, frozenset({"point", "point_cluster", "spot", "sun"})),
    "point_spot": (point_spot, frozenset({"point", "spot"})),
    "area_mesh": (area_mesh, frozenset({"area", "mesh"})),
    "sun_sky": (sun_sky, frozenset({"sun", "point", "background"})),
    "sun_only": (sun_only, frozenset({"sun"})),
    "sun_single": (sun_single, frozenset({"sun", "single_emitter"})),
    "narrow_spread": (narrow_spread, frozenset({"area_spread", "point", "sun"})),
    "points_grid": (points_grid, frozenset({"point", "point_cluster"})),
    "unnormalized": (unnormalized, frozenset({"point", "point_cluster", "spot", "area",
                                              "unnormalized"})),
    "sky_sun_lamps": (sky_sun_lamps, frozenset({"point", "point_cluster", "spot", "background",
                                                "sky_sun"})),
    # A constant world is no tree emitter (Cycles drops its light): no "background" kind.
    "weak_sun_grey": (weak_sun_grey, frozenset({"point", "point_cluster", "spot", "area",
                                                "sun"})),
    "dusk_lamps": (dusk_lamps, frozenset({"point", "point_cluster", "spot", "area",
                                          "background"})),
}


def write_scene(name: str, path: Path, width: int = 320, height: int = 240) -> Path:
    if name not in SCENES:
        raise ValueError(f"unknown built-in scene '{name}'; allowed: {', '.join(SCENES)}")
    doc = CyclesXML()
    SCENES[name][0](doc, width, height)
    path.parent.mkdir(parents=True, exist_ok=True)
    doc.write(path)
    return path
