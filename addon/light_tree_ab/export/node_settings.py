"""The settings `add_node()` (intern/cycles/blender/shader.cpp) takes from somewhere other
than a same-named property, one function per kind of node: the constant of an RGB, Value or
Normal node, a sky's sun direction, a colour ramp's table, a Texture Coordinate's object
transform, an Attribute's name, an image texture's file and colour space, a UV Map without a
map; and a texture's mapping (`get_tex_mapping()`). No `bpy` import.
"""
from __future__ import annotations

from typing import Any

from .cycles_nodes import NODES
from .sockets import enum_name

RAMP_TABLE_SIZE = 256  # RAMP_TABLE_SIZE in blender/util.h

# Blender's OCIO colour spaces the standalone (built without OpenColorIO) knows as its builtins.
_SRGB = {"sRGB", "srgb"}
_LINEAR = {"Non-Color", "Raw", "Linear", "Linear Rec.709", "Linear CIE-XYZ E", "scene_linear",
           "Generic Data", "Linear Rec.2020"}




# Each takes (Blender node, Cycles node type, the attributes to fill, the ShaderGraphExporter:
# its warn(), image_path() and matrix()).
def _rgb(b_node: Any, xml_type: str, attrs: dict, ex: Any) -> None:
    attrs["value"] = list(b_node.outputs[0].default_value)[:3]


def _value(b_node: Any, xml_type: str, attrs: dict, ex: Any) -> None:
    attrs["value"] = float(b_node.outputs[0].default_value)


def _normal(b_node: Any, xml_type: str, attrs: dict, ex: Any) -> None:
    attrs["direction"] = list(b_node.outputs[0].default_value)


def _sun_direction(b_node: Any, xml_type: str, attrs: dict, ex: Any) -> None:
    d = list(b_node.sun_direction)
    n = sum(c * c for c in d) ** 0.5 or 1.0
    attrs["sun_direction"] = [c / n for c in d]


def _ramp(b_node: Any, xml_type: str, attrs: dict, ex: Any) -> None:
    ramp = b_node.color_ramp
    samples = [ramp.evaluate(i / (RAMP_TABLE_SIZE - 1)) for i in range(RAMP_TABLE_SIZE)]
    attrs["ramp"] = [c for s in samples for c in list(s)[:3]]
    attrs["ramp_alpha"] = [list(s)[3] for s in samples]
    attrs["interpolate"] = ramp.interpolation != "CONSTANT"


def _object_transform(b_node: Any, xml_type: str, attrs: dict, ex: Any) -> None:
    if b_node.object is not None and ex.matrix:
        attrs["use_transform"] = True
        attrs["ob_tfm"] = [c for row in ex.matrix(b_node.object) for c in row]


# What the XML reader reads of a mesh besides positions (app/cycles_xml.cpp, xml_read_mesh):
# vertex normals, one UV map and its tangents. Any other attribute a node asks for reads zero.
_MESH_ATTRIBUTES_WRITTEN = "positions, normals and the active UV map"


def _is_uv_map(name: str) -> bool:
    import bpy   # here: the rest of the module works on the nodes it is given
    return any(name in m.uv_layers for m in bpy.data.meshes)


def _named_uv_map(b_node: Any, name: str, ex: Any) -> None:
    """A node that names a UV map. The XML carries one UV map per mesh, its active render one,
    under Cycles' standard UV name (geometry.mesh_parts): the node reads that map, which is the
    one it names on every mesh where the named map is the active render one."""
    import bpy
    other = sorted(m.name for m in bpy.data.meshes
                   if name in m.uv_layers and not m.uv_layers[name].active_render)
    if other:
        ex.warn(f"node '{b_node.name}': UV map '{name}' is not the active render UV map of "
                f"mesh '{other[0]}'" + (f" and {len(other) - 1} more" if len(other) > 1 else "")
                + "; the XML carries only that one, which the node reads instead")


def _attribute(b_node: Any, xml_type: str, attrs: dict, ex: Any) -> None:
    # blender_attribute_name_add_type(): object/instancer/view-layer attributes get a prefix
    # the XML reader has no way to fill; a geometry attribute would need the mesh to carry it.
    attrs["attribute"] = b_node.attribute_name
    if b_node.attribute_type != "GEOMETRY":
        ex.warn(f"node '{b_node.name}': {b_node.attribute_type.lower()} attributes are not "
                f"exported; it reads zero")
    elif _is_uv_map(b_node.attribute_name):
        attrs["attribute"] = "uv"   # Attribute::standard_name(ATTR_STD_UV), the exported map
        _named_uv_map(b_node, b_node.attribute_name, ex)
    else:
        ex.warn(f"node '{b_node.name}': mesh attribute '{b_node.attribute_name}' is not "
                f"exported (the XML has {_MESH_ATTRIBUTES_WRITTEN}); it reads zero")


def _vertex_color(b_node: Any, xml_type: str, attrs: dict, ex: Any) -> None:
    ex.warn(f"node '{b_node.name}': colour attribute '{b_node.layer_name or 'the active one'}' "
            f"is not exported (the XML has {_MESH_ATTRIBUTES_WRITTEN}); it reads zero")


def _image(b_node: Any, xml_type: str, attrs: dict, ex: Any) -> None:
    image = b_node.image
    path = ex.image_path(image, b_node.name) if image is not None else None
    if image is None:
        ex.warn(f"node '{b_node.name}' has no image; it renders the missing-texture colour")
    elif path is None:
        ex.warn(f"node '{b_node.name}': image '{image.name}' could not be written for the "
                f"standalone; it renders the missing-texture colour")
    else:
        attrs["filename"] = path
        attrs["colorspace"] = _colorspace(image, b_node.name, ex)
        attrs["alpha_type"] = enum_name(image, "alpha_mode",
                                        NODES[xml_type]["params"]["alpha_type"][1], ex.warn)


def _colorspace(image: Any, node: str, ex: Any) -> str:
    name = image.colorspace_settings.name
    if name in _SRGB:
        return "__builtin_srgb"
    if name not in _LINEAR:
        ex.warn(f"node '{node}': colour space '{name}' of image '{image.name}' needs "
                f"OpenColorIO, which the standalone build lacks; read as linear")
    return "__builtin_raw"


def _uv_map(b_node: Any, xml_type: str, attrs: dict, ex: Any) -> None:
    """UV Map and Normal Map (its tangents): the mesh's exported UV map, named or not."""
    attrs.pop("attribute", None)
    if b_node.uv_map:
        _named_uv_map(b_node, b_node.uv_map, ex)


def _normal_map(b_node: Any, xml_type: str, attrs: dict, ex: Any) -> None:
    # A tangent-space map reads the UV map's tangents and their signs, which the mesh export
    # then writes (mesh_objects.py, geometry.py).
    _uv_map(b_node, xml_type, attrs, ex)
    if b_node.space == "TANGENT":
        ex.graph.needs_tangents = True


_SETTINGS = {"color": _rgb, "value": _value, "normal": _normal, "sky_texture": _sun_direction,
             "rgb_ramp": _ramp, "texture_coordinate": _object_transform, "attribute": _attribute,
             "vertex_color": _vertex_color,
             "image_texture": _image, "environment_texture": _image, "uvmap": _uv_map,
             "normal_map": _normal_map}


def special_settings(b_node: Any, xml_type: str, attrs: dict, ex: Any) -> None:
    """Fill `attrs` with what `xml_type`'s node takes from elsewhere (nothing for most)."""
    settings = _SETTINGS.get(xml_type)
    if settings is not None:
        settings(b_node, xml_type, attrs, ex)


def tex_mapping(m: Any, params: dict) -> dict:
    """get_tex_mapping(): only what differs from the identity is written."""
    out: dict[str, Any] = {}
    if any(m.translation):
        out["tex_mapping.translation"] = list(m.translation)
    if any(m.rotation):
        out["tex_mapping.rotation"] = list(m.rotation)
    if list(m.scale) != [1.0, 1.0, 1.0]:
        out["tex_mapping.scale"] = list(m.scale)
    vector_type = enum_name(m, "vector_type", params["tex_mapping.type"][1], lambda s: None)
    if vector_type and vector_type != "texture":
        out["tex_mapping.type"] = vector_type
    for axis, default in (("x", "x"), ("y", "y"), ("z", "z")):
        value = getattr(m, f"mapping_{axis}").lower()
        if value != default:
            out[f"tex_mapping.{axis}_mapping"] = value
    return out
