#!/usr/bin/env bash
# A Debian trixie root with Debian's own `blender` 4.3.2 and an X server for it (Xvfb, xdotool,
# ImageMagick's `import`), made with `debootstrap --variant=minbase` and cached outside the
# repository: ${LTAB_TRIXIE_ROOT:-${LTAB_CACHE:-~/.cache/light-tree-ab}/trixie-root}. The
# host's apt setup is never touched; the root's apt uses the host's mirror (DEBIAN_MIRROR
# overrides). Idempotent: $ROOT/.ltab-packages lists what was installed, and a changed list
# installs again. Prints the root's path as the last line of stdout; progress goes to stderr.
#
#   root=$(scripts/trixie_root.sh | tail -n1)
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
cache=${LTAB_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/light-tree-ab}
root=${LTAB_TRIXIE_ROOT:-$cache/trixie-root}
# Blender and the X tools the real-window test drives it with; numpy, matplotlib and
# OpenImageIO for the add-on's A/B (Debian's Blender uses the system Python 3.13); pytest runs
# the test inside the root.
packages=(blender xvfb xauth libgl1-mesa-dri imagemagick xdotool python3-numpy python3-matplotlib
          python3-openimageio python3-pytest)

die() { echo "trixie_root: $*" >&2; exit 1; }
[ "$(id -u)" -eq 0 ] || die "needs root (debootstrap and chroot)"
mkdir -p "$(dirname "$root")"
# One maker at a time: a second caller waits, then finds the root made.
exec 9>"$root.lock"
flock 9

if [ ! -x "$root/usr/bin/apt-get" ]; then
  command -v debootstrap >/dev/null ||
    { apt-get update -q >&2 && DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends debootstrap >&2; }
  mirror=$("$here/scripts/debian_mirror.sh")
  echo "trixie_root: debootstrap --variant=minbase trixie $root ($mirror)" >&2
  # Into a side folder first: an interrupted debootstrap never looks like a finished root.
  rm -rf "$root.partial"
  debootstrap --variant=minbase trixie "$root.partial" "$mirror" >&2 ||
    die "debootstrap failed (log: $root.partial/debootstrap/debootstrap.log)"
  rm -rf "$root"; mv "$root.partial" "$root"
fi

want=$(printf '%s\n' "${packages[@]}" | sort)
if [ "$(cat "$root/.ltab-packages" 2>/dev/null)" != "$want" ]; then
  echo "trixie_root: installing ${packages[*]} into $root" >&2
  # apt inside the root wants /proc; a private mount namespace keeps the mount off the host.
  # debootstrap copied the host's resolv.conf; a cached root may be older than a DNS change.
  cp /etc/resolv.conf "$root/etc/resolv.conf"
  unshare -m --propagation private /bin/bash -c '
    set -e; r=$1; shift
    mount -t proc proc "$r/proc"
    chroot "$r" apt-get update -q
    DEBIAN_FRONTEND=noninteractive chroot "$r" apt-get install -y -q --no-install-recommends "$@"
    chroot "$r" apt-get clean
  ' _ "$root" "${packages[@]}" >&2 || die "apt-get install in $root failed"
  printf '%s' "$want" > "$root/.ltab-packages"
fi
# A real system's /etc/mtab (Blender's file browser reads it); debootstrap's minbase has none.
[ -e "$root/etc/mtab" ] || [ -L "$root/etc/mtab" ] || ln -s ../proc/self/mounts "$root/etc/mtab"
echo "$root"
