"""scripts/upstream_suite.py offline: its argument errors and the world map override (the renders
on main's binaries run in a session with the fetched tree)."""
from __future__ import annotations

import subprocess
import sys
import xml.etree.ElementTree as ET

import pytest

from conftest import REPO

sys.path.insert(0, str(REPO / "scripts"))
import upstream_suite  # noqa: E402

SCRIPT = REPO / "scripts" / "upstream_suite.py"


@pytest.mark.parametrize("args, words", [
    (["--changes", "area_spread,sky"], ["--changes", "'sky'", "allowed:", "sky_sun"]),
    (["--names", "main"], ["--names", "two different labels"]),
    (["--names", "a,a"], ["--names", "two different labels"]),
    (["--map-resolution", "-4"], ["--map-resolution", "0 (automatic)", "-4"]),
])
def test_bad_arguments_are_one_line_errors(args, words, tmp_path):
    out = tmp_path / "out"
    proc = subprocess.run([sys.executable, str(SCRIPT), "--base", "/nonexistent", "--pr",
                           "/nonexistent", "--out", str(out), *args],
                          capture_output=True, text=True, timeout=120, cwd=REPO)
    assert proc.returncode == 1
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("upstream_suite: error:"), proc.stderr
    assert all(w in lines[0] for w in words), lines[0]
    assert not out.exists()


def test_map_resolution_is_set_on_the_world_light_only():
    text = ('<cycles><light light_type="background" map_resolution="0" use_mis="true" />'
            '<transform><light light_type="point" strength="1 1 1" /></transform></cycles>')
    root = ET.fromstring(upstream_suite._with_map_resolution(text, 1024))
    lights = list(root.iter("light"))
    assert lights[0].get("map_resolution") == "1024" and lights[0].get("use_mis") == "true"
    assert lights[1].get("map_resolution") is None and lights[1].get("strength") == "1 1 1"
