"""One high-sample reference per scene, rendered by the unpatched control build (which the
patched build at its defaults reproduces bit for bit, so references stay valid while the series
changes), clamping off like every render of the benchmark, cached under a hash of the scene
file, the control binary and the settings.
"""
from __future__ import annotations

import hashlib
from pathlib import Path

from light_tree_ab import runner

SEED = 7919


def key(xml_bytes: bytes, ref_hash: str, reference_samples: int, width: int, height: int) -> str:
    return hashlib.sha256(xml_bytes + ref_hash.encode() + repr(
        (reference_samples, width, height, runner.UNCLAMPED)).encode()).hexdigest()[:16]


def path(cache: Path, scene_name: str, ref_key: str) -> Path:
    return cache / f"bench-{Path(scene_name).stem}-{ref_key}.exr"


def render(xml: Path, ref_path: Path, samples: int, ref_binary: Path) -> None:
    runner.render(runner.RenderJob(xml, ref_path, samples, SEED, binary=ref_binary,
                                   extra_integrator=runner.UNCLAMPED))
