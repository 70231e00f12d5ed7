"""The Blender version the tests run in (any of scripts/blender_versions/versions.txt, or 4.3.0)
against the engine's: export/compat.py's rules and translations, on the version's own `bpy`.

- the committed RNA dump of this version is what its RNA says now, and the generated table
  (docs/blender-versions-table.md) is current, with a rule for every difference;
- every rule the exporter checks fires where a scene uses it (a warning that names the
  datablock or node, or a one-line refusal), in the export and in the panel's findings, and
  only there;
- the translations (a light's exposure and temperature, `normalize`, the shadow terminator on
  the object, renamed sky settings, deprecated use_nodes) give the values Blender's sync gives.
The renders of these translations against the version's own Cycles: test_fidelity.py.
"""
from __future__ import annotations

import json
import subprocess
import sys

import bpy
import pytest

from conftest import REPO

from light_tree_ab.export import compat
from light_tree_ab.export.scene import export_depsgraph

VERSIONS = REPO / "scripts" / "blender_versions"
VERSION = ".".join(map(str, bpy.app.version))


def test_the_committed_dump_is_this_versions_rna(tmp_path):
    committed = VERSIONS / "rna" / f"{VERSION}.json"
    assert committed.is_file(), (f"no RNA dump of Blender {VERSION}: add the version with "
                                 f"scripts/blender_versions/rna_dump.py")
    # A fresh process: the dump makes datablocks of fixed names.
    proc = subprocess.run([sys.executable, str(VERSIONS / "rna_dump.py"), str(tmp_path / "d.json")],
                          capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr[-2000:]
    assert json.loads((tmp_path / "d.json").read_text()) == json.loads(committed.read_text())


def test_the_table_is_current_and_every_difference_has_a_rule():
    proc = subprocess.run([sys.executable, str(VERSIONS / "rna_table.py"), "--check"],
                          capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr


def test_a_difference_without_a_rule_is_an_error_naming_it(tmp_path):
    for dump in (VERSIONS / "rna").glob("*.json"):
        data = json.loads(dump.read_text())
        if dump.stem == "5.2.3":
            data["structs"]["CyclesRenderSettings"]["use_new_thing"] = {"type": "BOOLEAN",
                                                                        "default": False}
            data["shader_nodes"]["ShaderNodeTexNew"] = {"inputs": {}, "outputs": {},
                                                        "properties": {}}
        (tmp_path / dump.name).write_text(json.dumps(data))
    proc = subprocess.run([sys.executable, str(VERSIONS / "rna_table.py"), "--check", "--rna",
                           str(tmp_path)], capture_output=True, text=True, timeout=120)
    assert proc.returncode == 1
    assert proc.stderr.count("\n") == 1, proc.stderr
    assert "CyclesRenderSettings.use_new_thing" in proc.stderr
    assert "ShaderNodeTexNew" in proc.stderr


def test_the_manifest_claims_the_tested_versions():
    import tomllib
    manifest = tomllib.loads((REPO / "addon" / "light_tree_ab" / "blender_manifest.toml")
                             .read_text())
    tested = sorted([tuple(int(x) for x in line.split()[0].split("."))
                     for line in (VERSIONS / "versions.txt").read_text().splitlines()
                     if line.strip() and not line.startswith("#")] + [(4, 3, 0)])
    lowest, highest = tested[0], tested[-1]
    assert manifest["blender_version_min"] == f"{lowest[0]}.{lowest[1]}.0"
    assert manifest["blender_version_max"] == f"{highest[0]}.{highest[1] + 1}.0"


# -- the checked rules --------------------------------------------------------------------------
def _empty_scene() -> bpy.types.Scene:
    bpy.ops.wm.read_factory_settings(use_empty=True)
    scene = bpy.context.scene
    scene.render.engine = "CYCLES"
    scene.render.resolution_x, scene.render.resolution_y = 32, 24
    scene.cycles.use_denoising = False   # the factory default, which the exporter warns about
    cam = bpy.data.objects.new("Cam", bpy.data.cameras.new("Cam"))
    scene.collection.objects.link(cam)
    scene.camera = cam
    cam.location = (0, -5, 0)
    cam.rotation_euler = (1.5708, 0, 0)
    return scene


def _material_with(node_type: str) -> tuple[bpy.types.Material, bpy.types.Node]:
    """A plane whose material routes `node_type` to the output, so the exporter visits it: a
    shader's first output into Surface, anything else into a Principled BSDF's Base Color
    (a normal into its Normal)."""
    scene = bpy.context.scene
    mesh = bpy.data.meshes.new("Plane")
    mesh.from_pydata([(-1, 0, -1), (1, 0, -1), (1, 0, 1), (-1, 0, 1)], [], [(0, 1, 2, 3)])
    ob = bpy.data.objects.new("Plane", mesh)
    scene.collection.objects.link(ob)
    mat = bpy.data.materials.new("Probe")
    mat.use_nodes = True
    ob.data.materials.append(mat)
    nodes, links = mat.node_tree.nodes, mat.node_tree.links
    out = next(n for n in nodes if n.bl_idname == "ShaderNodeOutputMaterial")
    node = nodes.new(node_type)
    socket = next(s for s in node.outputs if s.enabled)
    if socket.type == "SHADER":
        links.new(socket, out.inputs["Surface"])
    else:
        bsdf = next((n for n in nodes if n.bl_idname == "ShaderNodeBsdfPrincipled"), None) \
            or nodes.new("ShaderNodeBsdfPrincipled")
        links.new(bsdf.outputs[0], out.inputs["Surface"])
        target = "Normal" if socket.name == "Normal" else "Base Color"
        links.new(socket, bsdf.inputs[target])
    return mat, node


def _changed(value):
    """Another value, inside the setting's range (which may end at the neutral one)."""
    if isinstance(value, bool):
        return not value
    if isinstance(value, float):
        return value * 0.5 if value else 100.0
    raise TypeError(value)


def _use(rule: compat.Rule):
    """Set up the smallest scene that uses `rule`'s difference: (the label its text must name,
    or None where this version lacks the setting)."""
    scene = _empty_scene()
    if rule.struct.startswith("ShaderNode"):
        if not hasattr(bpy.types, rule.struct):
            return None
        mat, owner = _material_with(rule.struct)
        label = f"node '{owner.name}'"
    elif rule.struct == "CyclesRenderSettings":
        owner, label = scene.cycles, f"scene '{scene.name}'"
    elif rule.struct == "CyclesWorldSettings":
        scene.world = bpy.data.worlds.new("World")
        owner, label = scene.world.cycles, "world 'World'"
    elif rule.struct == "Camera":
        owner, label = scene.camera.data, "camera 'Cam'"
    elif rule.struct == "Object":
        _material_with("ShaderNodeBsdfDiffuse")
        owner, label = bpy.data.objects["Plane"], "object 'Plane'"
    else:
        raise AssertionError(f"no scene for rules on {rule.struct}: add one here")
    if rule.when_input:
        next(s for s in owner.inputs if s.identifier == rule.when_input).default_value = 1.0
    if rule.when_prop:
        setattr(owner, rule.when_prop, True)
    if rule.since and tuple(bpy.app.version[:2]) < rule.since:
        return None
    if rule.prop.startswith("inputs."):
        ident = rule.prop.removeprefix("inputs.")
        socket = next((s for s in owner.inputs if s.identifier == ident), None)
        if socket is None:
            return None
        socket.default_value = _changed(rule.neutral)
        return label
    if rule.prop not in owner.bl_rna.properties:
        return None
    if rule.when_item and rule.when_item not in {
            i.identifier for i in owner.bl_rna.properties[rule.prop].enum_items}:
        return None
    if rule.item is not None:
        if rule.item not in {i.identifier for i in owner.bl_rna.properties[rule.prop].enum_items}:
            return None
        setattr(owner, rule.prop, rule.item)
    elif isinstance(rule.neutral, str):
        items = [i.identifier for i in owner.bl_rna.properties[rule.prop].enum_items]
        setattr(owner, rule.prop, next(i for i in items if i != rule.neutral))
    else:
        setattr(owner, rule.prop, _changed(rule.neutral))
    return label


CHECKED = [r for r in compat.RULES + compat.BEHAVIOUR if r.prop is not None]


@pytest.mark.parametrize("rule", CHECKED, ids=[r.key for r in CHECKED])
def test_a_checked_rule_fires_where_the_scene_uses_it(rule, tmp_path):
    label = _use(rule)
    if label is None:
        pytest.skip(f"Blender {VERSION} has no {rule.key}")
    depsgraph = bpy.context.evaluated_depsgraph_get()
    found = compat.scene_findings(bpy.context.scene, bpy.context.view_layer)
    assert [h for h, text in found if label in text and rule.note in text] == [rule.handling]
    if rule.handling == compat.REFUSE:
        with pytest.raises(compat.Unsupported) as e:
            export_depsgraph(depsgraph, tmp_path / "scene.xml")
        assert label in str(e.value) and "\n" not in str(e.value)
        assert not (tmp_path / "scene.xml").exists()
    else:
        result = export_depsgraph(depsgraph, tmp_path / "scene.xml")
        assert any(label in w and rule.note in w for w in result.warnings), result.warnings


def test_a_scene_at_neutral_values_has_no_findings(tmp_path):
    _empty_scene()
    _material_with("ShaderNodeBsdfPrincipled")
    assert compat.scene_findings(bpy.context.scene, bpy.context.view_layer) == []
    result = export_depsgraph(bpy.context.evaluated_depsgraph_get(), tmp_path / "scene.xml")
    assert result.warnings == []


# -- the translations --------------------------------------------------------------------------
def _light(kind: str) -> bpy.types.Light:
    scene = _empty_scene()
    light = bpy.data.lights.new("L", kind)
    light.energy, light.color = 10.0, (1.0, 0.5, 0.25)
    scene.collection.objects.link(bpy.data.objects.new("L", light))
    return light


def test_light_strength_carries_exposure_and_temperature():
    light = _light("POINT")
    assert compat.light_strength(light) == pytest.approx([10.0, 5.0, 2.5])
    if "exposure" not in light.bl_rna.properties:
        pytest.skip(f"Blender {VERSION} lights have no exposure or temperature")
    light.exposure = 1.5
    assert compat.light_strength(light) == pytest.approx([10 * 2 ** 1.5, 5 * 2 ** 1.5,
                                                          2.5 * 2 ** 1.5])
    light.use_temperature, light.temperature = True, 3000.0
    tint = list(light.temperature_color)
    assert tint[0] > tint[2]   # 3000 K is reddish
    assert compat.light_strength(light) == pytest.approx(
        [c * t * 2 ** 1.5 for c, t in zip((10.0, 5.0, 2.5), tint)])


def test_light_normalize_is_written(tmp_path):
    light = _light("AREA")
    if "normalize" in light.bl_rna.properties:
        light.normalize = False
    result = export_depsgraph(bpy.context.evaluated_depsgraph_get(), tmp_path / "scene.xml")
    text = (tmp_path / "scene.xml").read_text()
    expected = "false" if "normalize" in light.bl_rna.properties else "true"
    assert f'normalize="{expected}"' in text, result.warnings


def test_shadow_terminator_is_read_where_the_version_keeps_it():
    _material_with("ShaderNodeBsdfDiffuse")
    ob = bpy.data.objects["Plane"]
    if "shadow_terminator_shading_offset" in ob.bl_rna.properties:
        ob.shadow_terminator_shading_offset, ob.shadow_terminator_geometry_offset = 0.25, 0.5
    else:
        ob.cycles.shadow_terminator_offset = 0.25
        ob.cycles.shadow_terminator_geometry_offset = 0.5
    assert compat.shadow_terminator(ob) == pytest.approx((0.25, 0.5))


def test_renamed_sky_settings_reach_their_43_names(tmp_path):
    scene = _empty_scene()
    world = scene.world = bpy.data.worlds.new("World")
    world.use_nodes = True
    nodes = world.node_tree.nodes
    sky = nodes.new("ShaderNodeTexSky")
    world.node_tree.links.new(sky.outputs[0], nodes["Background"].inputs["Color"])
    single = "SINGLE_SCATTERING" if "SINGLE_SCATTERING" in {
        i.identifier for i in sky.bl_rna.properties["sky_type"].enum_items} else "NISHITA"
    sky.sky_type = single
    compat.node_property(sky, "dust_density")
    density = "aerosol_density" if "aerosol_density" in sky.bl_rna.properties else "dust_density"
    setattr(sky, density, 3.5)
    export_depsgraph(bpy.context.evaluated_depsgraph_get(), tmp_path / "scene.xml")
    text = (tmp_path / "scene.xml").read_text()
    assert 'sky_type="nishita_improved"' in text
    assert 'dust_density="3.5"' in text


def test_use_nodes_follows_the_version():
    mat = bpy.data.materials.new("M")
    mat.use_nodes = True
    assert compat.uses_nodes(mat)
    mat.use_nodes = False
    # Deprecated and ignored by the sync since 5.0: the tree still renders there.
    assert compat.uses_nodes(mat) == (bpy.app.version >= (5, 0))
