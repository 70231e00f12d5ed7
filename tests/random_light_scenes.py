"""Random light rigs for the default bit-identity matrix (tests/test_default_is_upstream.py).

Each scene is a small room with ten lights drawn from one seed: point, spot, area (rectangle,
square, disk, ellipse), sun and emissive meshes (with constant or Checker-textured emission),
of random size, strength, spread, `normalize` and non-uniform scale, some inside a box of
scattering volume, under one of four worlds (black, constant, gradient map, Nishita sky with its
sun). At the defaults the patched build must render each one bit for bit as the unpatched one.
"""
from __future__ import annotations

import math
import random
from pathlib import Path

from light_tree_ab.export.xml_writer import (CyclesXML, camera_look_at, light_tfm, matmul,
                                             scale, translate)

WIDTH, HEIGHT = 48, 36
LIGHTS_PER_SCENE = 10
WORLDS = ("black", "constant", "gradient", "sky")
LIGHT_KINDS = ("point", "spot", "rectangle", "square", "disk", "ellipse", "sun", "mesh",
               "mesh_textured")


def _box(doc: CyclesXML) -> None:
    P = [(-1, -1, -1), (1, -1, -1), (1, 1, -1), (-1, 1, -1),
         (-1, -1, 1), (1, -1, 1), (1, 1, 1), (-1, 1, 1)]
    doc.mesh(P, [(0, 3, 2, 1), (4, 5, 6, 7), (0, 1, 5, 4), (1, 2, 6, 5), (2, 3, 7, 6),
                 (3, 0, 4, 7)])


def _room(doc: CyclesXML) -> None:
    doc.element("integrator", max_bounce=3, max_volume_bounce=1, use_adaptive_sampling=False)
    with doc.transform(camera_look_at((0.0, -7.5, 3.0), (0.0, 0.0, 1.2))):
        doc.element("camera", type="perspective", fov=math.radians(60.0), width=WIDTH,
                    height=HEIGHT)
    doc.shader("diffuse", [("diffuse_bsdf", "d", {"color": (0.7, 0.65, 0.6)})],
               [("d bsdf", "output surface")])
    doc.shader("glossy", [("glossy_bsdf", "g", {"color": (0.8, 0.8, 0.8), "roughness": 0.3})],
               [("g bsdf", "output surface")])
    doc.shader("fog", [("scatter_volume", "v", {"density": 0.25, "anisotropy": 0.3})],
               [("v volume", "output volume")])
    doc.shader("lamp", [("emission", "e", {"color": (1.0, 1.0, 1.0), "strength": 1.0})],
               [("e emission", "output surface")])
    with doc.state(shader="diffuse", interpolation="flat"):
        doc.mesh([(-6, -6, 0), (6, -6, 0), (6, 6, 0), (-6, 6, 0)], [(0, 1, 2, 3)])
        doc.mesh([(-6, 3, 0), (6, 3, 0), (6, 3, 5), (-6, 3, 5)], [(0, 1, 2, 3)])
    with doc.transform(matmul(translate(1.5, 0.5, 0.8), scale(0.6, 0.6, 0.8))):
        with doc.state(shader="glossy", interpolation="flat"):
            _box(doc)
    # The volume: lights inside it are "in a volume" for the tree (volume segments).
    with doc.transform(matmul(translate(-2.0, 0.0, 1.5), scale(1.5, 1.5, 1.5))):
        with doc.state(shader="fog", interpolation="flat"):
            _box(doc)


def _world(doc: CyclesXML, kind: str, rng: random.Random) -> None:
    if kind == "black":
        doc.background([("background", "bg", {"color": (0.0, 0.0, 0.0), "strength": 0.0})],
                       [("bg background", "output surface")])
        return
    if kind == "constant":
        doc.background([("background", "bg", {"color": (0.3, 0.35, 0.4), "strength": 0.5})],
                       [("bg background", "output surface")])
    elif kind == "gradient":
        doc.background([("texture_coordinate", "coord", {}),
                        ("gradient_texture", "grad", {"gradient_type": "spherical"}),
                        ("background", "bg", {"strength": rng.uniform(0.2, 1.5)})],
                       [("coord generated", "grad vector"), ("grad color", "bg color"),
                        ("bg background", "output surface")])
    else:
        doc.background([("texture_coordinate", "coord", {}),
                        ("sky_texture", "sky", {"sky_type": "nishita_improved", "sun_disc": True,
                                                "sun_size": math.radians(rng.uniform(0.5, 5.0)),
                                                "sun_elevation": math.radians(
                                                    rng.uniform(-1.0, 40.0)),
                                                "sun_rotation": rng.uniform(0.0, 6.28)}),
                        ("background", "bg", {"strength": rng.uniform(0.02, 0.3)})],
                       [("coord generated", "sky vector"), ("sky color", "bg color"),
                        ("bg background", "output surface")])
    with doc.state(shader="default_background"):
        doc.light("background", [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]], use_mis=True,
                  map_resolution=64)


def _position(rng: random.Random, in_volume: bool) -> tuple[float, float, float]:
    if in_volume:
        return (-2.0 + rng.uniform(-1.2, 1.2), rng.uniform(-1.2, 1.2), 1.5 + rng.uniform(-1, 1))
    return (rng.uniform(-4.5, 4.5), rng.uniform(-3.5, 2.5), rng.uniform(0.3, 4.5))


def _direction(rng: random.Random) -> tuple[float, float, float]:
    return (rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, -0.1))


def _light(doc: CyclesXML, kind: str, rng: random.Random, index: int) -> None:
    in_volume = rng.random() < 0.3
    pos = _position(rng, in_volume)
    s = rng.uniform(1.0, 80.0)
    strength = (s, s * rng.uniform(0.5, 1.0), s * rng.uniform(0.5, 1.0))
    common = dict(use_camera=False, use_mis=rng.random() < 0.8, normalize=rng.random() < 0.7)
    if kind in ("mesh", "mesh_textured"):
        name = f"glow{index}"
        if kind == "mesh":
            doc.shader(name, [("emission", "e", {"color": (1.0, 0.8, 0.6),
                                                 "strength": rng.uniform(1.0, 20.0)})],
                       [("e emission", "output surface")])
        else:
            doc.shader(name, [("texture_coordinate", "coord", {}),
                              ("checker_texture", "c", {"scale": rng.uniform(1.0, 8.0),
                                                        "color1": (1.0, 0.9, 0.7),
                                                        "color2": (0.05, 0.05, 0.05)}),
                              ("emission", "e", {"strength": rng.uniform(1.0, 20.0)})],
                       [("coord generated", "c vector"), ("c color", "e color"),
                        ("e emission", "output surface")])
        size = rng.uniform(0.1, 0.8)
        with doc.transform(matmul(translate(*pos), scale(size, size * rng.uniform(0.3, 1.5),
                                                         size * rng.uniform(0.3, 1.5)))):
            with doc.state(shader=name, interpolation="flat"):
                _box(doc)
        return
    with doc.state(shader="lamp"):
        if kind == "sun":
            doc.light("distant", light_tfm((0, 0, 0), _direction(rng)),
                      strength=tuple(v * 0.05 for v in strength),
                      angle=math.radians(rng.choice((0.0, 0.5, 3.0, 20.0))), **common)
        elif kind == "point":
            doc.light("point", light_tfm(pos), strength=strength,
                      size=rng.choice((0.0, 0.05, 0.3, 1.0)), **common)
        elif kind == "spot":
            doc.light("spot", light_tfm(pos, _direction(rng), rng.uniform(0.5, 2.0),
                                        rng.uniform(0.5, 2.0)),
                      strength=tuple(4 * v for v in strength), size=rng.choice((0.0, 0.1, 0.4)),
                      spot_angle=math.radians(rng.uniform(10.0, 150.0)),
                      spot_smooth=rng.uniform(0.0, 1.0), **common)
        else:
            sizeu = rng.uniform(0.1, 2.5)
            sizev = {"square": sizeu, "disk": sizeu}.get(kind, rng.uniform(0.1, 2.5))
            spread = rng.choice((180.0, 180.0, 90.0, 30.0, 10.0, 3.0, 0.0))
            doc.light("area", light_tfm(pos, _direction(rng), rng.uniform(0.5, 2.0),
                                        rng.uniform(0.5, 2.0)),
                      strength=strength, size=rng.uniform(0.3, 1.5), sizeu=sizeu, sizev=sizev,
                      ellipse=kind in ("disk", "ellipse"), spread=math.radians(spread),
                      **common)


def write(seed: int, path: Path) -> dict:
    """Write scene `seed` to `path`; return what it holds (world, light kinds)."""
    rng = random.Random(seed)
    doc = CyclesXML()
    _room(doc)
    world = WORLDS[seed % len(WORLDS)]
    _world(doc, world, rng)
    # Every kind in every two scenes at least, the rest drawn at random.
    kinds = [LIGHT_KINDS[(seed * 5 + i) % len(LIGHT_KINDS)] for i in range(5)]
    kinds += [rng.choice(LIGHT_KINDS) for _ in range(LIGHTS_PER_SCENE - len(kinds))]
    for i, kind in enumerate(kinds):
        _light(doc, kind, rng, i)
    doc.write(path)
    return {"world": world, "kinds": kinds}
