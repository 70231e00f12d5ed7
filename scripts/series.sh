#!/usr/bin/env bash
# Work on a patch series as git commits, and write it back as `git format-patch` files.
#
#   scripts/series.sh worktree SRC DEST [SERIES_DIR]
#       DEST: a copy of the pristine source tree SRC (e.g. build/src/unpatched) as a git
#       repository whose first commit is the base and whose next commits are the series of
#       SERIES_DIR (default cycles_patch/), applied with `git am`. Edit with `git rebase -i`.
#   scripts/series.sh export TREE [SERIES_DIR]
#       Write the commits of TREE after its first commit to SERIES_DIR as NNNN-*.patch and its
#       `series` file, each with the author of PATCH_AUTHOR (one identity for both series).
#
# Only intern/cycles and the top CMakeLists.txt are tracked in DEST (what the series touches);
# the rest of the tree is there for building, ignored by git.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
die() { echo "series: $*" >&2; exit 1; }

author=$(sed -n '/^[^#]/{p;q}' "$here/PATCH_AUTHOR")
[[ $author =~ ^(.+)\ \<([^>]+)\>$ ]] || die "PATCH_AUTHOR must hold one line 'Name <email>', not '$author'"
name=${BASH_REMATCH[1]}; email=${BASH_REMATCH[2]}

case ${1:-} in
  worktree)
    src=${2:?usage: series.sh worktree SRC DEST [SERIES_DIR]}
    dest=${3:?usage: series.sh worktree SRC DEST [SERIES_DIR]}
    series_dir=${4:-$here/cycles_patch}
    [ -f "$src/intern/cycles/kernel/light/tree.h" ] || die "$src is not a Blender source tree"
    [ ! -e "$dest" ] || die "$dest exists; remove it first"
    cp -a "$src" "$dest"
    cd "$dest"
    git init -q
    printf '/*\n!/intern/\n/intern/*\n!/intern/cycles/\n!/CMakeLists.txt\n' > .git/info/exclude
    git add CMakeLists.txt intern/cycles
    git -c user.name="$name" -c user.email="$email" commit -q -m base
    patches=$(grep -v '^\s*#' "$series_dir/series" | sed "s#^#$series_dir/#")
    # shellcheck disable=SC2086
    git -c user.name="$name" -c user.email="$email" am -q $patches ||
      die "a patch of $series_dir does not apply (see git am's message above); $dest is left for inspection"
    echo "series: $dest holds the base and $(git rev-list --count HEAD~0 | awk '{print $1 - 1}') commits"
    ;;
  export)
    tree=${2:?usage: series.sh export TREE [SERIES_DIR]}
    series_dir=${3:-$here/cycles_patch}
    base=$(git -C "$tree" rev-list --max-parents=0 HEAD)
    out=$(mktemp -d)
    trap 'rm -rf "$out"' EXIT
    # The author of every commit becomes PATCH_AUTHOR; dates and messages stay.
    git -C "$tree" -c user.name="$name" -c user.email="$email" format-patch -q --no-signature \
      --zero-commit -o "$out" "$base"..HEAD
    for f in "$out"/*.patch; do
      AUTHOR="$name <$email>" perl -0pi -e 's/^From: .*$/From: $ENV{AUTHOR}/m' "$f"
    done
    (cd "$out" && ls ./*.patch | sed 's#^\./##') > "$out/series"
    # Replace the old series only once the new one is complete.
    rm -f "$series_dir"/[0-9][0-9][0-9][0-9]-*.patch
    cp "$out"/*.patch "$out/series" "$series_dir/"
    echo "series: wrote $(wc -l < "$out/series") patches to $series_dir"
    ;;
  *)
    sed -n '2,13p' "$0" | sed 's/^# \{0,1\}//' >&2
    exit 2
    ;;
esac
