"""Run inside a real Blender window by scripts/screenshot.sh: enable the add-on from the project,
open figure1.blend with Cycles, make the Properties editor fill the window on the Render tab with
Sampling ▸ Lights ▸ Light Tree A/B open, and print "ready" (the screenshot is taken from outside
with ImageMagick: Blender's own screen.screenshot is black under Xvfb)."""
import sys
from pathlib import Path

import addon_utils
import bpy

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO / "addon"))


def _open_by_default(*names: str) -> None:
    """Panels remember open/closed per region; for a fresh window, re-register the closed-by-
    default ones (and then their children) without DEFAULT_CLOSED."""
    for name in names:
        cls = getattr(bpy.types, name)
        bpy.utils.unregister_class(cls)
        cls.bl_options = set(cls.bl_options) - {"DEFAULT_CLOSED"}
        bpy.utils.register_class(cls)


def setup() -> None:
    bpy.ops.wm.open_mainfile(filepath=str(REPO / "blend_files" / "figure1.blend"), load_ui=False)
    addon_utils.enable("light_tree_ab", default_set=True)
    import light_tree_ab.ui as ui
    ui.unregister()
    _open_by_default("CYCLES_RENDER_PT_sampling_lights")
    ui.register()
    window = bpy.context.window_manager.windows[0]
    area = max(window.screen.areas, key=lambda a: a.width * a.height)
    area.type = "PROPERTIES"
    # The editor's tabs exist once it has drawn: choose Render on the next tick.
    bpy.app.timers.register(show_render_tab, first_interval=1.0)


def show_render_tab() -> None:
    window = bpy.context.window_manager.windows[0]
    area = next(a for a in window.screen.areas if a.type == "PROPERTIES")
    area.spaces.active.context = "RENDER"
    with bpy.context.temp_override(window=window, area=area):
        bpy.ops.screen.screen_full_area()
    for panel in ("CYCLES_RENDER_PT_sampling_lights", "LIGHTTREEAB_PT_variants"):
        print(f"screenshot_panel: {panel} registered: {hasattr(bpy.types, panel)}", flush=True)
    print("screenshot_panel: ready", flush=True)


bpy.app.timers.register(setup, first_interval=1.0)
