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
    # For each non-default value: light kind -> the factor class its tree energy gets relative
    # to the default. Kinds in one class are rescaled alike; kinds not listed are not rescaled.
    # A toggle can only change a render where it rescales some emitter (`can_change()`), and
    # only changes the estimator where it rescales one emitter relative to another
    # (`changes_estimator()`).
    classes: dict[str, dict[str, str]]
    doc: str
    # "enum": the binary rejects unknown values and lists the allowed ones (probed by
    # `runner.allowed_values()`); "bool": written as false/true, which the XML reader parses.
    kind: str = "enum"
    # The panel's label: short, it sits three panel levels deep in a narrow editor.
    label: str = ""
    # True: where the toggle acts it keeps every selection probability (it changes how the
    # emitter is picked, not how likely), so it never changes the estimator in the sense of
    # `changes_estimator()`.
    keeps_probabilities: bool = False


# Light kinds, as the exporters report them. "area_spread": an area light with spread < 180°;
# "unnormalized": any light with normalize off (its `exact` energy differs from `scaled`);
# "point_cluster": two or more point lights, which the tree may group into a cluster of point
# lights only (a single one never is; two far apart may not be, so this is a "can");
# "sky_sun": a world whose one Nishita sun disc Cycles samples on its own (`exact` counts it by
# its irradiance, see export.world.guided_sky_sun); "mesh_textured": a mesh light whose emission
# is not a constant (`exact` weighs each triangle by its mean emission, on CPU devices);
# "single_emitter": the scene's only emitter is one light (or the world), no emissive mesh.
ALL_KINDS = ("point", "spot", "area", "area_spread", "sun", "mesh", "background",
             "unnormalized", "point_cluster", "sky_sun", "mesh_textured", "single_emitter")

# Kinds that make a toggle able to change a scene, but not certain to.
MAY_KINDS = frozenset({"point_cluster"})

SOCKETS: dict[str, Socket] = {
    s.name: s
    for s in (
        Socket("light_tree_energy", ("unscaled", "scaled", "exact"), "scaled",
               {
                   # scaled -> unscaled drops 1/(4π) for point and spot, 1/π for area, the
                   # triangle area for mesh, π·L̄ for the background; the sun's E is S in both.
                   "unscaled": {"point": "1/4pi", "point_cluster": "1/4pi", "spot": "1/4pi",
                                "area": "1/pi",
                                "area_spread": "1/pi", "mesh": "area", "background": "pi*L",
                                "sky_sun": "pi*L", "mesh_textured": "area",
                                "unnormalized": "unnormalized"},
                   # scaled -> exact: the spread's peak (and the kernel falloff), the
                   # normalize-off terms, a sky texture's sun disc, textured emission, and the
                   # world counted once (without its shader's estimate a second time: a change
                   # wherever the world's strength times colour is not 1).
                   "exact": {"area_spread": "spread peak", "unnormalized": "unnormalized",
                             "sky_sun": "sun irradiance", "mesh_textured": "triangle mean",
                             "background": "world once"},
               },
               "Emitter energy in the light tree: raw strength (the design note's 'before'), "
               "strength times each kernel's eval_fac scaling (upstream), or the peak of each "
               "kernel's full evaluation (area spread, normalize off, a sky's sun disc, "
               "textured emission per triangle).", label="Energy"),
        Socket("background_energy", ("mean", "sin_theta"), "sin_theta",
               {"mean": {"background": "L"}},
               "Average radiance of the world map: plain pixel mean or sin θ (solid-angle) "
               "weighted (upstream).", label="World Energy"),
        Socket("light_tree_point_realign", ("false", "true"), "false",
               {"true": {"point_cluster": "realigned"}},
               "Kernel option: point the cone of a cluster of point lights at the shading point "
               "during traversal (the design note's open question); off upstream.",
               kind="bool", label="Point Realign"),
        Socket("light_tree_world", ("bounds", "irradiance"), "bounds",
               # bounds -> irradiance: the world weighed by its irradiance at the shading point
               # (the map's, to second order in spherical harmonics, or through the portals
               # facing the point), not by a bound over the whole sphere.
               {"irradiance": {"background": "irradiance", "sky_sun": "irradiance"}},
               "How the tree weighs the world: by its bounds, a uniform world over the whole "
               "sphere with no minimum importance (upstream), or by its irradiance at the "
               "shading point (the importance map's at the normal, or through the portals).",
               label="World"),
        Socket("light_tree_single_flat", ("false", "true"), "false",
               # A scene with one emitter is sampled through the flat distribution, as with
               # the light tree off (same selection, no traversal; the light threshold applies).
               {"true": {"single_emitter": "flat"}},
               "With a single emitter, sample it without the tree, through the flat "
               "distribution as with the light tree off: the tree would pick it with "
               "probability one, so its traversal only costs time. Off upstream.",
               kind="bool", label="Single Flat", keeps_probabilities=True),
    )
}


def _values(name: str, value: str | None) -> list[str]:
    sock = SOCKETS[name]
    return [value] if value is not None else [v for v in sock.values if v != sock.default]


def can_change(name: str, kinds: frozenset[str] | set[str], value: str | None = None) -> bool:
    """Whether socket `name` (set to `value`, or to any non-default value) can change a render
    whose emitters are of `kinds` at all: it rescales the tree energy of some emitter. Where it
    cannot, the render is bit-identical and the A/B tools do not render it."""
    return any(k in SOCKETS[name].classes.get(v, {}) for v in _values(name, value) for k in kinds)


def changes_estimator(name: str, kinds: frozenset[str] | set[str],
                      value: str | None = None) -> bool:
    """Whether socket `name` changes the selection probabilities of such a scene.

    They are ratios of importances, so rescaling every emitter by one factor leaves them as
    they were (the pixels then differ only by float rounding). They change where the scene has
    an emitter the toggle rescales and another it rescales by a different factor or not at
    all; emissive meshes count on their own under `unscaled`, since dropping the area changes
    triangles of different sizes relative to each other."""
    if SOCKETS[name].keeps_probabilities:
        return False
    for v in _values(name, value):
        classes = SOCKETS[name].classes.get(v, {})
        # A kind that only may form what the toggle acts on proves nothing here.
        touched = {classes[k] for k in kinds if k in classes and k not in MAY_KINDS}
        if not touched:
            continue
        untouched = any(k not in classes for k in kinds)
        if len(touched) > 1 or untouched or ("mesh" in kinds and classes.get("mesh") == "area"):
            return True
    return False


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
