#!/usr/bin/env bash
# Build the standalone CPU Cycles from one pinned base source, with the same flags:
#   build/unpatched/bin/cycles   the control (bit-identity, overhead)
#   build/patched/bin/cycles     the base with cycles_patch/series applied (+ its GoogleTests)
#   build/oracle/bin/cycles      the same tree with WITH_CYCLES_LIGHT_SELECTION_ORACLE (measurement)
# Idempotent: source trees are re-made only when BASE or the series changed; ninja + ccache do
# the rest. Environment: CYCLES_BASE_SOURCE (own Blender v4.3.2 tree), BUILD_DIR (default build),
# LTAB_CACHE (tarball/ccache cache), LTAB_SKIP_DEPS=1 (do not apt-get), CMAKE_ARGS (extra CMake
# flags for all builds, split at spaces, e.g. CMAKE_ARGS=-DPYTHON_VERSION=3.13 on trixie).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=${BUILD_DIR:-$here/build}
cache=${LTAB_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/light-tree-ab}
mkdir -p "$build/src" "$cache"

[ "${LTAB_SKIP_DEPS:-0}" = 1 ] || "$here/scripts/install_deps.sh"

# 1. Pristine base tree, re-made when BASE or CYCLES_BASE_SOURCE changes.
base_key=$(cat "$here/cycles_patch/BASE"; echo "user=${CYCLES_BASE_SOURCE:-}")
if [ ! -f "$build/src/unpatched/.ltab-base" ] || [ "$(cat "$build/src/unpatched/.ltab-base")" != "$base_key" ]; then
  "$here/scripts/get_source.sh" "$build/src/unpatched"
  printf '%s' "$base_key" > "$build/src/unpatched/.ltab-base"
  rm -f "$build/src/patched/.ltab-series"
fi

# 2. Patched tree: a copy of the base with the series applied, re-made when the series changes.
series_key=$(cd "$here/cycles_patch" && cat BASE series $(grep -v '^\s*#' series) | sha256sum | cut -d' ' -f1)
if [ ! -f "$build/src/patched/.ltab-series" ] || [ "$(cat "$build/src/patched/.ltab-series")" != "$series_key" ]; then
  "$here/scripts/apply_series.sh" "$build/src/unpatched" "$build/src/patched"
  printf '%s' "$series_key" > "$build/src/patched/.ltab-series"
fi

# 3. Configure and build both with identical flags.
cmake_flags=(-G Ninja -DCMAKE_BUILD_TYPE=Release
  -DWITH_BLENDER=OFF -DWITH_CYCLES_STANDALONE=ON -DWITH_CYCLES_STANDALONE_GUI=OFF
  -DWITH_CYCLES_NATIVE_ONLY=ON -DWITH_COMPILER_CCACHE=ON -DWITH_PYTHON=ON
  -DWITH_GTESTS=ON -DWITH_CYCLES_LOGGING=ON -DWITH_TESTS_SINGLE_BINARY=OFF -DWITH_BUILDINFO=OFF)
for opt in WITH_CYCLES_EMBREE WITH_CYCLES_OSL WITH_CYCLES_PATH_GUIDING WITH_CYCLES_DEVICE_CUDA \
           WITH_CYCLES_DEVICE_OPTIX WITH_CYCLES_DEVICE_HIP WITH_CYCLES_DEVICE_HIPRT \
           WITH_CYCLES_DEVICE_METAL WITH_CYCLES_DEVICE_ONEAPI WITH_CYCLES_CUDA_BINARIES \
           WITH_CYCLES_HIP_BINARIES WITH_CYCLES_ONEAPI_BINARIES WITH_OPENIMAGEDENOISE WITH_OPENVDB \
           WITH_NANOVDB WITH_OPENSUBDIV WITH_ALEMBIC WITH_USD WITH_MATERIALX \
           WITH_CYCLES_HYDRA_RENDER_DELEGATE WITH_OPENCOLORIO WITH_AUDASPACE WITH_OPENAL \
           WITH_SDL WITH_JACK WITH_PULSEAUDIO WITH_CODEC_FFMPEG WITH_CODEC_SNDFILE WITH_FFTW3 \
           WITH_GHOST_X11 WITH_GHOST_WAYLAND WITH_GHOST_SDL WITH_INPUT_NDOF WITH_X11_XINPUT \
           WITH_X11_XF86VMODE WITH_X11_XFIXES WITH_XR_OPENXR WITH_OPENGL_BACKEND \
           WITH_VULKAN_BACKEND WITH_IMAGE_OPENJPEG WITH_IMAGE_WEBP WITH_IMAGE_CINEON \
           WITH_HARU WITH_POTRACE WITH_PUGIXML_STATIC; do
  cmake_flags+=("-D$opt=OFF")
done

# Extra flags from the user, after ours so that they win; a change re-configures (the stamp).
read -ra extra_flags <<<"${CMAKE_ARGS:-}"
default_key=$(printf '%s\n' "${cmake_flags[@]}")
cmake_flags+=("${extra_flags[@]}")
flags_key=$(printf '%s\n' "${cmake_flags[@]}")

series_tests() {
  (cd "$here/cycles_patch" && grep -v '^\s*#' series | xargs cat) |
    sed -n 's#^+++ b/intern/cycles/test/\([a-z0-9_]*_test\)\.cpp$#cycles_\1#p' | sort -u
}

export CCACHE_DIR=${CCACHE_DIR:-$cache/ccache}
# Relative paths in the cache key: files the series leaves alone hit the cache across both trees.
export CCACHE_BASEDIR=$build/src CCACHE_NOHASHDIR=1 CCACHE_MAXSIZE=${CCACHE_MAXSIZE:-5G}

# build/oracle: the patched tree with the oracle light selection compiled in (a measurement-only
# kernel, `light_selection_oracle`); only the kernel and light.cpp differ, the rest hits the cache.
for variant in unpatched patched oracle; do
  bdir=$build/$variant
  src=$build/src/$variant
  flags=("${cmake_flags[@]}")
  key=$flags_key
  if [ $variant = oracle ]; then
    src=$build/src/patched
    flags+=(-DWITH_CYCLES_LIGHT_SELECTION_ORACLE=ON)
    key="$flags_key"$'\n'-DWITH_CYCLES_LIGHT_SELECTION_ORACLE=ON
  fi
  targets=(cycles)
  # The series' own GoogleTests: every intern/cycles/test/*_test.cpp a patch adds is one
  # executable bin/tests/cycles_<name>_test (WITH_TESTS_SINGLE_BINARY=OFF).
  [ $variant = patched ] && targets+=($(series_tests | sed 's#^#bin/tests/#'))
  # A build configured before the stamp existed was configured with the default flags.
  configured=$(cat "$bdir/.ltab-cmake-flags" 2>/dev/null || printf '%s' "$default_key")
  if [ ! -f "$bdir/build.ninja" ] || [ "$configured" != "$key" ]; then
    echo "build: configuring $variant${CMAKE_ARGS:+ (CMAKE_ARGS: $CMAKE_ARGS)}"
    mkdir -p "$bdir"
    cmake -S "$src" -B "$bdir" "${flags[@]}" > "$bdir.configure.log" 2>&1 ||
      { tail -40 "$bdir.configure.log" >&2; echo "build: cmake configure of $variant failed (log: $bdir.configure.log)" >&2; exit 1; }
    printf '%s' "$key" > "$bdir/.ltab-cmake-flags"
  fi
  echo "build: ninja ${targets[*]} ($variant)"
  ninja -C "$bdir" "${targets[@]}"
  [ -x "$bdir/bin/cycles" ] || { echo "build: $bdir/bin/cycles was not produced" >&2; exit 1; }
done
series_tests > "$build/patched/series-tests.txt"
echo "build: OK  $build/patched/bin/cycles  $build/unpatched/bin/cycles  $build/oracle/bin/cycles"
