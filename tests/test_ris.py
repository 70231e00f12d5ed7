"""Resampled light selection (patch 0024, `light_selection_ris_candidates`, build/oracle): the
same image as the tree's in expectation (direct and full, MIS with BSDF samples weighed by the
tree's density), one candidate the tree's own sample bit for bit, better than the tree where
the tree's bounds are poor, and refused with one line where it cannot run."""
from __future__ import annotations

import numpy as np
import pytest

from light_tree_ab import compare, runner
from scenes import builtin_scenes
from test_oracle import _points, _renders

SOCKET = "light_selection_ris_candidates"
DIRECT = {**runner.UNCLAMPED, "max_bounce": 0}


@pytest.mark.parametrize("scene_name,candidates", [("figure1", 2), ("figure1", 16),
                                                   ("narrow_spread", 8), ("weak_sun_grey", 8),
                                                   ("dusk_lamps", 4)])
@pytest.mark.parametrize("mode", ["direct", "full"])
def test_ris_converges_to_the_trees_image(scene_name, candidates, mode, tmp_path, oracle,
                                          patched):
    """The RIS weight (1/p^(y)) (1/M) sum(w) makes the kept candidate's estimate unbiased; with
    bounces the BSDF samples that hit a light are weighed by the tree's pdf, and NEE's MIS
    weight uses the same, so a mismatch in either would bias the image."""
    scene = builtin_scenes.write_scene(scene_name, tmp_path / "scene.xml", 48, 36)
    extra = DIRECT if mode == "direct" else dict(runner.UNCLAMPED)
    (tmp_path / "ris").mkdir()
    (tmp_path / "tree").mkdir()
    a = _renders(oracle, scene, tmp_path / "ris", 6, 16, {**extra, SOCKET: candidates})
    b = _renders(patched, scene, tmp_path / "tree", 6, 16, extra)
    z = compare.block_z_scores(a, b)
    assert np.isfinite(z).all()
    # 6x8 blocks x 3 channels: 5 standard errors is far beyond chance for an unbiased pair.
    assert z.max() < 5.0, f"RIS and tree disagree by {z.max():.1f} standard errors"
    rel = abs(a.mean() - b.mean()) / b.mean()
    assert rel < 0.02, f"mean brightness differs by {100 * rel:.2f} %"


def test_one_candidate_is_the_trees_sample(tmp_path, oracle):
    """M = 1 keeps the tree's sample with the weight 1 / p(y): the pixels of the same build
    with the socket off, bit for bit, with bounces."""
    scene = builtin_scenes.write_scene("figure1", tmp_path / "scene.xml", 48, 36)
    images = {}
    for m in (0, 1):
        images[m] = compare.read_rgb(runner.render(runner.RenderJob(
            scene, tmp_path / f"m{m}.exr", 8, 3, binary=oracle,
            extra_integrator={**runner.UNCLAMPED, SOCKET: m})).output)
    assert np.array_equal(images[0], images[1])


def test_more_candidates_beat_the_tree_on_narrow_spread_lights(tmp_path, oracle, patched):
    """The tree gives narrow-spread lights a diffuse light's energy; the candidates' target
    sees their actual contribution (measured: relMSE 0.20 for the tree, 0.025 with 8)."""
    scene = builtin_scenes.write_scene("narrow_spread", tmp_path / "scene.xml", 48, 36)
    ref = compare.read_rgb(runner.render(runner.RenderJob(
        scene, tmp_path / "ref.exr", 512, 1000, binary=patched,
        extra_integrator=DIRECT)).output)
    errors = {}
    for name, binary, extra in (("tree", patched, DIRECT),
                                ("ris 8", oracle, {**DIRECT, SOCKET: 8})):
        folder = tmp_path / name.replace(" ", "_")
        folder.mkdir()
        errors[name] = np.mean([compare.relmse(img, ref) for img in _renders(
            binary, scene, folder, 3, 8, extra)])
    assert errors["ris 8"] < 0.5 * errors["tree"], errors


@pytest.mark.parametrize("value", [3, 32, -1])
def test_other_numbers_of_candidates_are_refused(value, tmp_path, oracle):
    scene = builtin_scenes.write_scene("figure1", tmp_path / "scene.xml", 16, 12)
    with pytest.raises(runner.RenderError, match=rf"light_selection_ris_candidates must be 0 "
                                                 rf"\(off\), 1, 2, 4, 8 or 16, not {value}"):
        runner.render(runner.RenderJob(scene, tmp_path / "x.exr", 1, 0, binary=oracle,
                                       extra_integrator={SOCKET: value}))
    assert not (tmp_path / "x.exr").exists()


def test_candidates_need_the_oracle_build_the_tree_and_no_caustics(tmp_path, oracle, patched):
    scene = builtin_scenes.write_scene("figure1", tmp_path / "scene.xml", 16, 12)
    refusals = [
        (patched, {SOCKET: 4}, "light_selection_ris_candidates needs Cycles built with "
                               "WITH_CYCLES_LIGHT_SELECTION_ORACLE"),
        (oracle, {SOCKET: 4, "light_selection_oracle": True},
         "needs light_selection_oracle off"),
        (oracle, {SOCKET: 4, "use_light_tree": False}, "needs use_light_tree"),
    ]
    for binary, extra, message in refusals:
        with pytest.raises(runner.RenderError, match=message):
            runner.render(runner.RenderJob(scene, tmp_path / "x.exr", 1, 0, binary=binary,
                                           extra_integrator=extra))
    caustics = _points(tmp_path / "caustics.xml", 2, use_caustics=True)
    with pytest.raises(runner.RenderError, match="does not weigh shadow caustics"):
        runner.render(runner.RenderJob(caustics, tmp_path / "x.exr", 1, 0, binary=oracle,
                                       extra_integrator={SOCKET: 4}))
    assert not (tmp_path / "x.exr").exists()
    # Off, the same scene renders.
    runner.render(runner.RenderJob(caustics, tmp_path / "ok.exr", 1, 0, binary=oracle,
                                   extra_integrator={SOCKET: 0}))
