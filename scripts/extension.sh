#!/usr/bin/env bash
# `make extension`: dist/light_tree_ab-<version>-linux_x64.zip, built by Blender's own
# `blender --command extension build` (Debian trixie's blender 4.3.2, in the root of
# scripts/blender_root.sh trixie) from addon/light_tree_ab/ with the relocatable patched Cycles of
# `make bundle` inside as cycles_bundle/. `extension validate` must pass on the source folder
# and on the zip. Also dist/light_tree_ab-<version>-linux_x64-legacy.zip: the same files in a
# light_tree_ab/ folder, without the manifest, for Install from Disk as a legacy add-on.
# Both are written under temporary names and renamed when complete.
#
#   scripts/extension.sh [BUNDLE_DIR] [DIST_DIR]   (defaults build/bundle/cycles_bundle, dist)
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
bundle=${1:-${BUILD_DIR:-$here/build}/bundle/cycles_bundle}
dist=${2:-$here/dist}
die() { echo "extension: $*" >&2; exit 1; }
[ -x "$bundle/cycles" ] || die "no bundle at $bundle (run \`make bundle\`)"
version=$(sed -n 's/^version = "\(.*\)"$/\1/p' "$here/addon/light_tree_ab/blender_manifest.toml")
[ -n "$version" ] || die "no version in addon/light_tree_ab/blender_manifest.toml"
name=light_tree_ab-$version-linux_x64.zip
legacy=light_tree_ab-$version-linux_x64-legacy.zip
mkdir -p "$dist"
# Up to date: nothing in the add-on or the bundle is newer than the zip.
if [ -f "$dist/$name" ] && [ -f "$dist/$legacy" ] && [ -z "$(find "$here/addon/light_tree_ab" "$bundle" "$0" -newer "$dist/$name" \
      -not -path '*/__pycache__*' -print -quit)" ]; then
  echo "extension: $dist/$name is up to date"; exit 0
fi
out=$(mktemp -d "$dist/.build-XXXXXX")
trap 'rm -rf "$out"' EXIT

"$here/scripts/blender_root.sh" trixie >/dev/null
"$here/scripts/in_root.sh" trixie --ro-bind "$bundle" /bundle --bind "$out" /out -- /bin/bash -c '
  set -e
  stage=/tmp/stage/light_tree_ab
  mkdir -p /tmp/stage
  cp -a /project/addon/light_tree_ab "$stage"
  cp -a /bundle "$stage/cycles_bundle"
  blender --command extension validate "$stage"
  blender --command extension build --split-platforms --source-dir "$stage" --output-dir /out
  blender --command extension validate /out/'"$name"'
  # The legacy add-on: what the extension ships (its [build] excludes), minus the manifest.
  mkdir -p /tmp/legacy
  python3 -c "import zipfile, sys; zipfile.ZipFile(sys.argv[1]).extractall(sys.argv[2])" \
    /out/'"$name"' /tmp/legacy/light_tree_ab
  rm /tmp/legacy/light_tree_ab/blender_manifest.toml
  cd /tmp/legacy && python3 -m zipfile -c /out/'"$legacy"' light_tree_ab
'
for f in "$name" "$legacy"; do
  [ -f "$out/$f" ] || die "no $f was written (there is: $(ls "$out"))"
  mv "$out/$f" "$dist/$f"
  echo "extension: $dist/$f ($(du -h "$dist/$f" | cut -f1))"
done
