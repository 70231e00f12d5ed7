"""The stress matrix: hard light configurations, each a tiny Cycles XML scene (issue: numerical
stability). Valid cases must render with exit 0 and finite pixels under every variant; invalid
input must be refused with a one-line error. Used by tests/test_stress_matrix.py and by
scripts/stress_upstream.py (which runs the same cases on the unpatched control).
"""
from __future__ import annotations

import math
from pathlib import Path
from typing import Callable

import numpy as np

from light_tree_ab.export.xml_writer import CyclesXML, camera_look_at, light_tfm, matmul, scale, translate

WIDTH, HEIGHT = 32, 24
Case = Callable[[CyclesXML, Path], None]


def _base(doc: CyclesXML, world: str = "black") -> None:
    doc.element("integrator", max_bounce=1, use_adaptive_sampling=False)
    with doc.transform(camera_look_at((0.0, -6.0, 3.0), (0.0, 0.0, 0.5))):
        doc.element("camera", type="perspective", fov=math.radians(60.0), width=WIDTH,
                    height=HEIGHT)
    doc.shader("diffuse", [("diffuse_bsdf", "d", {"color": (0.7, 0.7, 0.7)})],
               [("d bsdf", "output surface")])
    doc.shader("lamp", [("emission", "e", {"color": (1.0, 1.0, 1.0), "strength": 1.0})],
               [("e emission", "output surface")])
    with doc.state(shader="diffuse", interpolation="flat"):
        doc.mesh([(-5, -5, 0), (5, -5, 0), (5, 5, 0), (-5, 5, 0)], [(0, 1, 2, 3)])
        doc.mesh([(-1, 1, 0), (1, 1, 0), (1, 1, 2), (-1, 1, 2)], [(0, 1, 2, 3)])
    if world == "black":
        doc.background([("background", "bg", {"color": (0.0, 0.0, 0.0), "strength": 0.0})],
                       [("bg background", "output surface")])


def _lamp(doc: CyclesXML, light_type: str, tfm, strength=(10.0, 10.0, 10.0), **attrs) -> None:
    with doc.state(shader="lamp"):
        doc.light(light_type, tfm, strength=strength, use_camera=False, use_mis=True, **attrs)


def _with_point(doc: CyclesXML) -> None:
    """A plain point light next to the hard one, so the tree has a choice to make."""
    _lamp(doc, "point", light_tfm((2.0, -2.0, 2.0)), (20.0, 20.0, 20.0), size=0.1)


def _sun(direction, angle_deg=1.0, **attrs) -> Case:
    def case(doc, folder):
        _base(doc)
        _with_point(doc)
        _lamp(doc, "distant", light_tfm((0, 0, 0), direction), (2.0, 2.0, 2.0),
              angle=math.radians(angle_deg), **attrs)
    return case


def _light(light_type: str, position=(0.0, -1.0, 2.5), direction=(0.0, 0.0, -1.0),
           strength=(30.0, 30.0, 30.0), tfm=None, **attrs) -> Case:
    def case(doc, folder):
        _base(doc)
        _with_point(doc)
        _lamp(doc, light_type, tfm if tfm is not None else light_tfm(position, direction),
              strength, **attrs)
    return case


def _emissive_mesh(P, faces, strength=5.0, transform=None) -> Case:
    def case(doc, folder):
        _base(doc)
        _with_point(doc)
        doc.shader("glow", [("emission", "e", {"color": (1.0, 0.9, 0.8), "strength": strength})],
                   [("e emission", "output surface")])
        with doc.transform(transform or [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]):
            with doc.state(shader="glow", interpolation="flat"):
                doc.mesh(P, faces)
    return case


def _one_hot_world(row: float) -> Case:
    """An equirectangular map, black but for one very bright pixel at `row` (0 = top pole,
    1 = bottom pole, 0.5 = horizon)."""
    def case(doc, folder):
        import OpenImageIO as oiio
        w, h = 64, 32
        img = np.zeros((h, w, 3), np.float32)
        img[min(int(row * h), h - 1), w // 3] = 1e4
        path = folder / f"onehot_{row:.2f}.exr"
        out = oiio.ImageOutput.create(str(path))
        out.open(str(path), oiio.ImageSpec(w, h, 3, oiio.FLOAT))
        out.write_image(img)
        out.close()
        _base(doc, world="map")
        _with_point(doc)
        doc.background([("environment_texture", "env", {"filename": path.name}),
                        ("background", "bg", {"strength": 1.0})],
                       [("env color", "bg color"), ("bg background", "output surface")])
        with doc.state(shader="default_background"):
            doc.light("background", [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]], use_mis=True)
    return case


def _black_world_light(doc: CyclesXML, folder: Path) -> None:
    _base(doc)
    _with_point(doc)
    with doc.state(shader="default_background"):
        doc.light("background", [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]], use_mis=True)


def _many_points_past_flt_max(doc: CyclesXML, folder: Path) -> None:
    """1000 point lights of strength 1e36: their energies sum past FLT_MAX (3.4e38)."""
    _base(doc)
    for i in range(1000):
        x, y = (i % 40) * 0.25 - 5.0, (i // 40) * 0.25 - 3.0
        _lamp(doc, "point", light_tfm((x, y, 3.0)), (1e36, 1e36, 1e36), size=0.01)


def _million_triangles_past_flt_max(doc: CyclesXML, folder: Path) -> None:
    """10^6 emissive triangles (a 708×708 grid, area 10) of strength 1e38: their energies sum
    past FLT_MAX under every variant (S·A sums to 1e39, S alone to 1e44)."""
    _base(doc)
    n = 708
    side = math.sqrt(10.0)
    xs = np.linspace(-side / 2, side / 2, n)
    gx, gy = np.meshgrid(xs, xs)
    P = np.stack([gx.ravel(), gy.ravel(), np.full(gx.size, 3.0)], axis=1)
    idx = np.arange(n * n).reshape(n, n)
    quads = np.stack([idx[:-1, :-1], idx[:-1, 1:], idx[1:, 1:], idx[1:, :-1]], axis=-1)
    quads = quads[:, :, ::-1].reshape(-1, 4)  # facing down
    doc.shader("glow", [("emission", "e", {"color": (1.0, 1.0, 1.0), "strength": 1e38})],
               [("e emission", "output surface")])
    with doc.state(shader="glow", interpolation="flat"):
        el = doc.element("mesh")
        el.set("P", " ".join(f"{v:.5g}" for v in P.ravel()))
        el.set("nverts", " ".join(["4"] * len(quads)))
        el.set("verts", " ".join(map(str, quads.ravel())))


D = math.radians
TFM_HUGE = matmul(translate(0.0, -1.0, 2.5), scale(1e15, 1e15, 1e15))
TFM_TINY = matmul(translate(0.0, -1.0, 2.5), scale(1e-15, 1e-15, 1e-15))

VALID: dict[str, Case] = {
    "sun_grazing": _sun((1.0, 0.0, -1e-4)),
    "sun_horizontal": _sun((1.0, 0.0, 0.0)),
    "sun_below_horizon": _sun((1.0, 0.0, 0.5)),
    "sun_angle_0": _sun((0.3, 0.4, -1.0), 0.0),
    "sun_angle_180": _sun((0.3, 0.4, -1.0), 180.0),
    "sun_angle_360": _sun((0.3, 0.4, -1.0), 360.0),
    "sun_angle_1e-20": _sun((0.3, 0.4, -1.0), 1e-20),
    "sun_unnormalized": _sun((0.3, 0.4, -1.0), 20.0, normalize=False),
    "point_size_0": _light("point", size=0.0),
    "point_size_1e-20": _light("point", size=1e-20),
    "point_size_1e20": _light("point", size=1e20),
    "point_strength_0": _light("point", strength=(0.0, 0.0, 0.0), size=0.1),
    "point_strength_1e-20": _light("point", strength=(1e-20, 1e-20, 1e-20), size=0.1),
    "point_strength_1e20": _light("point", strength=(1e20, 1e20, 1e20), size=0.1),
    "point_strength_negative": _light("point", strength=(-30.0, -30.0, -30.0), size=0.1),
    "point_unnormalized": _light("point", size=0.5, normalize=False),
    "point_around_scene": _light("point", position=(0.0, -2.0, 1.0), size=3.0),
    "point_at_camera": _light("point", position=(0.0, -6.0, 3.0), size=0.1),
    "points_coincident": lambda doc, folder: (_light("point", size=0.1)(doc, folder),
                                              _lamp(doc, "point", light_tfm((0.0, -1.0, 2.5)),
                                                    (30.0, 30.0, 30.0), size=0.1)),
    "area_size_0": _light("area", size=0.0, sizeu=1.0, sizev=1.0),
    "area_size_1e-20": _light("area", size=1e-20, sizeu=1.0, sizev=1.0),
    "area_size_1e20": _light("area", size=1e20, sizeu=1.0, sizev=1.0),
    "area_strength_1e20": _light("area", strength=(1e20, 1e20, 1e20), size=1.0),
    "area_strength_negative": _light("area", strength=(-30.0, -30.0, -30.0), size=1.0),
    "area_spread_0": _light("area", size=1.0, spread=0.0),
    "area_spread_1e-30": _light("area", size=1.0, spread=1e-30),
    "area_spread_1e-6": _light("area", size=1.0, spread=1e-6),
    "area_spread_180": _light("area", size=1.0, spread=math.pi),
    "area_ellipse_sliver": _light("area", size=1.0, sizeu=1e-7, sizev=2.0, ellipse=True),
    "area_unnormalized": _light("area", size=2.0, normalize=False, spread=D(30.0)),
    "area_on_surface_up": _light("area", position=(0.0, -1.0, 0.0), direction=(0.0, 0.0, 1.0),
                                 size=1.0),
    "area_on_surface_down": _light("area", position=(0.0, -1.0, 0.0),
                                   direction=(0.0, 0.0, -1.0), size=1.0),
    "area_scale_huge": _light("area", tfm=TFM_HUGE[:3], size=1.0),
    "area_scale_tiny": _light("area", tfm=TFM_TINY[:3], size=1.0),
    "spot_0_blend_0": _light("spot", size=0.1, spot_angle=0.0, spot_smooth=0.0),
    "spot_0_blend_1": _light("spot", size=0.1, spot_angle=0.0, spot_smooth=1.0),
    "spot_180_blend_0": _light("spot", size=0.1, spot_angle=math.pi, spot_smooth=0.0),
    "spot_180_blend_1": _light("spot", size=0.1, spot_angle=math.pi, spot_smooth=1.0),
    "spot_scale_nonuniform": _light("spot", size=0.1, spot_angle=D(40.0),
                                    tfm=[[1.0, 0, 0, 0.0], [0, 1e-6, 0, -1.0], [0, 0, 1.0, 2.5]]),
    "mesh_zero_area_triangle": _emissive_mesh([(0, 0, 1), (1, 0, 1), (2, 0, 1)], [(0, 1, 2)]),
    "mesh_sliver_triangle": _emissive_mesh([(0, 0, 1), (1, 0, 1), (0.5, 1e-7, 1)], [(0, 1, 2)]),
    "mesh_scale_huge": _emissive_mesh([(-1, -1, 0), (1, -1, 0), (1, 1, 0), (-1, 1, 0)],
                                      [(0, 3, 2, 1)], transform=TFM_HUGE),
    "mesh_scale_tiny": _emissive_mesh([(-1, -1, 0), (1, -1, 0), (1, 1, 0), (-1, 1, 0)],
                                      [(0, 3, 2, 1)], transform=TFM_TINY),
    "world_one_hot_north_pole": _one_hot_world(0.0),
    "world_one_hot_south_pole": _one_hot_world(1.0),
    "world_one_hot_horizon": _one_hot_world(0.5),
    "world_black_with_light": _black_world_light,
    "points_1000_energy_past_flt_max": _many_points_past_flt_max,
    "triangles_1e6_energy_past_flt_max": _million_triangles_past_flt_max,
}

# Invalid input: (builder, text the one-line error must contain).
INVALID: dict[str, tuple[Case, str]] = {
    "nan_strength": (_light("point", strength=(math.nan, 1.0, 1.0), size=0.1),
                     'attribute "strength" of <light> has the non-finite number "nan"'),
    "inf_size": (_light("point", size=math.inf),
                 'attribute "size" of <light> has the non-finite number "inf"'),
    "nan_in_light_tfm": (_light("area", tfm=[[math.nan, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 2]],
                                size=1.0),
                         'attribute "tfm" of <light> has the non-finite number "nan"'),
    "overflow_spread": (_light("area", size=1.0, spread="1e39"),
                        'attribute "spread" of <light> has the non-finite number "1e39"'),
}


def write_case(case: Case, path: Path) -> Path:
    doc = CyclesXML()
    case(doc, path.parent)
    doc.write(path)
    return path
