"""At its defaults the patched build is upstream 4.3.2: the same pixels, bit for bit, on 20 random
light rigs of 10 lights each (every light kind and shape, spreads, normalize, non-uniform scale,
textured emission, lights in a volume, four kinds of world); and the same machine code for the
light tree traversal (`scripts/check_default_code.py`)."""
from __future__ import annotations

import subprocess
import sys

import pytest

import random_light_scenes
from conftest import BUILD, REPO, render
from light_tree_ab import compare

SEEDS = range(20)


def test_the_matrix_covers_every_kind(tmp_path):
    # tmp_path, not results/: a fresh clone has no results/ folder.
    kinds, worlds = set(), set()
    for seed in SEEDS:
        info = random_light_scenes.write(seed, tmp_path / "matrix-probe.xml")
        kinds.update(info["kinds"])
        worlds.add(info["world"])
    assert kinds == set(random_light_scenes.LIGHT_KINDS)
    assert worlds == set(random_light_scenes.WORLDS)
    assert len(SEEDS) * random_light_scenes.LIGHTS_PER_SCENE >= 200


@pytest.mark.parametrize("seed", SEEDS)
def test_default_renders_bit_identically(seed, tmp_path, patched, unpatched):
    xml = tmp_path / f"rig{seed}.xml"
    random_light_scenes.write(seed, xml)
    a = render(patched, xml, tmp_path / "patched.exr", samples=4, seed=seed)
    b = render(unpatched, xml, tmp_path / "unpatched.exr", samples=4, seed=seed)
    assert a.any(), f"rig {seed} renders black: the scene is broken"
    assert compare.bit_identical(a, b), (
        f"rig {seed}: max |patched - unpatched| = {abs(a - b).max()}, "
        f"{int((a != b).any(axis=2).sum())} pixels differ")


def test_default_traversal_is_upstream_code():
    """check_default_code.py: every default instantiation of the light tree functions has the
    unpatched build's size and stack frame (patch 0017 gave them upstream's parameters: with the
    extended traversal's null-pointer parameters GCC 12 on an AMD EPYC host inlined the node
    importance into get_left_probability<false>, 1993 bytes against 645)."""
    proc = subprocess.run([sys.executable, str(REPO / "scripts" / "check_default_code.py"),
                           "--build", str(BUILD)], capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stdout[-4000:] + proc.stderr[-2000:]
    assert "default traversal: OK" in proc.stdout
