"""scripts/ab_render.py, headless with the bpy module: the report, the pictures, the toggles it
leaves out and why, and one-line errors that leave earlier results as they were."""
from __future__ import annotations

import json
import os
import stat
import subprocess
import sys
from pathlib import Path

import pytest

from conftest import REPO

SCRIPT = REPO / "scripts" / "ab_render.py"
FAST = ["--samples", "2", "--seeds", "2", "--reference-samples", "8", "--percentage", "20"]


def _run(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, str(SCRIPT), *args], capture_output=True, text=True,
                          timeout=600)


@pytest.fixture(scope="module")
def figure1_run(tmp_path_factory, patched) -> tuple[Path, str]:
    out = tmp_path_factory.mktemp("ab_figure1")
    # The point realignment acts on no cluster of figure1's: its pixels are the default's.
    proc = _run(str(REPO / "blend_files" / "figure1.blend"), "--variants",
                "light_tree_energy=unscaled,scaled", "--variants", "background_energy=mean",
                "--variants", "light_tree_point_realign=true",
                *FAST, "--out", str(out), "--binary", str(patched))
    assert proc.returncode == 0, proc.stderr
    return out, proc.stdout


@pytest.fixture(scope="module")
def figure1(figure1_run) -> Path:
    return figure1_run[0]


def test_report_has_every_number(figure1):
    data = json.loads((figure1 / "report.json").read_text())
    labels = [v["label"] for v in data["variants"]]
    assert labels == ["default", "light_tree_energy=unscaled", "background_energy=mean"]
    assert set(data["light_kinds"]) == {"point", "point_cluster", "spot", "area", "sun", "mesh",
                                        "background"}
    for v in data["variants"]:
        assert len(v["per_seed"]["relmse"]) == 2 and v["relmse"] > 0 and v["rmse"] > 0
        assert v["render_time_s"] > 0 and v["relmse_ci95"] is not None
        assert v["efficiency"] == pytest.approx(1 / (v["relmse"] * v["render_time_s"]))
        for name in v["files"]:
            assert (figure1 / name).is_file()
    base = data["variants"][0]
    assert base["equal_time_relmse_ratio"] == pytest.approx(1.0)
    other = data["variants"][1]
    assert other["equal_error_time_ratio"] == pytest.approx(base["efficiency"] /
                                                            other["efficiency"])
    md = (figure1 / "report.md").read_text()
    assert "| light_tree_energy=unscaled |" in md and "side_by_side.png" in md
    assert (figure1 / "side_by_side.png").stat().st_size > 10_000


def test_a_toggle_with_the_defaults_pixels_is_listed_not_measured(figure1_run):
    """Seed 0 bit-identical to the default's: listed (report.json, the sentences, report.md, the
    console), its further seeds not rendered, no row in the table, no panel in the pictures."""
    from light_tree_ab import compare
    figure1, stdout = figure1_run
    data = json.loads((figure1 / "report.json").read_text())
    (same,) = data["same_pixels_as_default"]
    assert same["label"] == "light_tree_point_realign=true"
    assert same["files"] == ["light_tree_point_realign-true_seed0.exr"]
    assert compare.bit_identical(compare.read_rgb(figure1 / same["files"][0]),
                                 compare.read_rgb(figure1 / data["variants"][0]["files"][0]))
    assert not (figure1 / "light_tree_point_realign-true_seed1.exr").exists()
    assert same["label"] not in [v["label"] for v in data["variants"]]
    sentence = ("Same pixels as the defaults (seed 0 bit-identical, not rendered further): "
                "`light_tree_point_realign=true`.")
    assert data["headline"][-1] == sentence and f"ab_render: {sentence}" in stdout
    md = (figure1 / "report.md").read_text()
    assert f"- {sentence}" in md and "## Same pixels as the defaults" in md
    assert not [l for l in md.splitlines() if l.startswith("| light_tree_point_realign")]
    assert data["crop"]["variant"] != same["label"]


def test_light_tree_off_row_is_rendered_with_the_tree_off_and_its_ratios_hold(figure1, tmp_path,
                                                                             patched):
    """The tree-off row: `use_light_tree=false` renders of the same scene and seeds (the seed-0
    EXR is what the binary gives for that setting), unlike the tree's, and its ratios follow
    from the EXRs against the reference and the render times."""
    from light_tree_ab import compare, runner
    data = json.loads((figure1 / "report.json").read_text())
    off, base = data["tree_off"], data["variants"][0]
    assert off["label"] == "light tree off (flat distribution, Cycles without the tree)"
    assert off["integrator"] == {"use_light_tree": False}
    assert len(off["files"]) == 2 and not off["identical_to_default"]

    direct = runner.render(runner.RenderJob(
        figure1 / "scene.xml", tmp_path / "off.exr", 2, 0, binary=patched,
        extra_integrator={**runner.UNCLAMPED, "use_light_tree": False}))
    seed0 = compare.read_rgb(figure1 / off["files"][0])
    assert compare.bit_identical(seed0, compare.read_rgb(direct.output))
    assert not compare.bit_identical(seed0, compare.read_rgb(figure1 / base["files"][0]))

    reference = compare.read_rgb(figure1 / data["reference"])

    def efficiency(row: dict) -> float:
        relmse = [compare.relmse(compare.read_rgb(figure1 / f), reference) for f in row["files"]]
        assert relmse == pytest.approx(row["per_seed"]["relmse"], rel=1e-12)
        times = row["per_seed"]["render_time_s"]
        return 1 / (sum(relmse) / len(relmse) * sum(times) / len(times))

    e_off = efficiency(off)
    assert off["efficiency_ratio_vs_tree_off"] == pytest.approx(1.0)
    assert off["equal_time_relmse_ratio"] == pytest.approx(efficiency(base) / e_off)
    for row in data["variants"]:
        assert row["efficiency_ratio_vs_tree_off"] == pytest.approx(efficiency(row) / e_off)

    md = (figure1 / "report.md").read_text()
    assert "| efficiency ratio vs light tree off [95 % CI] |" in md
    line = next(l for l in md.splitlines() if l.startswith(f"| {off['label']} |"))
    assert line.endswith(f"| {off['equal_time_relmse_ratio']:.3g} | "
                         f"{off['equal_error_time_ratio']:.3g} | 1 |"), line
    rows = [l.split(" | ")[0] for l in md.splitlines() if l.startswith("| ") and "---" not in l]
    assert rows[1:4] == ["| default", f"| {off['label']}", "| light_tree_energy=unscaled"]


def test_console_lines_use_the_reports_words(figure1_run):
    out, stdout = figure1_run
    data = json.loads((out / "report.json").read_text())
    lines = [l for l in stdout.splitlines() if "relMSE" in l]
    rows = [data["variants"][0], data["tree_off"], *data["variants"][1:]]
    assert len(lines) == len(rows)
    for line, row in zip(lines, rows):
        assert line.startswith(f"ab_render: {row['label']} "), line
        # What the report's table calls them, with its numbers.
        assert f"equal-time relMSE ratio {row['equal_time_relmse_ratio']:.3g} " in line, line
        ratio, (lo, hi) = row["efficiency_ratio_vs_tree_off"], \
            row["efficiency_ratio_vs_tree_off_ci95"]
        cell = "1" if row is data["tree_off"] else f"{ratio:.3g} [{lo:.3g}, {hi:.3g}]"
        assert line.endswith(f"efficiency ratio vs light tree off {cell}"), line


def test_a_toggle_that_cannot_change_the_scene_is_not_rendered(tmp_path, patched):
    # sun.blend: a sun and a constant world. No light the energy toggles rescale; its one
    # emitter is what light_tree_single_flat acts on, the only toggle rendered.
    proc = _run(str(REPO / "blend_files" / "sun.blend"), *FAST, "--out", str(tmp_path),
                "--binary", str(patched))
    assert proc.returncode == 0, proc.stderr
    data = json.loads((tmp_path / "report.json").read_text())
    assert [v["label"] for v in data["variants"]] == ["default", "light_tree_single_flat=true"]
    skipped = {(s["socket"], s["value"]) for s in data["not_rendered"]}
    assert ("light_tree_energy", "unscaled") in skipped and ("background_energy", "mean") in skipped
    assert "sun" in next(s["reason"] for s in data["not_rendered"])
    assert "## Not rendered" in (tmp_path / "report.md").read_text()
    assert not list(tmp_path.glob("light_tree_energy-*"))


def _snapshot(folder: Path) -> dict[str, bytes]:
    return {p.name: p.read_bytes() for p in folder.iterdir() if p.is_file()}


@pytest.mark.parametrize("case", ["binary", "blend", "variant", "output"])
def test_bad_input_is_one_line_and_keeps_earlier_results(figure1, tmp_path, patched, case):
    before = _snapshot(figure1)
    blend, binary, extra = str(REPO / "blend_files" / "figure1.blend"), str(patched), []
    out = str(figure1)
    if case == "binary":
        binary = str(tmp_path / "no-such-cycles")
    elif case == "blend":
        (tmp_path / "broken.blend").write_text("not a blend file")
        blend = str(tmp_path / "broken.blend")
    elif case == "variant":
        extra = ["--variants", "light_tree_energy=exakt"]
    else:
        (tmp_path / "file").write_text("")
        out = str(tmp_path / "file" / "sub")   # a folder under a file: cannot be created
    proc = _run(blend, *extra, *FAST, "--out", out, "--binary", binary)
    assert proc.returncode == 1
    lines = [l for l in proc.stderr.splitlines() if l.strip()]
    assert len(lines) == 1 and lines[0].startswith("ab_render: error: "), proc.stderr
    expected = {"binary": ["no-such-cycles", "make build"], "blend": ["broken.blend"],
                "variant": ["exakt", "allowed", "scaled"], "output": ["output folder"]}[case]
    for word in expected:
        assert word in lines[0], lines[0]
    assert _snapshot(figure1) == before


def test_files_get_the_users_umask(figure1):
    """Like any file the user saves."""
    umask = os.umask(0)
    os.umask(umask)
    modes = {p.name: stat.S_IMODE(p.stat().st_mode) for p in figure1.iterdir() if p.is_file()}
    assert set(modes.values()) == {0o666 & ~umask}, modes
    assert not [p for p in figure1.iterdir() if p.name.startswith(".ltab-")]


@pytest.fixture(scope="module")
def demo_run(tmp_path_factory, patched) -> tuple[Path, str]:
    """`make demo`'s scene with every variant (the default of --variants), small."""
    out = tmp_path_factory.mktemp("ab_demo")
    proc = _run(str(REPO / "blend_files" / "demo.blend"), *FAST, "--out", str(out),
                "--binary", str(patched))
    assert proc.returncode == 0, proc.stderr
    return out, proc.stdout


def test_demo_scene_has_a_light_every_variant_acts_on_and_each_changes_pixels(demo_run):
    """Issue 15: on the demo, no toggle is left out (no light it acts on) and none has the
    default's pixels; each one's renders differ from the default's. The exception is
    light_tree_single_flat, which acts only on a scene of one emitter: it is left out, saying
    so."""
    from light_tree_ab import compare, variants
    out, _ = demo_run
    data = json.loads((out / "report.json").read_text())
    assert [(s["socket"], s["value"]) for s in data["not_rendered"]] == [
        ("light_tree_single_flat", "true")]
    assert "single_emitter" in data["not_rendered"][0]["reason"]
    assert data["same_pixels_as_default"] == []
    every = [f"{name}={v}" for name, s in variants.SOCKETS.items() for v in s.values
             if v != s.default and name != "light_tree_single_flat"]
    assert [v["label"] for v in data["variants"]] == ["default", *every]
    assert {"area_spread", "mesh_textured", "sky_sun", "background",
            "point_cluster"} <= set(data["light_kinds"])
    base = compare.read_rgb(out / data["variants"][0]["files"][0])
    for v in data["variants"][1:]:
        assert not v["identical_to_default"], v["label"]
        assert not compare.bit_identical(compare.read_rgb(out / v["files"][0]), base), v["label"]


def test_demo_console_and_report_open_with_a_sentence_per_variant(demo_run):
    """The first lines after the progress are the report's sentences, in its order, each with
    the numbers of report.json; report.md opens with the same sentences."""
    out, stdout = demo_run
    data = json.loads((out / "report.json").read_text())
    ours = [l.removeprefix("ab_render: ") for l in stdout.splitlines()
            if l.startswith("ab_render: ") and not l.startswith("ab_render: [")]
    sentences = data["headline"]
    assert ours[:len(sentences)] == sentences
    assert len(sentences) == len(data["variants"])     # the defaults vs tree off, each variant
    base = data["variants"][0]
    r, (lo, hi) = base["efficiency_ratio_vs_tree_off"], base["efficiency_ratio_vs_tree_off_ci95"]
    assert sentences[0].startswith(f"`default` (upstream's light tree): {r:.3g}× as efficient "
                                   f"as light tree off, [{lo:.3g}, {hi:.3g}], ")
    for sentence, v in zip(sentences[1:], data["variants"][1:]):
        r, (lo, hi) = v["efficiency_ratio_vs_default"], v["efficiency_ratio_vs_default_ci95"]
        ro, (olo, ohi) = v["efficiency_ratio_vs_tree_off"], v["efficiency_ratio_vs_tree_off_ci95"]
        assert sentence.startswith(f"`{v['label']}` (rescales the tree energy of "), sentence
        assert f": {r:.3g}× as efficient as the defaults, [{lo:.3g}, {hi:.3g}], " in sentence, \
            sentence
        assert sentence.endswith(f"; {ro:.3g}× as efficient as light tree off, "
                                 f"[{olo:.3g}, {ohi:.3g}]."), sentence
        assert r == pytest.approx(1 / v["equal_time_relmse_ratio"])
    md = (out / "report.md").read_text().splitlines()
    assert md[2:2 + len(sentences)] == [f"- {s}" for s in sentences]


def test_demo_pictures_have_a_column_per_row_and_the_crop(demo_run):
    """side_by_side.png and crop.png have a column per row of the table (the panels' sizes:
    test_ab_report_units); the window of report.json lies inside the image."""
    from PIL import Image
    from light_tree_ab import compare, figures
    out, _ = demo_run
    data = json.loads((out / "report.json").read_text())
    crop = data["crop"]
    h, w = compare.read_rgb(out / data["reference"]).shape[:2]
    assert crop["size"] == min(32, h, w)
    assert 0 <= crop["row"] <= h - crop["size"] and 0 <= crop["column"] <= w - crop["size"]
    labels = [v["label"] for v in data["variants"][1:]]
    assert crop["variant"] in labels
    md = (out / "report.md").read_text()
    assert "![where the variants differ most](crop.png)" in md
    # A column per row of the table, no more (figures.figure_size).
    columns = len(data["variants"]) + 1
    for name, (ph, pw) in (("side_by_side.png", (h, w)), ("crop.png", (crop["size"],) * 2)):
        size = [x * figures.DPI for x in figures.figure_size(columns, 2, ph, pw)]
        assert Image.open(out / name).size == pytest.approx(size, abs=1), name
