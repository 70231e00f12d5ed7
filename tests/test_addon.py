"""The add-on in bpy: installed and enabled as a 4.2+ extension (from a zip built here, in a
private HOME), loaded as a legacy add-on, its properties, symmetric register/unregister, the
panel's place, and F12 through the patched binary. Each case runs in a fresh Python, since an
installed extension and registered classes are process-wide."""
from __future__ import annotations

import ast
import json
import os
import subprocess
import sys
import textwrap
import tomllib
import zipfile
from pathlib import Path

import pytest

from conftest import BUILD, REPO

ADDON = REPO / "addon" / "light_tree_ab"
VERSION = tomllib.loads((ADDON / "blender_manifest.toml").read_text())["version"]


def _bpy(code: str, home: Path) -> dict:
    """Run `code` with bpy in a fresh interpreter; it sets `out` (a dict), printed as JSON."""
    # os._exit: bpy 4.3.0 as a module segfaults at interpreter exit once any class has been
    # registered (a bare Operator is enough), add-on or not; the result is printed before.
    script = "import json, os, sys\nout = {}\n" + textwrap.dedent(code) + \
        "\nprint('RESULT ' + json.dumps(out), flush=True)\nos._exit(0)\n"
    # LTAB_BUILD_DIR: an installed extension lives outside the project, so it finds the
    # project's build through this variable (or the path set in the panel).
    env = {**os.environ, "HOME": str(home), "BLENDER_USER_RESOURCES": str(home / "blender"),
           "LTAB_BUILD_DIR": str(BUILD)}
    proc = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True,
                          env=env, timeout=300, cwd=str(REPO))
    assert proc.returncode == 0, proc.stderr[-3000:]
    line = next(l for l in proc.stdout.splitlines() if l.startswith("RESULT "))
    return json.loads(line[len("RESULT "):])


@pytest.fixture(scope="module")
def package(tmp_path_factory) -> Path:
    """The extension zip: the manifest at its root, as `blender --command extension build`."""
    path = tmp_path_factory.mktemp("ext") / f"light_tree_ab-{VERSION}.zip"
    with zipfile.ZipFile(path, "w") as z:
        for f in ADDON.rglob("*"):
            if f.is_file() and "__pycache__" not in f.parts:
                z.write(f, f.relative_to(ADDON))
    return path


def test_installs_as_extension_and_registers_symmetrically(package, tmp_path):
    out = _bpy(f"""
        import bpy
        bpy.ops.extensions.package_install_files(filepath={str(package)!r},
                                                 repo="user_default", enable_on_install=True)
        out["enabled"] = [a for a in bpy.context.preferences.addons.keys() if "light_tree_ab" in a]
        import importlib
        mod = importlib.import_module(out["enabled"][0])
        s = bpy.context.scene.light_tree_ab
        out["props"] = sorted(p for p in s.bl_rna.properties.keys() if p not in ("rna_type", "name"))
        # A dynamic enum lists its items only through an error: set a value it lacks.
        try:
            s.light_tree_energy = "__none__"
        except TypeError as e:
            out["enum_values"] = str(e).split(" not found in ")[1]
        P = bpy.types.LIGHTTREEAB_PT_variants
        out["panel"] = [P.bl_space_type, P.bl_region_type, P.bl_context,
                        getattr(P, "bl_parent_id", "")]
        out["engine_in_cycles_panels"] = "LIGHT_TREE_AB" in bpy.types.CYCLES_RENDER_PT_sampling.COMPAT_ENGINES
        cycles = []
        for i in range(2):
            mod.unregister()
            cycles.append([hasattr(bpy.types.Scene, "light_tree_ab"),
                           hasattr(bpy.types, "LIGHTTREEAB_PT_variants"),
                           "LIGHT_TREE_AB" in bpy.types.CYCLES_RENDER_PT_sampling.COMPAT_ENGINES])
            mod.register()
            cycles.append([hasattr(bpy.types.Scene, "light_tree_ab"),
                           hasattr(bpy.types, "LIGHTTREEAB_PT_variants"),
                           "LIGHT_TREE_AB" in bpy.types.CYCLES_RENDER_PT_sampling.COMPAT_ENGINES])
        out["cycles"] = cycles
        """, tmp_path)
    assert out["enabled"] == ["bl_ext.user_default.light_tree_ab"]
    from light_tree_ab import variants
    for name in variants.SOCKETS:
        assert name in out["props"] and f"ab_{name}" in out["props"]
    assert {"binary", "ab_samples", "ab_seeds", "ab_reference_samples"} <= set(out["props"])
    # The enum is what the binary accepts (the default binary is the project's build).
    from light_tree_ab import runner
    accepted = runner.allowed_values("light_tree_energy", BUILD / "patched" / "bin" / "cycles")
    assert sorted(ast.literal_eval(out["enum_values"])) == sorted(accepted)
    assert ast.literal_eval(out["enum_values"])[:2] == ("unscaled", "scaled")   # the table's order first
    assert out["panel"] == ["PROPERTIES", "WINDOW", "render", "CYCLES_RENDER_PT_sampling_lights"]
    assert out["engine_in_cycles_panels"]
    assert out["cycles"] == [[False, False, False], [True, True, True]] * 2


def test_loads_as_legacy_addon_and_f12_renders_through_the_patched_binary(tmp_path, patched):
    blend = REPO / "blend_files" / "point.blend"
    out = _bpy(f"""
        sys.path.insert(0, {str(REPO / "addon")!r})
        import bpy, addon_utils
        bpy.ops.wm.open_mainfile(filepath={str(blend)!r})
        out["module"] = bool(addon_utils.enable("light_tree_ab", default_set=True))
        sc = bpy.context.scene
        sc.render.engine = "LIGHT_TREE_AB"
        sc.render.resolution_percentage = 20
        sc.cycles.samples = 2
        sc.light_tree_ab.binary = {str(patched)!r}
        sc.light_tree_ab.light_tree_energy = "unscaled"
        sc.render.image_settings.file_format = "OPEN_EXR"
        sc.render.image_settings.color_depth = "32"
        sc.render.filepath = {str(tmp_path / "f12.exr")!r}
        out["render"] = list(bpy.ops.render.render(write_still=True))
        from light_tree_ab.export.scene import export_depsgraph
        export_depsgraph(bpy.context.evaluated_depsgraph_get(), {str(tmp_path / "s.xml")!r})
        addon_utils.disable("light_tree_ab")
        out["after_disable"] = hasattr(bpy.types.Scene, "light_tree_ab")
        """, tmp_path)
    assert out["module"] and out["render"] == ["FINISHED"] and not out["after_disable"]
    from light_tree_ab import compare, runner
    ref = runner.render(runner.RenderJob(tmp_path / "s.xml", tmp_path / "direct.exr", 2, 0,
                                         {"light_tree_energy": "unscaled"}, binary=patched))
    f12, direct = compare.read_rgb(tmp_path / "f12.exr"), compare.read_rgb(ref.output)
    assert f12.shape == direct.shape == (48, 64, 3)
    assert compare.bit_identical(f12, direct)


def test_manifest_and_bl_info_agree():
    manifest = tomllib.loads((ADDON / "blender_manifest.toml").read_text())
    init = ast.parse((ADDON / "__init__.py").read_text())
    bl_info = next(ast.literal_eval(n.value) for n in init.body if isinstance(n, ast.Assign)
                   and n.targets[0].id == "bl_info")
    assert tuple(int(x) for x in manifest["version"].split(".")) == bl_info["version"]
    assert manifest["platforms"] == ["linux-x64"]
    # `blender --command extension validate` limits (the real check runs in `make extension`).
    assert len(manifest["tagline"]) <= 64
    assert all(len(text) <= 64 for text in manifest["permissions"].values())


def test_choices_saved_by_version_0_1_are_read_back(tmp_path):
    """0.1 stored crc32 & 0x7FFFFFFF; those numbers match no item now. Loading such a file,
    and enabling the add-on with one open, gives the values the user picked."""
    from light_tree_ab.enum_numbers import legacy_number
    old = tmp_path / "saved_by_0_1.blend"
    out = _bpy(f"""
        sys.path.insert(0, {str(REPO / "addon")!r})
        import bpy, addon_utils
        # What 0.1 left in the file: the scene's ID properties, numbers as it numbered them.
        bpy.context.scene["light_tree_ab"] = {{"light_tree_energy": {legacy_number("exact")},
                                               "background_energy": {legacy_number("mean")}}}
        bpy.ops.wm.save_as_mainfile(filepath={str(old)!r})
        addon_utils.enable("light_tree_ab", default_set=True)
        s = bpy.context.scene.light_tree_ab
        out["enabled_with_file_open"] = [s.light_tree_energy, s.background_energy,
                                         s.light_tree_point_realign]
        bpy.ops.wm.open_mainfile(filepath={str(old)!r})
        s = bpy.context.scene.light_tree_ab
        out["loaded"] = [s.light_tree_energy, s.background_energy]
        """, tmp_path)
    assert out["enabled_with_file_open"] == ["exact", "mean", "false"]
    assert out["loaded"] == ["exact", "mean"]


def test_preferences_path_and_scene_override_come_before_the_build(tmp_path, patched):
    import shutil
    prefs_copy = Path(shutil.copy(patched, tmp_path / "prefs-cycles"))
    scene_copy = Path(shutil.copy(patched, tmp_path / "scene-cycles"))
    out = _bpy(f"""
        sys.path.insert(0, {str(REPO / "addon")!r})
        import bpy, addon_utils
        addon_utils.enable("light_tree_ab", default_set=True)
        from light_tree_ab import locate, properties
        prefs = bpy.context.preferences.addons["light_tree_ab"].preferences
        s = bpy.context.scene.light_tree_ab
        out["build"] = str(properties.binary_path(s))
        prefs.binary = {str(prefs_copy)!r}
        out["prefs"] = str(properties.binary_path(s))
        s.binary = {str(scene_copy)!r}
        out["scene"] = str(properties.binary_path(s))
        s.binary = ""
        prefs.binary = {str(tmp_path / "gone")!r}
        try:
            properties.binary_path(s)
        except locate.BinaryNotFound as e:
            out["error"] = str(e)
        """, tmp_path)
    assert out["build"] == str(BUILD / "patched" / "bin" / "cycles")
    assert out["prefs"] == str(prefs_copy) and out["scene"] == str(scene_copy)
    assert str(tmp_path / "gone") in out["error"] and "Preferences" in out["error"]


def test_render_ab_from_a_script_writes_the_report(tmp_path, patched):
    """`bpy.ops.light_tree_ab.render_ab()` without a window: the same worker, waited for."""
    blend = REPO / "blend_files" / "point.blend"
    out = _bpy(f"""
        sys.path.insert(0, {str(REPO / "addon")!r})
        import bpy, addon_utils
        bpy.ops.wm.open_mainfile(filepath={str(blend)!r})
        addon_utils.enable("light_tree_ab", default_set=True)
        s = bpy.context.scene
        s.render.resolution_percentage = 20
        ab = s.light_tree_ab
        ab.ab_samples, ab.ab_seeds, ab.ab_reference_samples = 2, 2, 8
        ab.ab_output = {str(tmp_path / "ab") + "/"!r}
        import contextlib, io
        console = io.StringIO()
        with contextlib.redirect_stdout(console):
            out["result"] = list(bpy.ops.light_tree_ab.render_ab())
        out["console"] = console.getvalue()
        out["images"] = sorted(i.name for i in bpy.data.images)
        """, tmp_path)
    assert out["result"] == ["FINISHED"]
    assert "side_by_side.png" in out["images"]
    data = json.loads((tmp_path / "ab" / "report.json").read_text())
    assert data["seeds"] == 2 and data["variants"][0]["label"] == "default"
    # The light-tree-off baseline: in the report, its render loaded beside the variants'.
    off = data["tree_off"]
    assert off["integrator"] == {"use_light_tree": False} and off["files"][0] in out["images"]
    assert f"| {off['label']} |" in (tmp_path / "ab" / "report.md").read_text()
    assert out["console"].count("efficiency ratio vs light tree off") == len(data["variants"]) + 1


# The package's modules, by when the add-on loads them: registering (the panel, the engine, the
# operators and what they import), and on demand: F12 exports the scene (export/), Render A/B
# also renders, compares and reports. Every file of the package is one of them (no fixtures).
AT_REGISTER = {"", "background_job", "engine", "enum_numbers", "errors", "export",
               "export.compat", "export.xml_writer", "findings", "locate", "operators",
               "optional_imports", "preferences", "properties", "runner", "ui", "variants"}
ON_DEMAND = {"ab", "ab_blend", "baselines", "compare", "figures", "report", "render_depsgraph",
             "export.camera",
             "export.context", "export.cycles_nodes", "export.geometry", "export.images",
             "export.light_objects", "export.lights", "export.materials", "export.mesh_objects",
             "export.node_settings", "export.node_types", "export.scene", "export.settings",
             "export.shaders", "export.sockets", "export.world"}


def test_the_package_holds_only_modules_the_addon_loads(tmp_path, patched):
    files = {".".join(p.relative_to(ADDON).with_suffix("").parts).removesuffix("__init__")
             .rstrip(".") for p in ADDON.rglob("*.py")}
    assert files == AT_REGISTER | ON_DEMAND and not AT_REGISTER & ON_DEMAND, \
        (sorted(files - AT_REGISTER - ON_DEMAND), sorted((AT_REGISTER | ON_DEMAND) - files))
    out = _bpy(f"""
        sys.path.insert(0, {str(REPO / "addon")!r})
        import bpy, addon_utils
        def loaded():
            return sorted(m.removeprefix("light_tree_ab").lstrip(".") for m in sys.modules
                          if m == "light_tree_ab" or m.startswith("light_tree_ab."))
        bpy.ops.wm.open_mainfile(filepath={str(REPO / "blend_files" / "point.blend")!r})
        addon_utils.enable("light_tree_ab", default_set=True)
        out["register"] = loaded()
        sc = bpy.context.scene
        sc.render.engine = "LIGHT_TREE_AB"
        sc.render.resolution_percentage = 10
        sc.cycles.samples = 1
        sc.light_tree_ab.binary = {str(patched)!r}
        sc.render.filepath = {str(tmp_path / "f12.png")!r}
        out["f12"] = list(bpy.ops.render.render(write_still=True))
        ab = sc.light_tree_ab
        ab.ab_samples, ab.ab_seeds, ab.ab_reference_samples = 1, 1, 2
        ab.ab_output = {str(tmp_path / "ab") + "/"!r}
        out["ab"] = list(bpy.ops.light_tree_ab.render_ab())
        out["used"] = loaded()
        """, tmp_path)
    assert out["f12"] == ["FINISHED"] and out["ab"] == ["FINISHED"]
    assert set(out["register"]) == AT_REGISTER
    assert set(out["used"]) == AT_REGISTER | ON_DEMAND
