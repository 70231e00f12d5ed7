#!/usr/bin/env bash
# `make test-blender`: the real-Blender tests (scripts/test_blender/) with the trixie root's
# pytest, inside the root (scripts/in_trixie.sh: the project read-only, without its build):
# the zip of `make extension` installed with Blender's own command, then the real window
# driven with xdotool and the headless cases. Screenshots: results/test-blender/.
#   scripts/test_blender.sh [PYTEST_ARGS...]     (e.g. -k headless)
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
version=$(sed -n 's/^version = "\(.*\)"$/\1/p' "$here/addon/light_tree_ab/blender_manifest.toml")
zip=$here/dist/light_tree_ab-$version-linux_x64.zip
legacy=$here/dist/light_tree_ab-$version-linux_x64-legacy.zip
for f in "$zip" "$legacy"; do
  [ -f "$f" ] || { echo "test_blender: no $f (run \`make extension\`)" >&2; exit 1; }
done
"$here/scripts/blender_root.sh" trixie >/dev/null
results=$here/results/test-blender
rm -rf "$results"; mkdir -p "$results"
exec "$here/scripts/in_root.sh" trixie --ro-bind "$zip" /dist/extension.zip --ro-bind "$legacy" /dist/legacy.zip \
  --bind "$results" /results --env LTAB_ZIP=/dist/extension.zip --env LTAB_LEGACY_ZIP=/dist/legacy.zip \
  --env LTAB_RESULTS=/results -- \
  python3 -m pytest -p no:cacheprovider -q -rA /project/scripts/test_blender "$@"
