#!/usr/bin/env bash
# A Debian root with Debian's own `blender` and an X server for it (Xvfb, xdotool, ImageMagick's
# `import`), made with `debootstrap --variant=minbase` and cached outside the repository: the
# real clients of the add-on.
#
#   root=$(scripts/blender_root.sh SUITE | tail -n1)      SUITE: trixie (Blender 4.3.2, Python
#                                                          3.13) or sid (Blender 5.2.2, Python 3.14)
#
# Where: ${LTAB_TRIXIE_ROOT:-$cache/trixie-root} or ${LTAB_SID_ROOT:-$cache/sid-root}, $cache
# being ${LTAB_CACHE:-~/.cache/light-tree-ab}. The host's apt setup is never touched; the root's
# apt uses the host's mirror (DEBIAN_MIRROR overrides). Idempotent: $ROOT/.ltab-packages lists
# what was installed, and a changed list installs again. Prints the root's path as the last line
# of stdout; progress goes to stderr.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
cache=${LTAB_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/light-tree-ab}
die() { echo "blender_root: $*" >&2; exit 1; }
[ $# -eq 1 ] || die "usage: scripts/blender_root.sh SUITE (SUITE: trixie or sid)"
suite=$1
# Blender and the X tools the real-window test drives it with; numpy, matplotlib and
# OpenImageIO for the add-on's A/B (Debian's Blender uses the system Python); pytest runs the
# test inside the root; python3-venv for the bpy wheel of the version matrix (trixie: 5.2.3's
# cp313, tests/versions.py).
packages=(blender xvfb xauth libgl1-mesa-dri imagemagick xdotool python3-numpy python3-matplotlib
          python3-openimageio python3-pytest python3-venv)
apt_opts=()
case $suite in
  trixie) root=${LTAB_TRIXIE_ROOT:-$cache/trixie-root} ;;
  sid)    root=${LTAB_SID_ROOT:-$cache/sid-root}
          # Blender 5.2's extension system (bl_pkg) imports cattrs and requests, which are only
          # Recommends of Debian's blender; without them `--command extension` fails.
          packages+=(python3-cattr python3-requests)
          # This mirror's sid Release file is past its Valid-Until date.
          apt_opts=(-o Acquire::Check-Valid-Until=false) ;;
  *) die "unknown SUITE '$suite' (allowed: trixie, sid)" ;;
esac
[ "$(id -u)" -eq 0 ] || die "needs root (debootstrap and chroot)"
mkdir -p "$(dirname "$root")"
# One maker at a time: a second caller waits, then finds the root made.
exec 9>"$root.lock"
flock 9

if [ ! -x "$root/usr/bin/apt-get" ]; then
  command -v debootstrap >/dev/null ||
    { apt-get update -q >&2 && DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends debootstrap >&2; }
  mirror=$("$here/scripts/debian_mirror.sh")
  echo "blender_root: debootstrap --variant=minbase $suite $root ($mirror)" >&2
  # Into a side folder first: an interrupted debootstrap never looks like a finished root.
  rm -rf "$root.partial"
  debootstrap --variant=minbase "$suite" "$root.partial" "$mirror" >&2 ||
    die "debootstrap failed (log: $root.partial/debootstrap/debootstrap.log)"
  rm -rf "$root"; mv "$root.partial" "$root"
fi

want=$(printf '%s\n' "${packages[@]}" | sort)
if [ "$(cat "$root/.ltab-packages" 2>/dev/null)" != "$want" ]; then
  echo "blender_root: installing ${packages[*]} into $root" >&2
  # apt inside the root wants /proc; a private mount namespace keeps the mount off the host.
  # debootstrap copied the host's resolv.conf; a cached root may be older than a DNS change.
  cp /etc/resolv.conf "$root/etc/resolv.conf"
  unshare -m --propagation private /bin/bash -c '
    set -e; r=$1; n=$2; shift 2
    opts=("${@:1:$n}"); shift "$n"
    mount -t proc proc "$r/proc"
    chroot "$r" apt-get "${opts[@]}" update -q
    DEBIAN_FRONTEND=noninteractive chroot "$r" apt-get "${opts[@]}" install -y -q --no-install-recommends "$@"
    chroot "$r" apt-get clean
  ' _ "$root" "${#apt_opts[@]}" "${apt_opts[@]}" "${packages[@]}" >&2 || die "apt-get install in $root failed"
  printf '%s' "$want" > "$root/.ltab-packages"
fi
# A real system's /etc/mtab (Blender's file browser reads it); debootstrap's minbase has none.
[ -e "$root/etc/mtab" ] || [ -L "$root/etc/mtab" ] || ln -s ../proc/self/mounts "$root/etc/mtab"
echo "$root"
