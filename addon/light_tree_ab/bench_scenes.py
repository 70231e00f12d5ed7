"""Cycles XML scenes of the benchmark suite (`scripts/bench.py`), beyond `builtin_scenes`.

Same room, camera and integrator as the built-in scenes (its helpers are reused), different
lights; each stresses one part of the light tree:

- `many_points`: 1000 point lights of varied colour and strength in a 10×10×10 lattice above
  the room — deep trees of point clusters (`light_tree_point_realign`'s case, and `unscaled`
  against a sun fill light).
- `spot_array`: a 6×4 array of spots of 15–60° with blends 0–1, aimed at the floor and wall,
  plus a dim area fill light — cone bounds of many narrow emitters.
- `textured_mesh`: a curved emissive panel of 10 368 triangles whose emission is a checker
  texture (bright and nearly black cells), plus a point light — the tree only knows the
  shader-wide emission estimate, not the texture.
- `sun_env`: a sun and an HDR-like equirectangular world (written next to the scene as an
  EXR): a dim sky, a bright region just above the horizon and one near the zenith —
  `background_energy` (the sin θ weight) and the sun against the world.

Deterministic: no random numbers, only closed-form patterns.
"""
from __future__ import annotations

import math
from pathlib import Path
from typing import Callable

import numpy as np

from .builtin_scenes import _black_world, _emission_shader, _lamp, _room
from .export.xml_writer import CyclesXML, light_tfm

IDENTITY3 = [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]]


def many_points(doc: CyclesXML, width: int, height: int, folder: Path) -> None:
    _room(doc, width, height)
    _emission_shader(doc, "lamp")
    for i in range(10):
        for j in range(10):
            for k in range(10):
                h = ((i * 100 + j * 10 + k) * 2654435761 % 1009) / 1009.0
                pos = (-4.5 + i, -4.0 + 0.7 * j, 1.2 + 0.35 * k)
                _lamp(doc, "point", light_tfm(pos),
                      (0.2 + 1.6 * h, 0.2 + 1.2 * (1 - h), 0.3 + 0.8 * h * h), size=0.03)
    _lamp(doc, "distant", light_tfm((0, 0, 0), (-0.6, 0.3, -0.5)), (0.2, 0.2, 0.25),
          angle=math.radians(5.0))
    _black_world(doc)


def spot_array(doc: CyclesXML, width: int, height: int, folder: Path) -> None:
    _room(doc, width, height)
    _emission_shader(doc, "lamp")
    for i in range(6):
        for j in range(4):
            n = i * 4 + j
            pos = (-3.75 + 1.5 * i, -3.0 + 1.2 * j, 4.2)
            target = (pos[0] * 0.8, 2.9 if j == 3 else pos[1] + 0.8, 0.0 if j < 3 else 1.5)
            direction = [t - p for t, p in zip(target, pos)]
            angle = math.radians(15.0 + 45.0 * ((n * 7) % 24) / 23.0)
            blend = ((n * 5) % 24) / 23.0
            s = 40.0 + 60.0 * ((n * 11) % 24) / 23.0
            _lamp(doc, "spot", light_tfm(pos, direction), (s, 0.9 * s, 0.8 * s), size=0.05,
                  spot_angle=angle, spot_smooth=blend)
    _lamp(doc, "area", light_tfm((0.0, -3.0, 4.5), (0.0, 0.4, -1.0)), (8.0, 8.0, 10.0),
          size=1.0, sizeu=2.0, sizev=1.0)
    _black_world(doc)


def textured_mesh(doc: CyclesXML, width: int, height: int, folder: Path) -> None:
    _room(doc, width, height)
    _emission_shader(doc, "lamp")
    doc.shader("checker_glow",
               [("texture_coordinate", "coord", {}),
                ("checker_texture", "check", {"color1": (1.0, 0.85, 0.6),
                                              "color2": (0.01, 0.01, 0.02), "scale": 6.0}),
                ("emission", "e", {"strength": 6.0})],
               [("coord generated", "check vector"), ("check color", "e color"),
                ("e emission", "output surface")])
    # A 73×73-vertex panel (72×72 quads = 10 368 triangles), bent into a quarter cylinder
    # above the back of the room, facing the floor and the camera.
    n = 73
    u = np.linspace(0.0, 1.0, n)
    gu, gv = np.meshgrid(u, u)
    ang = gv * (math.pi / 2)
    P = np.stack([-3.0 + 6.0 * gu, 2.8 - 1.5 * np.sin(ang), 4.5 - 1.5 * (1 - np.cos(ang))],
                 axis=-1).reshape(-1, 3)
    idx = np.arange(n * n).reshape(n, n)
    quads = np.stack([idx[:-1, :-1], idx[:-1, 1:], idx[1:, 1:], idx[1:, :-1]], axis=-1)
    with doc.state(shader="checker_glow", interpolation="flat"):
        doc.mesh(P.tolist(), quads.reshape(-1, 4).tolist())
    _lamp(doc, "point", light_tfm((-2.5, -2.0, 2.0)), (20.0, 20.0, 25.0), size=0.1)
    _black_world(doc)


def _hdr_map(path: Path, w: int = 256, h: int = 128) -> None:
    """Equirectangular: a dim blue sky, a bright warm region 5° above the horizon and a bright
    cool one 10° from the zenith; black below the horizon (a ground)."""
    import OpenImageIO as oiio
    theta = (np.arange(h) + 0.5) / h * math.pi            # from the zenith
    phi = (np.arange(w) + 0.5) / w * 2 * math.pi
    th, ph = np.meshgrid(theta, phi, indexing="ij")
    sky = np.where(th < math.pi / 2, 1.0, 0.02)
    img = np.stack([0.15 * sky, 0.2 * sky, 0.35 * sky], axis=-1)

    def blob(th0: float, ph0: float, radius: float, rgb) -> None:
        d = np.stack([np.sin(th) * np.cos(ph), np.sin(th) * np.sin(ph), np.cos(th)], axis=-1)
        c = np.array([math.sin(th0) * math.cos(ph0), math.sin(th0) * math.sin(ph0),
                      math.cos(th0)])
        ang = np.arccos(np.clip(d @ c, -1.0, 1.0))
        img[...] += np.exp(-(ang / radius) ** 2)[..., None] * np.asarray(rgb)

    blob(math.radians(85.0), math.radians(100.0), math.radians(4.0), (120.0, 90.0, 45.0))
    blob(math.radians(10.0), math.radians(250.0), math.radians(5.0), (45.0, 60.0, 90.0))
    out = oiio.ImageOutput.create(str(path))
    if out is None:
        raise OSError(f"cannot write {path}: {oiio.geterror()}")
    out.open(str(path), oiio.ImageSpec(w, h, 3, oiio.FLOAT))
    out.write_image(img.astype(np.float32))
    out.close()


def sun_env(doc: CyclesXML, width: int, height: int, folder: Path) -> None:
    _room(doc, width, height)
    _emission_shader(doc, "lamp")
    _lamp(doc, "distant", light_tfm((0, 0, 0), (0.4, 0.7, -0.6)), (2.0, 1.9, 1.7),
          angle=math.radians(1.0))
    path = folder / "sun_env_hdr.exr"
    _hdr_map(path)
    doc.background([("texture_coordinate", "coord", {}),
                    ("environment_texture", "env", {"filename": path.name}),
                    ("background", "bg", {"strength": 1.0})],
                   [("coord generated", "env vector"), ("env color", "bg color"),
                    ("bg background", "output surface")])
    with doc.state(shader="default_background"):
        doc.light("background", IDENTITY3, use_mis=True, map_resolution=256)


# name -> (builder, light kinds present), as builtin_scenes.SCENES
SCENES: dict[str, tuple[Callable[..., None], frozenset[str]]] = {
    "many_points": (many_points, frozenset({"point", "point_cluster", "sun"})),
    "spot_array": (spot_array, frozenset({"spot", "area"})),
    "textured_mesh": (textured_mesh, frozenset({"mesh", "point"})),
    "sun_env": (sun_env, frozenset({"sun", "background"})),
}


def write_scene(name: str, path: Path, width: int = 320, height: int = 240) -> Path:
    if name not in SCENES:
        raise ValueError(f"unknown benchmark scene '{name}'; allowed: {', '.join(SCENES)}")
    path.parent.mkdir(parents=True, exist_ok=True)
    doc = CyclesXML()
    SCENES[name][0](doc, width, height, path.parent)
    doc.write(path)
    return path
