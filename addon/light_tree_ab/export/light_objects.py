"""Light objects → Cycles XML lights (`sync_light()` in blender/light.cpp), each instance under
its world matrix with its light's shader; the light kinds it adds are what the variant toggles
act on. No `bpy`.
"""
from __future__ import annotations

import math
from typing import Any

from . import lights
from .context import ExportContext, rows
from .materials import Shaders


def _require_finite(what: str, attrs: dict[str, Any]) -> None:
    """Blender holds NaN and inf in float properties (e.g. a light's power); the patched reader
    refuses them too, but only the exporter can name the object."""
    for key, value in attrs.items():
        values = value if isinstance(value, (list, tuple)) else [value]
        for v in values:
            if isinstance(v, float) and not math.isfinite(v):
                raise ValueError(f"{what}: {key} is {v}, not a finite number; numbers must be "
                                 f"finite")


def export_light(ctx: ExportContext, shaders: Shaders, inst: Any, ob: Any) -> bool:
    """Write one light instance; whether it is a portal (which makes the world a light)."""
    data = ob.data
    ltype, kind = lights.LIGHT_TYPES[data.type]
    attrs = lights.light_sockets(data)
    attrs.update(lights.object_visibility_sockets(ob))
    if ob.lightgroup:
        attrs["lightgroup"] = ob.lightgroup
    link = getattr(ob, "light_linking", None)
    if link is not None and (link.receiver_collection or link.blocker_collection):
        ctx.warn(f"object '{ob.name}': light linking is not exported; it lights everything")
    tfm = rows(inst.matrix_world)[:3]
    _require_finite(f"light '{data.name}' of object '{ob.name}'",
                    {**attrs, "matrix_world": [v for row in tfm for v in row]})
    with ctx.doc.state(shader=shaders.light(data)):
        ctx.doc.light(ltype, tfm, **attrs)
    if kind == "area" and data.spread < math.pi - 1e-6:
        kind = "area_spread"   # the variants table's kind for a narrowed area light
    if kind == "point" and "point" in ctx.kinds:
        ctx.kinds.add("point_cluster")  # two or more: the tree may group them
    ctx.kinds.add(kind)
    ctx.lights += not attrs["is_portal"]
    return bool(attrs["is_portal"])
