"""Blender shader node trees → Cycles XML shader graphs, after `add_nodes()` and `add_node()` in
`intern/cycles/blender/shader.cpp`.

Blender matches a node's sockets to the Cycles node's by the Blender socket *identifier* against
the Cycles *UI name* (`node_find_input_by_name()`, with its Shader→Closure, Mix `_Float`/`_Color`
suffix and `_001`→`2` rules), sets every unlinked input from the socket's default value
(`set_default_value()`), and replaces reroutes and muted nodes by their internal links and node
groups by their contents. Cycles XML addresses sockets by identifier, so the UI name is looked up
in the table generated from the base source (`cycles_nodes.py`). Group inputs and pass-through
nodes are resolved here to the socket that feeds them (or to its constant), instead of Blender's
proxy nodes: the compiled graph is the same.

What has no Cycles counterpart here (an unknown node, an OSL script, an image without a file) is
reported as a warning naming the material and node; the rest of the graph is still exported.
No `bpy` import: it works on the node objects it is given.
"""
from __future__ import annotations

import re
from dataclasses import dataclass, field
from typing import Any, Callable, Optional, Union

from .cycles_nodes import NODES
from .xml_writer import unique_name

# Blender node bl_idname → Cycles XML node type, or a function of the node for nodes that map to
# different Cycles nodes by a setting (add_node() in blender/shader.cpp).
_TYPES: dict[str, Union[str, Callable[[Any], str]]] = {
    "ShaderNodeBsdfPrincipled": "principled_bsdf",
    "ShaderNodeBsdfDiffuse": "diffuse_bsdf",
    "ShaderNodeBsdfAnisotropic": "glossy_bsdf",   # the Glossy BSDF since 4.0
    "ShaderNodeBsdfGlossy": "glossy_bsdf",
    "ShaderNodeBsdfGlass": "glass_bsdf",
    "ShaderNodeBsdfRefraction": "refraction_bsdf",
    "ShaderNodeBsdfTranslucent": "translucent_bsdf",
    "ShaderNodeBsdfTransparent": "transparent_bsdf",
    "ShaderNodeBsdfMetallic": "metallic_bsdf",
    "ShaderNodeBsdfSheen": "sheen_bsdf",
    "ShaderNodeBsdfToon": "toon_bsdf",
    "ShaderNodeSubsurfaceScattering": "subsurface_scattering",
    "ShaderNodeEmission": "emission",
    "ShaderNodeBackground": "background_shader",
    "ShaderNodeHoldout": "holdout",
    "ShaderNodeMixShader": "mix_closure",
    "ShaderNodeAddShader": "add_closure",
    "ShaderNodeVolumeAbsorption": "absorption_volume",
    "ShaderNodeVolumeScatter": "scatter_volume",
    "ShaderNodeVolumePrincipled": "principled_volume",
    "ShaderNodeTexImage": "image_texture",
    "ShaderNodeTexEnvironment": "environment_texture",
    "ShaderNodeTexSky": "sky_texture",
    "ShaderNodeTexNoise": "noise_texture",
    "ShaderNodeTexVoronoi": "voronoi_texture",
    "ShaderNodeTexChecker": "checker_texture",
    "ShaderNodeTexGradient": "gradient_texture",
    "ShaderNodeTexWave": "wave_texture",
    "ShaderNodeTexMagic": "magic_texture",
    "ShaderNodeTexBrick": "brick_texture",
    "ShaderNodeTexWhiteNoise": "white_noise_texture",
    "ShaderNodeTexCoord": "texture_coordinate",
    "ShaderNodeUVMap": "uvmap",
    "ShaderNodeNewGeometry": "geometry",
    "ShaderNodeLightPath": "light_path",
    "ShaderNodeLightFalloff": "light_falloff",
    "ShaderNodeObjectInfo": "object_info",
    "ShaderNodeLayerWeight": "layer_weight",
    "ShaderNodeFresnel": "fresnel",
    "ShaderNodeBlackbody": "blackbody",
    "ShaderNodeWavelength": "wavelength",
    "ShaderNodeMapping": "mapping",
    "ShaderNodeNormalMap": "normal_map",
    "ShaderNodeBump": "bump",
    "ShaderNodeNormal": "normal",
    "ShaderNodeRGB": "color",
    "ShaderNodeValue": "value",
    "ShaderNodeValToRGB": "rgb_ramp",
    "ShaderNodeMath": "math",
    "ShaderNodeVectorMath": "vector_math",
    "ShaderNodeClamp": "clamp",
    "ShaderNodeMapRange": lambda n: ("vector_map_range" if n.data_type == "FLOAT_VECTOR"
                                     else "map_range"),
    "ShaderNodeMixRGB": "mix",
    "ShaderNodeMix": lambda n: {"VECTOR": ("mix_vector" if n.factor_mode == "UNIFORM"
                                           else "mix_vector_non_uniform"),
                                "RGBA": "mix_color"}.get(n.data_type, "mix_float"),
    "ShaderNodeInvert": "invert",
    "ShaderNodeGamma": "gamma",
    "ShaderNodeBrightContrast": "brightness_contrast",
    "ShaderNodeHueSaturation": "hsv",
    "ShaderNodeRGBToBW": "rgb_to_bw",
    "ShaderNodeSeparateXYZ": "separate_xyz",
    "ShaderNodeCombineXYZ": "combine_xyz",
    "ShaderNodeSeparateColor": "separate_color",
    "ShaderNodeCombineColor": "combine_color",
    "ShaderNodeAmbientOcclusion": "ambient_occlusion",
    "ShaderNodeAttribute": "attribute",
    "ShaderNodeVertexColor": "vertex_color",
    "ShaderNodeBevel": "bevel",
    "ShaderNodeWireframe": "wireframe",
    "ShaderNodeDisplacement": "displacement",
}

# Cycles parameter → Blender node property, per Cycles node type (the set_*() calls of add_node).
_PARAMS: dict[str, dict[str, str]] = {
    "principled_bsdf": {"distribution": "distribution", "subsurface_method": "subsurface_method"},
    "glossy_bsdf": {"distribution": "distribution"},
    "glass_bsdf": {"distribution": "distribution"},
    "refraction_bsdf": {"distribution": "distribution"},
    "metallic_bsdf": {"distribution": "distribution", "fresnel_type": "fresnel_type"},
    "sheen_bsdf": {"distribution": "distribution"},
    "toon_bsdf": {"component": "component"},
    "subsurface_scattering": {"method": "falloff"},
    "scatter_volume": {"phase": "phase"},
    "image_texture": {"interpolation": "interpolation", "extension": "extension",
                      "projection": "projection", "projection_blend": "projection_blend"},
    "environment_texture": {"interpolation": "interpolation", "projection": "projection"},
    "sky_texture": {"sky_type": "sky_type", "turbidity": "turbidity",
                    "ground_albedo": "ground_albedo", "sun_disc": "sun_disc",
                    "sun_size": "sun_size", "sun_intensity": "sun_intensity",
                    "sun_elevation": "sun_elevation", "sun_rotation": "sun_rotation",
                    "altitude": "altitude", "air_density": "air_density",
                    "dust_density": "dust_density", "ozone_density": "ozone_density"},
    "noise_texture": {"dimensions": "noise_dimensions", "type": "noise_type",
                      "use_normalize": "normalize"},
    "voronoi_texture": {"dimensions": "voronoi_dimensions", "feature": "feature",
                        "metric": "distance", "use_normalize": "normalize"},
    "gradient_texture": {"gradient_type": "gradient_type"},
    "wave_texture": {"wave_type": "wave_type", "bands_direction": "bands_direction",
                     "rings_direction": "rings_direction", "profile": "wave_profile"},
    "magic_texture": {"depth": "turbulence_depth"},
    "brick_texture": {"offset": "offset", "offset_frequency": "offset_frequency",
                      "squash": "squash", "squash_frequency": "squash_frequency"},
    "white_noise_texture": {"dimensions": "noise_dimensions"},
    "texture_coordinate": {"from_dupli": "from_instancer"},
    "uvmap": {"attribute": "uv_map", "from_dupli": "from_instancer"},
    "normal_map": {"space": "space", "attribute": "uv_map"},
    "bump": {"invert": "invert"},
    "mapping": {"mapping_type": "vector_type"},
    "math": {"math_type": "operation", "use_clamp": "use_clamp"},
    "vector_math": {"math_type": "operation"},
    "clamp": {"clamp_type": "clamp_type"},
    "map_range": {"range_type": "interpolation_type", "clamp": "clamp"},
    "vector_map_range": {"range_type": "interpolation_type", "use_clamp": "clamp"},
    "mix": {"mix_type": "blend_type", "use_clamp": "use_clamp"},
    "mix_color": {"blend_type": "blend_type", "use_clamp": "clamp_factor",
                  "use_clamp_result": "clamp_result"},
    "mix_float": {"use_clamp": "clamp_factor"},
    "mix_vector": {"use_clamp": "clamp_factor"},
    "mix_vector_non_uniform": {"use_clamp": "clamp_factor"},
    "separate_color": {"color_type": "mode"},
    "combine_color": {"color_type": "mode"},
    "ambient_occlusion": {"samples": "samples", "inside": "inside", "only_local": "only_local"},
    "vertex_color": {"layer_name": "layer_name"},
    "bevel": {"samples": "samples"},
    "wireframe": {"use_pixel_size": "use_pixel_size"},
    "displacement": {"space": "space"},
}
_TEXTURES_WITH_MAPPING = {t for t, n in NODES.items() if "tex_mapping.type" in n["params"]}
_PASS_THROUGH = {"NodeReroute"}
_GROUPS = {"ShaderNodeGroup", "NodeCustomGroup", "ShaderNodeCustomGroup"}
_RAMP_TABLE_SIZE = 256  # RAMP_TABLE_SIZE in blender/util.h

# Blender's OCIO colour spaces the standalone (built without OpenColorIO) knows as its builtins.
_SRGB = {"sRGB", "srgb"}
_LINEAR = {"Non-Color", "Raw", "Linear", "Linear Rec.709", "Linear CIE-XYZ E", "scene_linear",
           "Generic Data", "Linear Rec.2020"}


@dataclass
class Const:
    """An unlinked socket's value, carried to the Cycles input it ends up feeding."""
    value: Any
    blender_type: str   # Blender socket type: VALUE, INT, BOOLEAN, RGBA, VECTOR, STRING, …


@dataclass
class Out:
    """A Cycles output: XML node name and output identifier."""
    node: str
    socket: str


Source = Union[Const, Out, None]


@dataclass
class Graph:
    nodes: list[tuple[str, str, dict]] = field(default_factory=list)
    links: list[tuple[str, str]] = field(default_factory=list)
    spatially_varying: bool = False   # decides whether a world keeps its importance map
    emissive: bool = False            # has an emission closure (a mesh light, if a material)
    # Its emission is not a constant (Shader::estimate_emission after constant folding): an
    # Emission node's colour or strength linked from a texture or a spatially varying node, or a
    # Principled BSDF's emission; `exact` evaluates it per triangle.
    emission_varies: bool = False


class ShaderGraphExporter:
    """Exports one node tree (a material's, a world's or a light's) into a `Graph`."""

    def __init__(self, owner: str, image_path: Callable[[Any, str], Optional[str]],
                 warnings: list[str], matrix: Callable[[Any], list] | None = None) -> None:
        self.owner = owner              # "material 'Wood'", for warnings
        self.image_path = image_path    # (image, node label) → XML-relative file name or None
        self.warnings = warnings
        self.matrix = matrix            # object → 3×4 row-major world matrix (Texture Coordinate)
        self.graph = Graph()
        self._names: dict[tuple, Optional[str]] = {}   # (group path…, node) → XML name
        self._types: dict[str, str] = {}                # XML name → Cycles node type
        self._used: set[str] = {"output"}

    # -- entry -----------------------------------------------------------------------------
    def export_tree(self, ntree: Any) -> Graph:
        output = ntree.get_output_node("CYCLES")
        if output is None:
            self.warn("has no active output node for Cycles; it renders black")
            return self.graph
        for b_input in output.inputs:
            if b_input.identifier not in ("Surface", "Volume", "Displacement"):
                continue  # e.g. EEVEE's Thickness: Cycles' output node has no such input
            src = self.source_of(b_input, ())
            if isinstance(src, Out):
                self.graph.links.append((f"{src.node} {src.socket}",
                                         f"output {b_input.identifier.lower()}"))
        return self.graph

    def warn(self, text: str) -> None:
        self.warnings.append(f"{self.owner}: {text}")

    # -- link resolution ---------------------------------------------------------------------
    def source_of(self, b_input: Any, scope: tuple) -> Source:
        """What feeds `b_input`: a Cycles output, a constant, or None (a closure left open)."""
        links = [l for l in b_input.links if l.is_valid and not l.is_muted
                 and l.from_socket.enabled and l.to_socket.enabled]
        if not links:
            if hasattr(b_input, "default_value"):
                return Const(_plain(b_input.default_value), b_input.type)
            return None
        link = links[0]
        return self.output_source(link.from_node, link.from_socket, scope)

    def output_source(self, b_node: Any, b_output: Any, scope: tuple) -> Source:
        kind = b_node.bl_idname
        if kind in _PASS_THROUGH or b_node.mute:
            for link in b_node.internal_links:
                if link.to_socket.identifier == b_output.identifier:
                    return self.source_of(link.from_socket, scope)
            return None
        if kind in _GROUPS:
            tree = b_node.node_tree
            if tree is None:
                self.warn(f"node group '{b_node.name}' has no node tree; its outputs are unset")
                return None
            for inner in tree.nodes:
                if inner.bl_idname == "NodeGroupOutput" and inner.is_active_output:
                    for b_in in inner.inputs:
                        if b_in.identifier == b_output.identifier:
                            return self.source_of(b_in, scope + (b_node,))
            return None
        if kind == "NodeGroupInput":
            if not scope:
                return None
            group = scope[-1]
            for b_in in group.inputs:
                if b_in.identifier == b_output.identifier:
                    return self.source_of(b_in, scope[:-1])
            return None
        name = self.export_node(b_node, scope)
        if name is None:
            return None
        xml_type = self._types[name]
        socket = _match_output(NODES[xml_type]["outputs"], b_output.identifier,
                               b_node.bl_idname == "ShaderNodeMix")
        if socket is None:
            self.warn(f"node '{b_node.name}': output '{b_output.name}' has no Cycles "
                      f"counterpart; its link is not exported")
            return None
        return Out(name, socket)

    # -- nodes ---------------------------------------------------------------------------------
    def export_node(self, b_node: Any, scope: tuple) -> Optional[str]:
        key = tuple(g.as_pointer() for g in scope) + (b_node.as_pointer(),)
        if key in self._names:
            return self._names[key]
        kind = _TYPES.get(b_node.bl_idname)
        xml_type = kind(b_node) if callable(kind) else kind
        if xml_type is None or xml_type not in NODES:
            self.warn(f"node '{_path(scope, b_node)}' ({b_node.bl_idname}) is not supported by "
                      f"the exporter; its outputs are left unconnected")
            self._names[key] = None
            return None
        name = self._unique(_path(scope, b_node))
        self._names[key] = name
        self._types[name] = xml_type
        spec = NODES[xml_type]
        self.graph.spatially_varying |= spec["spatially_varying"]
        attrs: dict[str, Any] = {}
        for param, prop in _PARAMS.get(xml_type, {}).items():
            value = self._param(b_node, prop, _param_spec(spec, param))
            if value is not None:
                attrs[param] = value
        self._special(b_node, xml_type, attrs)
        if xml_type in _TEXTURES_WITH_MAPPING and getattr(b_node, "texture_mapping", None):
            attrs.update(_tex_mapping(b_node.texture_mapping, spec["params"]))
        # Appended before its inputs' sources are exported: the reader creates every node before
        # it makes any connection, so the order does not matter.
        self.graph.nodes.append((xml_type, name, attrs))
        is_mix = b_node.bl_idname == "ShaderNodeMix"
        for b_input in b_node.inputs:
            if not b_input.enabled or getattr(b_input, "is_unavailable", False):
                continue
            match = _match_input(spec["inputs"], b_input.identifier, is_mix)
            if match is None:
                if b_input.is_linked:
                    self.warn(f"node '{b_node.name}': input '{b_input.name}' has no Cycles "
                              f"counterpart; its link is not exported")
                continue
            ident, ctype = match
            src = self.source_of(b_input, scope)
            if isinstance(src, Out):
                self.graph.links.append((f"{src.node} {src.socket}", f"{name} {ident}"))
            elif isinstance(src, Const):
                value = _convert(src, ctype)
                if value is not None:
                    attrs[ident] = value
        if xml_type == "emission" or (xml_type == "principled_bsdf" and (
                attrs.get("emission_strength", 1.0) != 0.0)):
            self.graph.emissive = True
            # Cycles folds constant subgraphs (a Blackbody of fixed temperature, an RGB node)
            # into constants before it estimates the emission, so a link counts only where a
            # texture or a spatially varying node has been exported (its inputs are, by now).
            # Any such node of the graph counts, also one that feeds only a BSDF: an
            # over-approximation, which lets a toggle be rendered that changes nothing.
            linked = any(dst in (f"{name} color", f"{name} strength")
                         for _, dst in self.graph.links)
            varying = any(kind.endswith("_texture") or NODES[kind]["spatially_varying"]
                          for kind, _, _ in self.graph.nodes)
            self.graph.emission_varies |= xml_type == "principled_bsdf" or (linked and varying)
        return name

    def _param(self, b_node: Any, prop: str, spec: Optional[tuple]) -> Any:
        value = getattr(b_node, prop, None)
        if value is None or spec is None:
            return None
        ctype, names = spec
        if ctype == "enum":
            return enum_name(b_node, prop, names, self.warn)
        if ctype == "int" and isinstance(value, str):   # e.g. noise_dimensions '3D'
            return int(value[0])
        if ctype == "string":
            return str(value)
        return _plain(value)

    def _special(self, b_node: Any, xml_type: str, attrs: dict) -> None:
        """The settings add_node() takes from somewhere other than a same-named property."""
        if xml_type == "color":
            attrs["value"] = list(b_node.outputs[0].default_value)[:3]
        elif xml_type == "value":
            attrs["value"] = float(b_node.outputs[0].default_value)
        elif xml_type == "normal":
            attrs["direction"] = list(b_node.outputs[0].default_value)
        elif xml_type == "sky_texture":
            d = list(b_node.sun_direction)
            n = sum(c * c for c in d) ** 0.5 or 1.0
            attrs["sun_direction"] = [c / n for c in d]
        elif xml_type == "rgb_ramp":
            ramp = b_node.color_ramp
            samples = [ramp.evaluate(i / (_RAMP_TABLE_SIZE - 1)) for i in range(_RAMP_TABLE_SIZE)]
            attrs["ramp"] = [c for s in samples for c in list(s)[:3]]
            attrs["ramp_alpha"] = [list(s)[3] for s in samples]
            attrs["interpolate"] = ramp.interpolation != "CONSTANT"
        elif xml_type == "texture_coordinate" and b_node.object is not None and self.matrix:
            attrs["use_transform"] = True
            attrs["ob_tfm"] = [c for row in self.matrix(b_node.object) for c in row]
        elif xml_type == "attribute":
            # blender_attribute_name_add_type(): object/instancer/view-layer attributes get a
            # prefix the XML reader has no way to fill; geometry attributes work as named.
            attrs["attribute"] = b_node.attribute_name
            if b_node.attribute_type != "GEOMETRY":
                self.warn(f"node '{b_node.name}': {b_node.attribute_type.lower()} attributes "
                          f"are not exported; it reads zero")
        elif xml_type in ("image_texture", "environment_texture"):
            image = b_node.image
            path = self.image_path(image, b_node.name) if image is not None else None
            if image is None:
                self.warn(f"node '{b_node.name}' has no image; it renders the missing-texture "
                          f"colour")
            elif path is None:
                self.warn(f"node '{b_node.name}': image '{image.name}' could not be written "
                          f"for the standalone; it renders the missing-texture colour")
            else:
                attrs["filename"] = path
                attrs["colorspace"] = self._colorspace(image, b_node.name)
                attrs["alpha_type"] = enum_name(image, "alpha_mode",
                                                NODES[xml_type]["params"]["alpha_type"][1],
                                                self.warn)
        elif xml_type == "uvmap" and not b_node.uv_map:
            attrs.pop("attribute", None)

    def _colorspace(self, image: Any, node: str) -> str:
        name = image.colorspace_settings.name
        if name in _SRGB:
            return "__builtin_srgb"
        if name not in _LINEAR:
            self.warn(f"node '{node}': colour space '{name}' of image '{image.name}' needs "
                      f"OpenColorIO, which the standalone build lacks; read as linear")
        return "__builtin_raw"

    def _unique(self, wanted: str) -> str:
        # The reader splits "node socket" on whitespace: names must be one word.
        return unique_name(re.sub(r"[^A-Za-z0-9_.-]", "_", wanted) or "node", self._used)


def enum_name(owner: Any, prop: str, names: Optional[tuple], warn: Callable[[str], None]) -> Optional[str]:
    """A Blender enum value as the Cycles enum name: Blender casts the enum's integer value
    (`(NodeMix)b_mix_node.blend_type()`) or switches on it by name; the lower-case identifier
    matches the Cycles name in most cases, and the integer picks it in the rest (e.g. sky type
    NISHITA = 2 → `nishita_improved`, displacement method DISPLACEMENT = 1 → `true`)."""
    ident = getattr(owner, prop)
    if not names:
        return None
    if ident.lower() in names:
        return ident.lower()
    try:
        number = owner.bl_rna.properties[prop].enum_items[ident].value
    except (KeyError, AttributeError):
        number = -1
    if 0 <= number < len(names):
        return names[number]
    warn(f"{prop} '{ident}' has no Cycles counterpart ({', '.join(names)}); Cycles' default used")
    return None


def _param_spec(spec: dict, ident: str) -> Optional[tuple]:
    """A setting's (type, enum values): a parameter, or an input Blender sets from a property
    (e.g. UV Map's from_dupli, Map Range's clamp are unlinkable-in-Blender inputs in Cycles)."""
    if ident in spec["params"]:
        return spec["params"][ident]
    for input_ident, ctype in spec["inputs"].values():
        if input_ident == ident:
            return (ctype, None)
    return None


def _match_input(inputs: dict, identifier: str, is_mix: bool) -> Optional[tuple[str, str]]:
    """node_find_input_by_name(): the Blender identifier against the Cycles UI names."""
    for name in _candidates(identifier, is_mix, output=False):
        if name in inputs:
            return inputs[name]
    return None


def _match_output(outputs: dict, identifier: str, is_mix: bool) -> Optional[str]:
    for name in _candidates(identifier, is_mix, output=True):
        if name in outputs:
            return outputs[name]
    return None


def _candidates(name: str, is_mix: bool, output: bool) -> list[str]:
    result = [name]
    if output:
        if name == "Shader":
            result.append("Closure")
        if is_mix:
            result.append(re.sub(r"Result_(Float|Color|Vector)$", "Result", name))
        return result
    if name.startswith("Shader"):
        name = name.replace("Shader", "Closure", 1)
    if is_mix:
        name = re.sub(r"(Factor|A|B)_(Float|Vector|Color)$", r"\1", name)
    result.append(name)
    for suffix, number in (("_001", "2"), (".001", "2"), ("_002", "3"), (".002", "3")):
        if name.endswith(suffix):
            result.append(name[: -len(suffix)] + number)
            break
    else:
        result.append(name + "1")
    return result


def _convert(src: Const, ctype: str) -> Any:
    """set_default_value(): the socket's value in the Cycles socket's type."""
    v = src.value
    if ctype in ("closure",):
        return None
    if ctype == "string":
        return str(v)
    if isinstance(v, (list, tuple)):
        if ctype == "color" or ctype in ("vector", "point", "normal"):
            return [float(c) for c in v[:3]]
        # A colour or vector into a scalar: Cycles' ConvertNode rules.
        if src.blender_type == "RGBA":
            return 0.2126 * v[0] + 0.7152 * v[1] + 0.0722 * v[2]
        return (v[0] + v[1] + v[2]) / 3.0
    if ctype in ("color", "vector", "point", "normal"):
        return [float(v)] * 3
    if ctype == "int":
        return int(v)
    if ctype == "boolean":
        return bool(v)
    return float(v)


def _tex_mapping(m: Any, params: dict) -> dict:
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


def _path(scope: tuple, b_node: Any) -> str:
    return "/".join([g.name for g in scope] + [b_node.name])


def _plain(value: Any) -> Any:
    """bpy arrays and mathutils values as plain Python values."""
    if isinstance(value, (bool, int, float, str)):
        return value
    try:
        return [float(c) for c in value]
    except TypeError:
        return value

