#!/usr/bin/env bash
# Print the Debian archive mirror this machine's apt already uses: $DEBIAN_MIRROR if set, else
# the first `.../debian` URI of the deb822 `*.sources` files or of the one-line `sources.list`
# (`deb [options] URI suite components`), whichever the machine has. A minbase debootstrap
# root has only the one-line file; a bookworm install only `debian.sources`.
#
#   scripts/debian_mirror.sh [APT_ETC]     (default /etc/apt)
# Exit 1 with one line naming DEBIAN_MIRROR when no mirror is found.
set -euo pipefail
etc=${1:-/etc/apt}
if [ -n "${DEBIAN_MIRROR:-}" ]; then echo "$DEBIAN_MIRROR"; exit 0; fi
shopt -s nullglob
sources=("$etc"/sources.list.d/*.sources)
lists=("$etc"/sources.list "$etc"/sources.list.d/*.list)
mirror=""
if [ ${#sources[@]} -gt 0 ]; then
  mirror=$(sed -n 's#^URIs:[[:space:]]*\([^[:space:]]*/debian\)/\{0,1\}$#\1#p' "${sources[@]}" | head -n1)
fi
if [ -z "$mirror" ]; then
  for f in "${lists[@]}"; do
    [ -f "$f" ] || continue
    mirror=$(awk '$1 == "deb" { for (i = 2; i <= NF; i++) if ($i ~ /^[a-z]+:\/\/.*\/debian\/?$/) { sub(/\/$/, "", $i); print $i; exit } }' "$f")
    [ -z "$mirror" ] || break
  done
fi
[ -n "$mirror" ] || { echo "debian_mirror: no Debian mirror in $etc/sources.list or $etc/sources.list.d/*.sources; set DEBIAN_MIRROR=URL" >&2; exit 1; }
echo "$mirror"
