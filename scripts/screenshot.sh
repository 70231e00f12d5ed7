#!/usr/bin/env bash
# A real window: Debian trixie's blender 4.3.2 in a debootstrap root (never installed into the
# host), under Xvfb, the add-on enabled, a screenshot of Properties ▸ Render ▸ Sampling ▸
# Lights ▸ Light Tree A/B written to results/screenshot/panel.png.
#   scripts/screenshot.sh            (ROOT=build/trixie-root, about 1.8 GB, ~3 min the first time)
set -euo pipefail
cd "$(dirname "$0")/.."
REPO=$PWD
ROOT=${ROOT:-$REPO/build/trixie-root}
OUT=$REPO/results/screenshot
MIRROR=${DEBIAN_MIRROR:-http://deb.debian.org/debian}
if [ ! -x "$ROOT/usr/bin/blender" ] || [ ! -d "$ROOT/usr/lib/python3/dist-packages/numpy" ]; then
  command -v debootstrap >/dev/null || apt-get install -y -q --no-install-recommends debootstrap
  [ -d "$ROOT/usr" ] || debootstrap --variant=minbase trixie "$ROOT" "$MIRROR"
  chroot "$ROOT" apt-get update -q
  DEBIAN_FRONTEND=noninteractive chroot "$ROOT" apt-get install -y -q --no-install-recommends \
    blender python3-numpy xvfb xauth libgl1-mesa-dri imagemagick
fi
# The project, read-only inside the root: the add-on, the scenes and the patched build.
mkdir -p "$ROOT/project" "$OUT"
mountpoint -q "$ROOT/project" || mount --bind "$REPO" "$ROOT/project"
mountpoint -q "$ROOT/proc" || mount -t proc proc "$ROOT/proc"
trap 'umount "$ROOT/project" 2>/dev/null || true; umount "$ROOT/proc" 2>/dev/null || true' EXIT
chroot "$ROOT" /bin/bash -c '
  set -e
  export HOME=/tmp/home LTAB_BUILD_DIR=/project/build
  mkdir -p $HOME
  xvfb-run -a -s "-screen 0 1280x800x24" /bin/bash -c "
    blender --factory-startup --python /project/scripts/screenshot_panel.py > /tmp/blender.log 2>&1 &
    pid=\$!
    for i in \$(seq 60); do grep -q \"screenshot_panel: ready\" /tmp/blender.log && break; sleep 1; done
    sleep 4
    import -window root /tmp/panel.png
    kill \$pid
  "
  cat /tmp/blender.log | grep -i "screenshot_panel\|error\|light_tree" | head -20
'
cp "$ROOT/tmp/panel.png" "$OUT/panel.png"
echo "screenshot: wrote $OUT/panel.png"
