"""scripts/bench_exact.py on one small built-in scene: the light-tree-off line beside the two
variants, its columns consistent with theirs, and its render what `use_light_tree=false` gives."""
from __future__ import annotations

import csv
import math
import subprocess
import sys

import pytest

from conftest import REPO, run_small_bench

SCRIPT = REPO / "scripts" / "bench_exact.py"


@pytest.fixture(scope="module")
def run(tmp_path_factory, patched, unpatched):
    return run_small_bench(SCRIPT, "narrow_spread", tmp_path_factory.mktemp("bench_exact"),
                           seeds=2, samples=2, reference_samples=16, timeout=300)[0]


def test_table_has_the_tree_off_line_and_its_ratios_agree(run):
    with open(run / "table.csv", newline="") as f:
        header, *rows = list(csv.reader(f))
    assert header[14:] == ["relmse_tree_off", "ci", "efficiency_ratio_scaled_over_tree_off", "ci",
                           "efficiency_ratio_exact_over_tree_off", "ci",
                           "regions_worse_than_scaled_and_tree_off"]
    (row,) = rows
    values = {name: float(v) for name, v in zip(header, row) if name != "ci" and v[0].isdigit()}
    for name in ("relmse_tree_off", "efficiency_ratio_scaled_over_tree_off",
                 "efficiency_ratio_exact_over_tree_off"):
        assert math.isfinite(values[name]) and values[name] > 0, name
    # Ratios of mean efficiencies: exact/scaled is (exact/tree off) / (scaled/tree off).
    assert values["efficiency_ratio_exact_over_scaled"] == pytest.approx(
        values["efficiency_ratio_exact_over_tree_off"]
        / values["efficiency_ratio_scaled_over_tree_off"], rel=1e-9)
    assert values["regions_worse_than_scaled_and_tree_off"] <= values["regions_worse"]
    md = (run / "table.md").read_text()
    assert "| efficiency ratio scaled/light tree off | efficiency ratio exact/light tree off |" \
        in md and "use_light_tree=false" in md


def test_tree_off_render_is_use_light_tree_false(run, patched, tmp_path):
    from light_tree_ab import compare, runner
    off = compare.read_rgb(run / "narrow_spread-direct-use_light_tree-false-0.exr")
    direct = runner.render(runner.RenderJob(
        run / "narrow_spread.xml", tmp_path / "off.exr", 2, 1, binary=patched,
        extra_integrator={"max_bounce": 0, **runner.UNCLAMPED, "use_light_tree": False}))
    assert compare.bit_identical(off, compare.read_rgb(direct.output))
    assert not compare.bit_identical(off, compare.read_rgb(run / "narrow_spread-direct-scaled-0.exr"))
    assert (run / "narrow_spread-direct.png").stat().st_size > 5000


@pytest.mark.parametrize("args, words", [
    (["--modes", "indirect"], ["unknown mode 'indirect'", "direct, full"]),
    (["--scenes", "nope"], ["unknown scene 'nope'", "figure1"]),
    (["--values", "scaled"], ["--values takes two values"]),
    (["--socket", "nope"], ["--socket", "light_tree_energy"]),
])
def test_bad_input_is_one_line(args, words, tmp_path):
    proc = subprocess.run([sys.executable, str(SCRIPT), "--out", str(tmp_path / "o"), *args],
                          capture_output=True, text=True, timeout=60)
    lines = proc.stderr.strip().splitlines()
    assert proc.returncode == 1 and len(lines) == 1, proc.stderr
    assert lines[0].startswith("bench_exact: error: ")
    for w in words:
        assert w in lines[0], (w, lines[0])
    assert not (tmp_path / "o").exists()
