#!/usr/bin/env bash
# A real window for a person to look at (`make screenshot`): Debian trixie's blender 4.3.2 in the
# cached debootstrap root (scripts/blender_root.sh trixie; never installed into the host), under Xvfb,
# the extension zip of `make extension` installed with Blender's own command, figure1.blend
# open on Properties ▸ Render ▸ Sampling ▸ Lights ▸ Light Tree A/B. Writes
# results/screenshot/{default-layout,panel}.png (ImageMagick's `import`: Blender's own
# screenshot is black under Xvfb). `make test-blender` takes the screenshots of every step.
set -euo pipefail
cd "$(dirname "$0")/.."
version=$(sed -n 's/^version = "\(.*\)"$/\1/p' addon/light_tree_ab/blender_manifest.toml)
zip=$PWD/dist/light_tree_ab-$version-linux_x64.zip
[ -f "$zip" ] || { echo "screenshot: no $zip (run \`make extension\`)" >&2; exit 1; }
scripts/blender_root.sh trixie >/dev/null
out=$PWD/results/screenshot
mkdir -p "$out"
scripts/in_root.sh trixie --ro-bind "$zip" /tmp/ltab.zip --bind "$out" /results --env LTAB_RESULTS=/results -- \
  /bin/bash -c 'blender --command extension install-file -r user_default -e /tmp/ltab.zip >/dev/null &&
                python3 /project/scripts/screenshot_panel.py'
