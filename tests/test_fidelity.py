"""Fidelity (issue 4's acceptance): for every scene in blend_files/, the patched build at default
variants through the exporter and stock bpy 4.3.0 agree: |mean relative difference| < 1 % and
no 8×8 block mean differs by more than 5 standard errors (from the seeds).

Negative controls prove the two criteria can fail on the exporter bugs they are meant to catch:
a 3 % light strength error, and area lights left visible to the camera (the XML default).
"""
from __future__ import annotations

import json
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from conftest import REPO

from light_tree_ab import compare, runner

SEEDS = 6
SAMPLES = 16
PERCENTAGE = 30     # the scenes are 320×240: 96×72 here
BLENDS = sorted((REPO / "blend_files").glob("*.blend"))


@pytest.fixture(scope="module")
def fidelity(tmp_path_factory, patched) -> tuple[list[dict], Path]:
    out = tmp_path_factory.mktemp("fidelity")
    proc = subprocess.run([sys.executable, str(REPO / "scripts" / "fidelity.py"),
                           *map(str, BLENDS), "--seeds", str(SEEDS), "--samples", str(SAMPLES),
                           "--percentage", str(PERCENTAGE), "--out", str(out),
                           "--json", str(out / "fidelity.json"), "--binary", str(patched)],
                          capture_output=True, text=True, timeout=900)
    assert proc.returncode == 0, proc.stderr[-2000:]
    return json.loads((out / "fidelity.json").read_text()), out


def test_suite_has_the_scenes_the_issue_asks_for():
    names = {b.stem for b in BLENDS}
    assert len(names) >= 8
    assert {"point", "spot", "area", "sun", "mesh_light", "world_texture", "figure1",
            "points1000", "mesh_dense", "spot_array", "narrow_spread", "sun_env", "instanced",
            "interior"} <= names


@pytest.mark.parametrize("name", [b.name for b in BLENDS])
def test_patched_through_exporter_matches_stock_blender(fidelity, name):
    rows, _ = fidelity
    row = next(r for r in rows if r["scene"] == name)
    assert not row["warnings"], row["warnings"]
    assert row["mean_stock"] > 0.01, "scene renders (almost) black: nothing is compared"
    assert abs(row["mean_relative_difference"]) < 0.01, row
    assert row["max_block_z"] < 5.0, row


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
