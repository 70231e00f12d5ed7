#!/usr/bin/env python3
"""Dump what a Blender version's RNA says about the settings the exporter reads: every property
(type, enum items, default) of the structs the exporter walks (scene, render, Cycles' own
settings, world, material, light, object, camera, mesh, image), and every shader node type
(its inputs and outputs at the node's defaults, and its own properties).

    python scripts/blender_versions/rna_dump.py OUT.json          (with the bpy module)
    blender -b --factory-startup -P scripts/blender_versions/rna_dump.py -- OUT.json

The dumps of the supported versions are committed (`scripts/blender_versions/rna/`);
`rna_table.py` diffs them into docs/blender-versions-table.md and checks that `compat.py` has a
rule for every difference; tests/test_versions.py checks each dump against the version's live RNA.
"""
from __future__ import annotations

import json
import sys
from pathlib import Path

import bpy

# Struct name → how to reach an instance from the objects made in `_instances()`.
STRUCTS = {
    "Scene": "scene", "RenderSettings": "scene.render",
    "CyclesRenderSettings": "scene.cycles",
    "ViewLayer": "view_layer", "CyclesRenderLayerSettings": "view_layer.cycles",
    "World": "world", "CyclesWorldSettings": "world.cycles",
    "CyclesVisibilitySettings": "world.cycles_visibility",
    "WorldLighting": "world.light_settings", "WorldMistSettings": "world.mist_settings",
    "Material": "material", "CyclesMaterialSettings": "material.cycles",
    "PointLight": "point", "SpotLight": "spot", "SunLight": "sun", "AreaLight": "area",
    "CyclesLightSettings": "point.cycles",
    "Object": "object", "CyclesObjectSettings": "object.cycles",
    "ObjectLightLinking": "object.light_linking",
    "Camera": "camera", "CameraDOFSettings": "camera.dof",
    "Mesh": "mesh", "Image": "image", "ColorManagedInputColorspaceSettings":
        "image.colorspace_settings",
}


def _instances() -> dict:
    scene = bpy.data.scenes.new("rna_dump")
    mesh = bpy.data.meshes.new("rna_dump")
    obj = bpy.data.objects.new("rna_dump", mesh)
    scene.collection.objects.link(obj)
    made = {"scene": scene, "view_layer": scene.view_layers[0],
            "world": bpy.data.worlds.new("rna_dump"),
            "material": bpy.data.materials.new("rna_dump"),
            "object": obj, "camera": bpy.data.cameras.new("rna_dump"), "mesh": mesh,
            "image": bpy.data.images.new("rna_dump", 4, 4)}
    for kind in ("POINT", "SPOT", "SUN", "AREA"):
        made[kind.lower()] = bpy.data.lights.new(f"rna_dump_{kind}", kind)
    return made


def _resolve(made: dict, path: str):
    head, *rest = path.split(".")
    value = made[head]
    for name in rest:
        value = getattr(value, name, None)
    return value


def _jsonable(value):
    if isinstance(value, (bool, int, str)) or value is None:
        return value
    if isinstance(value, float):
        return round(value, 6) if value == value and abs(value) != float("inf") else str(value)
    try:
        return [_jsonable(v) for v in value]
    except TypeError:
        return str(type(value).__name__)


def _property(prop, owner) -> dict:
    out = {"type": prop.type}
    if prop.type == "ENUM":
        out["items"] = sorted(item.identifier for item in prop.enum_items)
        out["flag"] = bool(prop.is_enum_flag)
    elif prop.type == "POINTER":
        out["struct"] = prop.fixed_type.identifier
    elif prop.type == "COLLECTION":
        out["struct"] = prop.fixed_type.identifier
    if prop.type in ("BOOLEAN", "INT", "FLOAT", "STRING", "ENUM"):
        try:
            out["default"] = _jsonable(getattr(owner, prop.identifier))
        except (AttributeError, RuntimeError):
            out["default"] = None
    return out


# Not settings: the RNA type itself, and the session counter of the datablocks made here.
_SKIP = {"rna_type", "session_uid"}


def _struct(owner) -> dict:
    return {p.identifier: _property(p, owner) for p in owner.bl_rna.properties
            if p.identifier not in _SKIP}


def _shader_nodes() -> dict:
    tree = bpy.data.materials.new("rna_dump_nodes")
    tree.use_nodes = True
    nodes = tree.node_tree.nodes
    base = {p.identifier for p in bpy.types.ShaderNode.bl_rna.properties}
    out = {}
    for name in sorted(dir(bpy.types)):
        cls = getattr(bpy.types, name)
        if not (isinstance(cls, type) and issubclass(cls, bpy.types.ShaderNode)) \
                or cls is bpy.types.ShaderNode:
            continue
        try:
            node = nodes.new(name)
        except RuntimeError:
            continue   # abstract or not addable to a material tree
        sockets = {}
        for kind in ("inputs", "outputs"):
            sockets[kind] = {s.identifier: {"name": s.name, "type": s.bl_idname,
                                            "enabled": bool(s.enabled),
                                            "default": _jsonable(getattr(s, "default_value",
                                                                         None))}
                             for s in getattr(node, kind)}
        props = {p.identifier: _property(p, node) for p in node.bl_rna.properties
                 if p.identifier not in base | _SKIP}
        out[name] = {**sockets, "properties": props}
        nodes.remove(node)
    return out


def dump() -> dict:
    made = _instances()
    structs = {}
    for name, path in STRUCTS.items():
        owner = _resolve(made, path)
        if owner is not None:
            structs[name] = _struct(owner)
    return {"version": bpy.app.version_string.split()[0],
            "version_tuple": list(bpy.app.version), "structs": structs,
            "shader_nodes": _shader_nodes()}


def main(argv: list[str]) -> int:
    if argv[:1] in (["-h"], ["--help"]) or len(argv) != 1:
        print(__doc__)
        return 0 if argv[:1] in (["-h"], ["--help"]) else 2
    out = Path(argv[0])
    out.parent.mkdir(parents=True, exist_ok=True)
    tmp = out.with_suffix(".tmp")
    tmp.write_text(json.dumps(dump(), indent=1, sort_keys=True) + "\n")
    tmp.replace(out)
    print(f"rna_dump: Blender {bpy.app.version_string} → {out}")
    return 0


if __name__ == "__main__":
    args = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else sys.argv[1:]
    sys.exit(main(args))
