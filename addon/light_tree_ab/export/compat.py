"""The Blender versions the add-on supports (4.2 LTS, 4.3, 4.5 LTS, 5.0, 5.2 LTS) against the
one it renders with (Cycles 4.3.2, as Blender 4.3's sync feeds it): every API difference the
exporter meets, in one place, as Cycles' own add-on keeps `version_update.py`.

Two halves:
- `RULES`: for every difference between Blender 4.3's RNA and a supported version's (a setting,
  a node, a node socket or property, an enum item, a default; scripts/blender_versions/
  rna_table.py lists them from each version's own RNA and fails on one without a rule), how the
  exporter handles it: `exact` (translated), `approximate` (rendered differently, with a warning
  that names the datablock or node and what changes), `refuse` (the scene is not rendered: one
  line, `Unsupported`), or `no effect` on a final render (with the reason). A rule with a
  `prop` is checked on every datablock and node the exporter writes (`audit()`): the warning or
  refusal fires where the scene uses the difference, never for a setting at its neutral value.
  docs/blender-versions-table.md is the rendered table.
- the translations: the functions below, which read what moved or changed meaning (a light's
  exposure and temperature, the shadow terminator offsets on the object, a world's or
  material's node tree, renamed node properties and enum items) so that the exporter's other
  modules read each setting through one path for every version.

No `bpy` import: the version is read off the RNA of the datablocks themselves.
"""
from __future__ import annotations

import fnmatch
import math
from dataclasses import dataclass
from typing import Any, Callable, Optional

EXACT, APPROXIMATE, REFUSE, NO_EFFECT = "exact", "approximate", "refuse", "no effect"


class Unsupported(ValueError):
    """A scene Cycles 4.3.2 cannot render at all (e.g. an OSL camera): one line, naming what."""


_UNSET = object()


@dataclass(frozen=True)
class Rule:
    key: str            # fnmatch pattern over rna_table.py's difference keys
    handling: str       # EXACT, APPROXIMATE, REFUSE or NO_EFFECT
    note: str           # what the exporter does (the table's last column; the warning's end)
    # Checked at export (audit()): the RNA struct (bl_rna.identifier) and its property, or
    # "inputs.<identifier>" of a node; fires where the value is `item` (an enum item), or
    # differs from `neutral` (or, for an input, is linked).
    struct: Optional[str] = None
    prop: Optional[str] = None
    neutral: Any = _UNSET
    item: Optional[str] = None
    # Only where the RNA has this enum item too (a meaning that changed without a new name).
    when_item: Optional[str] = None
    # The node cannot be exported at all where the rule fires (its outputs are left open).
    drops_node: bool = False
    # Only where this input of the node is linked or not zero (e.g. a subsurface method matters
    # only with some subsurface weight).
    when_input: Optional[str] = None
    # Only where this boolean property is on, and only in this Blender version and later (a
    # change of behaviour that the RNA does not show: BEHAVIOUR below).
    when_prop: Optional[str] = None
    since: Optional[tuple[int, int]] = None


def _setting(key: str, handling: str, note: str, neutral: Any = _UNSET,
             item: Optional[str] = None, when_item: Optional[str] = None,
             drops_node: bool = False, when_input: Optional[str] = None) -> Rule:
    """A rule checked at export on the struct and property its key names."""
    name = key.split(" (")[0]
    struct, _, prop = name.partition(".")
    if prop.startswith(("properties.", "inputs.")):
        kind, _, prop = prop.partition(".")
        prop = prop if kind == "properties" else f"inputs.{prop}"
    prop, _, key_item = prop.partition("=")
    return Rule(key, handling, note, struct, prop, neutral, item or key_item or None, when_item,
                drops_node, when_input)


_DEFAULT_ONLY = ("the default of new data only: a saved file keeps its value, which the exporter "
                 "reads as before")
_UI_NAME = ("the socket's UI name or subtype only: the exporter matches sockets by identifier, "
            "which did not change")
_EEVEE = "EEVEE's setting; Cycles never read it"
_UNSUPPORTED_NODE = ("the node has no Cycles 4.3 counterpart: a warning names it and its outputs "
                     "are left unconnected (the exporter's path for every unknown node)")


RULES: tuple[Rule, ...] = (
    # -- lights -------------------------------------------------------------------------------
    *[Rule(f"{k}Light.{p}", EXACT, "strength = colour × energy × 2^exposure (× the temperature's "
           "colour when use_temperature), as Blender's sync multiplies it (`light_strength()`)")
      for k in ("Point", "Spot", "Sun", "Area")
      for p in ("exposure", "temperature", "temperature_color", "use_temperature")],
    *[Rule(f"{k}Light.normalize", EXACT, "written as the light's `normalize` socket, which "
           "Cycles 4.3 has (Blender 4.3 always set it on)") for k in ("Point", "Spot", "Sun",
                                                                    "Area")],
    Rule("*Light.use_nodes (default)", EXACT, "since 5.2 a light always uses its node tree "
         "(use_nodes is deprecated); the exporter reads the tree wherever there is one, else an "
         "Emission of strength 1, as before (`uses_nodes()`)"),
    Rule("*Light.contact_shadow_*", NO_EFFECT, _EEVEE),
    Rule("*Light.shadow_buffer_bias", NO_EFFECT, _EEVEE),
    Rule("*Light.shadow_color", NO_EFFECT, _EEVEE),
    Rule("*Light.use_contact_shadow", NO_EFFECT, _EEVEE),
    # -- camera -------------------------------------------------------------------------------
    _setting("Camera.type=CUSTOM", REFUSE, "a custom (OSL) camera: Cycles 4.3.2 has none, and "
             "the standalone is built without OSL; the scene is refused"),
    Rule("Camera.custom_*", NO_EFFECT, "read only by a custom camera, which is refused"),
    Rule("Camera.cycles_custom", NO_EFFECT, "read only by a custom camera, which is refused"),
    Rule("Camera.central_cylindrical_*", EXACT, "4.2 lacks the central cylindrical panorama; "
         "4.3's is exported as before"),
    Rule("Camera.panorama_type=CENTRAL_CYLINDRICAL", EXACT, "4.2 lacks it; nothing to translate"),
    Rule("Camera.composition_guide_color", NO_EFFECT, "a viewport overlay colour"),
    # -- colour spaces of images ----------------------------------------------------------------
    Rule("ColorManagedInputColorspaceSettings.name=*", APPROXIMATE, "the standalone (no "
         "OpenColorIO) knows sRGB and the linear spaces only; an image in another colour space "
         "is read as linear, with a warning naming the node and image"),
    # -- volumes ------------------------------------------------------------------------------
    Rule("CyclesMaterialSettings.homogeneous_volume", EXACT, "Blender 5.0 detects a homogeneous "
         "volume from the graph; Cycles 4.3's `heterogeneous_volume` on does the same "
         "(`heterogeneous_volume()`)"),
    Rule("CyclesWorldSettings.homogeneous_volume", EXACT, "not read: the exporter writes no "
         "world volume"),
    _setting("CyclesRenderSettings.volume_biased", APPROXIMATE, "Blender 5.0 renders volumes "
             "without bias (null scattering) unless this is on; Cycles 4.3.2 ray-marches a "
             "volume whose density varies in space either way (a warning names each such "
             "material, `volume_warning()`)", neutral=False),
    # -- scene and render settings ----------------------------------------------------------
    _setting("CyclesRenderSettings.use_sample_subset", APPROXIMATE, "the sample subset is not "
             "exported: every sample is rendered", neutral=False),
    Rule("CyclesRenderSettings.sample_subset_length", NO_EFFECT, "read only with "
         "use_sample_subset, which warns"),
    _setting("CyclesRenderSettings.use_pixel_jitter", APPROXIMATE, "Cycles 4.3.2 has no pixel "
             "jitter setting: rendered with its own pixel filter", neutral=False),
    _setting("CyclesRenderSettings.texture_resolution_render", APPROXIMATE, "Cycles 4.3.2 has no "
             "texture cache: images are read at full resolution", neutral=1.0),
    Rule("CyclesRenderSettings.texture_resolution", NO_EFFECT, "the viewport's texture "
         "resolution"),
    Rule("CyclesRenderSettings.debug_*", NO_EFFECT, "a debug or GPU-compile setting"),
    Rule("CyclesRenderSettings.feature_set", NO_EFFECT, "removed in 5.0 (it only unlocked "
         "adaptive subdivision, which the exporter does not export)"),
    Rule("CyclesObjectSettings.dicing_rate", NO_EFFECT, "adaptive subdivision is not exported "
         "in any version"),
    Rule("CyclesObjectSettings.use_adaptive_subdivision", NO_EFFECT, "adaptive subdivision is "
         "not exported in any version"),
    _setting("CyclesWorldSettings.use_shadows", APPROXIMATE, "Cycles 4.3.2's world light "
             "always casts shadows", neutral=True),
    Rule("CyclesRenderLayerSettings.*", NO_EFFECT, "a render pass or denoising-pass setting: the "
         "exporter renders the combined pass only"),
    Rule("RenderSettings.bake_*", NO_EFFECT, "baking, not rendering"),
    Rule("RenderSettings.use_bake_*", NO_EFFECT, "baking, not rendering"),
    Rule("RenderSettings.compositor_*", NO_EFFECT, "the compositor, which runs after the render "
         "(the A/B compares the render itself)"),
    Rule("RenderSettings.use_new_cpu_compositor", NO_EFFECT, "the compositor"),
    Rule("RenderSettings.ppm_*", NO_EFFECT, "the image's print resolution metadata"),
    Rule("RenderSettings.save_output", NO_EFFECT, "whether an animation render writes files"),
    Rule("RenderSettings.anisotropic_filter", NO_EFFECT, "the viewport's texture filtering"),
    Rule("RenderSettings.use_texture_cache", NO_EFFECT, "reads tiled texture-cache files; the "
         "image read is the same picture"),
    Rule("RenderSettings.use_auto_generate_texture_cache", NO_EFFECT, "makes texture-cache "
         "files; the picture is the same"),
    Rule("RenderSettings.engine*", NO_EFFECT, "EEVEE's identifier (BLENDER_EEVEE_NEXT in 4.2–4.5, "
         "BLENDER_EEVEE again in 5.0); the fidelity check sets Cycles itself"),
    Rule("RenderSettings.hair_type=CYLINDER", NO_EFFECT, "hair curves are not exported in any "
         "version (a warning names each curves object)"),
    Rule("Scene.node_tree", NO_EFFECT, "the compositor's node tree (compositing_node_group since "
         "5.0): after the render"),
    Rule("Scene.compositing_node_group", NO_EFFECT, "the compositor's node tree"),
    Rule("Scene.use_nodes (default)", NO_EFFECT, "the compositor"),
    Rule("Scene.annotation", NO_EFFECT, "viewport annotations"),
    Rule("Scene.grease_pencil", NO_EFFECT, "viewport annotations"),
    Rule("Scene.allow_preroll", NO_EFFECT, "playback"),
    Rule("Scene.playback_loop_mode", NO_EFFECT, "playback"),
    Rule("Scene.time_jump_*", NO_EFFECT, "playback"),
    Rule("ViewLayer.use_grease_pencil", NO_EFFECT, "Grease Pencil is not exported in any "
         "version (a warning names each object)"),
    Rule("ViewLayer.use_pass_grease_pencil", NO_EFFECT, "a render pass"),
    # -- datablocks ---------------------------------------------------------------------------
    Rule("*.is_linked_packed", NO_EFFECT, "whether a linked datablock is packed; its data is "
         "read the same way"),
    Rule("Image.bindcode", NO_EFFECT, "the viewport's OpenGL texture"),
    Rule("Image.file_format=*", NO_EFFECT, "the format images are saved in; the exporter writes "
         "its own copies"),
    Rule("Material.use_nodes (default)", EXACT, "since 5.0 a material and a world always use "
         "their node tree (use_nodes is deprecated); the exporter reads the tree wherever "
         "there is one (`uses_nodes()`)"),
    Rule("World.use_nodes (default)", EXACT, "as for materials (`uses_nodes()`)"),
    Rule("Material.shadow_method", NO_EFFECT, _EEVEE),
    Rule("Mesh.normals_domain (default)", EXACT, _DEFAULT_ONLY),
    Rule("Mesh.radial_symmetry", NO_EFFECT, "sculpt-mode symmetry"),
    Rule("Mesh.uv_layer_*_index (default)", NO_EFFECT, "texture-paint clone and stencil layers"),
    Rule("Object.grease_pencil_modifiers", NO_EFFECT, "Grease Pencil is not exported"),
    Rule("Object.mode=*", NO_EFFECT, "the editing mode"),
    Rule("Object.type=GPENCIL", NO_EFFECT, "Grease Pencil is not exported in any version (a "
         "warning names each object)"),
    Rule("Object.hide_surface_pick", NO_EFFECT, "viewport selection"),
    Rule("Object.parent_bone_head_tail_factor", EXACT, "where a bone-parented object sits; the "
         "exporter reads the evaluated world matrix"),
    Rule("Object.use_parent_final_indices", EXACT, "which instances geometry nodes make; the "
         "exporter reads the evaluated instances"),
    Rule("Object.shadow_terminator_geometry_offset", EXACT, "moved from the object's Cycles "
         "settings to the object in 4.5; read from where the version keeps it "
         "(`shadow_terminator()`)"),
    Rule("Object.shadow_terminator_shading_offset", EXACT, "moved from the object's Cycles "
         "settings to the object in 4.5 (`shadow_terminator()`)"),
    _setting("Object.shadow_terminator_normal_offset", APPROXIMATE, "Cycles 4.3.2 has no normal "
             "offset for the shadow terminator: rendered without", neutral=0.0),
    Rule("Object.visible_raycast", NO_EFFECT, "read only by the Raycast node, which is not "
         "exported"),
    # -- shader nodes: new, removed ---------------------------------------------------------
    Rule("ShaderNodeRadialTiling", APPROXIMATE, _UNSUPPORTED_NODE),
    Rule("ShaderNodeRaycast", APPROXIMATE, _UNSUPPORTED_NODE),
    Rule("ShaderNodeVolumeCoefficients", APPROXIMATE, _UNSUPPORTED_NODE),
    Rule("ShaderNodeBsdfMetallic", EXACT, "4.2 has no Metallic BSDF; nothing to translate"),
    Rule("ShaderNodeTexGabor", EXACT, "4.2 has no Gabor texture; nothing to translate"),
    Rule("ShaderNode{Combine,Separate}{HSV,RGB}", EXACT, "removed in 5.0: Blender turns them "
         "into Combine/Separate Color when it opens an older file"),
    Rule("ShaderNodeTexPointDensity", EXACT, "removed in 5.0; never exported (a warning names "
         "it in 4.x)"),
    # -- shader nodes: sockets --------------------------------------------------------------
    Rule("ShaderNode*.* (name)", EXACT, _UI_NAME),
    Rule("ShaderNode*.* (type)", EXACT, _UI_NAME),
    Rule("ShaderNode*.inputs.* (default)", EXACT, _DEFAULT_ONLY),
    Rule("ShaderNode*.properties.* (default)", EXACT, _DEFAULT_ONLY),
    *[_setting(f"ShaderNode{n}.inputs.Thin Film Thickness", APPROXIMATE, "Cycles 4.3's "
               f"{b} BSDF has no thin film: rendered without", neutral=0.0)
      for n, b in (("BsdfGlass", "Glass"), ("BsdfMetallic", "Metallic"))],
    *[Rule(f"ShaderNode{n}.inputs.Thin Film IOR", NO_EFFECT, "read only with a thin film "
           "thickness, which warns") for n in ("BsdfGlass", "BsdfMetallic")],
    _setting("ShaderNodeBsdfPrincipled.inputs.Thin Wall", APPROXIMATE, "Cycles 4.3 has no thin "
             "walls: rendered as a solid", neutral=False),
    Rule("ShaderNodeBsdfPrincipled.inputs.Diffuse Roughness", EXACT, "4.2 lacks it; Cycles 4.3 "
         "reads its default (0), as 4.2 rendered"),
    _setting("ShaderNodeBump.inputs.Filter Width", APPROXIMATE, "Cycles 4.3's bump uses its fixed "
             "filter width (0.1 pixel): another width renders differently", neutral=0.1),
    Rule("ShaderNodeLightPath.outputs.*", APPROXIMATE, "an output Cycles 4.3 lacks: a warning "
         "names the node and the link from it is left out"),
    Rule("ShaderNodeVolumeScatter.*", EXACT, "4.2 has only the Henyey-Greenstein phase; nothing "
         "to translate"),
    _setting("ShaderNodeNormalMap.properties.convention", APPROXIMATE, "Cycles 4.3 reads normal "
             "maps in OpenGL's convention: a DirectX map's green channel is not flipped",
             neutral="OPENGL"),
    _setting("ShaderNodeNormalMap.properties.base", APPROXIMATE, "Cycles 4.3 perturbs the "
             "displaced normal", neutral="DISPLACED"),
    # -- shader nodes: enum items -----------------------------------------------------------
    _setting("ShaderNodeTexSky.properties.sky_type=MULTIPLE_SCATTERING", APPROXIMATE, "Cycles "
             "4.3 has the single-scattering (Nishita) sky only: rendered with it"),
    _setting("ShaderNodeTexSky.properties.sky_type=SINGLE_SCATTERING", APPROXIMATE, "rendered "
             "with 4.3's Nishita sky, which 5.0 replaced by a new precomputation: measured at a "
             "sun elevation of 25°, 5.0's sky is 2.6 % darker in the mean and 20 % darker "
             "towards the zenith (`cycles_enum_name()`)"),
    Rule("ShaderNodeTexSky.properties.sky_type=NISHITA", APPROXIMATE, "replaced by "
         "SINGLE_SCATTERING in 5.0, which renders differently (see there)"),
    Rule("ShaderNodeTexSky.properties.aerosol_density", EXACT, "4.3's dust_density, renamed in "
         "5.0 (`node_property()`); the sky model itself is approximated (sky_type)"),
    Rule("ShaderNodeTexSky.properties.dust_density", EXACT, "renamed aerosol_density in 5.0"),
    *[_setting(f"ShaderNode{n}.properties.{p}=RANDOM_WALK", APPROXIMATE, "5.2's new random walk: "
               "Cycles 4.3 renders its own (5.2's RANDOM_WALK_LEGACY)",
               when_item="RANDOM_WALK_LEGACY", when_input=weight)
      for n, p, weight in (("BsdfPrincipled", "subsurface_method", "Subsurface Weight"),
                           ("SubsurfaceScattering", "falloff", None))],
    *[Rule(f"ShaderNode{n}.properties.{p}=RANDOM_WALK_LEGACY", EXACT, "Cycles 4.3's random walk "
           "(`cycles_enum_name()`)") for n, p in (("BsdfPrincipled", "subsurface_method"),
                                                 ("SubsurfaceScattering", "falloff"))],
    *[_setting(f"ShaderNodeVectorMath.properties.operation={op}", APPROXIMATE, "an operation "
               "Cycles 4.3's Vector Math lacks: a warning names the node and its outputs are "
               "left unconnected", drops_node=True) for op in ("POWER", "SIGN", "ROUND")],
)


# Changes of behaviour without an RNA difference: the same settings that a version's own Cycles
# renders differently from Cycles 4.3 (found by the fidelity tests; rna_table.py lists them
# apart). Checked like RULES.
BEHAVIOUR: tuple[Rule, ...] = (
    *[Rule(f"ShaderNodeTexSky.sky_type={sky} with sun_disc (5.0+)", APPROXIMATE,
           "Blender 5.0+'s Cycles also lights the scene by a Sun disc this sky model does not "
           "draw (its check was lost in 10d4bb7ce): objects come out about 2 % brighter there "
           "than in Cycles 4.3.2, which leaves the disc out",
           "ShaderNodeTexSky", "sky_type", item=sky, when_prop="sun_disc", since=(5, 0))
      for sky in ("PREETHAM", "HOSEK_WILKIE")],
)


def rule_of(warning: str) -> Optional[Rule]:
    """The rule an exporter warning comes from (its text ends in the rule's note), if any."""
    return next((r for r in RULES + BEHAVIOUR if r.note and warning.endswith(r.note)), None)


def rule_for(key: str) -> Optional[Rule]:
    """The first rule whose pattern matches a difference key (rna_table.py's)."""
    for rule in RULES:
        if fnmatch.fnmatchcase(key, rule.key) or any(
                fnmatch.fnmatchcase(key, p) for p in _braces(rule.key)):
            return rule
    return None


def _braces(pattern: str) -> list[str]:
    """fnmatch with shell-style {a,b} alternatives."""
    start = pattern.find("{")
    if start < 0:
        return [pattern]
    end = pattern.index("}", start)
    return [p for alt in pattern[start + 1:end].split(",")
            for p in _braces(pattern[:start] + alt + pattern[end + 1:])]


def _checked() -> dict[str, list[Rule]]:
    out: dict[str, list[Rule]] = {}
    for rule in RULES + BEHAVIOUR:
        if rule.prop is not None:
            for struct in _braces(rule.struct):
                out.setdefault(struct, []).append(rule)
    return out


_CHECKED = _checked()


# -- audit: where a scene uses a difference --------------------------------------------------
def _enum_items(owner: Any, prop: str) -> set[str]:
    try:
        return {i.identifier for i in owner.bl_rna.properties[prop].enum_items}
    except (KeyError, AttributeError):
        return set()


def _differs(value: Any, neutral: Any) -> bool:
    if isinstance(neutral, float):
        return not math.isclose(float(value), neutral, rel_tol=1e-6, abs_tol=1e-9)
    return value != neutral


def _input_used(node: Any, ident: str) -> bool:
    sock = next((s for s in node.inputs if s.identifier == ident), None)
    return sock is not None and (sock.is_linked or bool(sock.default_value))


def findings(owner: Any) -> list[tuple[Rule, str]]:
    """The checked rules that fire on one datablock, settings struct or node: (rule, what)."""
    try:
        struct = owner.bl_rna.identifier
    except AttributeError:
        return []
    out = []
    for rule in _CHECKED.get(struct, ()):
        if rule.when_input and not _input_used(owner, rule.when_input):
            continue
        if rule.when_prop and not getattr(owner, rule.when_prop, False):
            continue
        if rule.since and blender_version() < rule.since:
            continue
        if rule.prop.startswith("inputs."):
            ident = rule.prop[len("inputs."):]
            sock = next((s for s in owner.inputs if s.identifier == ident), None)
            if sock is None or not sock.enabled:
                continue
            if sock.is_linked:
                out.append((rule, f"input '{sock.name}' is linked"))
            elif rule.neutral is not _UNSET and _differs(sock.default_value, rule.neutral):
                out.append((rule, f"input '{sock.name}' is {_show(sock.default_value)}"))
            continue
        if rule.prop not in owner.bl_rna.properties:
            continue
        if rule.when_item and rule.when_item not in _enum_items(owner, rule.prop):
            continue
        value = getattr(owner, rule.prop)
        if rule.item is not None:
            if value == rule.item:
                out.append((rule, f"{rule.prop} is {value}"))
        elif rule.neutral is not _UNSET and _differs(value, rule.neutral):
            out.append((rule, f"{rule.prop} is {_show(value)}"))
    return out


def _show(value: Any) -> str:
    return f"{value:g}" if isinstance(value, float) else str(value)


def audit(owner: Any, label: str, warn: Callable[[str], None]) -> bool:
    """Warn (approximate) or raise `Unsupported` (refuse) for every checked rule that fires on
    `owner`; `label` names it ("material 'Glass': node 'Glass BSDF'"). Whether the owner is
    still exported as is (False: a node whose operation Cycles 4.3 lacks, left out)."""
    keep = True
    for rule, what in findings(owner):
        text = f"{label}: {what}: {rule.note}"
        if rule.handling == REFUSE:
            raise Unsupported(text)
        warn(text)
        keep &= not rule.drops_node
    return keep


# -- translations ------------------------------------------------------------------------------
def light_strength(light: Any) -> list[float]:
    """Blender's sync: strength = colour × energy, × 2^exposure (4.5+), × the blackbody colour
    of its temperature where use_temperature (4.5+)."""
    scale = light.energy * 2.0 ** getattr(light, "exposure", 0.0)
    tint = (list(light.temperature_color) if getattr(light, "use_temperature", False)
            else [1.0, 1.0, 1.0])
    return [c * t * scale for c, t in zip(light.color, tint)]


def light_normalize(light: Any) -> bool:
    """`normalize` (4.5+; Blender 4.3's sync always left Cycles' default, on)."""
    return bool(getattr(light, "normalize", True))


def shadow_terminator(ob: Any) -> tuple[float, float]:
    """(shading offset, geometry offset): on the object since 4.5, in its Cycles settings
    before."""
    if "shadow_terminator_shading_offset" in ob.bl_rna.properties:
        return ob.shadow_terminator_shading_offset, ob.shadow_terminator_geometry_offset
    return ob.cycles.shadow_terminator_offset, ob.cycles.shadow_terminator_geometry_offset


def uses_nodes(idblock: Any) -> bool:
    """Whether a material, world or light renders its node tree. Materials and worlds always
    do since 5.0, lights since 5.2: use_nodes is deprecated there and ignored by Blender's
    sync, and versioning gives an older node-less datablock a tree that reproduces it."""
    if idblock.node_tree is None:
        return False
    since = (5, 2) if getattr(idblock, "type", None) in ("POINT", "SPOT", "SUN", "AREA") \
        else (5, 0)
    return blender_version() >= since or bool(idblock.use_nodes)


def blender_version() -> tuple[int, int]:
    """The running Blender's (major, minor)."""
    import bpy   # here, not at the top: the rest of the module works on plain objects
    return tuple(bpy.app.version[:2])


def heterogeneous_volume(cycles_settings: Any) -> bool:
    """Cycles 4.3's `heterogeneous_volume`: on unless the user marked the volume homogeneous
    (4.x); 5.0 removed the option and detects homogeneity from the graph, which is what Cycles
    4.3 does with it on (Shader::has_volume_spatial_varying)."""
    return not getattr(cycles_settings, "homogeneous_volume", False)


def volume_warning(graph: Any, label: str, warn: Callable[[str], None]) -> None:
    """Blender 5.0 renders a volume whose density varies in space without bias (null
    scattering; ray marching only with `volume_biased`), Cycles 4.3 ray-marches it: the same
    mean only as the step size goes to zero. A homogeneous volume is exact in both."""
    has_volume = any(dst == "output volume" for _, dst in graph.links)
    if has_volume and graph.spatially_varying and blender_version() >= (5, 0):
        warn(f"{label}: its volume varies in space; Cycles 4.3.2 ray-marches it (Blender "
             f"5.0+ renders it without ray-marching bias): the image differs by that bias")


# Node properties renamed since 4.3: (node bl_idname, 4.3's property) → the newer name.
_RENAMED = {("ShaderNodeTexSky", "dust_density"): "aerosol_density"}
# Enum items Cycles 4.3 knows under another name: (node bl_idname, property) → {the running
# version's item: Cycles 4.3's enum name}. Blender's sync casts the item's number to Cycles'
# enum; a renamed or renumbered item is mapped here by name instead.
_RENAMED_ITEMS = {
    ("ShaderNodeTexSky", "sky_type"): {"SINGLE_SCATTERING": "nishita_improved",
                                       "MULTIPLE_SCATTERING": "nishita_improved"},
    ("ShaderNodeBsdfPrincipled", "subsurface_method"): {"RANDOM_WALK_LEGACY": "random_walk"},
    ("ShaderNodeSubsurfaceScattering", "falloff"): {"RANDOM_WALK_LEGACY": "random_walk"},
}


def node_property(b_node: Any, prop: str) -> Any:
    """A node property under 4.3's name, wherever the running version keeps it (None: absent)."""
    if prop not in b_node.bl_rna.properties:
        prop = _RENAMED.get((b_node.bl_idname, prop), prop)
    return getattr(b_node, prop, None)


def cycles_enum_name(owner: Any, prop: str) -> Optional[str]:
    """Cycles 4.3's name for an enum value whose item was renamed since 4.3 (None otherwise)."""
    value = getattr(owner, prop)
    return _RENAMED_ITEMS.get((getattr(owner, "bl_idname", ""), prop), {}).get(value)


# -- the whole scene, for the panel (before any export) -------------------------------------
def _nodes(tree: Any, seen: set) -> list[tuple[Any, str]]:
    """(node, path) of a node tree and the groups inside it, each group once."""
    out = []
    for node in tree.nodes:
        out.append((node, node.name))
        inner = getattr(node, "node_tree", None)
        if inner is not None and inner.as_pointer() not in seen:
            seen.add(inner.as_pointer())
            out += [(n, f"{node.name}/{p}") for n, p in _nodes(inner, seen)]
    return out


def scene_findings(scene: Any, view_layer: Any) -> list[tuple[str, str]]:
    """What the exporter will warn about or refuse, from the rules alone (no export): the
    scene's and world's settings, the camera, and every object, light and material the view
    layer holds, with their node trees. [(APPROXIMATE or REFUSE, text)], each text once."""
    found: dict[str, str] = {}

    def check(owner: Any, label: str) -> None:
        for rule, what in findings(owner):
            found.setdefault(f"{label}: {what}: {rule.note}", rule.handling)

    def check_tree(idblock: Any, label: str) -> None:
        if uses_nodes(idblock):
            for node, path in _nodes(idblock.node_tree, set()):
                check(node, f"{label}: node '{path}'")

    check(scene.cycles, f"scene '{scene.name}'")
    if scene.camera is not None and scene.camera.type == "CAMERA":
        check(scene.camera.data, f"camera '{scene.camera.name}'")
    world = scene.world
    if world is not None:
        check(world, f"world '{world.name}'")
        check(world.cycles, f"world '{world.name}'")
        check_tree(world, f"world '{world.name}'")
    materials = {}
    for ob in view_layer.objects:
        check(ob, f"object '{ob.name}'")
        if ob.type == "LIGHT":
            check(ob.data, f"light '{ob.data.name}'")
            check_tree(ob.data, f"light '{ob.data.name}'")
        for slot in getattr(ob, "material_slots", ()):
            if slot.material is not None:
                materials[slot.material.as_pointer()] = slot.material
    for mat in materials.values():
        check(mat, f"material '{mat.name}'")
        check(mat.cycles, f"material '{mat.name}'")
        check_tree(mat, f"material '{mat.name}'")
    return [(handling, text) for text, handling in found.items()]
