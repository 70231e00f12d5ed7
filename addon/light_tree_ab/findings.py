"""What Cycles 4.3.2 will render differently in the open scene, or refuse, as the panel shows it:
the rules of export/compat.py applied to the scene's datablocks (`compat.scene_findings()`),
kept on the window manager (`light_tree_ab_findings`) and refreshed after every change of the
scene (depsgraph_update_post) and when a file is opened (load_post). Panels may not write
properties while they draw, so the handler computes and the panel only reads.
"""
from __future__ import annotations

import textwrap

import bpy
from bpy.app.handlers import persistent
from bpy.props import BoolProperty, CollectionProperty, StringProperty
from bpy.types import PropertyGroup

from .export import compat


class LightTreeABFinding(PropertyGroup):
    text: StringProperty(name="Text")
    refused: BoolProperty(name="Refused", default=False)


class LightTreeABFindings(PropertyGroup):
    scene: StringProperty(name="Scene")
    lines: CollectionProperty(type=LightTreeABFinding)


def refresh(scene: bpy.types.Scene, view_layer: bpy.types.ViewLayer) -> None:
    """Recompute the findings of `scene` (only where they changed: a write redraws the UI)."""
    wm = bpy.context.window_manager
    if wm is None:
        return
    found = compat.scene_findings(scene, view_layer)
    store = wm.light_tree_ab_findings
    current = [(line.refused, line.text) for line in store.lines]
    wanted = [(handling == compat.REFUSE, text) for handling, text in found]
    if store.scene == scene.name and current == wanted:
        return
    store.scene = scene.name
    store.lines.clear()
    for refused, text in wanted:
        line = store.lines.add()
        line.text, line.refused = text, refused


@persistent
def _on_change(scene: bpy.types.Scene, depsgraph: bpy.types.Depsgraph = None) -> None:
    context = bpy.context
    if getattr(context, "scene", None) is None or context.view_layer is None:
        return
    refresh(context.scene, context.view_layer)


def _scene_lines(context: bpy.types.Context) -> list:
    """The stored findings, if they are the context's scene's (else none)."""
    store = context.window_manager.light_tree_ab_findings
    return list(store.lines) if store.scene == context.scene.name else []


def draw_summary(layout: bpy.types.UILayout, context: bpy.types.Context) -> None:
    """One line at the panel's top where the scene has findings (listed by `draw`)."""
    lines = _scene_lines(context)
    if not lines:
        return
    refused = sum(line.refused for line in lines)
    n = len(lines)
    # Short: the factory layout's Properties editor is narrow.
    text = (f"4.3.2 cannot render this ({refused} of {n} below)" if refused else
            f"4.3.2 renders {n} thing{'s' if n > 1 else ''} differently (below)")
    layout.label(text=text, icon='ERROR')


def draw(layout: bpy.types.UILayout, context: bpy.types.Context, limit: int = 6) -> None:
    """The findings of the context's scene, one box, refusals first."""
    lines = sorted(_scene_lines(context), key=lambda line: not line.refused)
    if not lines:
        return
    box = layout.box()
    box.label(text="Cycles 4.3.2 renders this scene differently:" if not lines[0].refused
              else "Cycles 4.3.2 cannot render this scene:", icon='ERROR')
    col = box.column(align=True)
    # Labels do not wrap: break each line to the panel's width (about 7 pixels a character).
    region = getattr(context, "region", None)
    scale = context.preferences.system.ui_scale if context.preferences else 1.0
    chars = max(30, int((region.width if region else 600) / (7 * scale)) - 6)
    for line in lines[:limit]:
        first = 'CANCEL' if line.refused else 'DOT'
        for i, part in enumerate(textwrap.wrap(line.text, chars) or [""]):
            col.label(text=part, icon=first if i == 0 else 'BLANK1')
    if len(lines) > limit:
        col.label(text=f"… and {len(lines) - limit} more (F12 and the A/B report list them all)")


def register() -> None:
    bpy.utils.register_class(LightTreeABFinding)
    bpy.utils.register_class(LightTreeABFindings)
    bpy.types.WindowManager.light_tree_ab_findings = bpy.props.PointerProperty(
        type=LightTreeABFindings)
    bpy.app.handlers.depsgraph_update_post.append(_on_change)
    bpy.app.handlers.load_post.append(_on_change)


def unregister() -> None:
    bpy.app.handlers.load_post.remove(_on_change)
    bpy.app.handlers.depsgraph_update_post.remove(_on_change)
    del bpy.types.WindowManager.light_tree_ab_findings
    bpy.utils.unregister_class(LightTreeABFindings)
    bpy.utils.unregister_class(LightTreeABFinding)
