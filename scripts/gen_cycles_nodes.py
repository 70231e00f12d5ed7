#!/usr/bin/env python3
"""Generate `addon/light_tree_ab/export/cycles_nodes.py` from the base source's shader nodes.

Blender's sync (`intern/cycles/blender/shader.cpp`) matches a Blender socket to a Cycles input by
the Cycles socket's UI name (`ShaderNode::input()` compares `socket_type.ui_name`), but Cycles XML
connects and sets sockets by their identifier (`socket_type.name`). This script reads every
`NODE_DEFINE` in `scene/shader_nodes.cpp` and writes, per XML node type, the UI name → identifier
map of its inputs and outputs, its parameters (non-linkable sockets) with their enum values,
whether the node is spatially varying (`has_spatial_varying()` in `scene/shader_nodes.h`, which
decides whether Cycles keeps a world's importance map), and the inputs Cycles links to default
coordinates when nothing is linked (a `SocketType::LINK_*` flag: `ShaderGraph::default_inputs()`
connects them to a Texture Coordinate or Geometry node, both spatially varying).

    python scripts/gen_cycles_nodes.py [BASE_SOURCE_TREE]   (default: build/src/unpatched)

The output is committed; `tests/test_export_nodes.py` checks it matches the base source.
"""
from __future__ import annotations

import pprint
import re
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
OUT = REPO / "addon" / "light_tree_ab" / "export" / "cycles_nodes.py"

_DEFINE = re.compile(r"^NODE_DEFINE\((\w+)\)", re.M)
_ADD = re.compile(r'NodeType::add\("(\w+)"')
_SOCKET = re.compile(r'\bSOCKET_(IN_|OUT_)?([A-Z0-9_]+)\(\s*([\w.]+)\s*,\s*"([^"]*)"\s*(?:,\s*(\w+))?')
_ENUM_DECL = re.compile(r"static NodeEnum (\w+);")
_ENUM_INSERT = re.compile(r'(\w+)\.insert\("([^"]+)"')
_MACRO = re.compile(r"#define TEXTURE_MAPPING_DEFINE\(TextureNode\)(.*?)\n\n(?!  )", re.S)
_CLASS = re.compile(r"^class (\w+) : public (\w+)", re.M)
# A socket's flags, up to the end of its SOCKET_IN_… line(s).
_FLAGS = re.compile(r"[^;]*?\);")


def _enums(text: str) -> dict[str, list[str]]:
    enums: dict[str, list[str]] = {name: [] for name in _ENUM_DECL.findall(text)}
    for name, value in _ENUM_INSERT.findall(text):
        enums.setdefault(name, []).append(value)
    return enums


def _sockets(text: str, node: dict) -> None:
    enums = _enums(text)
    for m in _SOCKET.finditer(text):
        kind, dtype, ident, ui, enum_var = m.groups()
        if kind == "IN_":
            node["inputs"][ui] = (ident, dtype.lower())
            flags = _FLAGS.match(text, m.end()).group(0)
            # OSL_INTERNAL: linked by default only under OSL; the exporter's renders are SVM.
            if "SocketType::LINK_" in flags and "OSL_INTERNAL" not in flags:
                node["default_linked"].append(ident)
                # Generated coordinates: a mesh's texture space, which the XML cannot carry.
                if "LINK_TEXTURE_GENERATED" in flags:
                    node["generated_linked"].append(ident)
        elif kind == "OUT_":
            node["outputs"][ui] = ident
        else:
            values = tuple(enums.get(enum_var, ())) if dtype == "ENUM" else None
            node["params"][ident] = (dtype.lower(), values)


def _spatially_varying(header: str) -> set[str]:
    """Classes whose has_spatial_varying() returns true, directly or through a base class."""
    bases = dict(_CLASS.findall(header))
    direct = set()
    starts = [(m.start(), m.group(1)) for m in _CLASS.finditer(header)] + [(len(header), "")]
    for (begin, name), (end, _) in zip(starts, starts[1:]):
        if re.search(r"bool has_spatial_varying\(\)\s*(override\s*)?\{\s*return true;", header[begin:end]):
            direct.add(name)
    result = set()
    for name in bases:
        cls = name
        while cls:
            if cls in direct:
                result.add(name)
                break
            cls = bases.get(cls, "")
    return result


def generate(src: Path) -> dict:
    cpp = (src / "intern/cycles/scene/shader_nodes.cpp").read_text()
    header = (src / "intern/cycles/scene/shader_nodes.h").read_text()
    macro = _MACRO.search(cpp)
    tex_mapping = macro.group(1).replace("\\\n", "\n") if macro else ""
    varying = _spatially_varying(header)
    nodes: dict[str, dict] = {}
    defines = list(_DEFINE.finditer(cpp))
    for i, m in enumerate(defines):
        end = defines[i + 1].start() if i + 1 < len(defines) else len(cpp)
        body = cpp[m.end():end]
        add = _ADD.search(body)
        if not add:
            continue
        node = {"inputs": {}, "outputs": {}, "params": {},
                "spatially_varying": m.group(1) in varying, "default_linked": [],
                "generated_linked": []}
        if "TEXTURE_MAPPING_DEFINE(" in body:
            _sockets(tex_mapping, node)
        _sockets(body, node)
        nodes[add.group(1)] = node
    return nodes


def main(argv: list[str]) -> int:
    import argparse
    ap = argparse.ArgumentParser(prog="gen_cycles_nodes.py", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("source", nargs="?", type=Path, default=REPO / "build" / "src" / "unpatched",
                    help="the base source tree (default: build/src/unpatched)")
    src = ap.parse_args(argv).source
    if not (src / "intern/cycles/scene/shader_nodes.cpp").is_file():
        print(f"gen_cycles_nodes: no Cycles source at {src} (run `make build` first)",
              file=sys.stderr)
        return 1
    nodes = generate(src)
    text = ('"""Cycles 4.3 shader nodes as Cycles XML sees them. GENERATED by '
            'scripts/gen_cycles_nodes.py\nfrom the base source; do not edit.\n\n'
            'NODES[xml_type] = {"inputs": {ui_name: (identifier, type)}, "outputs": {ui_name: '
            'identifier},\n"params": {identifier: (type, enum values or None)}, '
            '"spatially_varying": bool,\n"default_linked": [identifiers of inputs Cycles links to '
            'default coordinates when unlinked],\n"generated_linked": [those of them linked to '
            'Generated texture coordinates]}\n"""\n\nNODES = '
            + pprint.pformat(nodes, width=100) + "\n")
    sys.path.insert(0, str(REPO / "addon"))
    from light_tree_ab.export.xml_writer import write_text_atomic
    write_text_atomic(OUT, text)
    print(f"gen_cycles_nodes: {len(nodes)} node types -> {OUT.relative_to(REPO)}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
