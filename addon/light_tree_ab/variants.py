"""The runtime variants of the patched Cycles build: names, allowed values, defaults.

The patched binary is the authority: `allowed_values()` in `runner.py` asks it, and the tests
check that this table says the same. Defaults reproduce upstream 4.3.2 bit for bit.
"""
from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Socket:
    name: str          # Integrator socket, as written in Cycles XML
    values: tuple[str, ...]
    default: str
    # Light kinds whose tree energy this socket can change ("mesh" = emissive triangles);
    # a scene with none of them renders bit-identically under every value.
    affects: frozenset[str]
    doc: str


SOCKETS: dict[str, Socket] = {
    s.name: s
    for s in (
        Socket("light_tree_energy", ("unscaled", "scaled"), "scaled",
               frozenset({"point", "spot", "area", "mesh", "background"}),
               "Emitter energy in the light tree: raw strength (the design note's 'before') or "
               "strength times each kernel's eval_fac scaling (upstream)."),
        Socket("background_energy", ("mean", "sin_theta"), "sin_theta",
               frozenset({"background"}),
               "Average radiance of the world map: plain pixel mean or sin θ (solid-angle) "
               "weighted (upstream)."),
    )
}
# Sun energy is S under both light_tree_energy values (see the patch message), so "sun" is not
# in its `affects`: a sun-only scene renders identically, and the tests prove it.


def parse_assignments(text: str) -> dict[str, list[str]]:
    """Parse `socket=v1,v2 socket2=v3` (or several such arguments joined by spaces)."""
    result: dict[str, list[str]] = {}
    for item in text.split():
        if "=" not in item:
            raise ValueError(f"variant '{item}' is not of the form socket=value[,value...]; "
                             f"sockets: {', '.join(SOCKETS)}")
        name, _, values = item.partition("=")
        check(name, values.split(","))
        result[name] = values.split(",")
    return result


def check(name: str, values: list[str] | tuple[str, ...]) -> None:
    """Raise ValueError naming what is wrong and what is allowed."""
    if name not in SOCKETS:
        raise ValueError(f"unknown variant socket '{name}'; allowed: {', '.join(SOCKETS)}")
    for value in values:
        if value not in SOCKETS[name].values:
            raise ValueError(f"unknown value '{value}' for {name}; allowed: "
                             f"{', '.join(SOCKETS[name].values)}")


def defaults() -> dict[str, str]:
    return {name: s.default for name, s in SOCKETS.items()}


def label(assignment: dict[str, str]) -> str:
    """A file-name-safe label: only the sockets that differ from the default, or 'default'."""
    parts = [f"{k}-{v}" for k, v in sorted(assignment.items()) if SOCKETS[k].default != v]
    return "_".join(parts) or "default"
