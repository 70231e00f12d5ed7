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
[ -f "$zip" ] || { echo "test_blender: no $zip (run \`make extension\`)" >&2; exit 1; }
"$here/scripts/trixie_root.sh" >/dev/null
results=$here/results/test-blender
rm -rf "$results"; mkdir -p "$results"
exec "$here/scripts/in_trixie.sh" --ro-bind "$zip" "/dist/$(basename "$zip")" --bind "$results" /results \
  --env "LTAB_ZIP=/dist/$(basename "$zip")" --env LTAB_RESULTS=/results -- \
  python3 -m pytest -p no:cacheprovider -q -rA /project/scripts/test_blender "$@"
