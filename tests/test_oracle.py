"""The oracle light selection (patch 14, measurement only, build/oracle): unbiased, better than
the tree where the tree's bounds are poor, and refused with one line where it cannot run."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from conftest import BUILD
from light_tree_ab import compare, runner
from scenes import builtin_scenes
from light_tree_ab.export.xml_writer import CyclesXML, light_tfm

ORACLE = {"light_selection_oracle": True}
DIRECT = {**runner.UNCLAMPED, "max_bounce": 0}


@pytest.fixture(scope="module")
def oracle() -> Path:
    return runner.check_binary(BUILD / "oracle" / "bin" / "cycles")


def _renders(binary, scene, folder, seeds, samples, extra):
    out = []
    for seed in range(seeds):
        r = runner.render(runner.RenderJob(scene, folder / f"r{seed}.exr", samples, seed,
                                           binary=binary, extra_integrator=extra))
        out.append(compare.read_rgb(r.output))
    return np.stack(out)


@pytest.mark.parametrize("mode", ["direct", "full"])
def test_oracle_converges_to_the_same_image(mode, tmp_path, oracle, patched):
    """With bounces the BSDF samples that hit a light are weighed by the probabilities the
    oracle kept (MIS): a wrong one would bias the image."""
    scene = builtin_scenes.write_scene("figure1", tmp_path / "scene.xml", 48, 36)
    extra = DIRECT if mode == "direct" else dict(runner.UNCLAMPED)
    (tmp_path / "a").mkdir()
    (tmp_path / "b").mkdir()
    a = _renders(oracle, scene, tmp_path / "a", 6, 16, {**extra, **ORACLE})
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


def _points(path: Path, n: int) -> Path:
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
                      size=0.05, use_camera=False)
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
    with pytest.raises(runner.RenderError, match="WITH_CYCLES_LIGHT_SELECTION_ORACLE"):
        runner.render(runner.RenderJob(scene, tmp_path / "x.exr", 1, 0, binary=patched,
                                       extra_integrator=ORACLE))
    with pytest.raises(runner.RenderError, match="needs use_light_tree"):
        runner.render(runner.RenderJob(scene, tmp_path / "y.exr", 1, 0, binary=oracle,
                                       extra_integrator={**ORACLE, "use_light_tree": False}))
