"""Runs inside the real Blender window of the real-window test (`blender --python harness.py`),
as the test's eyes and hands for everything that is not under test; what is under test (picking
a value, F12, Esc, the A/B button) goes through the mouse and keyboard (xdotool).

- A command channel: the driver drops `cmd-NNN.py` into $LTAB_UI_DIR; a timer runs each on
  Blender's main thread, between events as any timer, and writes `cmd-NNN.json` (its `out`
  dict). The driver reads state and prepares the window with it, never to pick a value.
  That the channel answers while the A/B runs is itself the test of a responsive Blender.
- A probe: Ctrl+Shift+Alt+F5 (xdotool, with the mouse somewhere) appends the property or
  operator button under the mouse to probe.jsonl (`context.property`, or the operator the
  hovered button calls), so the driver knows where each row of the panel is.
- Render handlers append render_init / render_complete / render_cancel to events.jsonl.
"""
import json
import os
import re
import traceback

import bpy
from bpy.app.handlers import persistent

UI_DIR = os.environ["LTAB_UI_DIR"]
PROBE_KEY = dict(type="F5", value="PRESS", ctrl=True, shift=True, alt=True)


def _append(name: str, record: dict) -> None:
    with open(os.path.join(UI_DIR, name), "a") as f:
        f.write(json.dumps(record, default=str) + "\n")


class LTABTEST_OT_probe(bpy.types.Operator):
    """Report the button under the mouse"""
    bl_idname = "ltabtest.probe"
    bl_label = "Probe"

    def invoke(self, context, event):
        prop = context.property
        # (owner, path, index): 4.x gives the owning struct and the property's identifier,
        # 5.x the ID and the path from it ("cycles.adaptive_threshold"): keep the identifier.
        name = re.sub(r"\[.*?\]", "", prop[1]).rsplit(".", 1)[-1] if prop else None
        record = {"x": event.mouse_x, "y": event.mouse_y, "prop": name,
                  "owner": type(prop[0]).__name__ if prop else None, "op": None}
        if prop is None:
            # An operator button: the Python command it runs, through Blender's own "Copy
            # Python Command" (it polls for an operator button under the mouse).
            wm = context.window_manager
            wm.clipboard = ""
            try:
                bpy.ops.ui.copy_python_command_button()
                record["op"] = wm.clipboard.split("(")[0].removeprefix("bpy.ops.")
            except RuntimeError:
                pass
        _append("probe.jsonl", record)
        return {'FINISHED'}


def _event(kind):
    @persistent
    def handler(scene, *_):
        _append("events.jsonl", {"event": kind, "engine": scene.render.engine})
    handler.__name__ = f"ltabtest_{kind}"
    return handler


def run_commands():
    for name in sorted(os.listdir(UI_DIR)):
        if not (name.startswith("cmd-") and name.endswith(".py")):
            continue
        path = os.path.join(UI_DIR, name)
        source = open(path).read()
        os.rename(path, path + ".done")
        namespace = {"bpy": bpy, "out": {}}
        try:
            exec(compile(source, name, "exec"), namespace)
        except Exception:
            namespace["out"] = {"error": traceback.format_exc()}
        result = path[:-3] + ".json"
        with open(result + ".tmp", "w") as f:
            json.dump(namespace["out"], f, default=str)
        os.rename(result + ".tmp", result)
    return 0.05


def main():
    bpy.utils.register_class(LTABTEST_OT_probe)
    km = bpy.context.window_manager.keyconfigs.addon.keymaps.new(name="Window", space_type="EMPTY")
    km.keymap_items.new(LTABTEST_OT_probe.bl_idname, **PROBE_KEY)
    for kind in ("render_init", "render_complete", "render_cancel"):
        getattr(bpy.app.handlers, kind).append(_event(kind))
    bpy.app.timers.register(run_commands, first_interval=0.2, persistent=True)
    print("harness: ready", flush=True)


main()
