"""scripts/bench_selection.py on one small built-in scene (a sun, a point light and a sky): its
table's ratios are the ratios of its own relMSE columns and cells, the pass column follows the
rule it states, and a bad --setting is one line before anything renders."""
from __future__ import annotations

import csv
import math
import subprocess
import sys

import pytest

from conftest import REPO, run_small_bench

SCRIPT = REPO / "scripts" / "bench_selection.py"


@pytest.fixture(scope="module")
def run(tmp_path_factory, patched, unpatched):
    return run_small_bench(SCRIPT, "sun_sky", tmp_path_factory.mktemp("bench_selection"),
                           seeds=3, samples=2, reference_samples=32, timeout=600)


def _row(folder):
    with open(folder / "table.csv", newline="") as f:
        header, *rows = list(csv.reader(f))
    (row,) = rows
    # "ci" repeats: pair each value with the column before it.
    named = {}
    for i, (name, value) in enumerate(zip(header, row)):
        named[f"{header[i - 1]}_ci" if name == "ci" else name] = value
    return named


def test_ratios_and_pass_follow_the_columns(run):
    folder, stdout = run
    r = _row(folder)
    num = {k: float(v) for k, v in r.items() if k not in ("scene", "mode", "setting", "better")}
    assert r["setting"] == ("light_tree_energy-exact_light_tree_single_flat-true_"
                           "light_tree_world-irradiance")
    for k in ("relmse_tree", "relmse_off", "relmse_setting", "relmse_oracle"):
        assert math.isfinite(num[k]) and num[k] > 0, k
    # The better line is the one with the higher efficiency: setting/better is the larger
    # denominator, i.e. the smaller of the two ratios.
    assert r["better"] in ("tree", "off")
    assert num["eff_setting_over_better"] == pytest.approx(
        min(num["eff_setting_over_tree"], num["eff_setting_over_off"]), rel=1e-9)
    assert num["pass"] == (num["eff_setting_over_better"] >= 0.95)
    assert 0 <= num["regions_worse_than_both"] <= num["regions"] == 1  # one 32x32 region
    # Oracle fractions are relMSE(oracle) / relMSE(line), ratios of the same per-seed means:
    # their quotients are the quotients of the relMSE columns.
    assert num["oracle_fraction_tree"] / num["oracle_fraction_setting"] == pytest.approx(
        num["relmse_setting"] / num["relmse_tree"], rel=1e-6)
    assert num["oracle_fraction_off"] / num["oracle_fraction_tree"] == pytest.approx(
        num["relmse_tree"] / num["relmse_off"], rel=1e-6)
    md = (folder / "table.md").read_text()
    assert "use_light_tree=false" in md and "of 1 scene × mode × setting rows pass" in md
    assert "| sun_sky | direct |" in md and "| sun_sky | direct |" in stdout
    assert (folder / "sun_sky-direct.png").stat().st_size > 2000


def test_bad_setting_is_one_line(tmp_path):
    proc = subprocess.run([sys.executable, str(SCRIPT), "--scenes", "sun_sky", "--setting",
                           "light_tree_world=brightest", "--out", str(tmp_path / "o")],
                          capture_output=True, text=True, timeout=60)
    assert proc.returncode == 1
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("bench_selection: error:"), proc.stderr
    assert "brightest" in lines[0] and "irradiance" in lines[0], lines[0]
    assert not (tmp_path / "o").exists()


def test_summary_is_the_tables_pass_and_oracle_columns(run):
    folder, _ = run
    full = [l for l in (folder / "table.md").read_text().splitlines() if l.startswith("| sun")]
    short = [l for l in (folder / "summary.md").read_text().splitlines() if l.startswith("| sun")]
    assert len(full) == len(short) == 1
    cells = full[0].strip("| ").split(" | ")
    assert short[0].strip("| ").split(" | ") == [*cells[:2], *cells[9:]]
    assert (folder / "summary.md").read_text().startswith(
        "Setting: `light_tree_world=irradiance light_tree_energy=exact "
        "light_tree_single_flat=true`.")
