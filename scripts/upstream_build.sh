#!/usr/bin/env bash
# Build a blender/cycles checkout's standalone `cycles` and its GoogleTests with Debian's
# libraries (CPU device only), then run every GoogleTest executable the tree's CMake defines.
#
#   scripts/upstream_build.sh TREE [BUILD_DIR]      (BUILD_DIR default: TREE/build, which the
#                                                    upstream .gitignore ignores: `build*/`)
#
# stdout: one line, a `cycles` to run from this machine (bin=$(scripts/upstream_build.sh TREE));
# progress and the test report go to stderr. Exit 1 if configure or build fails, if a GoogleTest
# does not build or fails, if a src/test/*_test.cpp that TREE adds or changes since
# upstream/BASE is not built at all, or if clang-format (where installed) with the project's
# .clang-format would change a line TREE changes since upstream/BASE.
#
# Where it builds. blender/cycles main needs OpenColorIO >= 2.2 (src/util/colorspace.cpp:
# ColorSpace::hasAlias, Config::getRoleColorSpace(name), CPUProcessor::apply(const ImageDesc&));
# bookworm has 2.1.2 and trixie 2.1.3, so on such a host the build runs in a Debian sid root
# (debootstrap --variant=minbase, made here once and cached outside the repository:
# $LTAB_UPSTREAM_ROOT, default ~/.cache/light-tree-ab/sid-build-root) with sid's -dev packages
# (OpenColorIO 2.5, OpenImageIO 3.1, GCC 16 when this was written; the versions are written to
# BUILD_DIR/ltab-versions.txt). TREE, BUILD_DIR and the ccache folder are bind-mounted into the
# root at their own paths, in a private mount namespace, so paths are the same inside and out.
# A binary built there links sid's glibc and libraries: stdout then names BUILD_DIR/ltab-cycles,
# which runs bin/cycles with the root's dynamic loader and libraries, from the host, on host
# paths. A host with OpenColorIO >= 2.2 builds on the host (stdout: BUILD_DIR/bin/cycles).
#
# Idempotent: the root is made once (its package list is stamped), a configured BUILD_DIR is
# re-used (re-configured when the flags change), ninja and ccache do the rest. Environment:
# LTAB_UPSTREAM_ENV=host|root (override the choice above), CMAKE_ARGS (extra CMake flags, split
# at spaces, after ours so that they win), LTAB_SKIP_DEPS=1 (host: do not apt-get), LTAB_CACHE
# (default ~/.cache/light-tree-ab; ccache in $LTAB_CACHE/ccache-upstream), GTEST_TIMEOUT
# (seconds per test executable, default 900), GTEST_FILTER (GoogleTest's own), DEBIAN_MIRROR,
# LTAB_UPSTREAM_GPU=1: also compile TREE's CUDA and HIP kernels without a GPU, with their
# resource usage, into BUILD_DIR/ltab-gpu (scripts/upstream_gpu.sh; LTAB_GPU, LTAB_CUDA_ARCH,
# LTAB_HIP_ARCH are its settings); a kernel that does not compile fails the build.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
prog=upstream_build
exec 3>&1 1>&2   # stdout is for the binary path only
die() { echo "$prog: $*" >&2; exit 1; }
# shellcheck source=upstream_root.sh
. "$here/scripts/upstream_root.sh"

[ $# -ge 1 ] && [ $# -le 2 ] || die "usage: scripts/upstream_build.sh TREE [BUILD_DIR]"
[ -d "$1" ] || die "TREE '$1' is not a directory (expected a blender/cycles checkout)"
tree=$(cd "$1" && pwd -P)
if [ ! -f "$tree/src/app/cycles_standalone.cpp" ] || [ ! -f "$tree/CMakeLists.txt" ]; then
  hint=''
  [ -d "$tree/intern/cycles" ] && hint=' (this is a Blender tree: scripts/build.sh builds those)'
  die "TREE '$tree' is not a blender/cycles checkout: no src/app/cycles_standalone.cpp$hint"
fi
case ${LTAB_UPSTREAM_ENV:-auto} in
  auto|host|root) ;;
  *) die "LTAB_UPSTREAM_ENV must be host, root or unset (auto), not '$LTAB_UPSTREAM_ENV'" ;;
esac
build=$(realpath -m "${2:-$tree/build}")   # made once the environment is known to work
cache=${LTAB_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/light-tree-ab}
export CCACHE_DIR=${CCACHE_DIR:-$cache/ccache-upstream}
mkdir -p "$CCACHE_DIR"
CCACHE_DIR=$(cd "$CCACHE_DIR" && pwd -P)

# What the build needs from Debian, on the host or in the root. Boost is not among them: main's
# CMake looks for it only with the legacy (VFX 2024) libraries. openimageio-tools: sid's
# OpenImageIO CMake config fails unless the tools it exports as targets (iconvert, ...) exist.
pkgs=(cmake ninja-build ccache g++ libopenimageio-dev openimageio-tools libopencolorio-dev
      libopenexr-dev libimath-dev libtbb-dev libpugixml-dev zlib1g-dev libzstd-dev libgtest-dev)

# --- Host or root: the host if its OpenColorIO is new enough for main. ---
ocio_version() {  # ocio_version SYSROOT: "MAJOR MINOR" of SYSROOT/usr/include's OpenColorIO, or ""
  local h=$1/usr/include/OpenColorIO/OpenColorABI.h
  [ -f "$h" ] || return 0
  awk '/#define OCIO_VERSION_MAJOR/ {ma=$3} /#define OCIO_VERSION_MINOR/ {mi=$3} END {if (ma != "") print ma, mi}' "$h"
}
ocio_ok() {  # ocio_ok SYSROOT: is that OpenColorIO >= 2.2?
  local major minor
  read -r major minor <<<"$(ocio_version "$1")"
  [ -n "$major" ] && { [ "$major" -gt 2 ] || { [ "$major" -eq 2 ] && [ "${minor:-0}" -ge 2 ]; }; }
}
env_kind=${LTAB_UPSTREAM_ENV:-auto}
if [ "$env_kind" = auto ]; then
  host_ocio=$(ocio_version "" | tr ' ' .)
  if ocio_ok ""; then
    env_kind=host
    echo "$prog: the host's OpenColorIO is ${host_ocio}: building on the host"
  else
    env_kind=root
    echo "$prog: the host's OpenColorIO is ${host_ocio:-not installed}, main needs >= 2.2: building in a Debian sid root"
  fi
fi

sysroot=''
if [ "$env_kind" = host ]; then
  if [ "${LTAB_SKIP_DEPS:-0}" != 1 ]; then
    missing=()
    for p in "${pkgs[@]}"; do
      dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
    done
    if [ ${#missing[@]} -gt 0 ]; then
      [ "$(id -u)" -eq 0 ] || die "missing Debian packages: ${missing[*]} (run as root, install them, or set LTAB_SKIP_DEPS=1)"
      echo "$prog: installing ${missing[*]}"
      apt-get update -q
      DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends "${missing[@]}"
    fi
  fi
  ocio_ok "" || die "the host's OpenColorIO is $(ocio_version "" | tr ' ' . || true), main needs >= 2.2 (unset LTAB_UPSTREAM_ENV to build in a sid root)"
else
  sysroot=${LTAB_UPSTREAM_ROOT:-$cache/sid-build-root}
  root_make "$sysroot" sid main "${pkgs[@]}"
  ocio_ok "$sysroot" || die "the root's OpenColorIO is $(ocio_version "$sysroot" | tr ' ' . || true), main needs >= 2.2"
fi

# run CMD...: CMD on the host, or in the root with TREE, BUILD_DIR and the ccache folder bind-
# mounted at their own paths (and a fresh /tmp), in a private mount namespace: nothing stays
# mounted on the host. The environment in the root is only what is passed here.
run() {
  local pass=(CCACHE_DIR="$CCACHE_DIR" CCACHE_BASEDIR="$tree" CCACHE_NOHASHDIR=1
              CCACHE_MAXSIZE="${CCACHE_MAXSIZE:-5G}")
  [ -z "${GTEST_FILTER:-}" ] || pass+=(GTEST_FILTER="$GTEST_FILTER")
  if [ -z "$sysroot" ]; then
    env "${pass[@]}" "$@"
    return
  fi
  local binds=("$tree")
  case $build/ in "$tree"/*) ;; *) binds+=("$build") ;; esac
  binds+=("$CCACHE_DIR")
  root_run "$sysroot" "${binds[@]}" -- "${pass[@]}" "$@"
}

# --- CMake helpers, generated into BUILD_DIR (written only when their text changes, so that an
# unchanged re-run does not make ninja re-run CMake). Paths in them are as CMake sees them. ---
mkdir -p "$build"
helpers=$build/ltab-cmake
mkdir -p "$helpers"
put() {  # put FILE: stdin into FILE if different
  local tmp
  tmp=$(mktemp)
  cat > "$tmp"
  if cmp -s "$tmp" "$1"; then rm -f "$tmp"; else mv "$tmp" "$1"; fi
}

# GoogleTests in the standalone repository: src/test/CMakeLists.txt calls Blender's
# blender_add_test_suite_executable() and remove_strict_flags(), which the standalone CMake does
# not define ("TODO(sergey): Make this to work with standalone repository"). Injected after
# project() (CMAKE_PROJECT_INCLUDE), before the tree's own macros, so a definition the tree adds
# later wins. Like Blender's with WITH_TESTS_SINGLE_BINARY=OFF: one executable per source file,
# cycles_<stem>_test in bin/tests/, linked to Debian's GoogleTest and its gtest_main.
put "$helpers/gtests.cmake" <<'EOF'
# Generated by scripts/upstream_build.sh (Light Tree A/B); see the comment there.
include_guard(GLOBAL)
set(LTAB_GTEST_LIST "${CMAKE_BINARY_DIR}/ltab-gtests.txt")
file(WRITE "${LTAB_GTEST_LIST}" "")

macro(remove_strict_flags)
  # The standalone build adds no strict (-Werror) flags to remove.
endmacro()

function(blender_add_test_suite_executable name sources includes includes_sys library_deps)
  set(common_sources ${ARGN})
  if(NOT TARGET GTest::gtest_main)
    find_package(GTest REQUIRED)
  endif()
  foreach(source ${sources})
    get_filename_component(_ext ${source} LAST_EXT)
    if(_ext MATCHES "^\\.h")
      continue()
    endif()
    get_filename_component(_test_name ${source} NAME_WE)
    if(NOT _test_name MATCHES "^${name}_")
      set(_test_name "${name}_${_test_name}")
    endif()
    string(REGEX REPLACE "_tests?$" "" _test_name ${_test_name})
    set(_target ${_test_name}_test)
    add_executable(${_target} ${source} ${common_sources})
    target_include_directories(${_target} PRIVATE ${includes})
    target_include_directories(${_target} SYSTEM PRIVATE ${includes_sys})
    target_link_libraries(${_target} PRIVATE ${library_deps} GTest::gtest GTest::gtest_main)
    set_target_properties(${_target} PROPERTIES
      RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin/tests")
    add_test(NAME ${_test_name} COMMAND ${_target})
    get_filename_component(_abs ${source} ABSOLUTE)
    file(RELATIVE_PATH _rel "${CMAKE_SOURCE_DIR}" "${_abs}")
    file(APPEND "${LTAB_GTEST_LIST}" "${_target}\t${_rel}\n")
  endforeach()
endfunction()
EOF

# OpenImageIO's CMake config, with every include directory it names that does not exist dropped:
# bookworm's names /usr/include/opencv4 (from libopencv-dev, which nothing else needs), and CMake
# refuses a target with a missing include directory. (bookworm's OpenColorIO config is broken
# too, installed in /usr/share/cmake with prefix "/", but bookworm's 2.1 is too old for main
# anyway, so no stand-in for it is made.)
oiio_flags=()
oiio_config=$(cd "${sysroot:-/}" && ls usr/lib/*/cmake/OpenImageIO/OpenImageIOConfig.cmake 2>/dev/null | head -1 || true)
if [ -n "$oiio_config" ]; then
  oiio_config=/$oiio_config
  mkdir -p "$helpers/OpenImageIO"
  put "$helpers/OpenImageIO/OpenImageIOConfig.cmake" <<EOF
# Generated by scripts/upstream_build.sh: $oiio_config without its non-existent include dirs.
include("$oiio_config")
foreach(_t OpenImageIO::OpenImageIO OpenImageIO::OpenImageIO_Util)
  if(TARGET \${_t})
    foreach(_p INTERFACE_INCLUDE_DIRECTORIES INTERFACE_SYSTEM_INCLUDE_DIRECTORIES)
      get_target_property(_dirs \${_t} \${_p})
      if(_dirs)
        set(_kept)
        foreach(_d IN LISTS _dirs)
          if(EXISTS "\${_d}")
            list(APPEND _kept "\${_d}")
          endif()
        endforeach()
        set_target_properties(\${_t} PROPERTIES \${_p} "\${_kept}")
      endif()
    endforeach()
  endif()
endforeach()
EOF
  put "$helpers/OpenImageIO/OpenImageIOConfigVersion.cmake" <<EOF
include("$(dirname "$oiio_config")/OpenImageIOConfigVersion.cmake")
EOF
  oiio_flags=(-DOpenImageIO_DIR="$helpers/OpenImageIO")
fi

# --- Configure (only when there is no build yet or the flags changed). ---
cmake_flags=(-G Ninja -DCMAKE_BUILD_TYPE=Release
  # The precompiled libraries are git submodules from projects.blender.org (no network here);
  # with this ON and lib/linux_x64 present but empty, CMake would also ignore the system paths.
  -DWITH_LIBS_PRECOMPILED=OFF
  -DWITH_CYCLES_NATIVE_ONLY=ON -DWITH_CYCLES_STANDALONE_GUI=OFF -DWITH_CYCLES_PUGIXML=ON
  -DWITH_GTESTS=ON -DCMAKE_PROJECT_INCLUDE="$helpers/gtests.cmake"
  -DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache
  "${oiio_flags[@]}")
for opt in WITH_CYCLES_ALEMBIC WITH_CYCLES_EMBREE WITH_CYCLES_OPENIMAGEDENOISE \
           WITH_CYCLES_OPENSUBDIV WITH_CYCLES_OPENVDB WITH_CYCLES_NANOVDB WITH_CYCLES_OSL \
           WITH_CYCLES_USD WITH_CYCLES_HYDRA_RENDER_DELEGATE WITH_CYCLES_PATH_GUIDING \
           WITH_CYCLES_LOGGING WITH_CYCLES_DEVICE_CUDA WITH_CYCLES_DEVICE_OPTIX \
           WITH_CYCLES_CUDA_BINARIES WITH_CYCLES_DEVICE_HIP WITH_CYCLES_DEVICE_HIPRT \
           WITH_CYCLES_HIP_BINARIES WITH_CYCLES_DEVICE_ONEAPI WITH_CYCLES_ONEAPI_BINARIES \
           WITH_CYCLES_DEVICE_METAL; do
  cmake_flags+=("-D$opt=OFF")
done
read -ra extra_flags <<<"${CMAKE_ARGS:-}"
cmake_flags+=("${extra_flags[@]}")
flags_key=$(printf '%s\n' "$tree" "env=$env_kind" "${cmake_flags[@]}")

# A build folder belongs to one source tree (CMake refuses another); say so plainly.
configured_src=$(sed -n 's/^CMAKE_HOME_DIRECTORY:INTERNAL=//p' "$build/CMakeCache.txt" 2>/dev/null || true)
[ -z "$configured_src" ] || [ "$configured_src" = "$tree" ] ||
  die "BUILD_DIR $build is configured for another source tree ($configured_src); pass another BUILD_DIR or remove it"
configured=$(cat "$build/.ltab-cmake-flags" 2>/dev/null || true)
if [ -n "$configured" ] && [ "$configured" != "$flags_key" ] &&
   [ "$(sed -n 2p "$build/.ltab-cmake-flags")" != "env=$env_kind" ]; then
  # Host and root compilers differ: CMake cannot switch compilers in a configured folder.
  echo "$prog: $build was configured for the other environment; configuring afresh"
  rm -rf "$build/CMakeCache.txt" "$build/CMakeFiles"
fi
if [ ! -f "$build/build.ninja" ] || [ "$configured" != "$flags_key" ]; then
  echo "$prog: configuring $tree in $build${CMAKE_ARGS:+ (CMAKE_ARGS: $CMAKE_ARGS)}"
  rm -f "$build/.ltab-cmake-flags"
  run cmake -S "$tree" -B "$build" "${cmake_flags[@]}" > "$build/ltab-configure.log" 2>&1 ||
    { tail -40 "$build/ltab-configure.log"; die "cmake configure failed (log: $build/ltab-configure.log)"; }
  printf '%s' "$flags_key" > "$build/.ltab-cmake-flags"
fi
# What was built with what: the compiler and the libraries' Debian versions.
{
  echo "environment: $env_kind${sysroot:+ ($sysroot)}"
  run /bin/sh -c 'c++ --version | head -1; dpkg-query -W -f="\${Package} \${Version}\n" "$@"' _ "${pkgs[@]}" 2>/dev/null || true
} > "$build/ltab-versions.txt"

# --- Build: the binary first (a failure there stops everything), then every test target. ---
echo "$prog: ninja cycles"
run ninja -C "$build" cycles || die "building cycles failed (ninja -C $build cycles)"
bin=$build/bin/cycles
[ -x "$bin" ] || die "$bin was not produced"

# The list is (re)written by every CMake run, including one that ninja started just now.
list=$build/ltab-gtests.txt
[ -f "$list" ] || die "$list is missing: the GoogleTest helper was not used (re-run after rm $build/.ltab-cmake-flags)"
mapfile -t targets < <(cut -f1 "$list")
mapfile -t sources < <(cut -f2 "$list")
[ ${#targets[@]} -gt 0 ] || die "the tree defines no GoogleTest executables (src/test/CMakeLists.txt SRC is empty?)"

# The series' own tests must be among them: a test source TREE adds or changes against
# upstream/BASE (committed or not) that is not built is an error, not a silent skip.
base=$(sed -n 's/^commit=//p' "${UPSTREAM_BASE:-${UPSTREAM_DIR:-$here/upstream}/BASE}" 2>/dev/null || true)
if [ -n "$base" ] && git -C "$tree" cat-file -e "$base^{commit}" 2>/dev/null; then
  mapfile -t changed < <({ git -C "$tree" diff --name-only --diff-filter=AMR "$base" -- src/test;
                           git -C "$tree" ls-files --others --exclude-standard -- src/test; } |
                         grep -E '_tests?\.(cc|cpp)$' | sort -u)
  for f in "${changed[@]}"; do
    printf '%s\n' "${sources[@]}" | grep -qxF "$f" ||
      die "$f is added or changed since upstream/BASE but is not built: add it to SRC in src/test/CMakeLists.txt"
  done
  [ ${#changed[@]} -eq 0 ] || echo "$prog: tests TREE adds or changes since upstream/BASE: ${changed[*]}"
else
  echo "$prog: note: TREE does not contain upstream/BASE's commit; the check for the series' tests is skipped"
fi
# Test sources the tree's CMake leaves out (e.g. the AVX2 ones with WITH_CYCLES_NATIVE_ONLY).
for f in "$tree"/src/test/*_test.cpp; do
  rel=${f#"$tree"/}
  printf '%s\n' "${sources[@]}" | grep -qxF "$rel" || echo "$prog: note: $rel is not built by this configuration"
done

echo "$prog: ninja ${#targets[@]} GoogleTest executables"
build_failed=()
if ! run ninja -C "$build" -k 0 "${targets[@]}"; then
  for t in "${targets[@]}"; do
    # ninja -k 0 built what it could; a target whose executable is missing or out of date did
    # not build.
    if [ ! -x "$build/bin/tests/$t" ] ||
       [ -n "$(run ninja -C "$build" -n "$t" 2>/dev/null | grep -v '^ninja: ' | grep -m1 . || true)" ]; then
      build_failed+=("$t")
    fi
  done
  [ ${#build_failed[@]} -gt 0 ] || die "ninja failed on the GoogleTests but every executable is there (see above)"
fi

# --- Run every test executable that built; logs in BUILD_DIR/ltab-gtests/. ---
logs=$build/ltab-gtests
rm -rf "$logs"
mkdir -p "$logs"
failed=() passed=0
for t in "${targets[@]}"; do
  printf '%s\n' "${build_failed[@]}" | grep -qxF "$t" && continue
  log=$logs/$t.log
  rc=0
  run /bin/sh -c 'cd "$1" && exec timeout "$2" "$3"' _ "$build" "${GTEST_TIMEOUT:-900}" \
    "$build/bin/tests/$t" > "$log" 2>&1 || rc=$?
  n=$(sed -n 's/^\[==========\] \([0-9]*\) tests\{0,1\} from .* ran\..*/\1/p' "$log" | tail -1)
  if [ $rc -eq 0 ] && [ -n "$n" ]; then
    printf '  PASS  %-45s %s tests\n' "$t" "$n"
    passed=$((passed + 1))
  else
    why=$(sed -n 's/^\[  FAILED  \] \([A-Za-z0-9_./]*\)\(, .*\)\{0,1\}$/\1/p' "$log" | sort -u | tr '\n' ' ')
    [ $rc -eq 124 ] && why="timed out after ${GTEST_TIMEOUT:-900} s"
    [ -n "$why" ] || why="exit status $rc, no test summary (crash?)"
    printf '  FAIL  %-45s %s (log: %s)\n' "$t" "$why" "$log"
    failed+=("$t")
  fi
done
for t in "${build_failed[@]}"; do printf '  FAIL  %-45s did not build\n' "$t"; done

# --- What to run from here: the binary itself, or (root build) a launcher that runs it with
# the root's dynamic loader and libraries; the glibc it was linked against is the root's. ---
out=$bin
if [ -n "$sysroot" ]; then
  loader=$(cd "$sysroot" && ls usr/lib/x86_64-linux-gnu/ld-linux-x86-64.so.2 lib64/ld-linux-x86-64.so.2 2>/dev/null | head -1 || true)
  [ -n "$loader" ] || die "no ld-linux-x86-64.so.2 in $sysroot"
  libdirs=$sysroot/usr/lib/x86_64-linux-gnu:$sysroot/lib/x86_64-linux-gnu:$sysroot/usr/lib
  out=$build/ltab-cycles
  put "$out" <<EOF
#!/bin/sh
# Generated by scripts/upstream_build.sh: $bin, built in $sysroot, run with that root's
# dynamic loader and libraries (a glibc newer than the host's).
exec "$sysroot/$loader" --library-path "$libdirs" "$bin" "\$@"
EOF
  chmod +x "$out"
  "$out" --version > /dev/null 2>&1 || die "$out does not run here (try: $out --version)"
fi

# --- The style of what TREE changes since upstream/BASE: clang-format (the host's) with the
# project's .clang-format, upstream's settings restated, on the changed lines only. ---
style_failed=''
base_commit=$(sed -n 's/^commit=//p' "$here/upstream/BASE")
if ! command -v clang-format > /dev/null; then
  echo "$prog: clang-format is not installed: the style of the changes was not checked"
elif git -C "$tree" cat-file -e "$base_commit^{commit}" 2> /dev/null; then
  style=$(cd "$tree" && git clang-format --binary clang-format --style "file:$here/.clang-format" \
            --diff "$base_commit" -- 2>&1 || true)
  if printf '%s\n' "$style" | grep -q '^diff --git'; then
    printf '%s\n' "$style"
    style_failed="clang-format would change the lines above"
  else
    echo "$prog: style: clang-format leaves every line changed since $base_commit as it is"
  fi
fi

# --- The GPU kernels, compiled only (no GPU here). ---
gpu_note=''
if [ "${LTAB_UPSTREAM_GPU:-0}" = 1 ]; then
  "$here/scripts/upstream_gpu.sh" "$tree" "$build/ltab-gpu" || die "the GPU kernels did not compile (scripts/upstream_gpu.sh)"
  gpu_note="; CUDA and HIP kernels compiled ($build/ltab-gpu/resource-usage.tsv)"
fi

total=${#targets[@]}
[ -z "$style_failed" ] || die "$style_failed (.clang-format: upstream's settings)"
if [ ${#failed[@]} -gt 0 ] || [ ${#build_failed[@]} -gt 0 ]; then
  all_failed=("${failed[@]}" "${build_failed[@]}")
  die "${#all_failed[@]} of $total GoogleTest executables failed: ${all_failed[*]}"
fi
echo "$prog: OK: $out; $passed of $total GoogleTest executables pass$gpu_note"
echo "$out" >&3
