"""What each scene renders, one line of the tables and plots each: the default (upstream's
tree, what the ratios are against), light tree off (baselines.TREE_OFF), every requested
variant that can change the scene (one socket off its default; the others are listed as
skipped: their renders are bit-identical to the default's), and for a .blend stock bpy Cycles.
"""
from __future__ import annotations

from light_tree_ab import variants
from light_tree_ab.baselines import TREE_OFF

STOCK = "stock bpy 4.3.0"
DEFAULT = "default"
TREE_OFF_LINE = TREE_OFF.label   # rendered for every scene, beside the default

Variant = tuple  # (socket, value), or (None, None) for the default


def variant_label(socket: str | None, value: str | None) -> str:
    return DEFAULT if socket is None else f"{socket}={value}"


def file_stem(label: str) -> str:
    """A line's label as a file name."""
    return TREE_OFF.key if label == TREE_OFF_LINE else label.replace("=", "-").replace(" ", "_")


def plan(scenes: list, variant_list: list[Variant]) -> tuple[list[tuple], list[tuple]]:
    """Per scene the variants to render, the default first; and the (scene, label) pairs left
    out because the toggle rescales no emitter of the scene."""
    planned, skipped = [], []
    for sc in scenes:
        vs = [(None, None)]
        for n, v in variant_list:
            if variants.can_change(n, sc.kinds, v):
                vs.append((n, v))
            else:
                skipped.append((sc.name, variant_label(n, v)))
        planned.append((sc, vs))
    return planned, skipped


def labels(sc, vs: list[Variant], stock: bool) -> list[str]:
    """The scene's lines in their order: the default, light tree off, the variants, stock."""
    out = [variant_label(n, v) for n, v in vs]
    out.insert(1, TREE_OFF_LINE)
    if sc.blend and stock:
        out.append(STOCK)
    return out
