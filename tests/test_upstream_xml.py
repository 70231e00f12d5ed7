"""scripts/upstream_xml.py: the 4.3.2 XML of the built-in scenes in main's syntax (offline; the
renders on main's binary are scripts/upstream_suite.py's, in a session with the fetched tree)."""
from __future__ import annotations

import subprocess
import sys
import xml.etree.ElementTree as ET

import pytest

from conftest import REPO
from scenes import builtin_scenes

sys.path.insert(0, str(REPO / "scripts"))
import upstream_xml  # noqa: E402

SCRIPT = REPO / "scripts" / "upstream_xml.py"


def _scene(lights: str, integrator: str = "") -> str:
    return f"<cycles><integrator max_bounce=\"2\" {integrator}/>{lights}</cycles>"


def _light(**attrs) -> str:
    return "<light " + " ".join(f'{k}="{v}"' for k, v in attrs.items()) + " />"


TFM = "0.0 -1.0 0.0 1.5 1.0 0.0 0.0 -2.0 0.0 0.0 2.0 3.0"


def test_light_becomes_a_transformed_light_of_mains_types_and_sockets():
    text = _scene(_light(light_type="distant", tfm=TFM, angle="0.1", use_camera="false",
                         use_diffuse="true", is_shadow_catcher="true", is_portal="false") +
                  _light(light_type="area", tfm=TFM, size="2.0", sizeu="1.5", sizev="0.25") +
                  _light(light_type="spot", size="0.1", spot_angle="0.7", spot_smooth="0.2") +
                  _light(light_type="point", size="0.3"))
    root = ET.fromstring(upstream_xml.convert(text))
    transforms = root.findall("transform")
    assert len(transforms) == 4 and not root.findall("light")
    sun, area, spot, point = (t.find("light").attrib for t in transforms)
    assert sun == {"light_type": "sun", "angle": "0.1"}
    assert (area["sizeu"], area["sizev"]) == ("3.0", "0.5") and "size" not in area
    assert spot == {"light_type": "spot", "radius": "0.1", "angle": "0.7", "smooth": "0.2"}
    assert point == {"light_type": "point", "radius": "0.3"}
    # main's xml_read_transform() reads 16 numbers as rows and transposes: the rows it gets
    # must be the 4.3.2 tfm's three rows and (0, 0, 0, 1).
    v = [float(x) for x in transforms[0].get("matrix").split()]
    rows = [[v[4 * c + r] for c in range(4)] for r in range(4)]
    t = [float(x) for x in TFM.split()]
    assert rows == [t[0:4], t[4:8], t[8:12], [0.0, 0.0, 0.0, 1.0]]
    # No tfm: the identity.
    assert transforms[2].get("matrix").split() == [
        str(float(x)) for x in "1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1".split()]


@pytest.mark.parametrize("old,new,raycast", [(1693, 255, True), (157, 31, False),
                                             (1693 & ~1, 254, True), (0, 128, True)])
def test_visibility_bits_are_renumbered(old, new, raycast):
    assert upstream_xml.visibility(str(old), raycast) == str(new)


def test_sky_and_shader_renames():
    text = ('<cycles><background><sky_texture name="s" sky_type="nishita_improved" '
            'dust_density="2.0" /></background>'
            '<shader name="m" heterogeneous_volume="true" /></cycles>')
    root = ET.fromstring(upstream_xml.convert(text))
    sky = root.find("background/sky_texture").attrib
    assert sky == {"name": "s", "sky_type": "single_scattering", "aerosol_density": "2.0"}
    assert root.find("shader").attrib == {"name": "m"}


@pytest.mark.parametrize("text,words", [
    (_scene(_light(light_type="point", use_diffuse="false")), ["use_diffuse", "camera only"]),
    (_scene(_light(light_type="point", use_camera="true")), ["use_camera"]),
    (_scene(_light(light_type="point", is_portal="true")), ["portal", "area"]),
    (_scene("", 'light_tree_energy="exact"'), ["light_tree_energy", "scaled"]),
    ('<cycles><shader name="v" heterogeneous_volume="false" /></cycles>',
     ["heterogeneous_volume", "\"v\""]),
])
def test_what_main_cannot_express_is_an_error(text, words):
    with pytest.raises(upstream_xml.ConvertError) as e:
        upstream_xml.convert(text)
    assert all(w in str(e.value) for w in words), str(e.value)


def test_variant_defaults_are_dropped():
    root = ET.fromstring(upstream_xml.convert(_scene(
        "", 'light_tree_energy="scaled" light_tree_single_flat="false"')))
    assert root.find("integrator").attrib == {"max_bounce": "2"}


@pytest.mark.parametrize("scene", sorted(builtin_scenes.SCENES))
def test_built_in_scenes_convert(scene, tmp_path):
    src = builtin_scenes.write_scene(scene, tmp_path / "in.xml", 32, 24)
    proc = subprocess.run([sys.executable, str(SCRIPT), str(src), str(tmp_path / "out.xml")],
                          capture_output=True, text=True, timeout=60)
    assert proc.returncode == 0, proc.stderr
    root = ET.parse(tmp_path / "out.xml").getroot()
    lights = list(root.iter("light"))
    assert lights and all("tfm" not in l.attrib for l in lights)
    parents = {c: p for p in root.iter() for c in p}
    assert all(parents[l].tag == "transform" for l in lights)
    assert {l.get("light_type") for l in lights} <= {"point", "spot", "area", "sun",
                                                     "background"}


def test_bad_input_is_one_line_and_writes_nothing(tmp_path):
    src = tmp_path / "in.xml"
    src.write_text(_scene(_light(light_type="point", use_glossy="false")))
    out = tmp_path / "out.xml"
    out.write_text("earlier")
    proc = subprocess.run([sys.executable, str(SCRIPT), str(src), str(out)],
                          capture_output=True, text=True, timeout=60)
    assert proc.returncode == 1
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("upstream_xml: error:") and \
        "use_glossy" in lines[0], proc.stderr
    assert out.read_text() == "earlier"


def test_against_a_tree_lists_what_it_does_not_declare(tmp_path):
    """--against: an attribute no socket of the tree declares is listed (main's reader would
    ignore it silently); what it declares is not."""
    tree = tmp_path / "cycles"
    (tree / "src" / "app").mkdir(parents=True)
    (tree / "src" / "app" / "cycles_xml.cpp").write_text("")
    (tree / "src" / "scene").mkdir()
    (tree / "src" / "scene" / "light.cpp").write_text(
        'NodeType::add("light", nullptr); SOCKET_FLOAT(angle, "Angle", 0.0f);\n'
        'SOCKET_INT(max_bounce, "Max", 1); type_enum.insert("sun", LIGHT_SUN);')
    src = tmp_path / "in.xml"
    src.write_text(_scene(_light(light_type="distant", angle="0.1", brightness="2")))
    proc = subprocess.run([sys.executable, str(SCRIPT), "--against", str(tree), str(src)],
                          capture_output=True, text=True, timeout=60)
    assert proc.returncode == 1
    assert proc.stdout.strip().splitlines() == [f"{src}: <light brightness>"], proc.stdout
