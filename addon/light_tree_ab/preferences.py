"""The add-on's Preferences (the patched binary's path) and the binary lookup of locate.py as
Blender sees it: the scene's override, the Preferences path, then the bundle inside each
enabled copy of the add-on (this one first), the project build and PATH.

`scripts/ab_render.py` runs the project's own copy of these modules next to an installed
extension; it finds that extension's Preferences and bundle here too.
"""
from __future__ import annotations

import sys
from pathlib import Path

import bpy
from bpy.props import StringProperty
from bpy.types import AddonPreferences

from . import locate

PACKAGE = __package__
ADDON_ID = PACKAGE.rpartition(".")[2]     # "light_tree_ab", also inside bl_ext.<repo>.


def enabled_copies() -> list[tuple[str, AddonPreferences | None, Path]]:
    """(module name, its preferences, its folder) of every enabled Light Tree A/B, this
    package first: the legacy add-on is `light_tree_ab`, an extension `bl_ext.<repo>.light_tree_ab`."""
    copies = []
    for name, addon in bpy.context.preferences.addons.items():
        if name.rpartition(".")[2] != ADDON_ID or name not in sys.modules:
            continue
        copies.append((name, addon.preferences, Path(sys.modules[name].__file__).parent))
    copies.sort(key=lambda c: c[0] != PACKAGE)
    if PACKAGE not in (c[0] for c in copies):
        copies.insert(0, (PACKAGE, None, Path(__file__).parent))
    return copies


def binary(scene_override: str = "") -> Path:
    """The patched binary to run; locate.BinaryNotFound names where it looked."""
    copies = enabled_copies()
    set_paths = [("this scene's Patched Cycles path", bpy.path.abspath(scene_override)
                  if scene_override else "")]
    set_paths += [(f"{locate.PREFERENCES_HINT}" + ("" if name == PACKAGE else f" ({name})"),
                   bpy.path.abspath(prefs.binary) if prefs and prefs.binary else "")
                  for name, prefs, _ in copies if prefs is not None]
    return locate.find(set_paths, [folder for _, _, folder in copies])


class LightTreeABPreferences(AddonPreferences):
    bl_idname = PACKAGE

    binary: StringProperty(
        name="Patched Cycles", subtype="FILE_PATH", default="",
        description="The patched standalone Cycles binary. Empty: the one bundled with the "
                    "extension, else the project's build ($LTAB_BUILD_DIR), else `cycles` on PATH")

    def draw(self, context: bpy.types.Context) -> None:
        layout = self.layout
        layout.prop(self, "binary")
        try:
            layout.label(text=f"Renders with {binary()}", icon='CHECKMARK')
        except locate.BinaryNotFound as e:
            draw_not_found(layout, e)


def draw_not_found(layout: bpy.types.UILayout, error: locate.BinaryNotFound) -> None:
    """The lookup's error as a box: what is wrong, each place looked at, what to do."""
    box = layout.box()
    box.alert = True
    box.label(text=error.summary[:1].upper() + error.summary[1:], icon='ERROR')
    for line in error.looked:
        box.label(text=line)
    for line in error.advice:
        box.label(text=line[:1].upper() + line[1:])


def register() -> None:
    bpy.utils.register_class(LightTreeABPreferences)


def unregister() -> None:
    bpy.utils.unregister_class(LightTreeABPreferences)
