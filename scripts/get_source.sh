#!/usr/bin/env bash
# Fetch the pinned Blender base source (cycles_patch/BASE) with apt's own source download,
# through a private apt configuration, verify its checksum, and unpack it into $1.
#
#   scripts/get_source.sh DEST            unpack the verified base tree into DEST
#   CYCLES_BASE_SOURCE=/path/tree ...     use a user's own Blender v4.3.2 tree (copied to DEST)
#
# The machine's apt setup is never edited: the sources list, lists, cache and archive folders all
# live under the cache folder. The Debian mirror is taken from the machine's own apt sources
# (scripts/debian_mirror.sh; override with DEBIAN_MIRROR). Apt's exit code is not trusted (the
# .dsc of this version 404s); the tarball's sha256 is the only judge.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
dest=${1:?usage: get_source.sh DEST}
cache=${LTAB_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/light-tree-ab}

base_get() { sed -n "s/^$1=//p" "$here/cycles_patch/BASE"; }
package=$(base_get package); version=$(base_get version); suite=$(base_get suite)
tarball=$(base_get tarball); sha256=$(base_get sha256)

die() { echo "get_source: $*" >&2; exit 1; }

if [ -n "${CYCLES_BASE_SOURCE:-}" ]; then
  src=$CYCLES_BASE_SOURCE
  [ -f "$src/intern/cycles/scene/light_tree.cpp" ] ||
    die "CYCLES_BASE_SOURCE=$src is not a Blender source tree (no intern/cycles/scene/light_tree.cpp)"
  grep -q 'BLENDER_VERSION 403' "$src/source/blender/blenkernel/BKE_blender_version.h" 2>/dev/null ||
    die "CYCLES_BASE_SOURCE=$src is not Blender v4.3 (BKE_blender_version.h lacks BLENDER_VERSION 403)"
  rm -rf "$dest.tmp"; mkdir -p "$dest.tmp"
  # Only what the standalone build reads: CMake, build files, intern/, extern/ and source/ headers.
  cp -a "$src/." "$dest.tmp/"
  rm -rf "$dest"; mv "$dest.tmp" "$dest"
  echo "get_source: copied user tree $src -> $dest"
  exit 0
fi

verify() { echo "$sha256  $1" | sha256sum --check --status; }

mkdir -p "$cache"
tar_path=$cache/$tarball
if [ ! -f "$tar_path" ] || ! verify "$tar_path"; then
  # The machine's own mirror (deb822 or one-line sources), or DEBIAN_MIRROR; a one-line error if none.
  mirror=$("$here/scripts/debian_mirror.sh") || exit 1
  apt_dir=$cache/apt
  mkdir -p "$apt_dir/lists/partial" "$apt_dir/cache/archives/partial" "$apt_dir/parts" "$apt_dir/dl"
  echo "deb-src [signed-by=/usr/share/keyrings/debian-archive-keyring.gpg] $mirror $suite main" \
    > "$apt_dir/sources.list"
  apt_opts=(-o "Dir::Etc::SourceList=$apt_dir/sources.list" -o "Dir::Etc::SourceParts=$apt_dir/parts"
            -o "Dir::State::Lists=$apt_dir/lists" -o "Dir::Cache=$apt_dir/cache"
            -o "Dir::State::status=/var/lib/dpkg/status" -o "APT::Sandbox::User=root")
  echo "get_source: apt-get update (private lists in $apt_dir)"
  apt-get "${apt_opts[@]}" -q update >&2 || die "apt-get update with the private trixie deb-src list failed"
  echo "get_source: apt-get source --download-only $package=$version"
  # Exit status ignored on purpose: the .dsc 404s but the tarballs arrive (see docs/build.md).
  (cd "$apt_dir/dl" && apt-get "${apt_opts[@]}" -q source --download-only "$package=$version" >&2) || true
  [ -f "$apt_dir/dl/$tarball" ] || die "apt did not download $tarball"
  mv "$apt_dir/dl/$tarball" "$tar_path.part"
  mv "$tar_path.part" "$tar_path"
fi
verify "$tar_path" || die "checksum mismatch for $tar_path: expected sha256 $sha256, got $(sha256sum "$tar_path" | cut -d' ' -f1); nothing was unpacked or built"
echo "get_source: $tarball sha256 OK"

rm -rf "$dest.tmp"; mkdir -p "$dest.tmp"
tar -xf "$tar_path" -C "$dest.tmp" --strip-components=1
[ -f "$dest.tmp/intern/cycles/scene/light_tree.cpp" ] || die "$tarball has no intern/cycles/scene/light_tree.cpp"
rm -rf "$dest"; mv "$dest.tmp" "$dest"
echo "get_source: unpacked into $dest"
