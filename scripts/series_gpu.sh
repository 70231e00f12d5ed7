#!/usr/bin/env bash
# Compile a Blender 4.3.2 tree's Cycles CUDA and HIP kernels without a GPU (the patched tree of
# `make build` by default), with the compilers' resource usage of every kernel.
#
#   scripts/series_gpu.sh [TREE [OUT_DIR]]
#       TREE     a Blender source tree (intern/cycles/kernel/...), default build/src/patched
#                (the base with cycles_patch/series applied; build/src/unpatched is the base)
#       OUT_DIR  default build/gpu/<basename of TREE>
#
# The same Debian trixie root as scripts/upstream_gpu.sh ($LTAB_GPU_ROOT, default
# ~/.cache/light-tree-ab/gpu-root: nvidia-cuda-toolkit 12.4 from trixie's non-free, its host
# compiler g++-13, hipcc 5.7.1), made once by scripts/upstream_root.sh. The commands are those
# of 4.3.2's intern/cycles/kernel/CMakeLists.txt (CYCLES_CUDA_KERNEL_ADD, CYCLES_HIP_KERNEL_ADD;
# CUDA_NVCC_FLAGS and HIP_HIPCC_FLAGS empty, no NanoVDB, not WIN32), restated here:
#   OUT_DIR/kernel_$arch.cubin   nvcc --cubin -arch=$LTAB_CUDA_ARCH (default sm_86), plus
#                                --ptxas-options=-v (what WITH_CYCLES_DEBUG adds): registers,
#                                stack frame and spills of each kernel in OUT_DIR/cuda-$arch.log;
#   OUT_DIR/kernel_$arch.fatbin  hipcc --genco --offload-arch=$LTAB_HIP_ARCH (default gfx1030),
#                                plus -Rpass-analysis=kernel-resource-usage (OUT_DIR/hip-$arch.log);
#   OUT_DIR/resource-usage.tsv   the compilers of this run, one line per kernel
#                                (scripts/upstream_gpu_usage.py).
# The kernels are built with the series' defaults, which is all a GPU build has: the extended
# traversal (light_tree_sample<..., true> and the rest, behind KernelIntegrator's
# light_tree_extended at run time) is a template instantiated in the same kernel, so it is
# compiled too. ptxas warns "Stack size for entry function ... cannot be statically determined"
# where a kernel holds a call cycle (recursion); the script fails if the CUDA log has that line.
# LTAB_GPU=cuda or hip compiles only that one; LTAB_GPU_DEFINES adds -D flags to both (e.g.
# "-D WITH_CYCLES_LIGHT_SELECTION_ORACLE" for the oracle build's kernel). Exit 1 if a compiler
# fails (its log's last lines are printed).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
prog=series_gpu
die() { echo "$prog: $*" >&2; exit 1; }
# shellcheck source=upstream_root.sh
. "$here/scripts/upstream_root.sh"

[ $# -le 2 ] || die "usage: scripts/series_gpu.sh [TREE [OUT_DIR]]"
tree_arg=${1:-$here/build/src/patched}
kernel_dir=$tree_arg/intern/cycles/kernel
[ -f "$kernel_dir/device/cuda/kernel.cu" ] && [ -f "$kernel_dir/device/hip/kernel.cpp" ] ||
  die "TREE '$tree_arg' is not a Blender source tree: no intern/cycles/kernel/device/cuda/kernel.cu and .../hip/kernel.cpp (run make build first)"
tree=$(cd "$tree_arg" && pwd -P)
kernel_dir=$tree/intern/cycles/kernel
out_arg=${2:-$here/build/gpu/$(basename "$tree")}
mkdir -p "$out_arg"
out=$(cd "$out_arg" && pwd -P)
read -ra defines <<<"${LTAB_GPU_DEFINES:-}"
for d in "${defines[@]}"; do
  [[ $d == -D || $d =~ ^(-D)?[A-Z_][A-Z0-9_]*(=[A-Za-z0-9_]*)?$ ]] ||
    die "LTAB_GPU_DEFINES takes -D NAME[=VALUE] flags only, not '$d'"
done

# shellcheck source=gpu_common.sh
. "$here/scripts/gpu_common.sh"

logs=()
for kind in "${which[@]}"; do
  case $kind in
    cuda)
      log=$out/cuda-$cuda_arch.log
      compile "nvcc -arch=$cuda_arch" "$log" \
        nvcc -arch="$cuda_arch" --cubin "$kernel_dir/device/cuda/kernel.cu" \
        -D CCL_NAMESPACE_BEGIN= -D CCL_NAMESPACE_END= -D NVCC -m 64 \
        -I "$kernel_dir/.." -I "$kernel_dir/device/cuda" --use_fast_math \
        -o "$out/kernel_$cuda_arch.cubin" -Wno-deprecated-gpu-targets -std=c++17 \
        --ptxas-options=-v "${defines[@]}"
      logs+=("$log")
      if grep -q "cannot be statically determined" "$log"; then
        grep "cannot be statically determined" "$log" | head -5 >&2
        die "a CUDA kernel's stack size cannot be determined (a call cycle; log: $log)"
      fi ;;
    hip)
      log=$out/hip-$hip_arch.log
      compile "hipcc --offload-arch=$hip_arch" "$log" \
        hipcc --offload-arch="$hip_arch" --genco "$kernel_dir/device/hip/kernel.cpp" \
        -D CCL_NAMESPACE_BEGIN= -D CCL_NAMESPACE_END= -D HIPCC \
        -I "$kernel_dir/.." -I "$kernel_dir/device/hip" \
        -Wno-parentheses-equality -Wno-unused-value -ffast-math \
        -o "$out/kernel_$hip_arch.fatbin" -Rpass-analysis=kernel-resource-usage "${defines[@]}"
      logs+=("$log") ;;
  esac
done

python3 "$here/scripts/upstream_gpu_usage.py" tsv "${logs[@]}" > "$out/resource-usage.tsv" ||
  die "could not read the resource usage from ${logs[*]}"
echo "$prog: OK: $(($(wc -l < "$out/resource-usage.tsv") - 1)) kernels in $out/resource-usage.tsv (a header line and one per kernel and compiler)"
