"""scripts/bench_mixture.py on one small built-in scene (a sun, a point light and a sky): every
share's relMSE and bounds are in the table, the ends 0 and 1 are always rendered, the passing
shares follow the bounds, and a bad --shares is one line before anything renders."""
from __future__ import annotations

import csv
import math
import subprocess
import sys

import pytest

from conftest import REPO, run_small_bench

SCRIPT = REPO / "scripts" / "bench_mixture.py"
SHARES = ["0", "0.25", "0.5", "0.75", "0.9", "1"]   # the default inner shares and the ends
INNER = SHARES[1:-1]


@pytest.fixture(scope="module")
def run(tmp_path_factory, patched, unpatched, oracle):
    return run_small_bench(SCRIPT, "sun_sky", tmp_path_factory.mktemp("bench_mixture"),
                           seeds=3, samples=2, reference_samples=32, timeout=600)


def test_every_share_has_a_relmse_and_a_bound(run):
    folder, stdout = run
    with open(folder / "table.csv", newline="") as f:
        header, *rows = list(csv.reader(f))
    (row,) = rows
    values = dict(zip(header, row))   # the "ci" columns collapse: only the named ones are read
    assert values["scene"] == "sun_sky" and values["better"] in ("tree", "off")
    for s in SHARES:
        assert float(values[f"relmse_mix_{s}"]) > 0, s
        assert math.isfinite(float(values[f"bound_mix_{s}_over_better"])), s
    for s in INNER:
        assert math.isfinite(float(values[f"bound_mix_{s}_over_better_end"])), s
    assert values["better_end"] in ("0.0", "1.0")
    md = (folder / "table.md").read_text()
    (line,) = [l for l in md.splitlines() if l.startswith("| sun_sky | direct |")]
    assert line in stdout
    cells = line.strip("| ").split(" | ")
    n = len(SHARES)
    assert float(cells[4].split(" ± ")[0]) == pytest.approx(float(values["time_tree_over_off"]),
                                                             abs=0.006)   # a rounded cell
    bounds = [float(c.split(" ± ")[0]) for c in cells[5 + n:5 + 2 * n]]
    assert cells[5 + 2 * n] == (", ".join(s for s, b in zip(SHARES, bounds) if b >= 0.95)
                                or "none")
    to_end = [float(c.split(" ± ")[0]) for c in cells[6 + 2 * n:6 + 2 * n + len(INNER)]]
    assert cells[-1] == (", ".join(s for s, b in zip(INNER, to_end) if b >= 0.95) or "none")
    assert (folder / "mixture.png").stat().st_size > 2000


@pytest.mark.parametrize("shares", ["0.5,2", "a,b", "0.5,0.5"])
def test_bad_shares_are_one_line(shares, tmp_path):
    proc = subprocess.run([sys.executable, str(SCRIPT), "--scenes", "sun_sky", "--shares",
                           shares, "--out", str(tmp_path / "o")],
                          capture_output=True, text=True, timeout=60)
    assert proc.returncode == 1
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("bench_mixture: error: --shares"), proc.stderr
    assert "[0, 1]" in lines[0] and shares in lines[0], lines[0]
    assert not (tmp_path / "o").exists()
