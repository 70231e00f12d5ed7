"""Fidelity: for every scene in blend_files/, the patched build at default variants through the
exporter and the running `bpy`'s own Cycles (4.3.0 in the project venv; 4.2, 4.5, 5.0 and 5.2
in the version matrix, `make test-versions`) agree: |mean relative difference| < 1 % and no 8×8
block mean differs by more than 5 standard errors (from the seeds).

Two scenes are made by the running version: one that uses every setting export/compat.py
translates (scripts/scenes/version_scene.py), and a suite scene saved for EEVEE with the sample
clamp, denoising and adaptive sampling on, which fidelity.py must render with Cycles under its
pinned settings on both sides.

Negative controls prove the two criteria can fail on the exporter bugs they are meant to catch:
a 3 % light strength error, and area lights left visible to the camera (the XML default).
"""
from __future__ import annotations

import json
import math
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import bpy

from conftest import REPO

from light_tree_ab import compare, runner
from light_tree_ab.export import compat

SEEDS = 6
SAMPLES = 16
PERCENTAGE = 30     # the scenes are 320×240: 96×72 here
BLENDS = sorted((REPO / "blend_files").glob("*.blend"))


def _made_here(folder: Path, point: Path) -> list[Path]:
    """The two scenes this version makes: version_scene.blend, and point.blend saved for
    EEVEE with the sample clamp, denoising and adaptive sampling on (eevee_point.blend)."""
    version_scene = folder / "version_scene.blend"
    proc = subprocess.run([sys.executable, str(REPO / "scripts" / "scenes" / "version_scene.py"),
                           str(version_scene)], capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr[-2000:]
    eevee = folder / "eevee_point.blend"
    script = f"""
import bpy
bpy.ops.wm.open_mainfile(filepath={str(point)!r})
s = bpy.context.scene
s.render.engine = next(i.identifier for i in s.render.bl_rna.properties["engine"].enum_items
                       if "EEVEE" in i.identifier)
s.cycles.sample_clamp_indirect, s.cycles.sample_clamp_direct = 0.05, 0.05
s.cycles.use_denoising = s.cycles.use_adaptive_sampling = True
bpy.ops.wm.save_as_mainfile(filepath={str(eevee)!r})
"""
    proc = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True,
                          timeout=300)
    assert proc.returncode == 0, proc.stderr[-2000:]
    return [version_scene, eevee]


def _suite(folder: Path) -> list[Path]:
    """blend_files/ (saved by 4.3.0), or, for an older Blender, which reads a newer file with a
    loss of data ("File written by newer Blender binary"), the same suite made by this one."""
    if bpy.app.version >= (4, 3, 0):
        return BLENDS
    proc = subprocess.run([sys.executable, str(REPO / "scripts" / "make_scenes.py"), "--out",
                           str(folder)], capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, proc.stderr[-2000:]
    return [folder / b.name for b in BLENDS]


@pytest.fixture(scope="module")
def fidelity(tmp_path_factory, patched) -> tuple[list[dict], Path]:
    out = tmp_path_factory.mktemp("fidelity")
    suite = _suite(tmp_path_factory.mktemp("suite"))
    point = next(b for b in suite if b.name == "point.blend")
    blends = suite + _made_here(tmp_path_factory.mktemp("made"), point)
    proc = subprocess.run([sys.executable, str(REPO / "scripts" / "fidelity.py"),
                           *map(str, blends), "--seeds", str(SEEDS), "--samples", str(SAMPLES),
                           "--percentage", str(PERCENTAGE), "--out", str(out),
                           "--json", str(out / "fidelity.json"), "--binary", str(patched)],
                          capture_output=True, text=True, timeout=1800)
    assert proc.returncode == 0, proc.stderr[-2000:]
    return json.loads((out / "fidelity.json").read_text()), out


def test_suite_has_the_scenes_the_issue_asks_for():
    names = {b.stem for b in BLENDS}
    assert len(names) >= 8
    assert {"point", "spot", "area", "sun", "mesh_light", "world_texture", "figure1",
            "points1000", "mesh_dense", "spot_array", "narrow_spread", "sun_env", "instanced",
            "interior", "demo"} <= names


def _elements(xml: Path, tag: str) -> list[tuple[object, str | None]]:
    """(element, the shader of its enclosing <state>) for every `tag` element of a Cycles XML."""
    import xml.etree.ElementTree as ET
    found = []

    def walk(node, shader):
        for child in node:
            inner = child.get("shader", shader) if child.tag == "state" else shader
            if child.tag == tag:
                found.append((child, inner))
            walk(child, inner)
    walk(ET.parse(xml).getroot(), None)
    return found


def test_suite_scenes_have_what_they_stress(fidelity):
    """The exported benchmark scenes hold what their docstrings promise (issue 5)."""
    _, out = fidelity
    lights = {name: [e for e, _ in _elements(out / name / "scene.xml", "light")
                     if e.get("light_type") != "background"]
              for name in ("points1000", "spot_array", "narrow_spread", "instanced", "interior",
                           "demo")}
    assert sum(l.get("light_type") == "point" for l in lights["points1000"]) == 1000
    emissive = sum(sum(int(n) - 2 for n in m.get("nverts").split())
                   for m, shader in _elements(out / "mesh_dense" / "scene.xml", "mesh")
                   if shader in ("material/Panel.checker", "material/Glow"))
    assert 10_000 <= emissive <= 100_000
    assert _elements(out / "mesh_dense" / "scene.xml", "checker_texture")
    spots = [l for l in lights["spot_array"] if l.get("light_type") == "spot"]
    assert len(spots) == 24 and len({l.get("spot_smooth") for l in spots}) > 10
    spreads = [float(l.get("spread")) for l in lights["narrow_spread"]
               if l.get("light_type") == "area"]
    assert len(spreads) == 4 and all(math.radians(5) - 1e-6 <= s <= math.radians(20) + 1e-6
                                     for s in spreads)
    # Five instances of a fixture of three lights, plus one directly scaled area light.
    assert len(lights["instanced"]) == 5 * 3 + 1
    assert any(l.get("is_portal") == "true" for l in lights["interior"])
    assert any(e.get("light_type") == "background"
               for e, _ in _elements(out / "interior" / "scene.xml", "light"))
    # The demo (issue 15): narrow-spread area lights, a textured emitter, a cluster of point
    # lights and a Nishita sky with its sun disc, beside the Figure-1 mix.
    demo = out / "demo" / "scene.xml"
    narrow = [float(l.get("spread")) for l in lights["demo"]
              if l.get("light_type") == "area" and float(l.get("spread")) < math.radians(90)]
    assert len(narrow) >= 6 and all(math.radians(5) - 1e-6 <= s <= math.radians(15) + 1e-6
                                    for s in narrow)
    assert _elements(demo, "checker_texture")
    (sky, _), = _elements(demo, "sky_texture")
    assert sky.get("sky_type") == "nishita_improved" and sky.get("sun_disc") == "true"
    points = [l for l in lights["demo"] if l.get("light_type") == "point"]
    assert len(points) >= 4 and {l.get("light_type") for l in lights["demo"]} >= \
        {"point", "spot", "area", "distant"}


@pytest.mark.parametrize("name", [b.name for b in BLENDS]
                         + ["version_scene.blend", "eevee_point.blend"])
def test_patched_through_exporter_matches_stock_blender(fidelity, name):
    rows, _ = fidelity
    row = next(r for r in rows if r["scene"] == name)
    assert row["mean_stock"] > 0.01, "scene renders (almost) black: nothing is compared"
    # In 4.3 nothing is approximated. In another version a warning may only be one of
    # export/compat.py's, for what that version renders differently (a 5.x sky, say); where
    # the export warns, the image may differ by what the warning says, and that is reported.
    if bpy.app.version[:2] == (4, 3) or not row["warnings"]:
        assert not row["warnings"], row["warnings"]
        assert abs(row["mean_relative_difference"]) < 0.01, row
        assert row["max_block_z"] < 5.0, row
    else:
        assert all(compat.rule_of(w) for w in row["warnings"]), row["warnings"]
        print(f"{name}: Blender {bpy.app.version_string} warns {row['warnings']}; mean relative "
              f"difference {row['mean_relative_difference']:+.4f}, max block z "
              f"{row['max_block_z']:.1f}")


def test_a_file_saved_for_another_engine_is_compared_under_cycles(fidelity):
    """The "stock" side is Cycles with the clamps, denoising and adaptive sampling off, not
    the engine or settings the file was saved with (the matching criteria: above)."""
    rows, _ = fidelity
    row = next(r for r in rows if r["scene"] == "eevee_point.blend")
    assert "EEVEE" in row["file_settings"]["engine"]
    assert row["file_settings"]["sample_clamp_indirect"] == pytest.approx(0.05)
    assert row["file_settings"]["use_denoising"] is True
    assert row["file_settings"]["use_adaptive_sampling"] is True
    assert row["blender"] == bpy.app.version_string


def _stats(out: Path, scene: str, xml: Path, patched: Path) -> tuple[float, float]:
    ours = np.stack([compare.read_rgb(runner.render(runner.RenderJob(
        xml, out / f"neg_{xml.stem}_{s}.exr", SAMPLES, s, binary=patched)).output)
        for s in range(SEEDS)])
    stock = np.stack([compare.read_rgb(out / scene / f"stock_seed{s}.exr") for s in range(SEEDS)])
    return (compare.mean_relative_difference(ours.mean(0), stock.mean(0)),
            float(compare.block_z_scores(ours, stock).max()))


def test_the_criteria_catch_a_wrong_light_strength(fidelity, patched):
    _, out = fidelity
    xml = out / "point" / "scene.xml"
    bad = out / "point" / "wrong_strength.xml"
    # The lights' strength only (on <light>), not shader sockets of the same name.
    bad.write_text(re.sub(r'(<light [^>]*?strength=")([^"]*)"',
                          lambda m: m.group(1) + " ".join(repr(float(v) * 0.97)
                                                          for v in m.group(2).split()) + '"',
                          xml.read_text()))
    rel, _ = _stats(out, "point", bad, patched)
    assert abs(rel) > 0.01


def test_the_criteria_catch_lights_visible_to_the_camera(fidelity, patched):
    _, out = fidelity
    xml = out / "area" / "scene.xml"
    bad = out / "area" / "camera_visible.xml"
    bad.write_text(xml.read_text().replace('use_camera="false"', 'use_camera="true"'))
    _, z = _stats(out, "area", bad, patched)
    assert z > 5.0
