"""The stress matrix (numerical stability): every hard case renders under every variant with
exit 0 and no NaN/Inf pixel; invalid input exits non-zero with a one-line error naming it.
The tree-level checks (finite, non-negative energies) are GoogleTests in the series."""
from __future__ import annotations

import subprocess

import numpy as np
import pytest

from light_tree_ab import compare, runner, stress_scenes, variants

# Every value of every socket, one at a time against the defaults.
VARIANT_SETTINGS = [{}] + [{name: value} for name, sock in variants.SOCKETS.items()
                           for value in sock.values if value != sock.default]


def test_matrix_size():
    n = len(stress_scenes.VALID) + len(stress_scenes.INVALID)
    print(f"\nstress matrix: {len(stress_scenes.VALID)} valid and {len(stress_scenes.INVALID)} "
          f"invalid cases, {len(VARIANT_SETTINGS)} variant settings each")
    assert n >= 40


@pytest.fixture(scope="module")
def case_dir(tmp_path_factory):
    return tmp_path_factory.mktemp("stress")


@pytest.mark.parametrize("name", sorted(stress_scenes.VALID))
def test_valid_case_renders_finite(name, case_dir, patched):
    xml = stress_scenes.write_case(stress_scenes.VALID[name], case_dir / f"{name}.xml")
    for variant in VARIANT_SETTINGS:
        out = case_dir / f"{name}-{variants.label(variant)}.exr"
        try:
            runner.render(runner.RenderJob(xml, out, samples=2, seed=1, variant=variant,
                                           binary=patched))
        except runner.RenderError as e:
            pytest.fail(f"{name} under {variant or 'defaults'}: {e}")
        img = compare.read_rgb(out)
        bad = int(np.size(img) - np.count_nonzero(np.isfinite(img)))
        assert bad == 0, f"{name} under {variant or 'defaults'}: {bad} non-finite pixel values"
        out.unlink()


@pytest.mark.parametrize("name", sorted(stress_scenes.INVALID))
def test_invalid_input_is_a_one_line_error(name, case_dir, patched):
    case, message = stress_scenes.INVALID[name]
    xml = stress_scenes.write_case(case, case_dir / f"{name}.xml")
    out = case_dir / f"{name}.exr"
    proc = subprocess.run([str(patched), "--background", "--samples", "1", "--width", "8",
                           "--height", "8", "--output", str(out), str(xml)],
                          capture_output=True, text=True, timeout=120)
    assert proc.returncode != 0
    errors = [l for l in (proc.stdout + proc.stderr).splitlines() if l.startswith("Error:")]
    assert len(errors) == 1 and message in errors[0], proc.stderr[-500:]
    assert not out.exists()
