"""Blender lights and the world light → Cycles XML light sockets, after `sync_light()` and
`sync_background_light()` in `intern/cycles/blender/light.cpp`.

The light's transform is the object's world matrix as is (`get_transform(b_ob.matrix_world())`
in blender/object.cpp): Cycles reads position, direction (−Z) and the area/spot axes, scale
included, from it. Strength is colour × energy; the light's shader is its node tree or, without
one, an Emission of colour 1 and strength 1 (`sync_lights()` in blender/shader.cpp). No `bpy`
import.
"""
from __future__ import annotations

from typing import Any

from . import compat

# Blender light type → (Cycles light_type, the light kind the variants table speaks of).
LIGHT_TYPES = {"POINT": ("point", "point"), "SPOT": ("spot", "spot"),
               "SUN": ("distant", "sun"), "AREA": ("area", "area")}
_AREA_SHAPES = {"SQUARE": (False, False), "RECTANGLE": (True, False),
                "DISK": (False, True), "ELLIPSE": (True, True)}   # (own size_y, ellipse)


def light_sockets(light: Any) -> dict[str, Any]:
    """The type-dependent sockets and strength of a Light datablock."""
    kind = light.type
    attrs: dict[str, Any] = {}
    if kind in ("POINT", "SPOT"):
        attrs["size"] = light.shadow_soft_size
        attrs["is_sphere"] = not light.use_soft_falloff
        if kind == "SPOT":
            attrs["spot_angle"] = light.spot_size
            attrs["spot_smooth"] = light.spot_blend
    elif kind == "SUN":
        attrs["angle"] = light.angle
    elif kind == "AREA":
        own_v, ellipse = _AREA_SHAPES[light.shape]
        attrs.update(size=1.0, sizeu=light.size, sizev=light.size_y if own_v else light.size,
                     ellipse=ellipse, spread=light.spread)
    attrs["strength"] = compat.light_strength(light)
    attrs["normalize"] = compat.light_normalize(light)
    clight = light.cycles
    attrs["cast_shadow"] = light.use_shadow
    attrs["use_mis"] = clight.use_multiple_importance_sampling
    attrs["use_caustics"] = clight.is_caustics_light
    attrs["max_bounces"] = clight.max_bounces
    attrs["is_portal"] = kind == "AREA" and clight.is_portal
    return attrs


def object_visibility_sockets(ob: Any) -> dict[str, bool]:
    """object_ray_visibility() as the light's use_* flags (blender/util.h, light.cpp)."""
    return {"use_camera": ob.visible_camera, "use_diffuse": ob.visible_diffuse,
            "use_glossy": ob.visible_glossy, "use_transmission": ob.visible_transmission,
            "use_scatter": ob.visible_volume_scatter, "is_shadow_catcher": ob.is_shadow_catcher}


def world_light_sockets(world: Any, use_portal: bool) -> dict[str, Any] | None:
    """sync_background_light(): None when the world is not sampled as a light."""
    if world is None:
        return None
    cworld = world.cycles
    sample_as_light = cworld.sampling_method != "NONE"
    if not (sample_as_light or use_portal):
        return None
    return {"map_resolution": cworld.sample_map_resolution
            if cworld.sampling_method == "MANUAL" else 0,
            "use_mis": sample_as_light, "max_bounces": cworld.max_bounces,
            "use_caustics": cworld.is_caustics_light}
