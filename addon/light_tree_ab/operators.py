"""Operators: the A/B of the current scene (what `scripts/ab_render.py` does headless, then the
pictures opened as Blender images) and re-asking the binary for its variant values.
"""
from __future__ import annotations

from pathlib import Path

import bpy

from . import ab_blend, properties, runner


class LIGHTTREEAB_OT_render_ab(bpy.types.Operator):
    """Render every ticked variant × seed with the patched Cycles and compare them"""
    bl_idname = "light_tree_ab.render_ab"
    bl_label = "Render A/B"
    bl_options = {'REGISTER'}

    def execute(self, context: bpy.types.Context) -> set[str]:
        settings = context.scene.light_tree_ab
        wm = context.window_manager
        out = Path(bpy.path.abspath(settings.ab_output or "//light_tree_ab/"))
        if not bpy.data.filepath and settings.ab_output.startswith("//"):
            self.report({'ERROR'}, "save the .blend first, or choose an absolute output folder")
            return {'CANCELLED'}
        total = 1 + settings.ab_seeds * (1 + sum(len(v) for v in
                                                 properties.requested(settings).values()))
        steps = iter(range(total + 1))
        wm.progress_begin(0, total)

        def progress(text: str) -> None:
            wm.progress_update(next(steps, total))
            print(f"Light Tree A/B: {text}")

        try:
            done = ab_blend.run(context.evaluated_depsgraph_get(), out,
                                properties.requested(settings), settings.ab_samples,
                                settings.ab_seeds, settings.ab_reference_samples,
                                properties.binary_path(settings),
                                Path(bpy.data.filepath).name or "untitled", progress)
        except (runner.RenderError, ValueError, OSError) as e:
            self.report({'ERROR'}, str(e))
            return {'CANCELLED'}
        finally:
            wm.progress_end()
        images = [done.files["png"]] + [v.files[0] for v in done.result.variants]
        for path in images:
            bpy.data.images.load(str(path), check_existing=True).reload()
        self._show(context, done.files["png"])
        for warning in done.export.warnings:
            self.report({'WARNING'}, warning)
        self.report({'INFO'}, f"A/B written to {done.files['md']}")
        return {'FINISHED'}

    @staticmethod
    def _show(context: bpy.types.Context, png: Path) -> None:
        """Show the side-by-side in an open Image Editor, if there is one."""
        image = bpy.data.images.get(png.name)
        for area in (context.screen.areas if context.screen else ()):
            if area.type == 'IMAGE_EDITOR':
                area.spaces.active.image = image
                break


class LIGHTTREEAB_OT_refresh_values(bpy.types.Operator):
    """Ask the patched binary again which values each variant takes"""
    bl_idname = "light_tree_ab.refresh_values"
    bl_label = "Re-read Variants from Binary"

    def execute(self, context: bpy.types.Context) -> set[str]:
        properties.clear_cache()
        try:
            properties.binary_path(context.scene.light_tree_ab)
        except runner.RenderError as e:
            self.report({'WARNING'}, str(e))
        return {'FINISHED'}


classes = (LIGHTTREEAB_OT_render_ab, LIGHTTREEAB_OT_refresh_values)


def register() -> None:
    for cls in classes:
        bpy.utils.register_class(cls)


def unregister() -> None:
    for cls in reversed(classes):
        bpy.utils.unregister_class(cls)
