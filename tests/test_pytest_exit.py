"""A pytest run that imports bpy ends with pytest's summary and status (conftest.py ends it
before the bpy module prints its leak check at interpreter exit)."""
from __future__ import annotations

import re
import subprocess
import sys

from conftest import REPO

# A test that makes Blender data (a scene through the exporter): bpy then reports unfreed
# memory blocks at exit.
ONE = "test_every_attribute_is_a_socket_the_reader_knows"


def _pytest(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider",
                           str(REPO / "tests" / "test_export.py"), *args],
                          capture_output=True, text=True, timeout=300, cwd=REPO)


def test_run_with_bpy_ends_with_the_summary():
    proc = _pytest("-k", ONE)
    assert proc.returncode == 0, proc.stdout[-2000:]
    last = proc.stdout.strip().splitlines()[-1]
    assert re.fullmatch(r"1 passed, \d+ deselected in [0-9.]+s", last), last
    assert "Not freed memory" not in proc.stdout + proc.stderr


def test_run_with_bpy_keeps_pytests_status():
    proc = _pytest("-k", "no_test_has_this_name")
    assert proc.returncode == 5, proc.stdout[-2000:]   # pytest's "no tests collected"
    assert "deselected" in proc.stdout.strip().splitlines()[-1]
