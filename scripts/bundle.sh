#!/usr/bin/env bash
# A relocatable patched Cycles (`make bundle`): build/patched/bin/cycles and every shared
# library it loads outside the C library, in one folder that runs wherever it is put, on
# bookworm, trixie or any newer glibc:
#
#   $BUNDLE_DIR/cycles             the binary, RUNPATH $ORIGIN/lib
#   $BUNDLE_DIR/lib/*.so*          its libraries (the whole ldd closure), each RUNPATH $ORIGIN
#   $BUNDLE_DIR/licenses/          the Debian copyright file of every package a library is from
#   $BUNDLE_DIR/MANIFEST.txt       library -> Debian package and version, the binary's sha256
#
# glibc (libc, libm, libpthread, libdl, librt, libresolv, ... and the loader) stays the host's:
# it is the one library that must match the kernel interface and the loader, and it is
# backwards compatible, so a binary linked against bookworm's 2.36 runs on any newer one.
# Every RUNPATH is set, not only the binary's: RUNPATH (unlike RPATH) applies to an object's
# own direct dependencies only, so each library needs $ORIGIN to find its neighbours.
#
#   scripts/bundle.sh [BINARY] [BUNDLE_DIR]   (defaults build/patched/bin/cycles, build/bundle/cycles_bundle)
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
binary=${1:-${BUILD_DIR:-$here/build}/patched/bin/cycles}
dest=${2:-${BUILD_DIR:-$here/build}/bundle/cycles_bundle}

die() { echo "bundle: $*" >&2; exit 1; }
[ -x "$binary" ] || die "no patched binary at $binary (run \`make build\` first)"
command -v patchelf >/dev/null || die "patchelf is missing (apt install patchelf, or scripts/install_deps.sh)"

# Up to date: the same binary, bundled by the same script.
key="$(sha256sum "$binary" "$0" | cut -d' ' -f1 | tr '\n' ' ')"
if [ -f "$dest/.ltab-key" ] && [ "$(cat "$dest/.ltab-key")" = "$key" ]; then
  echo "bundle: $dest is up to date"; exit 0
fi

# glibc's own libraries, by soname stem.
glibc='^(ld-linux-x86-64|libc|libm|libmvec|libpthread|libdl|librt|libresolv|libutil|libanl|libnsl|libBrokenLocale|libthread_db|libcrypt)\.so'

tmp=$dest.tmp
rm -rf "$tmp"; mkdir -p "$tmp/lib" "$tmp/licenses"
cp "$binary" "$tmp/cycles"

# `ldd` lists the whole closure; a library it cannot find would fail at start-up anywhere.
ldd_out=$(ldd "$binary")
if grep -q "not found" <<<"$ldd_out"; then
  die "$binary has unresolved libraries: $(grep 'not found' <<<"$ldd_out" | awk '{print $1}' | tr '\n' ' ')"
fi
libs=$(awk '$2 == "=>" && $3 ~ /^\// {print $1, $3}' <<<"$ldd_out" | grep -Ev "$glibc")
# Which Debian package each library is from, in one dpkg call. usrmerge: /lib is /usr/lib,
# and dpkg knows each file under the name its package shipped, either one.
owners=$(awk '{print $2}' <<<"$libs" | xargs readlink -f | sed 'p;s#^/usr/#/#' | sort -u |
         xargs dpkg -S 2>/dev/null | sed 's#: /usr/#: /#' || true)
manifest=()
while read -r name path; do
  real=$(readlink -f "$path")
  cp "$real" "$tmp/lib/$name"
  chmod u+w "$tmp/lib/$name"
  patchelf --set-rpath '$ORIGIN' "$tmp/lib/$name"
  pkg=$(awk -v f="${real#/usr}" '$2 == f {sub(/:.*/, "", $1); print $1; exit}' <<<"$owners")
  if [ -n "$pkg" ]; then
    manifest+=("$name $pkg $(dpkg-query -W -f='${Version}' "$pkg")")
    [ ! -f "/usr/share/doc/$pkg/copyright" ] || cp "/usr/share/doc/$pkg/copyright" "$tmp/licenses/$pkg.copyright"
  else
    manifest+=("$name (no Debian package)")
  fi
done <<<"$libs"
patchelf --set-rpath '$ORIGIN/lib' "$tmp/cycles"

{
  echo "Patched standalone Cycles (Light Tree A/B), relocatable: libraries in lib/, RUNPATH \$ORIGIN."
  echo "binary sha256 $(sha256sum "$binary" | cut -d' ' -f1) (before its RUNPATH was set)"
  echo "built on $(. /etc/os-release && echo "$PRETTY_NAME"), glibc $(ldd --version | head -n1 | awk '{print $NF}') or newer needed"
  echo
  printf '%s\n' "${manifest[@]}" | sort
} > "$tmp/MANIFEST.txt"

# The bundle must resolve every library from itself: a stray system path here would only show
# on a machine that lacks that library.
outside=$(ldd "$tmp/cycles" | awk '$2 == "=>" {print $1, $3}' | grep -Ev "$glibc" | grep -v " $tmp/lib/" || true)
[ -z "$outside" ] || die "libraries resolved outside the bundle: $outside"

printf '%s' "$key" > "$tmp/.ltab-key"
rm -rf "$dest"; mv "$tmp" "$dest"
echo "bundle: $dest ($(ls "$dest/lib" | wc -l) libraries, $(du -sh "$dest" | cut -f1))"
