"""scripts/upstream_scenes.py offline: the render-test-like scenes that PR 02 ships are what the
script writes, well-formed main XML with spread-limited area lights (upstream_suite.py's kinds),
and its bad arguments are one-line errors."""
from __future__ import annotations

import subprocess
import sys
import xml.etree.ElementTree as ET

import pytest

from conftest import REPO

sys.path.insert(0, str(REPO / "scripts"))
import upstream_scenes  # noqa: E402
import upstream_suite  # noqa: E402

SCRIPT = REPO / "scripts" / "upstream_scenes.py"
SHIPPED = REPO / "upstream" / "02-light-tree-spread" / "scenes"


@pytest.mark.parametrize("name", upstream_scenes.NAMES)
def test_shipped_scene_is_the_generated_one(name):
    assert (SHIPPED / f"{name}.xml").read_text() == upstream_scenes.SCENES[name](960, 540)


@pytest.mark.parametrize("name", upstream_scenes.NAMES)
def test_scene_has_spread_lights_and_a_camera(name):
    text = upstream_scenes.SCENES[name](320, 180)
    root = ET.fromstring(text)
    [camera] = [c for c in root.iter("camera")]
    assert (camera.get("width"), camera.get("height")) == ("320", "180")
    assert "area_spread" in upstream_suite.main_xml_kinds(text)
    spreads = [float(l.get("spread")) for l in root.iter("light") if l.get("light_type") == "area"]
    assert len(spreads) >= 4 and min(spreads) < 0.2
    # Every light is inside a <state shader=...> whose shader exists.
    shaders = {s.get("name") for s in root.iter("shader")}
    for state in root.iter("state"):
        assert state.get("shader") in shaders | {"default_background"}


def test_main_xml_kinds_tells_the_changed_kinds_apart():
    pi = "3.1415927"
    text = (f'<cycles><light light_type="area" spread="{pi}" /><light light_type="point" />'
            f'</cycles>')
    assert upstream_suite.main_xml_kinds(text) == frozenset()
    text = ('<cycles><light light_type="area" spread="0.2" /><light light_type="background" />'
            '<background><sky_texture sky_type="hosek_wilkie" /></background></cycles>')
    assert upstream_suite.main_xml_kinds(text) == {"area_spread", "background", "sky_sun"}
    assert upstream_suite.main_xml_kinds(
        '<cycles><sky_texture sun_disc="false" /></cycles>') == frozenset()


def test_bad_size_is_a_one_line_error(tmp_path):
    proc = subprocess.run([sys.executable, str(SCRIPT), str(tmp_path / "out"), "--width", "0"],
                          capture_output=True, text=True)
    assert proc.returncode == 1
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and "must be positive" in lines[0]
    assert not (tmp_path / "out").exists()
