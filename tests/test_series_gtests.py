"""The patch series' own GoogleTests (intern/cycles/test), built by scripts/build.sh."""
from __future__ import annotations

import re
import subprocess

import pytest

from conftest import BUILD

LISTED = (BUILD / "patched" / "series-tests.txt")
NAMES = LISTED.read_text().split() if LISTED.exists() else []


def test_series_has_gtests():
    assert NAMES, f"{LISTED} lists no GoogleTest executables: was the build run?"


@pytest.mark.parametrize("name", NAMES)
def test_gtest_binary_passes(name):
    exe = BUILD / "patched" / "bin" / "tests" / name
    assert exe.is_file(), f"{exe} was not built"
    proc = subprocess.run([str(exe)], capture_output=True, text=True, timeout=600)
    passed = re.search(r"\[  PASSED  \] (\d+) test", proc.stdout)
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-2000:]
    assert passed and int(passed.group(1)) > 0, "no GoogleTest ran"
