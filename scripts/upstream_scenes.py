#!/usr/bin/env python3
"""Scenes in blender/cycles main's XML for the pull requests of upstream/ that have no .blend:
built like three of Blender's render tests of `tests/data/render/light` whose lights have a
spread below 180 degrees. Those .blend files could not be read here (Blender's test data is not
reachable from this machine), so these are scenes of the same kind, named after them, not
copies:

- light_spread: a row of five 0.6 m square area lights 1.6 m above a floor in front of a wall,
  aimed straight down, of spread 1, 10, 30, 60 and 180 degrees and equal strength, and a dim
  uniform world;
- ellipse_light_spread: four round and elliptic area lights of spread 5 to 90 degrees, two
  aimed at the floor and two at the wall, among three boxes, and a dim uniform world;
- multiple_area_lights: a 4 x 3 grid of area lights 2.2 m above a floor with six boxes:
  squares, rectangles and disks of 0.3 to 1.2 m, spreads from 5 to 180 degrees, strengths
  5 to 30; no world light.

    python scripts/upstream_scenes.py OUT_DIR [--width 960] [--height 540]

writes OUT_DIR/<name>.xml for the three. Exit 1 with one line on bad arguments.
"""
from __future__ import annotations

import argparse
import math
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

NAMES = ("light_spread", "ellipse_light_spread", "multiple_area_lights")


def _floats(values) -> str:
    return " ".join(f"{v:.6g}" for v in values)


def _matrix(x, y, z, t) -> str:
    """Cycles XML's `matrix`: the columns (x axis, y axis, z axis, translation) one after another."""
    return _floats([*x, 0.0, *y, 0.0, *z, 0.0, *t, 1.0])


def _sub(a, b):
    return [p - q for p, q in zip(a, b)]


def _cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def _normalize(a):
    n = math.sqrt(sum(c * c for c in a))
    return [c / n for c in a]


def _aim(co, target):
    """The columns of a light's transform at `co` whose -Z axis (where it shines) points at
    `target`."""
    w = _normalize(_sub(co, target))
    up = [0.0, 0.0, 1.0] if abs(w[2]) < 0.99 else [1.0, 0.0, 0.0]
    u = _normalize(_cross(up, w))
    return u, _cross(w, u), w, co


class Scene:
    def __init__(self, width: int, height: int):
        self.root = ET.Element("cycles")
        ET.SubElement(self.root, "integrator", max_bounce="4", sample_clamp_direct="0",
                      sample_clamp_indirect="0", use_light_tree="true")
        self.width, self.height = width, height
        self.lights = 0

    def camera(self, co, target, fov_degrees: float):
        """Cycles' camera looks down its +Z axis, +Y up; `fov` is on the smaller side."""
        f = _normalize(_sub(target, co))
        r = _normalize(_cross(f, [0.0, 0.0, 1.0]))
        u = _cross(r, f)
        t = ET.SubElement(self.root, "transform", matrix=_matrix(r, u, f, co))
        ET.SubElement(t, "camera", width=str(self.width), height=str(self.height),
                      camera_type="perspective", fov=f"{math.radians(fov_degrees):.6g}")

    def diffuse(self, name: str, color):
        shader = ET.SubElement(self.root, "shader", name=name)
        ET.SubElement(shader, "diffuse_bsdf", name="bsdf", color=_floats(color))
        ET.SubElement(shader, "connect", **{"from": "bsdf bsdf", "to": "output surface"})

    def quad(self, shader: str, corner, edge_u, edge_v):
        p = [corner, [a + b for a, b in zip(corner, edge_u)],
             [a + b + c for a, b, c in zip(corner, edge_u, edge_v)],
             [a + b for a, b in zip(corner, edge_v)]]
        state = ET.SubElement(self.root, "state", shader=shader)
        ET.SubElement(state, "mesh", P=_floats(c for v in p for c in v), nverts="4",
                      verts="0 1 2 3")

    def box(self, shader: str, lo, hi):
        (x0, y0, z0), (x1, y1, z1) = lo, hi
        p = [(x0, y0, z0), (x1, y0, z0), (x1, y1, z0), (x0, y1, z0),
             (x0, y0, z1), (x1, y0, z1), (x1, y1, z1), (x0, y1, z1)]
        faces = [(0, 3, 2, 1), (4, 5, 6, 7), (0, 1, 5, 4), (1, 2, 6, 5), (2, 3, 7, 6),
                 (3, 0, 4, 7)]
        state = ET.SubElement(self.root, "state", shader=shader)
        ET.SubElement(state, "mesh", P=_floats(c for v in p for c in v),
                      nverts=" ".join(["4"] * 6), verts=" ".join(str(i) for f in faces for i in f))

    def area_light(self, co, target, power: float, size_u: float, size_v: float,
                   spread_degrees: float, ellipse: bool = False):
        self.lights += 1
        name = f"light{self.lights}"
        shader = ET.SubElement(self.root, "shader", name=name)
        ET.SubElement(shader, "emission", name="emission", color="1 1 1", strength="1")
        ET.SubElement(shader, "connect", **{"from": "emission emission", "to": "output surface"})
        state = ET.SubElement(self.root, "state", shader=name)
        t = ET.SubElement(state, "transform", matrix=_matrix(*_aim(co, target)))
        ET.SubElement(t, "light", light_type="area", sizeu=f"{size_u:.6g}", sizev=f"{size_v:.6g}",
                      ellipse="true" if ellipse else "false",
                      spread=f"{math.radians(spread_degrees):.8g}", strength=_floats([power] * 3),
                      use_mis="true")

    def world(self, strength: float):
        bg = ET.SubElement(self.root, "background")
        ET.SubElement(bg, "background", name="bg", strength=f"{strength:.6g}", color="1 1 1")
        ET.SubElement(bg, "connect", **{"from": "bg background", "to": "output surface"})
        state = ET.SubElement(self.root, "state", shader="default_background")
        ET.SubElement(state, "light", light_type="background", use_mis="true")

    def room(self):
        self.diffuse("floor", [0.6, 0.6, 0.6])
        self.diffuse("wall", [0.7, 0.6, 0.5])
        self.quad("floor", [-6.0, -4.0, 0.0], [12.0, 0.0, 0.0], [0.0, 10.0, 0.0])
        self.quad("wall", [-6.0, 3.0, 0.0], [12.0, 0.0, 0.0], [0.0, 0.0, 5.0])

    def text(self) -> str:
        ET.indent(self.root)
        return ET.tostring(self.root, encoding="unicode") + "\n"


def light_spread(width: int, height: int) -> str:
    s = Scene(width, height)
    s.camera([0.0, -5.5, 3.2], [0.0, 0.8, 0.2], 40.0)
    s.room()
    for i, spread in enumerate((1.0, 10.0, 30.0, 60.0, 180.0)):
        x = -3.2 + 1.6 * i
        s.area_light([x, 0.5, 1.6], [x, 0.5, 0.0], 6.0, 0.6, 0.6, spread)
    s.world(0.05)
    return s.text()


def ellipse_light_spread(width: int, height: int) -> str:
    s = Scene(width, height)
    s.camera([0.0, -5.5, 3.2], [0.0, 0.8, 0.4], 40.0)
    s.room()
    s.diffuse("box", [0.5, 0.55, 0.6])
    s.box("box", [-2.6, -0.5, 0.0], [-1.8, 0.3, 0.8])
    s.box("box", [0.4, 0.6, 0.0], [1.2, 1.4, 1.4])
    s.box("box", [2.2, -1.2, 0.0], [2.8, -0.6, 0.5])
    s.area_light([-2.0, -1.0, 2.5], [-1.5, -0.2, 0.0], 12.0, 0.5, 0.5, 5.0, ellipse=True)
    s.area_light([0.0, -1.5, 2.8], [0.2, -0.4, 0.0], 12.0, 1.2, 0.4, 20.0, ellipse=True)
    s.area_light([1.5, -2.0, 2.5], [2.0, 3.0, 1.5], 20.0, 0.8, 0.8, 45.0, ellipse=True)
    s.area_light([-1.0, -2.0, 2.2], [-1.5, 3.0, 1.0], 20.0, 0.3, 0.3, 90.0, ellipse=True)
    s.world(0.05)
    return s.text()


def multiple_area_lights(width: int, height: int) -> str:
    s = Scene(width, height)
    s.camera([0.0, -6.5, 3.6], [0.0, 0.5, 0.3], 45.0)
    s.room()
    s.diffuse("box", [0.5, 0.55, 0.6])
    for i, (x, y, h) in enumerate(((-3.0, -1.0, 0.6), (-1.0, 1.5, 1.2), (1.2, -0.5, 0.8),
                                   (3.0, 1.0, 1.0), (-2.0, 2.0, 0.4), (0.2, -2.0, 0.5))):
        s.box("box", [x - 0.4, y - 0.4, 0.0], [x + 0.4, y + 0.4, h])
    spreads = (5.0, 180.0, 15.0, 90.0, 30.0, 10.0, 180.0, 45.0, 20.0, 60.0, 8.0, 120.0)
    shapes = ((0.6, 0.6, False), (1.2, 0.3, False), (0.5, 0.5, True), (0.3, 0.3, False),
              (1.0, 1.0, True), (0.8, 0.4, False))
    for k, spread in enumerate(spreads):
        x = -3.3 + 2.2 * (k % 4)
        y = -2.0 + 2.0 * (k // 4)
        size_u, size_v, ellipse = shapes[k % len(shapes)]
        power = (5.0, 12.0, 20.0, 30.0)[(k * 3) % 4]
        s.area_light([x, y, 2.2], [x + 0.3 * ((k % 3) - 1), y + 0.2, 0.0], power, size_u, size_v,
                     spread, ellipse)
    return s.text()


SCENES = {"light_spread": light_spread, "ellipse_light_spread": ellipse_light_spread,
          "multiple_area_lights": multiple_area_lights}


def main(argv: list[str]) -> int:
    ap = argparse.ArgumentParser(prog="upstream_scenes", description=__doc__.split("\n\n")[0])
    ap.add_argument("out", type=Path)
    ap.add_argument("--width", type=int, default=960)
    ap.add_argument("--height", type=int, default=540)
    args = ap.parse_args(argv)
    if args.width < 1 or args.height < 1:
        print(f"upstream_scenes: error: --width and --height must be positive, not "
              f"{args.width} x {args.height}", file=sys.stderr)
        return 1
    args.out.mkdir(parents=True, exist_ok=True)
    for name, make in SCENES.items():
        (args.out / f"{name}.xml").write_text(make(args.width, args.height))
    print(f"upstream_scenes: wrote {', '.join(SCENES)} to {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
