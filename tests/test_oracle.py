"""The oracle light selection (patch 14, measurement only, build/oracle): unbiased, better than
the tree where the tree's bounds are poor, and refused with one line where it cannot run."""
from __future__ import annotations

import re
import subprocess
from pathlib import Path

import numpy as np
import pytest

from conftest import BUILD
from light_tree_ab import compare, runner
from scenes import builtin_scenes
from light_tree_ab.export.xml_writer import CyclesXML, light_tfm

ORACLE = {"light_selection_oracle": True}
DIRECT = {**runner.UNCLAMPED, "max_bounce": 0}


def _renders(binary, scene, folder, seeds, samples, extra):
    out = []
    for seed in range(seeds):
        r = runner.render(runner.RenderJob(scene, folder / f"r{seed}.exr", samples, seed,
                                           binary=binary, extra_integrator=extra))
        out.append(compare.read_rgb(r.output))
    return np.stack(out)


def _mixture(share: float) -> dict:
    return {**ORACLE, "light_selection_tree_share": share}


@pytest.mark.parametrize("selection", ["oracle", "mixture 0.5"])
@pytest.mark.parametrize("mode", ["direct", "full"])
def test_oracle_converges_to_the_same_image(mode, selection, tmp_path, oracle, patched):
    """With bounces the BSDF samples that hit a light are weighed by the probabilities the
    oracle (or the tree–flat mixture) kept (MIS): a wrong one would bias the image."""
    scene = builtin_scenes.write_scene("figure1", tmp_path / "scene.xml", 48, 36)
    extra = DIRECT if mode == "direct" else dict(runner.UNCLAMPED)
    (tmp_path / "a").mkdir()
    (tmp_path / "b").mkdir()
    chosen = ORACLE if selection == "oracle" else _mixture(0.5)
    a = _renders(oracle, scene, tmp_path / "a", 6, 16, {**extra, **chosen})
    b = _renders(patched, scene, tmp_path / "b", 6, 16, extra)
    z = compare.block_z_scores(a, b)
    assert np.isfinite(z).all()
    # 6x8 blocks x 3 channels: 5 standard errors is far beyond chance for an unbiased pair.
    assert z.max() < 5.0, f"oracle and tree disagree by {z.max():.1f} standard errors"
    rel = abs(a.mean() - b.mean()) / b.mean()
    assert rel < 0.02, f"mean brightness differs by {100 * rel:.2f} %"


def test_oracle_beats_the_tree_on_narrow_spread_lights(tmp_path, oracle, patched):
    scene = builtin_scenes.write_scene("narrow_spread", tmp_path / "scene.xml", 64, 48)
    ref = compare.read_rgb(runner.render(runner.RenderJob(
        scene, tmp_path / "ref.exr", 512, 1000, binary=patched,
        extra_integrator=DIRECT)).output)
    errors = {}
    for name, binary, extra in (("tree", patched, DIRECT), ("oracle", oracle, {**DIRECT, **ORACLE})):
        folder = tmp_path / name
        folder.mkdir()
        errors[name] = np.mean([compare.relmse(img, ref) for img in
                                _renders(binary, scene, folder, 3, 8, extra)])
    # The tree ignores the lights' spread (upstream's energies): several times the oracle's error.
    assert errors["oracle"] < 0.5 * errors["tree"], errors


def test_the_mixture_ends_are_the_tree_and_tree_off(tmp_path, oracle, patched):
    """`light_selection_tree_share` 1 is the tree's selection and 0 the flat distribution's,
    which differ seven-fold in error on figure1: each end must have its selection's error.
    At one sample per pixel, because with more the stratified sampler ties each emitter's
    light samples to the slice of the selection dimension it gets, and the error then depends
    on the order of the emitters (the flat distribution's is the scene's, the mixture's the
    tree's): 1.5x on `sun_sky` at 8-16 spp. One sample per pixel and seed is a uniform
    point, whatever the order."""
    scene = builtin_scenes.write_scene("figure1", tmp_path / "scene.xml", 48, 36)
    ref = compare.read_rgb(runner.render(runner.RenderJob(
        scene, tmp_path / "ref.exr", 1024, 1000, binary=patched,
        extra_integrator=DIRECT)).output)
    errors = {}
    for name, binary, extra in (("tree", patched, DIRECT),
                                ("off", patched, {**DIRECT, "use_light_tree": False}),
                                ("share 1", oracle, {**DIRECT, **_mixture(1.0)}),
                                ("share 0", oracle, {**DIRECT, **_mixture(0.0)})):
        folder = tmp_path / name.replace(" ", "_")
        folder.mkdir()
        errors[name] = np.mean([compare.relmse(img, ref) for img in
                                _renders(binary, scene, folder, 40, 1, extra)])
    assert errors["off"] > 3 * errors["tree"], errors   # the two ends are far apart
    # Each mean is within about 7 % of its expectation (95 %, measured over 24 seeds).
    assert abs(errors["share 1"] / errors["tree"] - 1) < 0.2, errors
    assert abs(errors["share 0"] / errors["off"] - 1) < 0.2, errors


def test_a_tree_share_needs_the_oracle_and_lies_in_0_1(tmp_path, oracle, patched):
    scene = builtin_scenes.write_scene("figure1", tmp_path / "scene.xml", 16, 12)
    # Other builds have no such socket: their XML reader refuses the attribute.
    for binary, message in ((oracle, "light_selection_tree_share needs light_selection_oracle"),
                            (patched, "light_selection_tree_share needs Cycles built with "
                                      "WITH_CYCLES_LIGHT_SELECTION_ORACLE")):
        with pytest.raises(runner.RenderError, match=message):
            runner.render(runner.RenderJob(scene, tmp_path / "a.exr", 1, 0, binary=binary,
                                           extra_integrator={"light_selection_tree_share": 0.5}))
    for bad in (1.5, -0.5):
        with pytest.raises(runner.RenderError, match=r"must be -1 \(the oracle's estimate\) or "
                                                     r"in \[0, 1\], not " + str(bad)):
            runner.render(runner.RenderJob(scene, tmp_path / "b.exr", 1, 0, binary=oracle,
                                           extra_integrator=_mixture(bad)))
    assert not (tmp_path / "a.exr").exists() and not (tmp_path / "b.exr").exists()


def _points(path: Path, n: int, **first_light) -> Path:
    """n point lights in a grid over a grey floor; `first_light`: extra sockets of the first."""
    doc = CyclesXML()
    with doc.transform([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, -5], [0, 0, 0, 1]]):
        doc.element("camera", type="perspective", width=16, height=12)
    doc.shader("lamp", [("emission", "e", {"strength": 1.0})], [("e emission", "output surface")])
    doc.shader("grey", [("diffuse_bsdf", "d", {})], [("d bsdf", "output surface")])
    with doc.state(shader="grey"):
        doc.mesh([(-5, -5, 0), (5, -5, 0), (5, 5, 0), (-5, 5, 0)], [(0, 1, 2, 3)])
    with doc.state(shader="lamp"):
        for i in range(n):
            doc.light("point", light_tfm((i % 10 - 4.5, i // 10 - 4.5, 1.0)), strength=(1, 1, 1),
                      size=0.05, use_camera=False, **(first_light if i == 0 else {}))
    doc.write(path)
    return path


def test_more_lights_than_the_oracle_weighs_is_an_error(tmp_path, oracle):
    scene = _points(tmp_path / "scene.xml", 65)
    with pytest.raises(runner.RenderError, match="weighs at most 64 lights.*the scene has 65"):
        runner.render(runner.RenderJob(scene, tmp_path / "x.exr", 1, 0, binary=oracle,
                                       extra_integrator=ORACLE))
    assert not (tmp_path / "x.exr").exists()
    # 64 are fine.
    scene = _points(tmp_path / "ok.xml", 64)
    runner.render(runner.RenderJob(scene, tmp_path / "ok.exr", 1, 0, binary=oracle,
                                   extra_integrator=ORACLE))


def test_the_oracle_needs_its_build_and_the_tree(tmp_path, oracle, patched):
    scene = _points(tmp_path / "scene.xml", 4)
    # Refused, also where it is off: builds without the oracle have no such socket, and an
    # attribute the reader does not know would otherwise be ignored.
    for value in (True, False):
        with pytest.raises(runner.RenderError, match="light_selection_oracle needs Cycles built "
                                                     "with WITH_CYCLES_LIGHT_SELECTION_ORACLE"):
            runner.render(runner.RenderJob(scene, tmp_path / "x.exr", 1, 0, binary=patched,
                                           extra_integrator={"light_selection_oracle": value}))
    with pytest.raises(runner.RenderError, match="needs use_light_tree"):
        runner.render(runner.RenderJob(scene, tmp_path / "y.exr", 1, 0, binary=oracle,
                                       extra_integrator={**ORACLE, "use_light_tree": False}))


def test_the_oracle_build_gtests_pass():
    """The oracle build's copy of `scene_light_oracle_test` (patch 0022): there the light manager
    refuses instanced emissive meshes (their instances share one set of triangle emitters,
    which carry the first instance's object, so the oracle would sample the first instance
    only) and weighs meshes of their own. Cycles XML has no instancing, so only a scene built
    through the API, as the GoogleTest builds it, has them. `make build` builds the series'
    GoogleTests in build/patched only; this builds the one executable in build/oracle (the
    libraries are there, ccache has the rest)."""
    target = "bin/tests/cycles_scene_light_oracle_test"
    build = subprocess.run(["ninja", "-C", str(BUILD / "oracle"), target], capture_output=True,
                           text=True, timeout=1800)
    assert build.returncode == 0, build.stdout[-3000:] + build.stderr[-2000:]
    proc = subprocess.run([str(BUILD / "oracle" / target)], capture_output=True, text=True,
                          timeout=300)
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-2000:]
    for name in ("sockets_only_in_its_build", "instanced_emissive_mesh_is_refused",
                 "meshes_of_their_own_are_weighed"):
        assert re.search(rf"\[       OK \] LightOracle_?\.{name}", proc.stdout), \
            proc.stdout[-3000:]
