#!/usr/bin/env bash
# Compile a blender/cycles checkout's CUDA and HIP kernels without a GPU, with the compilers'
# resource usage of every kernel. scripts/upstream_build.sh calls it when LTAB_UPSTREAM_GPU=1.
#
#   scripts/upstream_gpu.sh TREE OUT_DIR
#
# In a Debian trixie root (debootstrap, made here once and cached outside the repository:
# $LTAB_GPU_ROOT, default ~/.cache/light-tree-ab/gpu-root) with nvidia-cuda-toolkit 12.4 (trixie's
# non-free; host compiler g++-13, the newest it accepts) and hipcc 5.7.1 (clang 17), the kernels are
# compiled as src/kernel/device/cuda/CMakeLists.txt and src/kernel/device/hip/CMakeLists.txt do
# (the flags restated below, without WITH_NANOVDB: no NanoVDB headers here), one binary each:
#   OUT_DIR/kernel_$arch.cubin   nvcc --cubin -arch=$LTAB_CUDA_ARCH (default sm_86), with
#                                --ptxas-options=-v (what WITH_CYCLES_DEBUG adds, without its
#                                -D WITH_CYCLES_DEBUG): registers, stack frame and spills of
#                                each kernel in OUT_DIR/cuda-$arch.log;
#   OUT_DIR/kernel_$arch.fatbin  hipcc --genco --offload-arch=$LTAB_HIP_ARCH (default gfx1030),
#                                with -Rpass-analysis=kernel-resource-usage: SGPRs, VGPRs,
#                                scratch and spills of each kernel in OUT_DIR/hip-$arch.log;
#   OUT_DIR/resource-usage.tsv   both, one line per kernel (scripts/upstream_gpu_usage.py).
# The main CMake's own HIP check wants HIP >= 6.0 (src/cmake/external_libs.cmake), so it is not
# used: this is the command it would run, on 5.7.1. Exit 1 if either compiler fails (its log's
# last lines are printed). LTAB_GPU=cuda or hip compiles only that one.
#
# The kernels include only src/kernel/ and src/util/ (as `nvcc -M` lists them). A TREE whose
# two folders are committed and equal, by their git tree ids, to those of an earlier compile
# reuses that compile's logs ($LTAB_CACHE/gpu-kernels/, default ~/.cache/light-tree-ab/): the
# compilers would get the same sources. LTAB_GPU_REUSE=0 compiles anyway.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
prog=upstream_gpu
die() { echo "$prog: $*" >&2; exit 1; }
# shellcheck source=upstream_root.sh
. "$here/scripts/upstream_root.sh"

[ $# -eq 2 ] || die "usage: scripts/upstream_gpu.sh TREE OUT_DIR"
[ -f "$1/src/kernel/device/cuda/kernel.cu" ] && [ -f "$1/src/kernel/device/hip/kernel.cpp" ] ||
  die "TREE '$1' is not a blender/cycles checkout: no src/kernel/device/cuda/kernel.cu and src/kernel/device/hip/kernel.cpp"
tree=$(cd "$1" && pwd -P)
mkdir -p "$2"
out=$(cd "$2" && pwd -P)
# shellcheck source=gpu_common.sh
. "$here/scripts/gpu_common.sh"

# The sources' key: the git tree ids of src/kernel and src/util, if both are committed as they are.
key=''
if [ -z "$(git -C "$tree" status --porcelain -- src/kernel src/util 2>/dev/null)" ]; then
  key=$(git -C "$tree" rev-parse HEAD:src/kernel HEAD:src/util 2>/dev/null | cut -c1-12 | paste -sd- || true)
fi
reuse=$cache/gpu-kernels

# The flags of CYCLES_CUDA_KERNEL_ADD and cuda_add_common_flags() (CUDA_NVCC_FLAGS empty, no
# CUDA_HOST_COMPILER), and of CYCLES_HIP_KERNEL_ADD (HIP_HIPCC_FLAGS empty, not WIN32).
src=$tree/src/kernel/device
for kind in "${which[@]}"; do
  case $kind in cuda) log=cuda-$cuda_arch.log ;; hip) log=hip-$hip_arch.log ;; esac
  if [ -n "$key" ] && [ "${LTAB_GPU_REUSE:-1}" = 1 ] && [ -s "$reuse/$key/$log" ]; then
    cp "$reuse/$key/$log" "$out/$log"
    echo "$prog: $log: src/kernel and src/util are those of an earlier compile ($key): its log reused"
    continue
  fi
  case $kind in
    cuda)
      compile "nvcc -arch=$cuda_arch" "$out/cuda-$cuda_arch.log" \
        nvcc -arch="$cuda_arch" --cubin "$src/cuda/kernel.cu" \
        -D CCL_NAMESPACE_BEGIN= -D CCL_NAMESPACE_END= -D NVCC \
        -D _ALLOW_COMPILER_AND_STL_VERSION_MISMATCH -m 64 -I "$tree/src" \
        -o "$out/kernel_$cuda_arch.cubin" \
        -std=c++17 --use_fast_math -Wno-deprecated-gpu-targets --ptxas-options=-v ;;
    hip)
      compile "hipcc --offload-arch=$hip_arch" "$out/hip-$hip_arch.log" \
        hipcc --offload-arch="$hip_arch" --genco "$src/hip/kernel.cpp" \
        -D CCL_NAMESPACE_BEGIN= -D CCL_NAMESPACE_END= -D HIPCC -I "$tree/src" \
        -Wno-parentheses-equality -Wno-unused-value -ffast-math -std=c++17 \
        -o "$out/kernel_$hip_arch.fatbin" -Rpass-analysis=kernel-resource-usage ;;
  esac
  if [ -n "$key" ]; then
    mkdir -p "$reuse/$key"
    cp "$out/$log" "$reuse/$key/$log"
  fi
done

logs=()
for kind in "${which[@]}"; do
  case $kind in cuda) logs+=("$out/cuda-$cuda_arch.log") ;; hip) logs+=("$out/hip-$hip_arch.log") ;; esac
done
python3 "$here/scripts/upstream_gpu_usage.py" tsv "${logs[@]}" > "$out/resource-usage.tsv" ||
  die "could not read the resource usage from ${logs[*]}"
echo "$prog: OK: $(wc -l < "$out/resource-usage.tsv") kernels in $out/resource-usage.tsv"
