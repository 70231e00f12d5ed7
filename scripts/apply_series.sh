#!/usr/bin/env bash
# Copy the pristine base tree SRC to DEST and apply cycles_patch/series in order.
# A patch that does not apply: its name and the rejected hunks on stderr, exit 1, DEST untouched.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
src=${1:?usage: apply_series.sh SRC DEST}; dest=${2:?usage: apply_series.sh SRC DEST}
series_dir=${SERIES_DIR:-$here/cycles_patch}
tmp=$dest.tmp
rm -rf "$tmp"; cp -a "$src" "$tmp"
while read -r name; do
  case $name in ''|'#'*) continue;; esac
  patch_file=$series_dir/$name
  [ -f "$patch_file" ] || { echo "apply_series: $name is listed in series but $patch_file does not exist" >&2; rm -rf "$tmp"; exit 1; }
  rej=$(mktemp)
  if ! out=$(patch -d "$tmp" -p1 --forward --no-backup-if-mismatch --reject-file="$rej" < "$patch_file" 2>&1); then
    echo "apply_series: patch $name does not apply to $src:" >&2
    echo "$out" | grep -E 'FAILED|can.t find file|Reversed|malformed' >&2 || echo "$out" >&2
    [ -s "$rej" ] && { echo "--- rejected hunks of $name:" >&2; cat "$rej" >&2; }
    rm -rf "$tmp" "$rej"; exit 1
  fi
  rm -f "$rej"
  echo "apply_series: applied $name"
done < "$series_dir/series"
rm -rf "$dest"; mv "$tmp" "$dest"
