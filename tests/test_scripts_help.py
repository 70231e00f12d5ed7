"""Every script's --help: exit 0, and its description is the script's whole docstring (argparse
prints it as written), not a line cut mid-sentence."""
from __future__ import annotations

import ast
import subprocess
import sys

import pytest

from conftest import REPO

# The command-line scripts with argparse (make_scenes.py prints its first paragraph, a sentence).
SCRIPTS = ["ab_render.py", "bench.py", "bench_exact.py", "bench_overhead.py",
           "check_default_code.py", "demo.py", "fidelity.py", "gen_cycles_nodes.py",
           "stress_upstream.py", "upstream_suite.py", "bench_selection.py", "bench_mixture.py",
           "bench_light_order.py", "bench_ris.py", "make_scenes.py", "blender_versions/rna_table.py",
           "blender_versions/rna_dump.py", "scenes/version_scene.py",
           "real_blends/fetch_blends.py"]


def _words(text: str) -> str:
    return " ".join(text.split())


@pytest.mark.parametrize("script", SCRIPTS)
def test_help_prints_the_whole_description(script):
    path = REPO / "scripts" / script
    doc = ast.get_docstring(ast.parse(path.read_text()), clean=False)
    proc = subprocess.run([sys.executable, str(path), "--help"], capture_output=True, text=True,
                          timeout=60, cwd=REPO)
    assert proc.returncode == 0, proc.stderr
    first = doc.strip().split("\n\n")[0]
    expected = first if script == "make_scenes.py" else doc
    assert _words(expected) in _words(proc.stdout), proc.stdout
    assert _words(first).endswith((".", ":", ")")), first
