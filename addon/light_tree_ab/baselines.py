"""The baseline every A/B and benchmark carries besides upstream's tree (the defaults): what a
user would pick instead of the tree. No `bpy`.

Light tree off is upstream's own Integrator socket `use_light_tree=false` (Blender's "Light
Tree" checkbox unticked), rendered by the same patched binary with the same samples and seeds.
Cycles then samples lights from its flat distribution (`LightManager::
device_update_distribution()`): every light (lamps, sun, world) equally likely, emissive mesh
triangles by area, and the triangles together as likely as the lights when a scene has both.
"""
from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Baseline:
    key: str                       # file-name-safe, as variants.label() makes them
    label: str                     # the report's row
    short: str                     # a picture's title, a plot's legend
    integrator: dict[str, object]  # upstream Integrator sockets it sets
    description: str               # one sentence for the report


TREE_OFF = Baseline(
    key="use_light_tree-false",
    label="light tree off (flat distribution, Cycles without the tree)",
    short="light tree off",
    integrator={"use_light_tree": False},
    description="`use_light_tree=false`, Cycles' flat distribution (what unticking Light Tree "
                "gives): every light equally likely, emissive mesh triangles by area, the "
                "triangles together as likely as the lights; same binary, samples and seeds")
