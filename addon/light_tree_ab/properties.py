"""Scene settings of the add-on: `scene.light_tree_ab` (a PropertyGroup, as Cycles' own
`scene.cycles`).

The variant enums list what the patched binary accepts (`runner.allowed_values()`, asked once
per binary file and cached by its path and modification time), with `variants.SOCKETS` as the
fallback while no binary is found and as the source of the descriptions. One enum per socket of
that table, so a socket added there appears here without a second list.
"""
from __future__ import annotations

import functools
import zlib
from pathlib import Path

import bpy
from bpy.props import BoolProperty, EnumProperty, IntProperty, PointerProperty, StringProperty
from bpy.types import PropertyGroup

from . import runner, variants


def _number(value: str) -> int:
    """A stable enum number per value, so that a saved choice survives values being added."""
    return zlib.crc32(value.encode()) & 0x7FFFFFFF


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
    """The patched binary to use; RenderError (naming the build command) when it is missing."""
    path = Path(bpy.path.abspath(settings.binary)) if settings.binary else runner.default_binary()
    return runner.check_binary(path)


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
    return [(v, v + (" (default, upstream)" if v == default else ""),
             f"{v}" + (": upstream 4.3 behaviour" if v == default else ""), _number(v))
            for v in values]


def _variant_properties() -> dict[str, object]:
    props: dict[str, object] = {}
    for name, spec in variants.SOCKETS.items():
        props[name] = EnumProperty(name=name.replace("_", " ").title(), description=spec.doc,
                                   items=_enum_items(name), default=_number(spec.default))
        props[f"ab_{name}"] = BoolProperty(
            name=name.replace("_", " ").title(), default=True,
            description=f"Render every value of {name} in the A/B")
    return props


class LightTreeABSettings(PropertyGroup):
    binary: StringProperty(
        name="Patched Cycles", subtype="FILE_PATH", default="",
        description="The patched standalone Cycles binary (empty: the project's build, "
                    "build/patched/bin/cycles; build it with `make build`)")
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


def register() -> None:
    bpy.utils.register_class(LightTreeABSettings)
    bpy.types.Scene.light_tree_ab = PointerProperty(type=LightTreeABSettings,
                                                    name="Light Tree A/B")


def unregister() -> None:
    del bpy.types.Scene.light_tree_ab
    bpy.utils.unregister_class(LightTreeABSettings)
    clear_cache()
