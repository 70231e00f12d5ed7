"""Scene settings of the add-on: `scene.light_tree_ab` (a PropertyGroup, as Cycles' own
`scene.cycles`), and the A/B's progress on the window manager (`light_tree_ab_job`).

The variant enums list what the patched binary accepts (`runner.allowed_values()`, asked once
per binary file and cached by its path and modification time), with `variants.SOCKETS` as the
fallback while no binary is found and as the source of the descriptions. One enum per socket of
that table, so a socket added there appears here without a second list.

Enum item numbers (what a .blend stores) stay below 2**24, the limit of Blender's menus:
enum_numbers.py. Files saved by 0.1 hold its numbers; `migrate_legacy_numbers()` maps them.
"""
from __future__ import annotations

import functools
from pathlib import Path

import bpy
from bpy.app.handlers import persistent
from bpy.props import (BoolProperty, EnumProperty, FloatProperty, IntProperty, PointerProperty,
                       StringProperty)
from bpy.types import PropertyGroup

from . import preferences, runner, variants
from .enum_numbers import enum_number, legacy_number


@functools.lru_cache(maxsize=16)
def _allowed(binary: str, mtime: float, socket: str) -> tuple[str, ...]:
    """The binary's values, in the table's order where the table knows them (the binary lists
    them alphabetically), then any the table does not describe yet."""
    accepted = runner.allowed_values(socket, binary)
    known = [v for v in variants.SOCKETS[socket].values if v in accepted]
    return tuple(known + [v for v in accepted if v not in known])


def allowed_values(settings: "LightTreeABSettings", socket: str) -> tuple[str, ...]:
    """The binary's values for `socket`, or the table's when the binary cannot be asked."""
    try:
        binary = binary_path(settings)
        return _allowed(str(binary), binary.stat().st_mtime, socket)
    except (runner.RenderError, OSError):
        return variants.SOCKETS[socket].values


def clear_cache() -> None:
    _allowed.cache_clear()


def binary_path(settings: "LightTreeABSettings") -> Path:
    """The patched binary to use (locate.py's order, the scene's path first); a RenderError
    naming every place looked at when there is none."""
    return preferences.binary(settings.binary)


def assignment(settings: "LightTreeABSettings") -> dict[str, str]:
    """The variant the panel selects, as Integrator socket → value."""
    return {name: getattr(settings, name) for name in variants.SOCKETS}


def requested(settings: "LightTreeABSettings") -> dict[str, list[str]]:
    """The A/B plan: every value the binary accepts, of each socket ticked for the A/B."""
    return {name: list(allowed_values(settings, name)) for name in variants.SOCKETS
            if getattr(settings, f"ab_{name}")}


def _enum_items(socket: str):
    spec = variants.SOCKETS[socket]

    def items(self, context):
        # Blender needs the strings kept alive: the cache holds the tuples this is built from.
        return _items(allowed_values(self, socket), spec.default)

    return items


@functools.lru_cache(maxsize=64)
def _items(values: tuple[str, ...], default: str) -> list[tuple[str, str, str, int]]:
    # Short names (the field is narrow in the default layout); the tooltip says more.
    return [(v, v + (" (default)" if v == default else ""),
             f"{v}" + (": upstream 4.3 behaviour" if v == default else ""), enum_number(v))
            for v in values]


def _variant_properties() -> dict[str, object]:
    props: dict[str, object] = {}
    for name, spec in variants.SOCKETS.items():
        label = spec.label or name.replace("_", " ").title()
        props[name] = EnumProperty(name=label, description=spec.doc,
                                   items=_enum_items(name), default=enum_number(spec.default))
        props[f"ab_{name}"] = BoolProperty(
            name=label, default=True,
            description=f"Render every value of {name} in the A/B")
    return props


class LightTreeABSettings(PropertyGroup):
    binary: StringProperty(
        name="Patched Cycles", subtype="FILE_PATH", default="",
        description="This scene's patched standalone Cycles binary, overriding the add-on's "
                    "Preferences (empty: the Preferences path, else the bundled binary, else the "
                    "project's build, else `cycles` on PATH)")
    ab_samples: IntProperty(name="Samples", default=16, min=1, soft_max=4096,
                            description="Samples per pixel of each A/B render")
    ab_seeds: IntProperty(name="Seeds", default=4, min=1, soft_max=64,
                          description="Independent renders per variant, for confidence "
                                      "intervals")
    ab_reference_samples: IntProperty(name="Reference Samples", default=512, min=1,
                                      description="Samples of the shared reference render")
    ab_output: StringProperty(name="Output", subtype="DIR_PATH", default="//light_tree_ab/",
                              description="Folder for the A/B EXRs, report and pictures")
    __annotations__.update(_variant_properties())  # noqa: F821  (the class body's annotations)


class LightTreeABJob(PropertyGroup):
    """The running A/B as the panel shows it (set by the operator's timer)."""
    running: BoolProperty(name="Running", default=False)
    fraction: FloatProperty(name="Progress", subtype="FACTOR", min=0.0, max=1.0)
    text: StringProperty(name="Step")


@persistent
def migrate_legacy_numbers(_file: object = None) -> None:
    """Give every scene's stored 0.1 enum numbers (which match no item now) their values."""
    for scene in bpy.data.scenes:
        stored = scene.get("light_tree_ab")
        if stored is None:
            continue
        for name, spec in variants.SOCKETS.items():
            number = stored.get(name)
            current = {enum_number(v) for v in spec.values}
            legacy = {legacy_number(v): v for v in spec.values}
            if isinstance(number, int) and number not in current and number in legacy:
                stored[name] = enum_number(legacy[number])


def register() -> None:
    bpy.utils.register_class(LightTreeABSettings)
    bpy.utils.register_class(LightTreeABJob)
    bpy.types.Scene.light_tree_ab = PointerProperty(type=LightTreeABSettings,
                                                    name="Light Tree A/B")
    bpy.types.WindowManager.light_tree_ab_job = PointerProperty(type=LightTreeABJob)
    bpy.app.handlers.load_post.append(migrate_legacy_numbers)
    try:   # the file already open when the add-on is enabled
        migrate_legacy_numbers()
    except AttributeError:   # bpy.data is not accessible while Blender starts up
        pass


def unregister() -> None:
    bpy.app.handlers.load_post.remove(migrate_legacy_numbers)
    del bpy.types.WindowManager.light_tree_ab_job
    del bpy.types.Scene.light_tree_ab
    bpy.utils.unregister_class(LightTreeABJob)
    bpy.utils.unregister_class(LightTreeABSettings)
    clear_cache()
