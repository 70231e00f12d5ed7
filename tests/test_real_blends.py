"""Real .blend files no one here wrote (scripts/real_blends/pins.json: public repositories,
pinned by commit and checksum, saved by Blender 2.79 to 5.2, made for Cycles, EEVEE, LuxCore,
appleseed, Armory; linked libraries, instancing, particles, curves, volumes, no camera, …), under
the running Blender version: each renders like that version's own Cycles (fidelity.py's
criteria), or the export names what it cannot match, or it is refused in one line — never a
traceback, never a crash, never a silent difference.

The files are not in git (their licences are their authors'); scripts/real_blends/
fetch_blends.py copies them from the fetch tool's mirror into $LTAB_REAL_BLENDS (default
~/.cache/light-tree-ab/real-blends). On a machine with neither, these tests are skipped, saying so.
"""
from __future__ import annotations

import importlib.util
import json
import os
import subprocess
import sys
from pathlib import Path

import bpy
import pytest

from conftest import REPO

PINS = REPO / "scripts" / "real_blends" / "pins.json"
CACHE = Path(os.environ.get("LTAB_REAL_BLENDS",
                            Path.home() / ".cache" / "light-tree-ab" / "real-blends"))
SEEDS, SAMPLES, SIZE = 4, 16, 96


def _fetch_module():
    spec = importlib.util.spec_from_file_location(
        "fetch_blends", REPO / "scripts" / "real_blends" / "fetch_blends.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def _files() -> list[tuple[str, Path, str]]:
    """(name, cached path, the Blender version that saved it) of each main file."""
    pins = json.loads(PINS.read_text())
    groups = {p["library_of"] for p in pins if p.get("library_of")}
    fetch = _fetch_module()
    return [(p["name"], fetch.cache_path(p, groups, CACHE), p["saved_by"]) for p in pins
            if not p.get("library_of")]


FILES = _files()


def test_the_set_covers_the_ages_and_kinds_asked_for():
    pins = [p for p in json.loads(PINS.read_text()) if not p.get("library_of")]
    assert len(pins) >= 10
    # 2.7x, 2.8x, 2.9x, 3.x, 4.x and 5.x.
    eras = {p["saved_by"][:3] if p["saved_by"].startswith("2.") else p["saved_by"][0]
            for p in pins}
    assert {"2.7", "2.8", "2.9", "3", "4", "5"} <= eras, eras
    kinds = " ".join(k for p in pins for k in p["kinds"]).lower()
    for kind in ("other engine", "eevee", "no camera", "linked librar", "modifiers",
                 "instanc", "hair", "volume", "curve"):
        assert kind in kinds, kind


@pytest.fixture(scope="module")
def cached() -> None:
    present = [path.is_file() for _, path, _ in FILES]
    if not any(present):
        pytest.skip(f"no real .blend files in {CACHE}: run python scripts/real_blends/"
                    f"fetch_blends.py where the fetch tool's mirror of their repositories is")
    missing = [name for (name, _, _), ok in zip(FILES, present) if not ok]
    assert not missing, f"missing in {CACHE}: {missing} (run scripts/real_blends/fetch_blends.py)"


@pytest.mark.parametrize("name,path,saved_by", FILES, ids=[n for n, _, _ in FILES])
def test_a_real_file_renders_alike_or_says_why_not(cached, name, path, saved_by, tmp_path,
                                                   patched):
    proc = subprocess.run([sys.executable, str(REPO / "scripts" / "fidelity.py"), str(path),
                           "--seeds", str(SEEDS), "--samples", str(SAMPLES), "--size", str(SIZE),
                           "--out", str(tmp_path / "out"), "--json", str(tmp_path / "f.json"),
                           "--binary", str(patched)], capture_output=True, text=True, timeout=900)
    assert proc.returncode >= 0, f"Blender crashed (signal {-proc.returncode})"
    assert "Traceback" not in proc.stderr + proc.stdout, proc.stderr[-3000:]
    newer = tuple(map(int, saved_by.split("."))) > tuple(bpy.app.version[:2])
    if proc.returncode == 1 and newer and "cannot read" in proc.stderr:
        # Blender itself cannot open a file of a later version (4.2: "not a blend file").
        pytest.skip(f"Blender {bpy.app.version_string} cannot open a file saved by {saved_by}: "
                    f"{proc.stderr.strip().splitlines()[-1]}")
    assert proc.returncode == 0, proc.stderr[-2000:]
    assert len([l for l in proc.stderr.splitlines() if l.startswith("fidelity: error")]) == 0
    (row,) = json.loads((tmp_path / "f.json").read_text())
    if "refused" in row:
        assert "\n" not in row["refused"] and "'" in row["refused"], row["refused"]
        return
    agrees = (abs(row["mean_relative_difference"]) < 0.01 and row["max_block_z"] < 5.0)
    # Where the renders differ, the export must have said what it could not match.
    assert agrees or row["warnings"], row
