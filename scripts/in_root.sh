#!/usr/bin/env bash
# Run a command inside a Debian root with Blender (scripts/blender_root.sh: trixie or sid) the
# way a user's machine would see it: the project read-only at /project *without its build* (an empty /project/build: the
# bookworm binaries must not be what a test in the root finds), a fresh /tmp and HOME=/tmp/home
# for every run, /proc, and an environment of its own (no LTAB_BUILD_DIR). Everything is
# mounted in a private mount namespace, so nothing is left mounted on the host and two runs
# never see each other's mounts.
#
#   scripts/in_root.sh SUITE [--bind HOST DEST]... [--ro-bind HOST DEST]... [--env NAME=VALUE]... -- CMD [ARG...]
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
cache=${LTAB_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/light-tree-ab}
die() { echo "in_root: $*" >&2; exit 1; }
case ${1:-} in
  trixie) root=${LTAB_TRIXIE_ROOT:-$cache/trixie-root} ;;
  sid)    root=${LTAB_SID_ROOT:-$cache/sid-root} ;;
  *) die "usage: scripts/in_root.sh SUITE [options] -- CMD (SUITE: trixie or sid, not '${1:-}')" ;;
esac
suite=$1; shift
[ "$(id -u)" -eq 0 ] || die "needs root (mount namespace, bind mounts, chroot)"
[ -x "$root/usr/bin/blender" ] || die "no $suite root with blender at $root (run scripts/blender_root.sh $suite)"

binds=() envs=()
while [ $# -gt 0 ]; do
  case $1 in
    --bind|--ro-bind) [ $# -ge 3 ] || die "$1 needs HOST and DEST"
                      [ -e "$2" ] || die "$1: no such path $2"
                      binds+=("$1" "$(realpath "$2")" "$3"); shift 3 ;;
    --env) [ $# -ge 2 ] || die "--env needs NAME=VALUE"; envs+=("$2"); shift 2 ;;
    --) shift; break ;;
    *) die "unknown option $1 (options: --bind, --ro-bind, --env, then -- CMD)" ;;
  esac
done
[ $# -gt 0 ] || die "no command (usage: in_root.sh SUITE [--bind HOST DEST]... -- CMD [ARG...])"

# The mounts, as a script for the namespace's shell: arguments stay arguments (no quoting).
# shellcheck disable=SC2016
setup='
  set -e
  root=$1 repo=$2; shift 2
  mount -t tmpfs -o mode=1777 tmpfs "$root/tmp"
  mount -t proc proc "$root/proc"
  mount -t tmpfs -o mode=1777 tmpfs "$root/dev/shm"
  mkdir -p "$root/project"
  mount --bind "$repo" "$root/project"
  mount -o remount,bind,ro "$root/project"
  [ ! -d "$repo/build" ] || mount -t tmpfs -o ro tmpfs "$root/project/build"
  while [ "$1" != "--" ]; do
    kind=$1 src=$2 dst=$root$3; shift 3
    if [ -d "$src" ]; then mkdir -p "$dst"; else mkdir -p "$(dirname "$dst")"; touch "$dst"; fi
    mount --bind "$src" "$dst"
    [ "$kind" = --bind ] || mount -o remount,bind,ro "$dst"
  done
  shift
  exec chroot "$root" "$@"
'
exec unshare -m --propagation private /bin/bash -c "$setup" _ "$root" "$here" "${binds[@]}" -- \
  /usr/bin/env -i PATH=/usr/local/bin:/usr/bin:/bin HOME=/tmp/home LANG=C.UTF-8 \
  PYTHONDONTWRITEBYTECODE=1 "${envs[@]}" /bin/bash -c 'mkdir -p "$HOME" && cd /tmp && exec "$@"' _ "$@"
