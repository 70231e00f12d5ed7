"""The render engine "Cycles Light Tree A/B": F12 and `bpy.ops.render.render` export the
evaluated depsgraph and render it with the patched standalone Cycles under the variant the
panel selects. Progress comes from the binary's output (`update_progress`), Esc kills the
process (`test_break`), and the finished EXR is loaded into the Render Result.

Cycles' own panels are shown for this engine too (its name is added to their COMPAT_ENGINES
while the add-on is registered): the exporter reads those settings, as Cycles' sync does.
"""
from __future__ import annotations

import tempfile
from pathlib import Path

import bpy

from . import errors, optional_imports, properties, runner


class LightTreeABRenderEngine(bpy.types.RenderEngine):
    bl_idname = "LIGHT_TREE_AB"
    bl_label = "Cycles Light Tree A/B"
    bl_use_preview = False
    bl_use_postprocess = True

    def render(self, depsgraph: bpy.types.Depsgraph) -> None:
        # Whatever fails ends this render with one line in the UI and the console; nothing
        # escapes into Blender's render job (errors.py).
        try:
            self._render(depsgraph)
        except Exception as e:  # noqa: BLE001
            if not self.test_break():
                message = errors.one_line(e)
                print(f"Light Tree A/B: {message}", flush=True)
                self.report({'ERROR'}, message)

    def _render(self, depsgraph: bpy.types.Depsgraph) -> None:
        scene = depsgraph.scene
        settings = scene.light_tree_ab
        # Imported here: the exporter needs numpy, registering the add-on does not.
        optional_imports.require("Rendering with Cycles Light Tree A/B", optional_imports.EXPORT)
        from .export import settings as export_settings
        from .export.scene import export_depsgraph
        binary = properties.binary_path(settings)
        with tempfile.TemporaryDirectory(prefix="ltab-render-") as tmp:
            self.update_stats("", "Light Tree A/B: exporting")
            exported = export_depsgraph(depsgraph, Path(tmp) / "scene.xml")
            for warning in exported.warnings:
                self.report({'WARNING'}, warning)
            seed = export_settings.integrator(scene, lambda text: None)["seed"]
            variant = properties.assignment(settings)
            self.update_stats("", "Light Tree A/B: rendering " +
                              ", ".join(f"{k}={v}" for k, v in variant.items()))
            done = runner.render(
                runner.RenderJob(exported.path, Path(tmp) / "render.exr",
                                 scene.cycles.samples, seed, variant, binary=binary),
                progress=self.update_progress, cancel=self.test_break)
            self._write_result(done.output, exported.width, exported.height)
            if done.render_time is not None:
                self.update_stats("", f"Light Tree A/B: render time {done.render_time:.2f} s")

    def _write_result(self, exr: Path, width: int, height: int) -> None:
        """The EXR into the Render Result's Combined pass. RenderLayer.load_from_file() wants
        Blender's channel names ("Combined.R"), the standalone writes plain R, G, B, A: read it
        as an image instead (float, linear, rows bottom to top like the Render Result)."""
        import numpy as np
        image = bpy.data.images.load(str(exr), check_existing=False)
        try:
            if tuple(image.size) != (width, height):
                raise runner.RenderError(f"the render is {tuple(image.size)}, expected "
                                         f"{(width, height)}")
            rgba = np.empty(width * height * 4, dtype=np.float32)
            image.pixels.foreach_get(rgba)
        finally:
            bpy.data.images.remove(image)
        result = self.begin_result(0, 0, width, height)
        result.layers[0].passes["Combined"].rect = rgba.reshape(-1, 4)
        self.end_result(result)


def _cycles_panels() -> list[type]:
    """Cycles' panels: they poll `context.engine in COMPAT_ENGINES`."""
    return [cls for cls in bpy.types.Panel.__subclasses__()
            if "CYCLES" in getattr(cls, "COMPAT_ENGINES", ())]


def register() -> None:
    bpy.utils.register_class(LightTreeABRenderEngine)
    for panel in _cycles_panels():
        panel.COMPAT_ENGINES.add(LightTreeABRenderEngine.bl_idname)


def unregister() -> None:
    for panel in _cycles_panels():
        panel.COMPAT_ENGINES.discard(LightTreeABRenderEngine.bl_idname)
    bpy.utils.unregister_class(LightTreeABRenderEngine)
