"""Blender node sockets → Cycles node sockets and values: `node_find_input_by_name()` (the
Blender identifier against the Cycles UI names, with its Shader→Closure, Mix `_Float`/`_Color`
suffix and `_001`→`2` rules), `set_default_value()` (an unlinked socket's value in the Cycles
socket's type) and Blender enums by their Cycles names. No `bpy` import.
"""
from __future__ import annotations

import re
from dataclasses import dataclass
from typing import Any, Callable, Optional, Union

from . import compat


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


def enum_name(owner: Any, prop: str, names: Optional[tuple],
              warn: Callable[[str], None]) -> Optional[str]:
    """A Blender enum value as the Cycles enum name: Blender casts the enum's integer value
    (`(NodeMix)b_mix_node.blend_type()`) or switches on it by name; the lower-case identifier
    matches the Cycles name in most cases, and the integer picks it in the rest (e.g. sky type
    NISHITA = 2 → `nishita_improved`, displacement method DISPLACEMENT = 1 → `true`)."""
    ident = getattr(owner, prop)
    if not names:
        return None
    renamed = compat.cycles_enum_name(owner, prop)
    if renamed in names:
        return renamed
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


def param_spec(spec: dict, ident: str) -> Optional[tuple]:
    """A setting's (type, enum values): a parameter, or an input Blender sets from a property
    (e.g. UV Map's from_dupli, Map Range's clamp are unlinkable-in-Blender inputs in Cycles)."""
    if ident in spec["params"]:
        return spec["params"][ident]
    for input_ident, ctype in spec["inputs"].values():
        if input_ident == ident:
            return (ctype, None)
    return None


def match_input(inputs: dict, identifier: str, is_mix: bool) -> Optional[tuple[str, str]]:
    """node_find_input_by_name(): the Blender identifier against the Cycles UI names."""
    for name in _candidates(identifier, is_mix, output=False):
        if name in inputs:
            return inputs[name]
    return None


def match_output(outputs: dict, identifier: str, is_mix: bool) -> Optional[str]:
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


def convert(src: Const, ctype: str) -> Any:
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


def plain(value: Any) -> Any:
    """bpy arrays and mathutils values as plain Python values."""
    if isinstance(value, (bool, int, float, str)):
        return value
    try:
        return [float(c) for c in value]
    except TypeError:
        return value
