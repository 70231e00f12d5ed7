# Sourced by scripts/series_gpu.sh and scripts/upstream_gpu.sh, once `prog`, `here`, `die`, the
# root functions of upstream_root.sh, `tree` and `out` are set: what the two GPU compiles share.
# The architectures (LTAB_CUDA_ARCH, default sm_86; LTAB_HIP_ARCH, default gfx1030) and which
# compilers run (LTAB_GPU: cuda, hip or unset for both), checked; the Debian trixie root with
# nvidia-cuda-toolkit 12.4 (non-free; its host compiler g++-13) and hipcc 5.7.1 ($LTAB_GPU_ROOT,
# default ~/.cache/light-tree-ab/gpu-root, made once); the compilers' versions in
# OUT_DIR/versions.txt; and compile(), which runs one compiler in the root.
cuda_arch=${LTAB_CUDA_ARCH:-sm_86}
hip_arch=${LTAB_HIP_ARCH:-gfx1030}
[[ $cuda_arch =~ ^sm_[0-9]+$ ]] || die "LTAB_CUDA_ARCH must be sm_NN, not '$cuda_arch'"
[[ $hip_arch =~ ^gfx[0-9a-f]+$ ]] || die "LTAB_HIP_ARCH must be gfxNNNN, not '$hip_arch'"
case ${LTAB_GPU:-cuda,hip} in
  cuda) which=(cuda) ;;
  hip) which=(hip) ;;
  cuda,hip|hip,cuda) which=(cuda hip) ;;
  *) die "LTAB_GPU must be cuda, hip or unset (both), not '$LTAB_GPU'" ;;
esac

cache=${LTAB_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/light-tree-ab}
root=${LTAB_GPU_ROOT:-$cache/gpu-root}
root_make "$root" trixie main,contrib,non-free nvidia-cuda-toolkit g++-13 hipcc

binds=("$tree")
case $out/ in "$tree"/*) ;; *) binds+=("$out") ;; esac
root_run "$root" "${binds[@]}" -- /bin/sh -c \
  'nvcc --version | tail -2 | head -1; hipcc --version 2>/dev/null | head -2' > "$out/versions.txt" 2>&1 || true

compile() {  # compile NAME LOG CMD...: CMD in the root, its output in LOG
  local name=$1 log=$2
  shift 2
  echo "$prog: $name ($(basename "$log"))"
  local start=$SECONDS
  if ! root_run "$root" "${binds[@]}" -- HIP_PLATFORM=amd "$@" > "$log" 2>&1; then
    tail -20 "$log" >&2
    die "$name failed after $((SECONDS - start)) s (log: $log)"
  fi
  echo "$prog: $name took $((SECONDS - start)) s"
}
