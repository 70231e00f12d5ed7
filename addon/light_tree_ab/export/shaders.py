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
The pieces: node_types.py (which Cycles node a Blender node becomes, which properties set which
parameters), sockets.py (socket matching and values), node_settings.py (what a node takes from
elsewhere: constants, ramps, images, …); this module walks the tree and resolves the links.
No `bpy` import: it works on the node objects it is given.
"""
from __future__ import annotations

import re
from dataclasses import dataclass, field
from typing import Any, Callable, Optional

from . import compat
from .cycles_nodes import NODES
from .node_settings import special_settings, tex_mapping
from .node_types import GROUPS, PARAMS, PASS_THROUGH, TEXTURES_WITH_MAPPING, TYPES
from .sockets import (Const, Out, Source, convert, enum_name, match_input, match_output,
                      param_spec, plain)
from .xml_writer import unique_name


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
    # Reads Generated texture coordinates (Texture Coordinate ▸ Generated, or an input Cycles
    # links to them when unlinked): a mesh's texture space, which the XML cannot carry.
    reads_generated: bool = False
    # Has a tangent-space Normal Map: the mesh must carry its UV map's tangents and signs.
    needs_tangents: bool = False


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
        self.warn_line(f"{self.owner}: {text}")

    def warn_line(self, text: str) -> None:
        if text not in self.warnings:
            self.warnings.append(text)

    # -- link resolution ---------------------------------------------------------------------
    def source_of(self, b_input: Any, scope: tuple) -> Source:
        """What feeds `b_input`: a Cycles output, a constant, or None (a closure left open)."""
        links = [l for l in b_input.links if l.is_valid and not l.is_muted
                 and l.from_socket.enabled and l.to_socket.enabled]
        if not links:
            if hasattr(b_input, "default_value"):
                return Const(plain(b_input.default_value), b_input.type)
            return None
        link = links[0]
        return self.output_source(link.from_node, link.from_socket, scope)

    def output_source(self, b_node: Any, b_output: Any, scope: tuple) -> Source:
        kind = b_node.bl_idname
        if kind in PASS_THROUGH or b_node.mute:
            for link in b_node.internal_links:
                if link.to_socket.identifier == b_output.identifier:
                    return self.source_of(link.from_socket, scope)
            return None
        if kind in GROUPS:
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
        socket = match_output(NODES[xml_type]["outputs"], b_output.identifier,
                              b_node.bl_idname == "ShaderNodeMix")
        if xml_type == "texture_coordinate" and socket == "generated" and \
                not getattr(b_node, "from_instancer", False):
            self.graph.reads_generated = True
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
        kind = TYPES.get(b_node.bl_idname)
        xml_type = kind(b_node) if callable(kind) else kind
        if xml_type is None or xml_type not in NODES:
            self.warn(f"node '{_path(scope, b_node)}' ({b_node.bl_idname}) is not supported by "
                      f"the exporter; its outputs are left unconnected")
            self._names[key] = None
            return None
        if not compat.audit(b_node, f"{self.owner}: node '{_path(scope, b_node)}'",
                            self.warn_line):
            self._names[key] = None
            return None
        name = self._unique(_path(scope, b_node))
        self._names[key] = name
        self._types[name] = xml_type
        spec = NODES[xml_type]
        self.graph.spatially_varying |= spec["spatially_varying"]
        attrs: dict[str, Any] = {}
        for param, prop in PARAMS.get(xml_type, {}).items():
            value = self._param(b_node, prop, param_spec(spec, param))
            if value is not None:
                attrs[param] = value
        special_settings(b_node, xml_type, attrs, self)
        if xml_type in TEXTURES_WITH_MAPPING and getattr(b_node, "texture_mapping", None):
            attrs.update(tex_mapping(b_node.texture_mapping, spec["params"]))
        # Appended before its inputs' sources are exported: the reader creates every node before
        # it makes any connection, so the order does not matter.
        self.graph.nodes.append((xml_type, name, attrs))
        self._export_inputs(b_node, scope, name, spec, attrs)
        # An input Cycles links to default coordinates when nothing feeds it (a texture's
        # Vector: ShaderGraph::default_inputs) varies in space too. Blender leaves a Nishita
        # sky's Vector unavailable while its sun disc is on, so there it is always unlinked.
        linked = {dst for _, dst in self.graph.links}
        self.graph.spatially_varying |= any(f"{name} {ident}" not in linked
                                            for ident in spec["default_linked"])
        self.graph.reads_generated |= any(f"{name} {ident}" not in linked
                                          for ident in spec["generated_linked"])
        _note_emission(self.graph, name, xml_type, attrs)
        return name

    def _export_inputs(self, b_node: Any, scope: tuple, name: str, spec: dict,
                       attrs: dict) -> None:
        """Each enabled input: a link from what feeds it, or its constant in `attrs`."""
        is_mix = b_node.bl_idname == "ShaderNodeMix"
        for b_input in b_node.inputs:
            if not b_input.enabled or getattr(b_input, "is_unavailable", False):
                continue
            match = match_input(spec["inputs"], b_input.identifier, is_mix)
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
                value = convert(src, ctype)
                if value is not None:
                    attrs[ident] = value

    def _param(self, b_node: Any, prop: str, spec: Optional[tuple]) -> Any:
        value = compat.node_property(b_node, prop)
        if value is None or spec is None:
            return None
        ctype, names = spec
        if ctype == "enum":
            return enum_name(b_node, prop, names, self.warn)
        if ctype == "int" and isinstance(value, str):   # e.g. noise_dimensions '3D'
            return int(value[0])
        if ctype == "string":
            return str(value)
        return plain(value)

    def _unique(self, wanted: str) -> str:
        # The reader splits "node socket" on whitespace: names must be one word.
        return unique_name(re.sub(r"[^A-Za-z0-9_.-]", "_", wanted) or "node", self._used)


def _note_emission(graph: Graph, name: str, xml_type: str, attrs: dict) -> None:
    """Mark `graph` emissive (and its emission varying) for an emitting node just exported."""
    if not (xml_type == "emission" or (xml_type == "principled_bsdf" and (
            attrs.get("emission_strength", 1.0) != 0.0))):
        return
    graph.emissive = True
    # Cycles folds constant subgraphs (a Blackbody of fixed temperature, an RGB node) into
    # constants before it estimates the emission, so a link counts only where a texture or a
    # spatially varying node has been exported (its inputs are, by now). Any such node of the
    # graph counts, also one that feeds only a BSDF: an over-approximation, which lets a toggle
    # be rendered that changes nothing.
    linked = any(dst in (f"{name} color", f"{name} strength") for _, dst in graph.links)
    varying = any(kind.endswith("_texture") or NODES[kind]["spatially_varying"]
                  for kind, _, _ in graph.nodes)
    graph.emission_varies |= xml_type == "principled_bsdf" or (linked and varying)


def _path(scope: tuple, b_node: Any) -> str:
    return "/".join([g.name for g in scope] + [b_node.name])
