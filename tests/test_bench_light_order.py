"""scripts/bench_light_order.py: the reversed scene lists the same lights in the opposite
order at the end of the file and renders, and a small run prints one row per scene and mode with
both orders' relMSE and their ratios."""
from __future__ import annotations

import sys
import xml.etree.ElementTree as ET

import pytest

from conftest import REPO, run_small_bench
from scenes import builtin_scenes

sys.path.insert(0, str(REPO / "scripts"))
import bench_light_order  # noqa: E402

SCRIPT = REPO / "scripts" / "bench_light_order.py"


def _lights(path):
    return [(e.get("light_type"), e.get("tfm")) for e in ET.parse(path).getroot().iter("light")]


def test_reversed_lists_the_lights_backwards_after_everything_else(tmp_path):
    xml = builtin_scenes.write_scene("sun_sky", tmp_path / "scene.xml", 16, 16)
    flipped, count = bench_light_order.reversed_lights(xml)
    assert count == 3 and flipped.parent == xml.parent
    assert _lights(flipped) == _lights(xml)[::-1]
    root = ET.parse(flipped).getroot()
    tail = list(root)[-count:]
    assert all(e.tag == "state" and e.find("light") is not None for e in tail)
    # Everything else keeps its order.
    rest = [e.tag for e in ET.parse(xml).getroot() if e.find("light") is None]
    assert [e.tag for e in list(root)[:-count]] == rest


def test_a_small_run_has_both_orders(tmp_path, patched, unpatched):
    folder, stdout = run_small_bench(SCRIPT, "sun_sky", tmp_path, seeds=2, samples=2,
                                     reference_samples=16, timeout=300)
    (line,) = [l for l in (folder / "table.md").read_text().splitlines()
               if l.startswith("| sun_sky | direct |")]
    assert line in stdout
    cells = line.strip("| ").split(" | ")
    assert cells[2] == "3"
    values = [float(c.split(" ± ")[0]) for c in cells[3:]]
    assert len(values) == 6 and all(v > 0 for v in values)
    assert values[2] == pytest.approx(values[1] / values[0], rel=0.05)   # rounded cells
