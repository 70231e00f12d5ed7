"""The scene as a final render evaluates it, for the exports that do not come from F12.

Python gets only the viewport's evaluated depsgraph (`context.evaluated_depsgraph_get()`), and
a viewport evaluation is not a render's: modifiers use their viewport levels (a Subdivision
Surface's Levels Viewport, not Render), particle systems their display amount, an emitter
shows per "Show Emitter" in the viewport, and objects hidden for renders but shown in the
viewport are there. F12 hands the render engine the render-mode depsgraph; so the A/B, the
headless script and the fidelity check export from inside a render too: a render engine that
exports and draws nothing, run once with `bpy.ops.render.render()`, for the active view layer.
"""
from __future__ import annotations

from typing import Any, Callable

import bpy


class LightTreeABExportEngine(bpy.types.RenderEngine):
    """Registered only while `export()` runs; its render() hands the depsgraph to the job."""
    bl_idname = "LIGHT_TREE_AB_EXPORT"
    bl_label = "Light Tree A/B (export)"
    bl_use_postprocess = False
    bl_use_preview = False

    job: dict = {}

    def render(self, depsgraph: bpy.types.Depsgraph) -> None:
        job = type(self).job
        if "result" in job or "error" in job:
            return   # a second view layer: the active one was exported
        try:
            job["result"] = job["fn"](depsgraph)
        except BaseException as e:  # noqa: BLE001  (re-raised by export(), outside Blender's job)
            job["error"] = e


def export(scene: bpy.types.Scene, fn: Callable[[Any], Any]) -> Any:
    """fn(render depsgraph) for `scene`'s active view layer; what it returns or raises."""
    from .export import compat
    if scene.camera is None:   # Blender's render refuses too, in words of its own
        raise compat.Unsupported(f"scene '{scene.name}' has no camera: set one (Scene "
                                 f"properties ▸ Camera) to render it")
    render = scene.render
    saved = (render.engine, render.use_single_layer, render.use_compositing,
             render.use_sequencer)
    bpy.utils.register_class(LightTreeABExportEngine)
    LightTreeABExportEngine.job = {"fn": fn}
    try:
        render.engine = LightTreeABExportEngine.bl_idname
        render.use_single_layer, render.use_compositing, render.use_sequencer = True, False, False
        bpy.ops.render.render()
        job = LightTreeABExportEngine.job
    except RuntimeError as e:   # Blender's own refusal ("Error: Cannot render, …")
        raise ValueError(str(e).strip().splitlines()[-1].removeprefix("Error: ")) from None
    finally:
        render.use_single_layer, render.use_compositing, render.use_sequencer = saved[1:]
        try:
            render.engine = saved[0]
        except TypeError:   # an engine of an add-on that is not installed: keep ours out
            render.engine = "CYCLES"
        LightTreeABExportEngine.job = {}
        bpy.utils.unregister_class(LightTreeABExportEngine)
    if "error" in job:
        raise job["error"]
    if "result" not in job:
        raise RuntimeError("Blender did not render the scene to export it")
    return job["result"]
