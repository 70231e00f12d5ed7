"""scripts/bench.py --quick: the output files' structure, finite metrics, resume, bad input."""
from __future__ import annotations

import csv
import json
import math
import subprocess
import sys
import time
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
BENCH = REPO / "scripts" / "bench.py"
TABLE_COLUMNS = ["scene", "variant", "spp", "relmse", "relmse_ci", "time_s", "time_ci",
                 "efficiency", "efficiency_ci", "efficiency_ratio_vs_tree_off",
                 "efficiency_ratio_vs_tree_off_ci"]
TREE_OFF = "light tree off (flat distribution, Cycles without the tree)"
RATIO_COLUMNS = ["scene", "variant", "at_default_spp", "equal_time_relmse_ratio", "et_lo",
                 "et_hi", "equal_error_time_ratio", "ee_lo", "ee_hi", "extrapolated"]


def _bench(*args: str, timeout: float = 170) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, str(BENCH), *args], capture_output=True, text=True,
                          timeout=timeout)


@pytest.fixture(scope="module")
def quick(tmp_path_factory, patched, unpatched):
    out = tmp_path_factory.mktemp("bench")
    start = time.perf_counter()
    proc = _bench("--quick", "--out", str(out / "run"), "--cache", str(out / "cache"))
    elapsed = time.perf_counter() - start
    assert proc.returncode == 0, proc.stderr[-2000:]
    return out / "run", elapsed


def _rows(path: Path) -> tuple[list[str], list[dict]]:
    with open(path, newline="") as f:
        r = csv.DictReader(f)
        return list(r.fieldnames or []), list(r)


def test_quick_runs_in_time(quick):
    _, elapsed = quick
    assert elapsed < 180, f"--quick took {elapsed:.0f} s"


def test_tables_and_plots(quick):
    out, _ = quick
    results = json.loads((out / "results.json").read_text())
    scenes = list(results["scenes"])
    assert len(scenes) >= 2
    assert any(s.endswith(".blend") for s in scenes)

    fields, rows = _rows(out / "table.csv")
    assert fields == TABLE_COLUMNS
    ladder = results["settings"]["ladder"]
    assert len(ladder) == 2
    for scene in scenes:
        mine = [r for r in rows if r["scene"] == scene]
        variants = {r["variant"] for r in mine}
        assert {"default", TREE_OFF} < variants, (scene, variants)
        if scene.endswith(".blend"):
            assert "stock bpy 4.3.0" in variants
        for v in variants:
            assert sorted(int(r["spp"]) for r in mine if r["variant"] == v) == ladder
    for r in rows:
        for key in TABLE_COLUMNS[3:]:
            assert math.isfinite(float(r[key])), (r, key)
        assert float(r["relmse"]) > 0 and float(r["time_s"]) > 0
    # More samples, less error: the default's relMSE falls along the ladder (4 -> 16 spp
    # divides it by about 4; a broken reference or mismatched pixels would not).
    for scene in scenes:
        e = [float(r["relmse"]) for r in rows if r["scene"] == scene and r["variant"] == "default"]
        assert e[-1] < 0.6 * e[0], (scene, e)

    fields, ratios = _rows(out / "ratios.csv")
    assert fields == RATIO_COLUMNS
    # Every non-default line of every scene at every ladder point; a ratio is left empty only
    # where its target lies too far outside the line's ladder, and most are not.
    lines = {(r["scene"], r["variant"]) for r in rows if r["variant"] != "default"}
    assert len(ratios) == len(lines) * len(ladder)
    reported = 0
    for r in ratios:
        for group in (RATIO_COLUMNS[3:6], RATIO_COLUMNS[6:9]):
            if all(r[k] == "" for k in group):
                continue
            reported += 1
            for key in group:
                assert math.isfinite(float(r[key])) and float(r[key]) > 0, (r, key)
            assert float(r[group[1]]) <= float(r[group[2]]), r
    assert reported >= len(ratios), (reported, len(ratios))

    md = (out / "table.md").read_text()
    assert "| scene | variant | spp | relMSE | time (s) | efficiency 1/(relMSE·s) | " \
           "efficiency ratio vs light tree off |" in md
    assert "| scene | variant | at default spp | equal-time relMSE ratio | " \
           "equal-error time ratio |" in md
    assert md.count("\n| ") >= len(rows) + len(ratios)

    pngs = sorted(out.glob("convergence-*.png"))
    assert len(pngs) == len(scenes)
    for p in pngs:
        assert p.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and p.stat().st_size > 5000
    assert not list(out.glob("**/.tmp-*")) and not list(out.glob(".bench-*"))


def test_tree_off_line_and_its_efficiency_ratios_come_from_its_cells(quick):
    """Every line's efficiency ratio vs light tree off is its mean efficiency over tree off's,
    from the cells (per seed relMSE and render time); tree off's own renders differ from the
    default's."""
    out, _ = quick
    cells = json.loads((out / "results.json").read_text())["cells"]
    _, rows = _rows(out / "table.csv")
    ladder = json.loads((out / "results.json").read_text())["settings"]["ladder"]

    def eff(scene: str, line: str, k: int) -> list[float]:
        c = cells[scene][line]
        return [1 / (e * t) for e, t in zip(c["relmse"][k], c["time"][k])]

    for r in rows:
        k = ladder.index(int(r["spp"]))
        mine, off = eff(r["scene"], r["variant"], k), eff(r["scene"], TREE_OFF, k)
        assert float(r["efficiency_ratio_vs_tree_off"]) == pytest.approx(
            sum(mine) / sum(off), rel=1e-9), r
        assert float(r["efficiency_ratio_vs_tree_off_ci"]) >= 0, r
    for scene in cells:
        assert cells[scene][TREE_OFF]["relmse"] != cells[scene]["default"]["relmse"], scene
    # Its cells are stored under the baseline's file-name key.
    assert sorted((out / "cells").glob("*/use_light_tree-false-*.json"))


def test_resume_skips_finished_cells(quick, tmp_path):
    out, elapsed = quick
    cells = sorted((out / "cells").glob("*/*.json"))
    assert cells
    before = {p: p.stat().st_mtime_ns for p in cells}
    victim = cells[0]
    victim.unlink()
    proc = _bench("--quick", "--out", str(out), "--cache", str(out.parent / "cache"))
    assert proc.returncode == 0, proc.stderr[-2000:]
    assert victim.exists()      # the missing cell was rendered again …
    for p, mtime in before.items():
        if p != victim:         # … and every other one was skipped
            assert p.stat().st_mtime_ns == mtime, p


@pytest.mark.parametrize("args, words", [
    (["--scenes", "nope"], ["unknown scene 'nope'", "figure1"]),
    (["--variants", "light_tree_energy=exakt"], ["exakt", "unscaled, scaled, exact"]),
    (["--samples", "16,4"], ["--samples", "increasing"]),
    (["--seeds", "1"], ["--seeds", "at least 2"]),
    (["--scenes", "missing.blend"], ["not found", "missing.blend"]),
])
def test_bad_input(args, words, tmp_path):
    proc = _bench("--quick", "--out", str(tmp_path / "o"), *args, timeout=60)
    assert proc.returncode == 1
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("bench: error:"), proc.stderr
    for w in words:
        assert w in lines[0], (w, lines[0])
    assert not (tmp_path / "o").exists()


def test_build_time_quick(tmp_path, patched, unpatched):
    proc = _bench("--build-time", "--emitters", "100,2000", "--repeats", "1", "--out",
                  str(tmp_path), timeout=120)
    assert proc.returncode == 0, proc.stderr[-2000:]
    fields, rows = _rows(tmp_path / "build_time.csv")
    assert fields[:3] == ["emitters", "variant", "wall_on_s"]
    assert {r["variant"] for r in rows} == {"default (scaled)", "light_tree_energy=unscaled",
                                           "light_tree_energy=exact", "unpatched"}
    assert sorted({int(r["emitters"]) for r in rows}) == [100, 2000]
    for r in rows:
        for key in ("wall_on_s", "wall_off_s", "build_s", "build_min_s", "build_max_s"):
            assert math.isfinite(float(r[key])), (r, key)
        assert float(r["wall_on_s"]) > 0 and float(r["wall_off_s"]) > 0
    assert (tmp_path / "build_time.png").read_bytes()[:4] == b"\x89PNG"
    assert "| emitters | variant |" in (tmp_path / "build_time.md").read_text()


def test_overhead_geometric_mean_ci():
    sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "scripts"))
    from bench_overhead import geometric_mean_ci
    assert geometric_mean_ci([2.0, 2.0, 2.0]) == pytest.approx((2.0, 2.0, 2.0))
    mean, lo, hi = geometric_mean_ci([1.0, 4.0])
    # exp of the log mean, t(1 dof) = 12.71 times the log spread / sqrt(2).
    assert mean == pytest.approx(2.0)
    assert lo == pytest.approx(2.0 / math.exp(12.71 * math.log(4.0) / math.sqrt(2) / math.sqrt(2)))
    assert hi == pytest.approx(2.0 * math.exp(12.71 * math.log(4.0) / math.sqrt(2) / math.sqrt(2)))
    assert all(math.isnan(v) for v in geometric_mean_ci([1.0, -0.5]))


def test_overhead_callgrind_total():
    """bench_overhead.py --measure instructions reads the total Ir of callgrind's output file."""
    sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "scripts"))
    from bench_overhead import callgrind_total
    from light_tree_ab import runner
    head = "version: 1\ncreator: callgrind-3.19.0\ncmd: cycles\nevents: Ir\n"
    assert callgrind_total(head + "fn=main\n0 12\nsummary: 4521\ntotals: 4521\n") == 4521
    assert callgrind_total(head + "summary: 98765432101\n") == 98765432101
    with pytest.raises(runner.RenderError, match="no totals line"):
        callgrind_total(head + "fn=main\n0 12\n")
