#!/usr/bin/env python3
"""Rewrite a Cycles XML scene written for 4.3.2 (the add-on's exporter, the built-in scenes)
in the syntax of blender/cycles main at upstream/BASE, so that the suite renders on main.

    python scripts/upstream_xml.py IN.xml OUT.xml
    python scripts/upstream_xml.py --against TREE IN.xml [IN2.xml ...]

The first form writes OUT.xml (atomically; images and other files the scene names are looked up
relative to OUT's folder, as Cycles does, so write it next to IN). The second converts in memory
and lists every attribute name and enum-like value the converted scene uses that TREE's sources
(src/scene/*.cpp) never declare, exit status 1 if any: main's XML reader ignores an attribute it
does not know, so a rename left out here would render a default silently.

What changes between 4.3.2 and main (read from both trees' sources):
- Lights are objects (3b32a587d): main's `<light>` takes its transform from the enclosing
  `<transform>` state, not a `tfm` attribute, and its object visibility is fixed to everything
  but the camera; the per-light `use_camera`, `use_diffuse`, ... and `is_shadow_catcher` are
  object settings main's reader does not take. A light that is not exactly "invisible to the
  camera, visible to everything else" cannot be written, and is an error.
- `light_type="distant"` is `sun`; a point or spot light's `size` is `radius`; a spot's
  `spot_angle` / `spot_smooth` are `angle` / `smooth`; an area light has no `size`: its
  `sizeu` / `sizev` carry it (4.3.2's extent is axis × sizeu × size); `is_portal` is an area
  light's only (an error on another kind where it is true).
- Visibility bits were renumbered (kernel/types.h: PathRayFlag in 4.3.2,
  PathRayVisibilityFlag on main): camera, transmit, diffuse, glossy, volume scatter, opaque
  and transparent shadow map one to one; 4.3.2's reflect, singular and transparent bits have no
  visibility bit on main and are dropped; main's raycast bit, which 4.3.2 lacks, is set on
  objects (main's default for an object) and left off the background.
- The sky texture's `nishita_improved` is main's `single_scattering`, its `dust_density` is
  `aerosol_density`.
- A shader's `heterogeneous_volume` is gone (main tells a homogeneous volume by itself): true,
  4.3.2's default, is dropped; false is an error.
- The 4.3.2 series' own Integrator sockets (the variants) do not exist on main: at their
  defaults they are dropped; any other value is an error.
"""
from __future__ import annotations

import argparse
import re
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "addon"))

from light_tree_ab import variants  # noqa: E402
from light_tree_ab.export.xml_writer import write_text_atomic  # noqa: E402


class ConvertError(Exception):
    """A construct of the 4.3.2 scene that main's XML cannot express."""


# 4.3.2 PathRayFlag bit -> main PathRayVisibilityFlag bit.
VISIBILITY_BITS = {0: 0,    # camera
                   2: 1,    # transmit
                   3: 2,    # diffuse
                   4: 3,    # glossy
                   7: 4,    # volume scatter
                   9: 5,    # shadow opaque
                   10: 6}   # shadow transparent
RAYCAST_BIT = 7             # main only
# The per-light ray visibility of 4.3.2, which main's reader fixes to everything but the camera.
LIGHT_VISIBILITY = {"use_camera": "false", "use_diffuse": "true", "use_glossy": "true",
                    "use_transmission": "true", "use_scatter": "true"}
LIGHT_TYPES = {"distant": "sun"}
SKY_TYPES = {"nishita_improved": "single_scattering"}


def visibility(value: str, raycast: bool) -> str:
    """A 4.3.2 visibility mask in main's bits."""
    old = int(value)
    new = sum(1 << to for frm, to in VISIBILITY_BITS.items() if old >> frm & 1)
    return str(new | (1 << RAYCAST_BIT if raycast else 0))


def column_major(tfm: str) -> str:
    """A 4.3.2 light's `tfm` (3×4, row by row) as main's `<transform matrix>` (4×4, column by
    column: xml_read_transform() reads rows and transposes)."""
    v = [float(x) for x in tfm.split()]
    if len(v) != 12:
        raise ConvertError(f"light tfm has {len(v)} numbers, not 12: '{tfm}'")
    rows = [v[0:4], v[4:8], v[8:12], [0.0, 0.0, 0.0, 1.0]]
    return " ".join(repr(rows[r][c]) for c in range(4) for r in range(4))


def _rename(el: ET.Element, old: str, new: str) -> None:
    if old in el.attrib:
        el.attrib[new] = el.attrib.pop(old)


def _light(el: ET.Element, where: str) -> ET.Element:
    """Convert one `<light>` in place; return the `<transform>` that now holds it."""
    a = el.attrib
    kind = a.get("light_type", "point")
    name = f"{where}: <light light_type=\"{kind}\">"
    a["light_type"] = kind = LIGHT_TYPES.get(kind, kind)
    for key, wanted in LIGHT_VISIBILITY.items():
        if a.pop(key, wanted) != wanted:
            raise ConvertError(f"{name} has {key} not {wanted}; main's XML makes every light "
                               f"invisible to the camera only")
    a.pop("is_shadow_catcher", None)   # an object setting on main, off there
    if kind in ("point", "spot"):
        _rename(el, "size", "radius")
    if kind == "spot":
        _rename(el, "spot_angle", "angle")
        _rename(el, "spot_smooth", "smooth")
    if kind == "area":
        size = float(a.pop("size", "1.0"))
        for axis in ("sizeu", "sizev"):
            a[axis] = repr(float(a.get(axis, "1.0")) * size)
    elif a.pop("is_portal", "false") != "false":
        raise ConvertError(f"{name} is a portal: on main only area lights are")
    transform = ET.Element("transform", matrix=column_major(
        a.pop("tfm", "1 0 0 0 0 1 0 0 0 0 1 0")))
    transform.text, transform.tail = el.tail, el.tail
    transform.append(el)
    return transform


def _integrator(el: ET.Element) -> None:
    for name, sock in variants.SOCKETS.items():
        value = el.attrib.pop(name, None)
        if value is not None and value != sock.default:
            raise ConvertError(f"<integrator {name}=\"{value}\">: the variant sockets are the "
                               f"4.3.2 series'; main has only the default ({sock.default})")
    el.attrib.pop("light_selection_oracle", None)


def convert(text: str, where: str = "scene") -> str:
    """The 4.3.2 Cycles XML `text` in main's syntax."""
    root = ET.fromstring(text)

    def walk(parent: ET.Element) -> None:
        for i, el in enumerate(list(parent)):
            if el.tag == "light":
                parent[i] = _light(el, where)
                continue
            if el.tag == "object" and "visibility" in el.attrib:
                el.attrib["visibility"] = visibility(el.attrib["visibility"], raycast=True)
            elif el.tag == "background" and "visibility" in el.attrib:
                el.attrib["visibility"] = visibility(el.attrib["visibility"], raycast=False)
            elif el.tag == "integrator":
                _integrator(el)
            elif el.tag == "shader" and el.attrib.pop("heterogeneous_volume", "true") != "true":
                raise ConvertError(f"{where}: <shader name=\"{el.get('name')}\"> has "
                                   f"heterogeneous_volume false, which main does not have")
            elif el.tag == "sky_texture":
                if "sky_type" in el.attrib:
                    el.attrib["sky_type"] = SKY_TYPES.get(el.attrib["sky_type"],
                                                          el.attrib["sky_type"])
                _rename(el, "dust_density", "aerosol_density")
            walk(el)

    walk(root)
    return ET.tostring(root, encoding="unicode") + "\n"


# -- --against TREE: what the converted scene names that main never declares ----------------
_SOCKET = re.compile(r"\bSOCKET_[A-Z_0-9]+\(\s*([a-z_0-9.]+)\s*,")
_ENUM = re.compile(r"\.insert\(\s*\"([a-z_0-9]+)\"")
_NODE = re.compile(r"NodeType::add\(\s*\"([a-z_0-9]+)\"")
# Attributes the XML reader itself takes (src/app/cycles_xml.cpp), not node sockets.
READER_ATTRIBUTES = {"name", "shader", "object", "interpolation", "from", "to", "matrix",
                     "translate", "rotate", "scale", "P", "UV", "nverts", "verts",
                     "dicing_rate", "light_type", "src", "width", "height",
                     # the exporter's vertex normals: neither 4.3.2's reader nor main's reads them
                     "N"}
READER_VALUES = {"smooth", "flat"}   # <state interpolation>


def declared(tree: Path) -> tuple[set[str], set[str]]:
    """Every socket name and enum value in TREE's src/scene and src/graph sources."""
    names, values = set(READER_ATTRIBUTES), set(READER_VALUES)
    for path in [*(tree / "src" / "scene").glob("*.cpp"), *(tree / "src" / "graph").glob("*.cpp")]:
        text = path.read_text(errors="replace")
        names.update(_SOCKET.findall(text))
        names.update(_NODE.findall(text))
        values.update(_ENUM.findall(text))
    return names, values


def undeclared(text: str, names: set[str], values: set[str]) -> list[str]:
    """Attribute names (and word values) of the scene that main does not declare."""
    found = set()
    for el in ET.fromstring(text).iter():
        if el.tag not in names and el.tag not in ("cycles", "transform", "state", "connect",
                                                  "include", "shader", "background",
                                                  "integrator", "film", "camera", "object",
                                                  "light", "mesh"):
            found.add(f"<{el.tag}>")
        for key, value in el.attrib.items():
            base = key.split(".")[-1]
            if key not in names and base not in names:
                found.add(f"<{el.tag} {key}>")
            elif re.fullmatch(r"[a-z][a-z_0-9]*", value) and value not in ("true", "false") \
                    and key not in ("name", "shader", "object", "from", "to") \
                    and value not in values:
                found.add(f"<{el.tag} {key}=\"{value}\">")
    return sorted(found)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--against", type=Path, help="a blender/cycles checkout to check against")
    ap.add_argument("files", nargs="+", type=Path)
    args = ap.parse_args(argv)
    try:
        if args.against is None:
            if len(args.files) != 2:
                raise ConvertError("give IN.xml OUT.xml (or --against TREE IN.xml ...)")
            src, dst = args.files
            write_text_atomic(dst, convert(src.read_text(), str(src)))
            return 0
        if not (args.against / "src" / "app" / "cycles_xml.cpp").is_file():
            raise ConvertError(f"--against {args.against} is not a blender/cycles checkout "
                               f"(no src/app/cycles_xml.cpp)")
        names, values = declared(args.against)
        bad = 0
        for src in args.files:
            for item in undeclared(convert(src.read_text(), str(src)), names, values):
                print(f"{src}: {item}")
                bad += 1
        return 1 if bad else 0
    except (ConvertError, OSError, ET.ParseError, ValueError) as e:
        print(f"upstream_xml: error: {e}", file=sys.stderr)
        return 1


if __name__ == "__main__":
    sys.exit(main())
