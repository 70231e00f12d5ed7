#!/usr/bin/env bash
# The Python environment of one Blender version of the test matrix: the `bpy` module of that
# version (PyPI's wheel, Blender as a Python module, its own Cycles inside) and what the tests
# and the exporter need beside it.
#
#   scripts/blender_versions/venv.sh VERSION      VERSION: one of versions.txt's
#
# 4.2.23, 4.5.18, 5.0.1 are cp311 wheels: a venv of the host's Python 3.11 at
# .venvs/bpy-VERSION, the pins of requirements.txt with that bpy. 5.2.3 is a cp313 wheel only
# and bookworm has no Python 3.13: the venv lives inside the Debian trixie root (system Python
# 3.13; scripts/blender_root.sh trixie) at /opt/ltab/bpy-5.2.3, installed offline from wheels the
# host downloads for Python 3.13 (requirements-cp313.txt) into $LTAB_CACHE/wheels/cp313, so the
# root needs no network and no CA certificates of its own. Idempotent: a stamp holding the
# requirements' checksum skips a venv already made from them.
set -euo pipefail
here=$(cd "$(dirname "$0")/../.." && pwd)
cache=${LTAB_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/light-tree-ab}
die() { echo "venv: $*" >&2; exit 1; }
[ $# -eq 1 ] || die "usage: scripts/blender_versions/venv.sh VERSION"
version=$1
line=$(awk -v v="$version" '$1 == v' "$here/scripts/blender_versions/versions.txt")
[ -n "$line" ] || die "unknown VERSION '$version' (allowed: $(awk '!/^#/ {print $1}' "$here/scripts/blender_versions/versions.txt" | xargs | sed 's/ /, /g'))"
read -r _ python where <<<"$line"

if [ "$where" = host ]; then
  venv=$here/.venvs/bpy-$version
  # requirements.txt's pins, with this version's bpy instead of 4.3.0.
  reqs=$(sed "s/^bpy==.*/bpy==$version/" "$here/requirements.txt")
  key=$(printf '%s\n' "$reqs" | sha256sum | cut -d' ' -f1)
  [ "$(cat "$venv/.stamp" 2>/dev/null)" = "$key" ] && { echo "$venv"; exit 0; }
  command -v "python$python" >/dev/null || die "bpy $version needs python$python on PATH"
  rm -rf "$venv"
  "python$python" -m venv "$venv" >&2
  "$venv/bin/pip" install -q --upgrade pip >&2
  printf '%s\n' "$reqs" > "$venv/requirements.txt"
  # The wheel (350-400 MB) is kept in the cache: a re-made venv does not download it again.
  mkdir -p "$cache/wheels"
  "$venv/bin/pip" download -q --no-deps -d "$cache/wheels" "bpy==$version" >&2 ||
    die "downloading bpy $version failed"
  "$venv/bin/pip" install -q --find-links "$cache/wheels" -r "$venv/requirements.txt" >&2 ||
    die "pip install for bpy $version failed"
  echo "$key" > "$venv/.stamp"
  echo "$venv"
  exit 0
fi

# In the trixie root, offline from wheels downloaded here for that Python.
[ "$where" = trixie ] || die "versions.txt: unknown place '$where' for $version (host or trixie)"
reqs_file=$here/scripts/blender_versions/requirements-cp${python/./}.txt
root=$("$here/scripts/blender_root.sh" trixie | tail -n1)
venv=/opt/ltab/bpy-$version
key=$(sha256sum < "$reqs_file" | cut -d' ' -f1)
[ "$(cat "$root$venv/.stamp" 2>/dev/null)" = "$key" ] && { echo "$root$venv"; exit 0; }
wheels=$cache/wheels/cp${python/./}
mkdir -p "$wheels"
python3.11 -m pip download -q --only-binary=:all: --python-version "$python" \
  --platform manylinux_2_28_x86_64 --platform manylinux_2_17_x86_64 --platform any \
  -d "$wheels" -r "$reqs_file" >&2 || die "downloading the cp${python/./} wheels of $reqs_file failed"
rm -rf "$root$venv"
mkdir -p "$root/opt/ltab"
unshare -m --propagation private /bin/bash -c '
  set -e; root=$1 wheels=$2 reqs=$3 venv=$4
  mkdir -p "$root/wheels"; mount --bind "$wheels" "$root/wheels"
  cp "$reqs" "$root/opt/ltab/requirements-$(basename "$venv").txt"
  run() { chroot "$root" /usr/bin/env -i PATH=/usr/bin:/bin HOME=/tmp "$@"; }
  run /usr/bin/python3 -m venv "$venv"
  run "$venv/bin/pip" install -q --no-index --find-links /wheels \
    -r "/opt/ltab/requirements-$(basename "$venv").txt"
' _ "$root" "$wheels" "$reqs_file" "$venv" >&2 || die "the venv $venv in $root failed"
echo "$key" > "$root$venv/.stamp"
echo "$root$venv"
