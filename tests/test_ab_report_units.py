"""The A/B's report without a Cycles binary (a fake renderer writes the EXRs): a toggle with the
default's pixels is rendered once and listed, not measured; the opening sentences carry the
table's numbers and intervals; the efficiency interval is the paired delta method; the
side-by-side's panels are all one size; the crop is the window where a variant differs most."""
from __future__ import annotations

import json
import math
import re
from pathlib import Path

import numpy as np
import pytest

from light_tree_ab import ab, compare, figures, report, runner

H, W = 40, 56


def _write_exr(path: Path, img: np.ndarray) -> None:
    import OpenImageIO as oiio
    out = oiio.ImageOutput.create(str(path))
    out.open(str(path), oiio.ImageSpec(img.shape[1], img.shape[0], 3, oiio.FLOAT))
    out.write_image(np.ascontiguousarray(img, dtype=np.float32))
    out.close()


def _reference(h: int = H, w: int = W) -> np.ndarray:
    ramp = np.linspace(0.1, 1.0, w, dtype=np.float32)[None, :, None]
    return np.ones((h, w, 3), np.float32) * ramp


# Noise per render: the defaults', light tree off's, and per variant (0: the default's pixels).
NOISE = {(): 0.1, ("use_light_tree", False): 0.3, ("light_tree_energy", "exact"): 0.03,
         ("light_tree_energy", "unscaled"): 0.11, ("light_tree_point_realign", "true"): 0.0}


@pytest.fixture
def fake_run(tmp_path, monkeypatch):
    """ab.run with a renderer that writes reference + noise (the default's noise, same seed, for
    a variant that leaves the pixels alone; the exact variant's extra noise in one block)."""
    calls: list[tuple[str, int]] = []
    binary = tmp_path / "cycles"
    binary.write_text("")
    binary.chmod(0o755)

    def render(job: runner.RenderJob, cancel=None) -> runner.RenderResult:
        key = next(iter(job.variant.items()), None) or \
            (("use_light_tree", False) if "use_light_tree" in job.extra_integrator else ())
        calls.append((key, job.seed))
        if job.seed == ab.REFERENCE_SEED:
            img = _reference()
        else:
            rng = np.random.default_rng(job.seed)
            n = (NOISE[key] or NOISE[()]) * np.ones((H, W, 1), np.float32)
            if key == ("light_tree_energy", "exact"):
                n[8:18, 30:42] *= 60.0
            img = _reference() + rng.normal(0.0, 1.0, (H, W, 3)).astype(np.float32) * n
        _write_exr(job.output, img)
        # Render times that vary from seed to seed, differently per row.
        t = 1.0 + 0.05 * np.random.default_rng([job.seed, len(calls)]).random()
        return runner.RenderResult(job.output, float(t), float(t), "")

    monkeypatch.setattr(runner, "render", render)
    scene = tmp_path / "scene.xml"
    scene.write_text("<cycles/>")
    job = ab.ABJob(scene, tmp_path, {"area_spread", "point", "point_cluster", "sky_sun",
                                     "background"},
                   {"light_tree_energy": ["unscaled", "exact"],
                    "light_tree_point_realign": ["true"]}, 2, 3, 8, binary)
    result = ab.run(job)
    data = report.as_dict(result, "fake.blend", [])
    files = report.write(result, data)
    return result, data, files, calls


def test_a_toggle_with_the_defaults_pixels_is_rendered_once_and_listed(fake_run):
    result, data, files, calls = fake_run
    assert [seed for key, seed in calls if key == ("light_tree_point_realign", "true")] == [0]
    assert [seed for key, seed in calls if key == ("light_tree_energy", "exact")] == [0, 1, 2]
    assert [v["label"] for v in data["variants"]] == ["default", "light_tree_energy=unscaled",
                                                      "light_tree_energy=exact"]
    (same,) = data["same_pixels_as_default"]
    assert same["label"] == "light_tree_point_realign=true" and len(same["files"]) == 1
    md = files["md"].read_text()
    assert not [l for l in md.splitlines() if l.startswith("| light_tree_point_realign")]
    assert "Same pixels as the defaults (seed 0 bit-identical, not rendered further): " \
           "`light_tree_point_realign=true`." in data["headline"]
    assert "## Same pixels as the defaults" in md
    assert not data["tree_off"]["identical_to_default"]


def test_the_opening_sentences_carry_the_reports_numbers(fake_run):
    result, data, files, _ = fake_run
    sentences = data["headline"]
    rows = data["variants"][1:]
    assert len(sentences) == 1 + len(rows) + 1
    number = r"([0-9.e+-]+)"
    pattern = re.compile(rf"`(.+?)` \(rescales the tree energy of (.+?)\): {number}× as "
                         rf"efficient as the defaults, \[{number}, {number}\], (.+?); {number}× "
                         rf"as efficient as light tree off, \[{number}, {number}\]\.$")
    for sentence, row in zip(sentences[1:], rows):
        m = pattern.match(sentence)
        assert m, sentence
        label, kinds, r, lo, hi, verdict, r_off, lo_off, hi_off = m.groups()
        assert label == row["label"]
        ratio, (low, high) = row["efficiency_ratio_vs_default"], \
            row["efficiency_ratio_vs_default_ci95"]
        assert low < ratio < high
        assert [float(r), float(lo), float(hi)] == pytest.approx([ratio, low, high], rel=5e-3)
        # The efficiency ratio is the inverse of the table's equal-time relMSE ratio.
        assert ratio == pytest.approx(1 / row["equal_time_relmse_ratio"])
        assert verdict == ("a gain beyond its interval" if low > 1 else
                           "a loss beyond its interval" if high < 1 else
                           "1× is inside its interval")
        off, (off_lo, off_hi) = row["efficiency_ratio_vs_tree_off"], \
            row["efficiency_ratio_vs_tree_off_ci95"]
        assert [float(r_off), float(lo_off), float(hi_off)] == \
            pytest.approx([off, off_lo, off_hi], rel=5e-3)
    exact = next(s for s in sentences if s.startswith("`light_tree_energy=exact`"))
    assert "(rescales the tree energy of area_spread, background, sky_sun)" in exact
    assert sentences[0].startswith("`default` (upstream's light tree): ")
    # report.md opens with them, before the table, and its table carries the same interval.
    md = files["md"].read_text().splitlines()
    assert md[2:2 + len(sentences)] == [f"- {s}" for s in sentences]
    first_table = md.index(next(l for l in md if l.startswith("| variant |")))
    assert first_table > 2 + len(sentences)
    row = data["variants"][2]
    line = next(l for l in md if l.startswith(f"| {row['label']} |"))
    ratio, (lo, hi) = row["efficiency_ratio_vs_default"], row["efficiency_ratio_vs_default_ci95"]
    assert f"| {ratio:.3g} [{lo:.3g}, {hi:.3g}] |" in line
    assert json.loads(files["json"].read_text())["headline"] == sentences


def test_the_efficiency_interval_is_the_paired_delta_method(fake_run):
    result, data, _, _ = fake_run
    base, exact = result.variants[0], result.variants[2]
    ratio, lo, hi = ab.efficiency_ratio_ci(exact, base)
    assert ratio == pytest.approx(exact.efficiency / base.efficiency)
    # On the log of the ratio: the inverse ratio's interval is the inverse interval.
    assert ab.efficiency_ratio_ci(base, exact) == pytest.approx((1 / ratio, 1 / hi, 1 / lo))
    assert math.log(hi / ratio) == pytest.approx(math.log(ratio / lo))
    # With both rows' times constant it is paired_ratio_ci of the relMSE, scaled by the times.
    const = [ab.VariantResult(v.label, v.assignment, relmse=v.relmse,
                              render_times=[v.time] * len(v.relmse)) for v in (base, exact)]
    r, h = compare.paired_ratio_ci(base.relmse, exact.relmse)
    scale = base.time / exact.time
    assert ab.efficiency_ratio_ci(const[1], const[0]) == \
        pytest.approx((r * scale, r * scale * math.exp(-h / r), r * scale * math.exp(h / r)))
    # The times' noise counts; against itself it is exactly 1 with no width.
    assert math.log(hi / ratio) != pytest.approx(h / r)
    assert ab.efficiency_ratio_ci(base, base) == pytest.approx((1.0, 1.0, 1.0))
    assert data["variants"][2]["efficiency_ratio_vs_default_ci95"] == pytest.approx([lo, hi])


def test_paired_product_ratio_ci_is_paired_ratio_ci_for_one_factor():
    a, b = [1.0, 1.4, 0.9, 1.2], [2.0, 2.5, 1.7, 2.6]
    ma, mb = np.mean(a), np.mean(b)
    cov = np.cov(a, b, ddof=1)
    var = (cov[0, 0] / mb**2 - 2 * ma * cov[0, 1] / mb**3 + ma**2 * cov[1, 1] / mb**4) / 4
    assert compare.paired_ratio_ci(a, b) == pytest.approx((ma / mb, 1.96 * math.sqrt(var)))
    assert math.isnan(compare.paired_product_ratio_ci([[1.0]], [[2.0]])[1])


def test_every_panel_of_the_side_by_side_is_one_size():
    """Renders and error maps alike, the colour bar beside them taking none of their room."""
    import matplotlib.pyplot as plt
    for h, w in ((H, W), (60, 30)):
        ref = _reference(h, w)
        fig = figures.figure([(f"row {i}", ref + 0.05 * i) for i in range(4)], ref, "t",
                             box=(2, 3, 16))
        fig.canvas.draw()
        sizes = {(round(im.get_window_extent().width), round(im.get_window_extent().height))
                 for ax in fig.axes for im in ax.get_images()}
        plt.close(fig)
        assert len(sizes) == 1, sizes
        (pw, ph), = sizes
        assert pw / ph == pytest.approx(w / h, rel=0.05)


def test_the_crop_is_where_a_variant_differs_most_and_both_pictures_are_written(fake_run):
    result, data, files, _ = fake_run
    crop = data["crop"]
    assert crop["size"] == report.CROP and crop["variant"] == "light_tree_energy=exact"
    # The exact variant's noisy block (rows 8–17, columns 30–41) lies inside the window.
    assert crop["row"] <= 8 and crop["row"] + crop["size"] >= 18
    assert crop["column"] <= 30 and crop["column"] + crop["size"] >= 42
    assert crop["relmse_variant"] > crop["relmse_default"]
    assert files["crop"].name == "crop.png" and files["crop"].stat().st_size > 5_000
    md = files["md"].read_text()
    assert "![where the variants differ most](crop.png)" in md
    # The window found is the best one: no other position differs more.
    ref = compare.read_rgb(result.reference)
    mean_map = [np.mean([compare.relative_error_map(compare.read_rgb(f), ref) for f in v.files],
                        axis=0) for v in result.variants]
    s = crop["size"]
    best = max(abs(m[y:y + s, x:x + s].mean() - mean_map[0][y:y + s, x:x + s].mean())
               for m in mean_map[1:] for y in range(H - s + 1) for x in range(W - s + 1))
    y, x = crop["row"], crop["column"]
    got = abs(mean_map[2][y:y + s, x:x + s].mean() - mean_map[0][y:y + s, x:x + s].mean())
    assert got == pytest.approx(best)


def test_no_variant_no_crop(tmp_path, fake_run):
    result, *_ = fake_run
    result.variants = result.variants[:1]
    assert report.crop_window(result, compare.read_rgb(result.reference)) is None


def test_render_test_fraction_counts_pixels_off_by_more_than_the_threshold():
    """render_report.py's measure: display values (sRGB, clamped) differing by more than 0.016
    in some channel. 0.016 is about 4 steps of 255."""
    a = np.full((10, 10, 3), 0.18, dtype=np.float32)
    b = a.copy()
    assert compare.render_test_fraction(a, b) == 0.0
    # One step of 8 bit (0.0039) is below the threshold; a channel moved by 0.1 is above it.
    b[0, 0, 0] = 0.1801
    b[1, :, 2] = 0.28
    # Above 1 clamps: no difference on the display.
    a[2, 0] = 5.0
    b[2, 0] = 9.0
    assert compare.render_test_fraction(a, b) == pytest.approx(10 / 100)
    with pytest.raises(ValueError, match="sizes differ"):
        compare.render_test_fraction(a, b[:5])
