"""The stress matrix (numerical stability): every hard case renders under every variant with
exit 0 and no NaN/Inf pixel; invalid input exits non-zero with a one-line error naming it.
The tree-level checks (finite, non-negative energies) are GoogleTests in the series."""
from __future__ import annotations

import subprocess

import numpy as np
import pytest

from light_tree_ab import compare, runner, variants
from scenes import stress_scenes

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


def test_nan_from_a_blend_is_a_one_line_error(tmp_path, patched):
    """Blender keeps NaN in a light's power: the exporter refuses it, naming the light."""
    import os
    import sys

    from conftest import REPO
    blend = tmp_path / "nan.blend"
    make = ("import bpy, os\n"
            f"bpy.ops.wm.open_mainfile(filepath={str(REPO / 'blend_files' / 'point.blend')!r})\n"
            "for light in bpy.data.lights:\n    light.energy = float('nan')\n"
            f"bpy.ops.wm.save_as_mainfile(filepath={str(blend)!r})\n"
            "os._exit(0)\n")  # bpy 4.3 as a module can crash at interpreter exit
    subprocess.run([sys.executable, "-c", make], check=True, capture_output=True, timeout=300)
    out = tmp_path / "out"
    out.mkdir()
    (out / "earlier.txt").write_text("kept")
    proc = subprocess.run([sys.executable, str(REPO / "scripts" / "ab_render.py"), str(blend),
                           "--samples", "1", "--seeds", "2", "--out", str(out)],
                          capture_output=True, text=True, timeout=600,
                          env=dict(os.environ, LTAB_BUILD_DIR=str(patched.parents[2])))
    assert proc.returncode == 1
    lines = [l for l in proc.stderr.splitlines() if "error" in l]
    assert len(lines) == 1 and "is nan, not a finite number" in lines[0], proc.stderr[-800:]
    assert (out / "earlier.txt").read_text() == "kept"


def test_binary_that_crashes_mid_render(tmp_path, case_dir):
    """A binary that dies mid-render (SIGSEGV after printing progress): a one-line RenderError,
    and the finished image already at the output path is left as it was."""
    fake = tmp_path / "cycles"
    fake.write_text("#!/bin/sh\nprintf 'Progress 10.00   Sample 1/4\\n'\nkill -SEGV $$\n")
    fake.chmod(0o755)
    xml = stress_scenes.write_case(stress_scenes.VALID["point_size_0"], case_dir / "crash.xml")
    out = tmp_path / "done.exr"
    out.write_bytes(b"an earlier, finished image")
    with pytest.raises(runner.RenderError, match="exited with status -11") as err:
        runner.render(runner.RenderJob(xml, out, samples=4, binary=fake))
    assert "\n" not in str(err.value)
    assert out.read_bytes() == b"an earlier, finished image"
    assert not list(tmp_path.glob(".ltab-*"))
