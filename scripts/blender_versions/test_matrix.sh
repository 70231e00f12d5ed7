#!/usr/bin/env bash
# `make test-versions`: the exporter's tests on every Blender version the add-on supports, each
# against that version's own Cycles (the `bpy` wheel): tests/test_versions.py (compat.py's rules
# and translations, the RNA dumps and the generated table), test_export.py, test_export_nodes.py,
# test_fidelity.py (the suite, the version's own scene, a file saved for EEVEE) and
# test_real_blends.py (public .blend files no one here wrote). 4.3.0 runs in `make test`'s main
# pytest; this runs the others of versions.txt (or those named).
#
#   scripts/blender_versions/test_matrix.sh [VERSION...] [-- PYTEST_ARGS...]
#
# Host versions use .venvs/bpy-VERSION and the project build; 5.2.3 (cp313) runs inside the
# trixie root (scripts/in_root.sh) with the venv scripts/blender_versions/venv.sh made there, the
# build read-only at /host-build and the patched binary from the relocatable bundle
# (`make bundle`), since the bookworm build's libraries are not in trixie.
set -euo pipefail
here=$(cd "$(dirname "$0")/../.." && pwd)
build=${LTAB_BUILD_DIR:-$here/build}
cache=${LTAB_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/light-tree-ab}
list=$here/scripts/blender_versions/versions.txt
die() { echo "test_matrix: $*" >&2; exit 1; }

versions=() pytest_args=()
while [ $# -gt 0 ]; do
  case $1 in --) shift; pytest_args=("$@"); break ;; *) versions+=("$1"); shift ;; esac
done
[ ${#versions[@]} -gt 0 ] || mapfile -t versions < <(awk '!/^#/ && NF {print $1}' "$list")
tests=(tests/test_versions.py tests/test_export.py tests/test_export_nodes.py tests/test_fidelity.py
       tests/test_real_blends.py)
real=$cache/real-blends
# fidelity.py's stock renders, reused on warm runs (the patched side is always rendered).
stock=${LTAB_STOCK_CACHE:-$cache/fidelity-stock}
mkdir -p "$real" "$stock"

status=0
for v in "${versions[@]}"; do
  read -r _ python where <<<"$(awk -v v="$v" '$1 == v' "$list")"
  [ -n "${where:-}" ] || die "unknown version '$v' (allowed: $(awk '!/^#/ && NF {print $1}' "$list" | xargs))"
  echo "test_matrix: Blender $v (bpy $v, Python $python, $where)" >&2
  venv=$("$here/scripts/blender_versions/venv.sh" "$v" | tail -n1)
  if [ "$where" = host ]; then
    (cd "$here" && LTAB_BUILD_DIR=$build LTAB_REAL_BLENDS=$real LTAB_STOCK_CACHE=$stock \
      "$venv/bin/python" -m pytest -q -p no:cacheprovider "${tests[@]}" "${pytest_args[@]}") || status=1
  else
    bundle=$build/bundle/cycles_bundle
    [ -x "$bundle/cycles" ] || die "no $bundle/cycles (run \`make bundle\`)"
    "$here/scripts/in_root.sh" trixie --ro-bind "$build" /host-build --ro-bind "$real" /real-blends \
      --bind "$stock" /stock-cache --env LTAB_STOCK_CACHE=/stock-cache \
      --env LTAB_BUILD_DIR=/host-build --env LTAB_CYCLES_BINARY=/host-build/bundle/cycles_bundle/cycles \
      --env LTAB_REAL_BLENDS=/real-blends -- \
      /bin/bash -c 'cd /project && exec "$@"' _ "/opt/ltab/bpy-$v/bin/python" -m pytest -q \
      -p no:cacheprovider "${tests[@]}" "${pytest_args[@]}" || status=1
  fi
done
exit $status
