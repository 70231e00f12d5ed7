"""Renders: the patched build at default variants is the unpatched build, bit for bit; every
non-default variant changes a scene that has the lights it affects and leaves every other scene
bit-identical; an unknown variant value is an error that names the allowed values."""
from __future__ import annotations

import subprocess

import pytest

from conftest import render
from light_tree_ab import compare, runner, variants
from scenes import builtin_scenes

SCENES = sorted(builtin_scenes.SCENES)


@pytest.mark.parametrize("scene", SCENES)
def test_default_is_bit_identical_to_unpatched(scene, scene_dir, tmp_path, patched, unpatched):
    xml = scene_dir / f"{scene}.xml"
    a = render(patched, xml, tmp_path / "patched.exr", samples=4)
    b = render(unpatched, xml, tmp_path / "unpatched.exr", samples=4)
    assert a.any(), "the render is black: the test scene is broken"
    assert compare.bit_identical(a, b), (
        f"max |patched - unpatched| = {abs(a - b).max()} on {scene}")


def test_explicit_defaults_equal_implicit(scene_dir, tmp_path, patched):
    xml = scene_dir / "figure1.xml"
    implicit = render(patched, xml, tmp_path / "a.exr")
    explicit = render(patched, xml, tmp_path / "b.exr", variants.defaults())
    assert compare.bit_identical(implicit, explicit)


CASES = [(name, value, scene)
         for name, sock in variants.SOCKETS.items()
         for value in sock.values if value != sock.default
         for scene in SCENES]


@pytest.mark.parametrize("name,value,scene", CASES)
def test_variant_changes_exactly_the_scenes_it_affects(name, value, scene, scene_dir, tmp_path,
                                                      patched):
    xml = scene_dir / f"{scene}.xml"
    base = render(patched, xml, tmp_path / "default.exr")
    other = render(patched, xml, tmp_path / "variant.exr", {name: value})
    kinds = builtin_scenes.SCENES[scene][1]
    if variants.changes_estimator(name, kinds, value):
        # A different estimator: well beyond float rounding somewhere in the image.
        rel = abs(base - other).max() / max(float(abs(base).max()), 1e-12)
        assert rel > 1e-3, f"{name}={value} barely changed {scene} ({sorted(kinds)}): {rel}"
    elif not variants.can_change(name, kinds, value):
        assert compare.bit_identical(base, other), (
            f"{name}={value} changed {scene} ({sorted(kinds)}), which it cannot affect")
    # else: every emitter rescaled alike, the same estimator up to float rounding.


def test_single_emitter_flat_is_the_render_without_the_tree(scene_dir, tmp_path, patched):
    """`light_tree_single_flat`: the one sun is sampled as with the light tree off, bit for bit
    (the light manager hands the device the flat distribution instead of a tree)."""
    xml = scene_dir / "sun_single.xml"
    flat = render(patched, xml, tmp_path / "flat.exr", {"light_tree_single_flat": "true"},
                  samples=8)
    off = runner.render(runner.RenderJob(xml, tmp_path / "off.exr", 8, 3, {}, binary=patched,
                                         extra_integrator={"use_light_tree": False}))
    off = compare.read_rgb(off.output)
    assert flat.any(), "the render is black: the test scene is broken"
    assert compare.bit_identical(flat, off), f"max |single flat - tree off| = {abs(flat - off).max()}"


def test_uniform_rescale_is_only_rounding(scene_dir, tmp_path, patched):
    """point and spot share the 1/(4 pi) factor: `unscaled` keeps their probabilities."""
    xml = scene_dir / "point_spot.xml"
    base = render(patched, xml, tmp_path / "default.exr", samples=8)
    other = render(patched, xml, tmp_path / "variant.exr", {"light_tree_energy": "unscaled"},
                   samples=8)
    assert compare.relmse(other, base) < 1e-6


ENUMS = sorted(n for n, s in variants.SOCKETS.items() if s.kind == "enum")


@pytest.mark.parametrize("name", ENUMS)
def test_binary_accepts_exactly_the_table(name, patched):
    assert sorted(runner.allowed_values(name, patched)) == sorted(variants.SOCKETS[name].values)


@pytest.mark.parametrize("name", ENUMS)
def test_unknown_value_is_an_error(name, scene_dir, tmp_path, patched):
    # The bad integrator goes into a copy of the scene itself.
    wrapper = tmp_path / "bad.xml"
    text = (scene_dir / "figure1.xml").read_text().replace(
        "</cycles>", f'<integrator {name}="exakt"/></cycles>')
    wrapper.write_text(text)
    out = tmp_path / "never.exr"
    proc = subprocess.run([str(patched), "--background", "--samples", "1", "--width", "8",
                           "--height", "8", "--output", str(out), str(wrapper)],
                          capture_output=True, text=True, timeout=120)
    message = proc.stdout + proc.stderr
    assert proc.returncode != 0
    allowed = ", ".join(sorted(variants.SOCKETS[name].values))
    assert f'unknown value "exakt" for attribute "{name}"' in message
    assert f"allowed: {allowed}" in message
    assert not out.exists()


def test_runner_rejects_unknown_value_before_rendering(scene_dir, tmp_path, patched):
    with pytest.raises(ValueError, match="allowed: unscaled, scaled"):
        runner.render(runner.RenderJob(scene_dir / "figure1.xml", tmp_path / "x.exr", 1, 0,
                                       {"light_tree_energy": "exakt"}, binary=patched))
    assert not (tmp_path / "x.exr").exists()


def test_a_render_reports_its_own_cpu_time(scene_dir, tmp_path, patched):
    """RenderResult.cpu_time, the time of a binary that prints none (main's standalone, for
    scripts/upstream_suite.py): the child's user + system time, which holds the render time it
    prints, and with one render thread stays near its wall time."""
    res = runner.render(runner.RenderJob(scene_dir / "sun_single.xml", tmp_path / "a.exr", 16, 1,
                                         binary=patched, threads=1))
    assert res.render_time is not None and 0 < res.render_time <= res.cpu_time * 1.05
    assert res.cpu_time <= 2.0 * res.wall_time
