"""The panel: Properties ▸ Render ▸ Sampling ▸ Lights ▸ Light Tree A/B.

A child of Cycles' "Lights" panel (CYCLES_RENDER_PT_sampling_lights) when Cycles is registered,
else a panel of its own in the Render properties; the parent is chosen at registration.
"""
from __future__ import annotations

import bpy

from . import findings, locate, optional_imports, preferences, properties, variants
from .engine import LightTreeABRenderEngine

CYCLES_LIGHTS_PANEL = "CYCLES_RENDER_PT_sampling_lights"
ENGINES = {"CYCLES", LightTreeABRenderEngine.bl_idname}


class LIGHTTREEAB_PT_variants(bpy.types.Panel):
    bl_label = "Light Tree A/B"
    bl_space_type = "PROPERTIES"
    bl_region_type = "WINDOW"
    bl_context = "render"

    @classmethod
    def poll(cls, context: bpy.types.Context) -> bool:
        return context.engine in ENGINES

    def draw(self, context: bpy.types.Context) -> None:
        layout = self.layout
        layout.use_property_split = True
        layout.use_property_decorate = False
        settings = context.scene.light_tree_ab
        job = context.window_manager.light_tree_ab_job

        layout.prop(settings, "binary", text="Binary Override")
        try:
            properties.binary_path(settings)
        except locate.BinaryNotFound as e:
            preferences.draw_not_found(layout, e)

        findings.draw_summary(layout, context)

        col = layout.column(heading="Variant")
        for name in variants.SOCKETS:
            col.prop(settings, name)
        layout.operator("light_tree_ab.refresh_values", icon='FILE_REFRESH')

        layout.separator()
        col = layout.column(heading="A/B")
        col.prop(settings, "ab_samples")
        col.prop(settings, "ab_seeds")
        col.prop(settings, "ab_reference_samples")
        col.prop(settings, "ab_output")
        col = layout.column(heading="Compare")
        for name in variants.SOCKETS:
            col.prop(settings, f"ab_{name}")
        if job.running:
            layout.progress(factor=job.fraction, type='BAR', text=job.text)
            layout.label(text="Esc cancels the A/B", icon='INFO')
        else:
            absent = optional_imports.absent_without_import(optional_imports.AB)
            if absent:
                layout.label(text=f"Render A/B needs {', '.join(absent)}", icon='ERROR')
            layout.operator("light_tree_ab.render_ab", icon='RENDER_STILL')
        findings.draw(layout, context)


def register() -> None:
    # Child of Cycles' Lights panel when Cycles is there, else a panel of its own.
    if hasattr(bpy.types, CYCLES_LIGHTS_PANEL):
        LIGHTTREEAB_PT_variants.bl_parent_id = CYCLES_LIGHTS_PANEL
    elif "bl_parent_id" in LIGHTTREEAB_PT_variants.__dict__:
        del LIGHTTREEAB_PT_variants.bl_parent_id
    bpy.utils.register_class(LIGHTTREEAB_PT_variants)


def unregister() -> None:
    bpy.utils.unregister_class(LIGHTTREEAB_PT_variants)
