"""The extension and `scripts/ab_render.py` in Debian's real `blender -b`: the zip renders with
nothing else on the machine, the headless A/B passes, and with numpy, OpenImageIO or
matplotlib taken away from Blender's Python the script fails in one line with status 1 before
rendering anything, while the add-on still registers."""
from __future__ import annotations

import json
import os
import textwrap
import time
from pathlib import Path

import pytest

from blender_cli import CONFIG, blender
from conftest import PROJECT, copy_blend

AB_RENDER = PROJECT / "scripts" / "ab_render.py"
FAST = ["--samples", "2", "--seeds", "2", "--reference-samples", "8", "--percentage", "20"]
# Debian package -> the module Blender's Python then cannot import.
MODULES = {"python3-numpy": "numpy", "python3-openimageio": "OpenImageIO",
           "python3-matplotlib": "matplotlib"}


def _f12_script(out: Path, before: str = "") -> str:
    """F12's code path (bpy.ops.render.render with the add-on's engine), small, into `out`."""
    return textwrap.dedent(before) + textwrap.dedent(f"""
        sc = bpy.context.scene
        sc.render.engine = "LIGHT_TREE_AB"
        sc.render.resolution_percentage = 20
        sc.cycles.samples = 4
        sc.render.image_settings.file_format = "OPEN_EXR"
        sc.render.filepath = {str(out)!r}
        bpy.ops.render.render(write_still=True)
        """)


def test_zip_renders_with_nothing_else_installed(installed, no_project_build, tmp_path):
    """F12 in `blender -b`, the binary found by the lookup alone: the bundle inside the
    installed extension."""
    blend = copy_blend("point", tmp_path)
    out = tmp_path / "f12.exr"
    bundled = installed / "cycles_bundle" / "cycles"
    executable_before = os.access(bundled, os.X_OK)
    proc = blender(["-b", str(blend), "--python-expr", _f12_script(out, "import bpy\n")])
    assert out.is_file(), proc.stdout[-3000:]
    assert out.stat().st_size > 1000
    # Blender's installer unpacks with zipfile, which drops the executable bit; the add-on
    # sets it at first use (locate.py). Printed for the record, asserted afterwards.
    print(f"bundled binary executable right after install: {executable_before}")
    assert os.access(bundled, os.X_OK)


def test_legacy_zip_installs_and_renders(no_project_build, tmp_path):
    """The legacy add-on zip, installed as Preferences ▸ Add-ons ▸ Install from Disk does
    (preferences.addon_install), in a HOME of its own, renders through its own bundle."""
    blend = copy_blend("point", tmp_path)
    out = tmp_path / "f12.exr"
    script = _f12_script(out, f"""
        import bpy
        bpy.ops.preferences.addon_install(filepath={os.environ["LTAB_LEGACY_ZIP"]!r})
        bpy.ops.preferences.addon_enable(module="light_tree_ab")
        from light_tree_ab import properties
        print("CHECK binary", properties.binary_path(bpy.context.scene.light_tree_ab))
        """)
    proc = blender(["-b", str(blend), "--python-expr", script], home=tmp_path / "home")
    legacy = tmp_path / "home" / ".config" / "blender" / CONFIG / "scripts" / "addons"
    assert f"CHECK binary {legacy / 'light_tree_ab' / 'cycles_bundle' / 'cycles'}" in \
        proc.stdout, proc.stdout[-3000:] + proc.stderr[-2000:]
    assert out.is_file() and out.stat().st_size > 1000


def test_ab_render_in_real_blender(installed, no_project_build, tmp_path):
    blend = copy_blend("figure1", tmp_path)
    out = tmp_path / "ab"
    proc = blender(["-b", str(blend), "-P", str(AB_RENDER), "--", *FAST, "--out", str(out),
                    "--variants", "light_tree_energy=unscaled,scaled"])
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    data = json.loads((out / "report.json").read_text())
    assert [v["label"] for v in data["variants"]] == ["default", "light_tree_energy=unscaled"]
    assert all(v["relmse"] > 0 for v in data["variants"])
    # The lookup found the bundle of the installed extension (there is nothing else).
    assert data["binary"] == str(installed / "cycles_bundle" / "cycles")
    assert (out / "side_by_side.png").stat().st_size > 10_000
    assert not list(out.glob(".ltab-ab-*")), "the staging folder was left behind"


@pytest.mark.parametrize("package", sorted(MODULES))
def test_ab_render_missing_module_is_one_line(installed, tmp_path, package):
    module = MODULES[package]
    blend = copy_blend("figure1", tmp_path)
    out = tmp_path / "ab"
    start = time.monotonic()
    proc = blender(["-b", str(blend), "-P", str(AB_RENDER), "--", *FAST, "--out", str(out)],
                   hide=[package])
    elapsed = time.monotonic() - start
    text = proc.stdout + proc.stderr
    assert proc.returncode == 1, text[-3000:]
    ours = [l for l in text.splitlines() if l.startswith("ab_render:")]
    assert len(ours) == 1, text[-3000:]
    assert ours[0].startswith("ab_render: error: ab_render.py needs ")
    assert module in ours[0] and f"apt install {package}" in ours[0], ours[0]
    assert "Traceback" not in text, text[-3000:]
    print(ours[0])
    assert not out.exists(), "something was written before the check"
    assert elapsed < 60, f"{elapsed:.0f} s: it rendered before failing?"


def test_addon_registers_without_numpy_openimageio_matplotlib(installed, tmp_path):
    """Registration imports none of them; the A/B and F12 each say in one line what is
    missing and how to install it."""
    blend = copy_blend("point", tmp_path)
    script = textwrap.dedent("""
        import bpy, sys
        engines = {getattr(e, "bl_idname", "") for e in bpy.types.RenderEngine.__subclasses__()}
        print("CHECK registered", hasattr(bpy.types, "LIGHTTREEAB_PT_variants"),
              hasattr(bpy.context.scene, "light_tree_ab"), "LIGHT_TREE_AB" in engines)
        print("CHECK numpy", "numpy" in sys.modules)
        bpy.context.scene.light_tree_ab.ab_output = "/tmp/ab-without-numpy/"
        # An operator that reports an error raises it too when called from Python.
        try:
            bpy.ops.light_tree_ab.render_ab()
        except RuntimeError:
            pass
        bpy.context.scene.render.engine = "LIGHT_TREE_AB"
        bpy.context.scene.render.resolution_percentage = 10
        try:
            bpy.ops.render.render()
        except RuntimeError:
            pass
        """)
    proc = blender(["-b", str(blend), "--python-expr", script],
                   hide=["python3-numpy", "python3-openimageio", "python3-matplotlib"])
    text = proc.stdout + proc.stderr
    assert "CHECK registered True True True" in text, text[-3000:]
    assert "CHECK numpy False" in text, text[-3000:]
    # Blender prints each report once, as "Error: …".
    reports = [l for l in text.splitlines() if l.startswith("Error: ")]
    assert len(reports) == 2, text[-3000:]
    assert reports[0].startswith("Error: Render A/B needs numpy, OpenImageIO and matplotlib")
    assert reports[0].endswith("apt install python3-numpy python3-openimageio python3-matplotlib")
    assert reports[1].startswith("Error: Rendering with Cycles Light Tree A/B needs numpy,")
    assert reports[1].endswith("apt install python3-numpy")
    assert "Traceback" not in text, text[-3000:]
    print("\n".join(reports))
    assert not Path("/tmp/ab-without-numpy").exists()


# -- failures end the render, never Blender ------------------------------------------------
_ALIVE = """
import bpy
sc = bpy.context.scene
sc.render.engine = "LIGHT_TREE_AB"
sc.render.resolution_percentage = 10
for attempt in (1, 2):
    try:
        bpy.ops.render.render()
    except RuntimeError:
        pass
    print("CHECK alive after F12", attempt, flush=True)
"""


def _our_lines(text: str) -> list[str]:
    """What the engine printed to the console (its report is Blender's "Error: …" beside)."""
    return [l for l in text.splitlines() if l.startswith("Light Tree A/B: ")]


def _f12_twice(blend: Path, script: str) -> tuple[str, list[str]]:
    """`script`, then F12 twice in `blender -b`: (all it printed, the engine's lines), after
    checking that Blender lived through both and quit as usual."""
    proc = blender(["-b", str(blend), "--python-expr", script + _ALIVE])
    text = proc.stdout + proc.stderr
    assert "CHECK alive after F12 2" in text, text[-3000:]
    assert "Blender quit" in text, text[-3000:]
    return text, _our_lines(text)


def test_a_scene_the_exporter_refuses_ends_the_render_in_one_line(installed, tmp_path):
    """A custom (OSL) camera, which Cycles 4.3.2 cannot render (Blender 4.5+): F12 says so in
    one line, twice, and Blender carries on to a normal exit."""
    probe = blender(["-b", "--factory-startup", "--python-expr",
                     "import bpy; print('CHECK custom', 'CUSTOM' in {i.identifier for i in "
                     "bpy.types.Camera.bl_rna.properties['type'].enum_items})"])
    if "CHECK custom True" not in probe.stdout:
        pytest.skip("this Blender has no custom camera: nothing the exporter refuses")
    text, lines = _f12_twice(copy_blend("point", tmp_path),
                             "import bpy\nbpy.context.scene.camera.data.type = 'CUSTOM'\n")
    assert len(lines) == 2 and all("custom (OSL) camera" in l for l in lines), lines
    assert "Traceback" not in text, text[-3000:]


def test_ab_render_refuses_a_scene_without_a_camera_in_one_line(installed, tmp_path):
    blend = copy_blend("point", tmp_path)
    fixed = tmp_path / "no_camera.blend"
    blender(["-b", str(blend), "--python-expr",
             f"import bpy\nbpy.context.scene.camera = None\n"
             f"bpy.ops.wm.save_as_mainfile(filepath={str(fixed)!r})"])
    out = tmp_path / "ab"
    proc = blender(["-b", str(fixed), "-P", str(AB_RENDER), "--", *FAST, "--out", str(out)])
    text = proc.stdout + proc.stderr
    assert proc.returncode == 1, text[-3000:]
    ours = [l for l in text.splitlines() if l.startswith("ab_render:")]
    assert ours == ["ab_render: error: scene 'Scene' has no camera: set one (Scene properties "
                    "▸ Camera) to render it"], ours
    assert "Traceback" not in text
    assert not out.exists() or not any(out.iterdir()), list(out.iterdir())


def test_a_bug_in_the_export_ends_the_render_not_blender(installed, tmp_path):
    """An exception the add-on does not expect (here the AttributeError 5.x gave the old
    exporter, injected): one line naming it, its traceback in the console, Blender alive."""
    blend = copy_blend("figure1", tmp_path)
    script = textwrap.dedent("""
        import importlib
        scene_export = importlib.import_module("bl_ext.user_default.light_tree_ab.export.scene")
        def broken(depsgraph, path):
            for inst in depsgraph.object_instances:   # fail inside the instance iteration
                raise AttributeError("'CyclesMaterialSettings' object has no attribute 'x'")
        scene_export.export_depsgraph = broken
        """)
    text, lines = _f12_twice(blend, script)
    assert len(lines) == 2 and all("internal error AttributeError" in l for l in lines), lines
    assert text.count("Traceback") == 2, text[-3000:]   # for the bug report, in the console


# -- real files no one here wrote: F12 against the Blender's own Cycles --------------------
REAL = Path(os.environ.get("LTAB_REAL_BLENDS", "/real-blends"))
_F12_VS_STOCK = """
import bpy, json, sys
sys.path.insert(0, "/project/scripts")
import fidelity   # its pinned settings: Cycles, CPU, no clamp, denoiser or adaptivity
sc = bpy.context.scene
out = {}
fidelity.pin_settings(sc, 32)
sc.render.resolution_percentage = fidelity._percentage(sc.render, 80)
sc.render.image_settings.file_format = "OPEN_EXR"
sc.render.use_compositing = False
import importlib
scene_export = importlib.import_module("bl_ext.user_default.light_tree_ab.export.scene")
exported = scene_export.export_depsgraph(bpy.context.evaluated_depsgraph_get(), "/tmp/probe.xml")
out["warnings"] = exported.warnings
for engine in ("LIGHT_TREE_AB", "CYCLES"):
    means = []
    for seed in range(4):
        sc.cycles.seed = seed
        sc.render.engine = engine
        sc.render.filepath = f"/tmp/real_{engine}_{seed}.exr"
        bpy.ops.render.render(write_still=True)
        img = bpy.data.images.load(sc.render.filepath)
        px = list(img.pixels)
        means.append(sum(px[i] for i in range(len(px)) if i % 4 != 3) / (len(px) * 3 / 4))
        bpy.data.images.remove(img)
    out[engine] = sum(means) / len(means)
print("CHECK", json.dumps(out), flush=True)
"""


def _blender_version() -> tuple[int, int]:
    from blender_cli import VERSION
    return VERSION


def _real_files() -> list[Path]:
    """Files others made, that this Blender can open (4.x cannot read a 5.x file)."""
    index = REAL / "index.json"
    if not index.is_file():
        return []
    names = ("ignis_lights", "bat_particles_emissive", "armory_area_light",
             "gltf_gn_instances", "gltf_lamp_eevee_52", "gltf_vertex_colors_45")
    paths = []
    for name, entry in json.loads(index.read_text()).items():
        saved_by = tuple(int(x) for x in entry["saved_by"].split("."))
        if name in names and saved_by <= _blender_version():
            # index.json has the host's paths; the cache is at /real-blends here.
            host_cache = Path(entry["path"]).as_posix().split("/real-blends/", 1)[1]
            paths.append(REAL / host_cache)
    return paths


@pytest.mark.parametrize("blend", _real_files(), ids=lambda p: p.stem)
def test_f12_on_a_real_file_matches_this_blenders_cycles(installed, blend):
    """F12 through the bundled binary at the defaults against this Blender's own Cycles, on
    files other people made: mean within 1 % (4 seeds, 32 spp), where the export has nothing
    to warn about (a warned-about file is the fidelity tests' case)."""
    proc = blender(["-b", str(blend), "--python-expr", _F12_VS_STOCK], timeout=900)
    text = proc.stdout + proc.stderr
    assert proc.returncode == 0, text[-3000:]
    line = next(l for l in text.splitlines() if l.startswith("CHECK "))
    got = json.loads(line.removeprefix("CHECK "))
    print(blend.stem, got)
    if got["warnings"]:
        pytest.skip(f"{blend.stem}: the export warns: {got['warnings'][0]}")
    ours, stock = got["LIGHT_TREE_AB"], got["CYCLES"]
    assert stock > 1e-3, got
    assert abs(ours - stock) / stock < 0.01, got
