"""scripts/series_gpu.sh: the patched 4.3.2 tree's CUDA and HIP kernels compiled without a GPU.

Offline: its argument checks, before any root is made. With the GPU root in place (made by
scripts/upstream_root.sh for scripts/upstream_gpu.sh; skipped without it): its call-cycle
check on two small CUDA kernels that stand in for Cycles' (one with a recursive device
function, which ptxas cannot give a static stack size, and one without), so the check can fail.
The compile of the real kernels takes tens of minutes on 2 cores and is run by hand
(docs/default-path.md).
"""
from __future__ import annotations

import os
import subprocess
from pathlib import Path

import pytest

from conftest import REPO

SCRIPT = REPO / "scripts" / "series_gpu.sh"
GPU_ROOT = Path(os.environ.get("LTAB_GPU_ROOT",
                               Path.home() / ".cache" / "light-tree-ab" / "gpu-root"))


def _tree(tmp_path: Path, cuda: str = "", hip: str = "") -> Path:
    tree = tmp_path / "tree"
    for rel, text in (("intern/cycles/kernel/device/cuda/kernel.cu", cuda),
                      ("intern/cycles/kernel/device/hip/kernel.cpp", hip)):
        (tree / rel).parent.mkdir(parents=True, exist_ok=True)
        (tree / rel).write_text(text)
    return tree


def _run(args, env=None, timeout=60):
    return subprocess.run([str(SCRIPT), *map(str, args)], capture_output=True, text=True,
                          timeout=timeout, env=dict(os.environ, **(env or {})))


@pytest.mark.parametrize("env, words", [
    ({"LTAB_CUDA_ARCH": "86"}, ["LTAB_CUDA_ARCH must be sm_NN"]),
    ({"LTAB_HIP_ARCH": "rdna2"}, ["LTAB_HIP_ARCH must be gfxNNNN"]),
    ({"LTAB_GPU": "metal"}, ["LTAB_GPU must be cuda, hip"]),
    ({"LTAB_GPU_DEFINES": "-D X; rm -rf /"}, ["LTAB_GPU_DEFINES takes -D NAME"]),
])
def test_settings_are_checked_before_any_root(tmp_path, env, words):
    proc = _run([_tree(tmp_path), tmp_path / "out"],
                dict(env, LTAB_GPU_ROOT=str(tmp_path / "no-root")))
    assert proc.returncode == 1
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and all(w in lines[0] for w in words), proc.stderr
    assert not (tmp_path / "no-root").exists()


def test_a_tree_without_the_kernels_is_refused(tmp_path):
    proc = _run([tmp_path, tmp_path / "out"], {"LTAB_GPU_ROOT": str(tmp_path / "no-root")})
    assert proc.returncode == 1
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and "not a Blender source tree" in lines[0], proc.stderr


RECURSIVE = """
__device__ __noinline__ int walk(int n, int *p)
{
  return n < 2 ? p[n] : walk(n - 1, p) + walk(n - 2, p);
}
extern "C" __global__ void kernel_gpu_walk(int *p) { p[0] = walk(p[1], p); }
"""
FLAT = """
__device__ __noinline__ int walk(int n, int *p)
{
  int a = p[0], b = p[1];
  for (int i = 2; i <= n; i++) { const int c = a + b; a = b; b = c; }
  return b;
}
extern "C" __global__ void kernel_gpu_walk(int *p) { p[0] = walk(p[1], p); }
"""


@pytest.mark.skipif(not (GPU_ROOT / "usr" / "bin" / "nvcc").exists() or os.geteuid() != 0,
                    reason="needs the GPU root (scripts/upstream_gpu.sh makes it) and root")
@pytest.mark.parametrize("source, fails", [(RECURSIVE, True), (FLAT, False)],
                         ids=["recursive", "flat"])
def test_call_cycle_check(tmp_path, source, fails):
    out = tmp_path / "out"
    proc = _run([_tree(tmp_path, cuda=source), out], {"LTAB_GPU": "cuda"}, timeout=300)
    if fails:
        assert proc.returncode == 1, proc.stdout + proc.stderr
        assert "call cycle" in proc.stderr and "cannot be statically determined" in proc.stderr
    else:
        assert proc.returncode == 0, proc.stdout + proc.stderr
        assert (out / "kernel_sm_86.cubin").stat().st_size > 0
        tsv = (out / "resource-usage.tsv").read_text().splitlines()
        assert len(tsv) == 2 and tsv[1].startswith("sm_86\tkernel_gpu_walk\t"), tsv
