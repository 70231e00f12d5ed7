"""scripts/upstream_gpu_usage.py offline, on the compilers' own output as they print it (ptxas
-v of nvcc 12.4, clang 17's kernel-resource-usage remarks as hipcc 5.7.1 prints them), and
upstream_gpu.sh's argument checks. The compiles themselves need the GPU root and run in a session
(docs/upstream.md)."""
from __future__ import annotations

import subprocess
import sys

import pytest

from conftest import REPO

sys.path.insert(0, str(REPO / "scripts"))
import upstream_gpu_usage as usage  # noqa: E402

SCRIPT = REPO / "scripts" / "upstream_gpu_usage.py"
PTXAS = """\
ptxas info    : 77696 bytes gmem, 72 bytes cmem[4]
ptxas info    : Compiling entry function 'kernel_gpu_integrator_reset' for 'sm_86'
ptxas info    : Function properties for kernel_gpu_integrator_reset
    0 bytes stack frame, 0 bytes spill stores, 0 bytes spill loads
ptxas info    : Used 10 registers, 364 bytes cmem[0]
ptxas info    : Function properties for _Z13helper_not_inlinedv
    48 bytes stack frame, 0 bytes spill stores, 0 bytes spill loads
ptxas info    : Compiling entry function 'kernel_gpu_integrator_shade_surface' for 'sm_86'
ptxas info    : Function properties for kernel_gpu_integrator_shade_surface
    1312 bytes stack frame, 208 bytes spill stores, 236 bytes spill loads
ptxas info    : Used 255 registers, 380 bytes cmem[0], 32 bytes cmem[2]
"""
HIP = """\
kernel.cpp:12:1: remark: Function Name: kernel_gpu_integrator_shade_surface [-Rpass-analysis=kernel-resource-usage]
   12 | ccl_gpu_kernel(GPU_KERNEL_BLOCK_NUM_THREADS, GPU_KERNEL_MAX_REGISTERS)
      | ^
kernel.cpp:12:1: remark:     SGPRs: 106 [-Rpass-analysis=kernel-resource-usage]
kernel.cpp:12:1: remark:     VGPRs: 128 [-Rpass-analysis=kernel-resource-usage]
kernel.cpp:12:1: remark:     AGPRs: 0 [-Rpass-analysis=kernel-resource-usage]
kernel.cpp:12:1: remark:     ScratchSize [bytes/lane]: 1540 [-Rpass-analysis=kernel-resource-usage]
kernel.cpp:12:1: remark:     Occupancy [waves/SIMD]: 8 [-Rpass-analysis=kernel-resource-usage]
kernel.cpp:12:1: remark:     SGPRs Spill: 0 [-Rpass-analysis=kernel-resource-usage]
kernel.cpp:12:1: remark:     VGPRs Spill: 310 [-Rpass-analysis=kernel-resource-usage]
kernel.cpp:12:1: remark:     LDS Size [bytes/block]: 0 [-Rpass-analysis=kernel-resource-usage]
kernel.cpp:40:1: remark: Function Name: kernel_gpu_integrator_reset [-Rpass-analysis=kernel-resource-usage]
kernel.cpp:40:1: remark:     SGPRs: 14 [-Rpass-analysis=kernel-resource-usage]
kernel.cpp:40:1: remark:     VGPRs: 4 [-Rpass-analysis=kernel-resource-usage]
kernel.cpp:40:1: remark:     ScratchSize [bytes/lane]: 0 [-Rpass-analysis=kernel-resource-usage]
kernel.cpp:40:1: remark:     Occupancy [waves/SIMD]: 16 [-Rpass-analysis=kernel-resource-usage]
kernel.cpp:40:1: remark:     SGPRs Spill: 0 [-Rpass-analysis=kernel-resource-usage]
kernel.cpp:40:1: remark:     VGPRs Spill: 0 [-Rpass-analysis=kernel-resource-usage]
"""


def test_ptxas_entries_get_their_registers_and_stack():
    found = {u.kernel: u for u in usage.parse_ptxas(PTXAS)}
    assert set(found) == {"kernel_gpu_integrator_reset", "kernel_gpu_integrator_shade_surface"}
    shade = found["kernel_gpu_integrator_shade_surface"]
    assert (shade.target, shade.registers, shade.stack, shade.spills) == \
        ("sm_86", "255", "1312", "208 / 236")
    assert found["kernel_gpu_integrator_reset"].stack == "0"


def test_hip_remarks_get_vgprs_sgprs_and_scratch():
    found = {u.kernel: u for u in usage.parse_hip(HIP, "gfx1030")}
    shade = found["kernel_gpu_integrator_shade_surface"]
    assert (shade.registers, shade.sgprs, shade.stack, shade.spills, shade.occupancy) == \
        ("128", "106", "1540", "310 / 0", "8")
    assert found["kernel_gpu_integrator_reset"].registers == "4"


def test_tsv_and_table_mark_what_changed(tmp_path):
    (tmp_path / "cuda-sm_86.log").write_text(PTXAS)
    (tmp_path / "hip-gfx1030.log").write_text(HIP)
    before = subprocess.run([sys.executable, str(SCRIPT), "tsv", str(tmp_path / "cuda-sm_86.log"),
                             str(tmp_path / "hip-gfx1030.log")], capture_output=True, text=True,
                            check=True).stdout
    (tmp_path / "before.tsv").write_text(before)
    (tmp_path / "after.tsv").write_text(before.replace("\t255\t", "\t254\t"))
    lines = before.splitlines()
    assert lines[0].split("\t") == usage.FIELDS and len(lines) == 5
    table = subprocess.run([sys.executable, str(SCRIPT), "table", str(tmp_path / "before.tsv"),
                            str(tmp_path / "after.tsv")], capture_output=True, text=True,
                           check=True).stdout.splitlines()
    shade = [l for l in table if "sm_86 | integrator_shade_surface" in l]
    assert shade == ["| sm_86 | integrator_shade_surface | 255 regs, 1312 B stack, spills 208 / "
                     "236 | **254 regs, 1312 B stack, spills 208 / 236** |"]
    # An unchanged kernel that is not asked for is left out; one asked for is shown.
    assert not [l for l in table if "integrator_reset" in l]
    assert [l for l in table if "gfx1030 | integrator_shade_surface" in l]


@pytest.mark.parametrize("args, words", [
    (["tsv", "{empty}"], ["no kernel resource usage"]),
    (["table", "{empty}", "{empty}"], ["not a resource-usage TSV"]),
    (["nothing"], ["usage:"]),
])
def test_bad_input_is_one_line_error(tmp_path, args, words):
    empty = tmp_path / "empty.log"
    empty.write_text("nvcc: nothing here\n")
    proc = subprocess.run([sys.executable, str(SCRIPT), *[a.format(empty=empty) for a in args]],
                          capture_output=True, text=True)
    assert proc.returncode == 1
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and all(w in lines[0] for w in words), proc.stderr


@pytest.mark.parametrize("env, words", [
    ({"LTAB_CUDA_ARCH": "86"}, ["LTAB_CUDA_ARCH must be sm_NN"]),
    ({"LTAB_GPU": "metal"}, ["LTAB_GPU must be cuda, hip"]),
])
def test_gpu_script_checks_its_settings_before_any_root(tmp_path, env, words):
    tree = tmp_path / "tree"
    for f in ("src/kernel/device/cuda/kernel.cu", "src/kernel/device/hip/kernel.cpp"):
        (tree / f).parent.mkdir(parents=True, exist_ok=True)
        (tree / f).write_text("")
    import os
    proc = subprocess.run([str(REPO / "scripts" / "upstream_gpu.sh"), str(tree),
                           str(tmp_path / "out")], capture_output=True, text=True, timeout=60,
                          env=dict(os.environ, LTAB_GPU_ROOT=str(tmp_path / "no-root"), **env))
    assert proc.returncode == 1
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and all(w in lines[0] for w in words), proc.stderr
    assert not (tmp_path / "no-root").exists()


def test_gpu_script_refuses_a_tree_without_the_kernels(tmp_path):
    proc = subprocess.run([str(REPO / "scripts" / "upstream_gpu.sh"), str(tmp_path),
                           str(tmp_path / "out")], capture_output=True, text=True, timeout=60)
    assert proc.returncode == 1
    assert "not a blender/cycles checkout" in proc.stderr
    assert len(proc.stderr.strip().splitlines()) == 1
