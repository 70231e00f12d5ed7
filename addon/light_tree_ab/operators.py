"""Operators: the A/B of the current scene (what `scripts/ab_render.py` does headless, then the
side-by-side shown in an Image Editor) and re-asking the binary for its variant values.

The A/B runs modal: the scene is exported on the main thread (it reads the depsgraph), then
the renders, metrics and report run in a worker thread (background_job.py) while a timer
copies their progress to the status bar and the panel. Esc cancels: the running render is
killed and the staging folder dropped, so the output folder keeps the earlier run's files.
Called from a script (`bpy.ops.light_tree_ab.render_ab()`, no UI), it runs to the end before
returning, the same way.
"""
from __future__ import annotations

from pathlib import Path
from typing import Optional

import bpy

from . import errors, optional_imports, properties, runner
from .background_job import BackgroundJob, Progress

TIMER_INTERVAL = 0.25   # seconds between progress updates


def _output_folder(context: bpy.types.Context) -> Path:
    settings = context.scene.light_tree_ab
    if not bpy.data.filepath and settings.ab_output.startswith("//"):
        raise ValueError("save the .blend first, or choose an absolute output folder")
    return Path(bpy.path.abspath(settings.ab_output or "//light_tree_ab/"))


class LIGHTTREEAB_OT_render_ab(bpy.types.Operator):
    """Render every ticked variant × seed with the patched Cycles, in the background, and compare
    them (Esc cancels)"""
    bl_idname = "light_tree_ab.render_ab"
    bl_label = "Render A/B"
    bl_options = {'REGISTER'}

    _job: Optional[BackgroundJob] = None
    _timer: Optional[bpy.types.Timer] = None

    @classmethod
    def poll(cls, context: bpy.types.Context) -> bool:
        return not context.window_manager.light_tree_ab_job.running

    def _start(self, context: bpy.types.Context) -> BackgroundJob:
        """Check, export (main thread) and start the worker; errors are one-line exceptions."""
        optional_imports.require("Render A/B", optional_imports.AB)
        from . import ab_blend
        settings = context.scene.light_tree_ab
        out = _output_folder(context)
        binary = properties.binary_path(settings)
        requested = properties.requested(settings)
        args = (settings.ab_samples, settings.ab_seeds, settings.ab_reference_samples, binary,
                Path(bpy.data.filepath).name or "untitled")
        staging = ab_blend.Staging(out)
        try:
            exported = ab_blend.export_for_render(context.scene, staging)
        except BaseException:
            staging.discard()
            raise

        def work(progress, cancelled):
            try:
                return ab_blend.render(exported, staging, requested, *args, progress, cancelled)
            finally:
                staging.discard()   # after commit() it is gone already

        return BackgroundJob(work).start()

    def invoke(self, context: bpy.types.Context, event: bpy.types.Event) -> set[str]:
        try:
            self._job = self._start(context)
        except Exception as e:  # noqa: BLE001  (errors.py: one line, Blender keeps running)
            self._fail(errors.one_line(e))
            return {'CANCELLED'}
        wm = context.window_manager
        wm.light_tree_ab_job.running = True
        self._timer = wm.event_timer_add(TIMER_INTERVAL, window=context.window)
        wm.modal_handler_add(self)
        self._show_progress(context, self._job.progress)
        return {'RUNNING_MODAL'}

    def modal(self, context: bpy.types.Context, event: bpy.types.Event) -> set[str]:
        job = self._job
        if event.type == 'ESC' and event.value == 'PRESS' and not job.cancelling:
            job.cancel()
            self._show_progress(context, job.progress)
            return {'RUNNING_MODAL'}
        if event.type != 'TIMER':
            return {'PASS_THROUGH'}   # Blender stays usable meanwhile
        if not job.finished:
            self._show_progress(context, job.progress)
            return {'PASS_THROUGH'}
        self._end(context)
        if job.error is not None:
            cancelled = job.cancelling and isinstance(job.error, runner.RenderError)
            message = ("A/B cancelled; the output folder keeps the earlier results"
                       if cancelled else errors.one_line(job.error))
            # Blender prints the reports of finished operators only: the console gets it here.
            print(f"Light Tree A/B: {message}", flush=True)
            self.report({'WARNING'} if cancelled else {'ERROR'}, message)
            return {'CANCELLED'}
        self._finished(context, job.result)
        return {'FINISHED'}

    def execute(self, context: bpy.types.Context) -> set[str]:
        """From a script: the same work, waited for."""
        try:
            job = self._start(context)
        except Exception as e:  # noqa: BLE001  (errors.py: one line, Blender keeps running)
            self._fail(errors.one_line(e))
            return {'CANCELLED'}
        job.join()
        if job.error is not None:
            self._fail(errors.one_line(job.error))
            return {'CANCELLED'}
        self._finished(context, job.result)
        return {'FINISHED'}

    def _fail(self, message: str) -> None:
        # Blender prints the reports of finished operators only: the console gets it here.
        print(f"Light Tree A/B: {message}", flush=True)
        self.report({'ERROR'}, message)

    def cancel(self, context: bpy.types.Context) -> None:
        """Blender ends the operator (a file is loaded, Blender quits): stop the worker."""
        if self._job is not None:
            self._job.cancel()
            self._job.join()
        self._end(context)

    def _show_progress(self, context: bpy.types.Context, progress: Progress) -> None:
        state = context.window_manager.light_tree_ab_job
        text = ("cancelling…" if self._job.cancelling else
                f"{progress.done}/{progress.total}: {progress.text}")
        if text != state.text:   # the console gets each step once, as Blender's render prints
            print(f"Light Tree A/B: {text}", flush=True)
        state.fraction = progress.fraction
        state.text = text
        if context.workspace is not None:
            context.workspace.status_text_set(
                f"Light Tree A/B {progress.fraction:.0%}, step {state.text}  —  Esc to cancel")
        _redraw_panels(context)

    def _end(self, context: bpy.types.Context) -> None:
        wm = context.window_manager
        if self._timer is not None:
            wm.event_timer_remove(self._timer)
            self._timer = None
        wm.light_tree_ab_job.running = False
        if context.workspace is not None:
            context.workspace.status_text_set(None)
        _redraw_panels(context)

    def _finished(self, context: bpy.types.Context, done) -> None:
        for path in [done.files["png"], *done.seed0]:
            bpy.data.images.load(str(path), check_existing=True).reload()
        show_image(context, bpy.data.images[done.files["png"].name])
        for warning in done.export.warnings:
            self.report({'WARNING'}, warning)
        for line in [*done.headline, *done.summary]:   # as ab_render.py prints them
            print(f"Light Tree A/B: {line}", flush=True)
        self.report({'INFO'}, f"A/B written to {done.files['md']}")


def _redraw_panels(context: bpy.types.Context) -> None:
    for window in context.window_manager.windows:
        for area in window.screen.areas:
            if area.type == 'PROPERTIES':
                area.tag_redraw()


def show_image(context: bpy.types.Context, image: bpy.types.Image) -> None:
    """Show `image` in an Image Editor: an open one, else a new window with one (as Blender
    shows a render)."""
    wm = context.window_manager
    for window in wm.windows:
        for area in window.screen.areas:
            if area.type == 'IMAGE_EDITOR':
                area.spaces.active.image = image
                _fit_when_drawn(window, area)
                return
    if context.window is None or bpy.app.background:
        return
    count = len(wm.windows)
    with context.temp_override(window=context.window):
        bpy.ops.wm.window_new()
    if len(wm.windows) == count:
        return
    window = wm.windows[-1]
    area = max(window.screen.areas, key=lambda a: a.width * a.height)
    area.type = 'IMAGE_EDITOR'
    area.spaces.active.image = image
    _fit_when_drawn(window, area)


def _fit_when_drawn(window: bpy.types.Window, area: bpy.types.Area) -> None:
    """Fit the whole image into the editor (View ▸ Frame All, with Fit View) once the editor
    has its final size: a new editor has no region size before its first draw, an old one
    keeps the zoom of its last image (which cut off the side-by-side's left panels), and
    Blender 5.2 under software GL can take a second or more to draw a new window. So: fit
    every quarter second until the region's size has stayed the same over two fits (at
    most 5 s)."""
    state = {"size": None, "tries": 0}

    def fit() -> float | None:
        try:
            region = next((r for r in area.regions if r.type == 'WINDOW'), None)
            if region is None or area.type != 'IMAGE_EDITOR':
                return None
            size = (region.width, region.height)
            if size[0] > 1 and size[1] > 1:
                with bpy.context.temp_override(window=window, area=area, region=region):
                    bpy.ops.image.view_all(fit_view=True)
                if size == state["size"]:
                    return None
            state["size"] = size
        except (ReferenceError, RuntimeError):   # the window was closed meanwhile
            return None
        state["tries"] += 1
        return 0.25 if state["tries"] < 20 else None
    bpy.app.timers.register(fit, first_interval=0.2)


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
