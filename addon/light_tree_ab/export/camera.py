"""The scene camera → Cycles XML camera, after `intern/cycles/blender/camera.cpp`.

Blender computes a viewplane (`blender_camera_viewplane()`: sensor fit, aspect, orthographic
scale, shift) and a field of view `2 atan(sensor / 2 / lens / aspectratio)`. The standalone
recomputes the viewplane itself after reading the file (`compute_auto_viewplane()` in
app/cycles_standalone.cpp: ±aspect on the longer side, ±1 on the shorter), so what Blender's
viewplane does is expressed through what the reader keeps: the perspective field of view is set
so that the shorter side spans the same angle, and an orthographic camera's x/y scale sets its
extent. A shift (an off-centre viewplane) or a non-square pixel aspect cannot be expressed
and is reported. No `bpy` import.
"""
from __future__ import annotations

import math
from typing import Any, Callable

from . import compat
from .xml_writer import Matrix, matmul, scale

_PANORAMA = {"EQUIRECTANGULAR": "equirectangular",
             "EQUIANGULAR_CUBEMAP_FACE": "equiangular_cubemap_face",
             "MIRRORBALL": "mirrorball", "FISHEYE_EQUIDISTANT": "fisheye_equidistant",
             "FISHEYE_EQUISOLID": "fisheye_equisolid",
             "FISHEYE_LENS_POLYNOMIAL": "fisheye_lens_polynomial",
             "CENTRAL_CYLINDRICAL": "central_cylindrical"}


def render_size(render: Any) -> tuple[int, int]:
    """render_resolution_x/y() in blender/util.h."""
    pct = render.resolution_percentage / 100.0
    return int(render.resolution_x * pct), int(render.resolution_y * pct)


def _clear_scale(m: Matrix) -> list[list[float]]:
    """transform_clear_scale(): unit-length columns 0–2."""
    out = [list(row) for row in m]
    for c in range(3):
        n = math.sqrt(sum(out[r][c] ** 2 for r in range(3))) or 1.0
        for r in range(3):
            out[r][c] /= n
    return out


def camera(scene: Any, cam_ob: Any, width: int, height: int,
           warn: Callable[[str], None]) -> tuple[list[list[float]], dict[str, Any]]:
    """(camera-to-world 4×4 in Cycles' convention, camera sockets)."""
    render = scene.render
    data = cam_ob.data
    compat.audit(data, f"camera '{cam_ob.name}'", warn)
    attrs: dict[str, Any] = {"width": width, "height": height,
                             "nearclip": data.clip_start, "farclip": data.clip_end}
    ctype = {"ORTHO": "orthographic", "PANO": "panorama"}.get(data.type, "perspective")
    attrs["camera_type"] = ctype
    if render.pixel_aspect_x != render.pixel_aspect_y:
        warn(f"camera '{cam_ob.name}': pixel aspect {render.pixel_aspect_x}:"
             f"{render.pixel_aspect_y} is not exported (the standalone assumes square pixels)")
    if (data.shift_x or data.shift_y) and ctype != "panorama":
        warn(f"camera '{cam_ob.name}': shift ({data.shift_x}, {data.shift_y}) is not exported: "
             f"the standalone recomputes a centred viewplane")
    if render.use_border:
        warn("render region (border) is not exported; the whole frame is rendered")

    # blender_camera_viewplane(): sensor fit and the half extents of the viewplane.
    xratio, yratio = float(width), float(height)
    fit = data.sensor_fit
    horizontal = xratio > yratio if fit == "AUTO" else fit == "HORIZONTAL"
    sensor = data.sensor_height if fit == "VERTICAL" else data.sensor_width
    aspectratio = xratio / yratio if horizontal else yratio / xratio
    xaspect, yaspect = (aspectratio, 1.0) if horizontal else (1.0, aspectratio)
    if ctype == "orthographic":
        xaspect *= data.ortho_scale / (aspectratio * 2.0)
        yaspect *= data.ortho_scale / (aspectratio * 2.0)
    short_half = yaspect if width >= height else xaspect  # the auto viewplane's ±1 side

    m = [list(row) for row in cam_ob.matrix_world]
    if ctype == "panorama":
        attrs["panorama_type"] = _PANORAMA.get(data.panorama_type, "fisheye_equisolid")
        for name in ("fisheye_fov", "fisheye_lens", "latitude_min", "latitude_max",
                     "longitude_min", "longitude_max", "fisheye_polynomial_k0",
                     "fisheye_polynomial_k1", "fisheye_polynomial_k2", "fisheye_polynomial_k3",
                     "fisheye_polynomial_k4"):
            attrs[name] = getattr(data, name)
        if data.panorama_type == "MIRRORBALL":
            fix = [[1, 0, 0, 0], [0, 0, 1, 0], [0, 1, 0, 0], [0, 0, 0, 1]]
        else:
            fix = [[0, -1, 0, 0], [0, 0, 1, 0], [-1, 0, 0, 0], [0, 0, 0, 1]]
        # Fisheye sensor size (blender_camera_sync): in millimetres, fitted like the viewplane.
        if horizontal:
            attrs["sensorwidth"], attrs["sensorheight"] = sensor, sensor * yratio / xratio
        else:
            attrs["sensorwidth"], attrs["sensorheight"] = sensor * xratio / yratio, sensor
        matrix = _clear_scale(matmul(m, fix))
    else:
        # Cycles looks down +Z, Blender's camera down −Z (blender_camera_matrix()).
        matrix = _clear_scale(matmul(m, scale(1.0, 1.0, -1.0)))
        if ctype == "perspective":
            half_tan = (0.5 * sensor) / data.lens / aspectratio
            attrs["fov"] = 2.0 * math.atan(half_tan * short_half)
        else:
            # The auto viewplane spans ±1 on the short side in camera units; scale x and y.
            matrix = matmul(matrix, scale(short_half, short_half, 1.0))

    dof = data.dof
    if dof.use_dof:
        fstop = max(dof.aperture_fstop, 1e-5)
        attrs["aperturesize"] = (1.0 if ctype == "orthographic" else data.lens * 1e-3) / (2 * fstop)
        attrs["blades"] = dof.aperture_blades
        attrs["bladesrotation"] = dof.aperture_rotation
        attrs["aperture_ratio"] = dof.aperture_ratio
        attrs["focaldistance"] = _focal_distance(cam_ob, dof)
    else:
        attrs.update(aperturesize=0.0, blades=0, bladesrotation=0.0, focaldistance=0.0,
                     aperture_ratio=1.0)
    if render.use_motion_blur:
        warn("motion blur is not exported (the XML reader has no motion); rendered without")
    return matrix, attrs


def _focal_distance(cam_ob: Any, dof: Any) -> float:
    """blender_camera_focal_distance(): distance to the focus object along the view axis."""
    target = dof.focus_object
    if target is None:
        return dof.focus_distance
    m = _clear_scale([list(r) for r in cam_ob.matrix_world])
    view = [m[r][2] for r in range(3)]
    d = [m[r][3] - target.matrix_world[r][3] for r in range(3)]
    return abs(sum(a * b for a, b in zip(view, d)))
