#!/usr/bin/env bash
# `make test-blender`: the real-Blender tests (scripts/test_blender/) with the root's pytest,
# inside a Debian root (scripts/in_root.sh: the project read-only, without its build): trixie's
# Blender 4.3.2 or sid's Blender 5.2.2. The zip of `make extension` installed with Blender's own
# command, then the real window driven with xdotool and the headless cases; the real .blend
# files of scripts/real_blends/ (where cached) at /real-blends. Screenshots:
# results/test-blender/SUITE/.
#   scripts/test_blender.sh SUITE [PYTEST_ARGS...]     (SUITE: trixie or sid; e.g. sid -k headless)
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
case ${1:-} in
  trixie|sid) suite=$1; shift ;;
  *) echo "test_blender: usage: scripts/test_blender.sh SUITE [PYTEST_ARGS...] (SUITE: trixie or sid, not '${1:-}')" >&2; exit 1 ;;
esac
version=$(sed -n 's/^version = "\(.*\)"$/\1/p' "$here/addon/light_tree_ab/blender_manifest.toml")
zip=$here/dist/light_tree_ab-$version-linux_x64.zip
legacy=$here/dist/light_tree_ab-$version-linux_x64-legacy.zip
for f in "$zip" "$legacy"; do
  [ -f "$f" ] || { echo "test_blender: no $f (run \`make extension\`)" >&2; exit 1; }
done
"$here/scripts/blender_root.sh" "$suite" >/dev/null
cache=${LTAB_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/light-tree-ab}
real=${LTAB_REAL_BLENDS:-$cache/real-blends}
mkdir -p "$real"
results=$here/results/test-blender/$suite
rm -rf "$results"; mkdir -p "$results"
exec "$here/scripts/in_root.sh" "$suite" --ro-bind "$zip" /dist/extension.zip --ro-bind "$legacy" /dist/legacy.zip \
  --bind "$results" /results --ro-bind "$real" /real-blends --env LTAB_ZIP=/dist/extension.zip \
  --env LTAB_LEGACY_ZIP=/dist/legacy.zip --env LTAB_RESULTS=/results --env LTAB_REAL_BLENDS=/real-blends -- \
  python3 -m pytest -p no:cacheprovider -q -rA /project/scripts/test_blender "$@"
