"""The shader node table the exporter uses is the base source's (scripts/gen_cycles_nodes.py)."""
from __future__ import annotations

import importlib.util
import sys

from conftest import REPO, BUILD

from light_tree_ab.export import cycles_nodes, node_types, sockets


def _generator():
    spec = importlib.util.spec_from_file_location("gen_cycles_nodes",
                                                  REPO / "scripts" / "gen_cycles_nodes.py")
    module = importlib.util.module_from_spec(spec)
    sys.modules["gen_cycles_nodes"] = module
    spec.loader.exec_module(module)
    return module


def test_table_matches_base_source():
    src = BUILD / "src" / "unpatched"
    assert _generator().generate(src) == cycles_nodes.NODES, \
        "export/cycles_nodes.py is stale: run scripts/gen_cycles_nodes.py"


def test_table_knows_the_node_sockets_the_xml_needs():
    nodes = cycles_nodes.NODES
    assert nodes["principled_bsdf"]["inputs"]["Base Color"] == ("base_color", "color")
    assert nodes["mix_closure"]["inputs"]["Closure2"][0] == "closure2"
    # Blender's NISHITA is enum value 2, Cycles' third sky type.
    assert nodes["sky_texture"]["params"]["sky_type"][1][2] == "nishita_improved"
    assert nodes["texture_coordinate"]["spatially_varying"]
    assert not nodes["sky_texture"]["spatially_varying"]
    # ShaderGraph::default_inputs links these when unlinked (a Texture Coordinate, a Geometry).
    for texture in ("sky_texture", "environment_texture", "image_texture", "noise_texture"):
        assert nodes[texture]["default_linked"] == ["vector"], texture
    assert nodes["background_shader"]["default_linked"] == []


def test_every_mapped_blender_node_has_a_cycles_type():
    for bl_idname, kind in node_types.TYPES.items():
        if isinstance(kind, str):
            assert kind in cycles_nodes.NODES, bl_idname
    for xml_type, params in node_types.PARAMS.items():
        assert xml_type in cycles_nodes.NODES
        for param in params:
            assert sockets.param_spec(cycles_nodes.NODES[xml_type], param), (xml_type, param)
