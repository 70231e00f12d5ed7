#!/usr/bin/env bash
# Apply the upstream pull requests (upstream/*/) to a blender/cycles checkout, as commits.
#
#   scripts/upstream_apply.sh TREE [PR ...]
#
# TREE: a git checkout of blender/cycles whose HEAD is the commit pinned in upstream/BASE and
# whose work tree is clean. Every folder upstream/*/ is one pull request. PR names the folders
# to apply, by name or by the number it starts with (`02` for 02-light-tree-spread); without
# one, every folder. Each pull request applies to BASE on its own: several on one tree stack
# only where they touch no line another touches (a line beside another's is enough to fail, as
# in src/test/CMakeLists.txt, where each adds its test file). Folders are applied in name order
# (LC_ALL=C), and inside a folder the patches its `series` file lists (blank lines and '#'
# comments skipped), or, without a `series` file, its *.patch files in name order (not those of
# its blender/ folder, the same patches for blender/blender). A folder with a `needs` file (one
# folder name a line) is a pull request that builds on others: naming it applies those first.
# Each patch is applied with `git am`, committed by the identity in PATCH_AUTHOR.
#
# On any failure TREE is put back at the commit it had when the script started (git am --abort,
# then a reset to that commit), so nothing is ever left half-applied; the error names the PR
# folder, the patch file and the hunk that failed. On success the applied commits are printed.
#
# Environment (for tests): UPSTREAM_DIR (default: upstream/ of this repository), UPSTREAM_BASE
# (the BASE file; default: $UPSTREAM_DIR/BASE).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
prog=upstream_apply
die() { echo "$prog: $*" >&2; exit 1; }

[ $# -ge 1 ] || die "usage: scripts/upstream_apply.sh TREE [PR ...] (TREE: a blender/cycles git checkout; PR: an upstream/ folder or its number)"
tree=$1
shift
wanted=("$@")
upstream_dir=${UPSTREAM_DIR:-$here/upstream}
base_file=${UPSTREAM_BASE:-$upstream_dir/BASE}

# --- The committer: the one identity of both series (PATCH_AUTHOR, first non-comment line). ---
author=$(sed -n '/^[^#]/{p;q}' "$here/PATCH_AUTHOR" 2>/dev/null || true)
[[ $author =~ ^(.+)\ \<([^>]+)\>$ ]] || die "$here/PATCH_AUTHOR must hold one line 'Name <email>', not '$author'"
name=${BASH_REMATCH[1]}; email=${BASH_REMATCH[2]}

# --- BASE: repository=, commit=<40 hex>, date=YYYY-MM-DD; nothing else. ---
[ -f "$base_file" ] || die "no BASE file at $base_file (it pins the blender/cycles commit: lines repository=URL, commit=<40 hex>, date=YYYY-MM-DD)"
base_commit='' base_repo='' base_date=''
lineno=0
while IFS= read -r line || [ -n "$line" ]; do
  lineno=$((lineno + 1))
  case $line in ''|'#'*) continue ;; esac
  key=${line%%=*} value=${line#*=}
  [ "$key" != "$line" ] || die "$base_file:$lineno: '$line' is not key=value (allowed keys: repository, commit, date)"
  case $key in
    repository) base_repo=$value ;;
    commit)
      [[ $value =~ ^[0-9a-f]{40}$ ]] || die "$base_file:$lineno: commit must be 40 lowercase hex digits, not '$value'"
      base_commit=$value ;;
    date)
      [[ $value =~ ^[0-9]{4}-[0-9]{2}-[0-9]{2}$ ]] || die "$base_file:$lineno: date must be YYYY-MM-DD, not '$value'"
      base_date=$value ;;
    *) die "$base_file:$lineno: unknown key '$key' (allowed keys: repository, commit, date)" ;;
  esac
done < "$base_file"
[ -n "$base_commit" ] || die "$base_file has no commit= line (commit=<40 hex>)"
[ -n "$base_repo" ] || die "$base_file has no repository= line (repository=URL)"
[ -n "$base_date" ] || die "$base_file has no date= line (date=YYYY-MM-DD)"

# --- TREE: the top of a git checkout, HEAD at BASE, clean, no am/rebase in progress. ---
[ -d "$tree" ] || die "TREE '$tree' is not a directory (expected a blender/cycles git checkout)"
tree=$(cd "$tree" && pwd)
top=$(git -C "$tree" rev-parse --show-toplevel 2>/dev/null) ||
  die "TREE '$tree' is not a git checkout (expected a clone of $base_repo)"
[ "$(cd "$top" && pwd -P)" = "$(cd "$tree" && pwd -P)" ] ||
  die "TREE '$tree' is inside the checkout $top; pass its top directory"
head=$(git -C "$tree" rev-parse --verify -q HEAD) || die "TREE '$tree' has no commits"
[ "$head" = "$base_commit" ] ||
  die "TREE '$tree' is at $head, not at the BASE commit $base_commit ($base_date); check that commit out first (git -C '$tree' checkout $base_commit)"
gitdir=$(git -C "$tree" rev-parse --absolute-git-dir)
for d in rebase-apply rebase-merge; do
  [ ! -e "$gitdir/$d" ] || die "TREE '$tree' has a git am/rebase in progress ($gitdir/$d); finish or abort it first"
done
# Untracked files count as dirty too: a patch that adds a file fails if it is already there.
dirty=$(git -C "$tree" status --porcelain --untracked-files=normal)
[ -z "$dirty" ] || die "TREE '$tree' has local changes; commit, stash or remove them first: $(echo "$dirty" | head -3 | tr '\n' ';')"

# --- The patch list, checked completely before anything is applied. ---
[ -d "$upstream_dir" ] || die "no upstream folder at $upstream_dir"
mapfile -t folders < <(find "$upstream_dir" -mindepth 1 -maxdepth 1 -type d ! -name '.*' | LC_ALL=C sort)
if [ ${#wanted[@]} -gt 0 ]; then
  selected=()
  for want in "${wanted[@]}"; do
    match=()
    for pr in "${folders[@]}"; do
      name=$(basename "$pr")
      if [ "$name" = "$want" ] || [ "${name%%-*}" = "$want" ]; then match+=("$pr"); fi
    done
    [ ${#match[@]} -eq 1 ] ||
      die "PR '$want' names ${#match[@]} folders of $upstream_dir (one expected; there are: $(for pr in "${folders[@]}"; do basename "$pr"; done | tr '\n' ' '))"
    printf '%s\n' "${selected[@]}" | grep -qxF "${match[0]}" || selected+=("${match[0]}")
    if [ -f "${match[0]}/needs" ]; then
      while IFS= read -r need || [ -n "$need" ]; do
        need=${need%%#*}; need=${need//[[:space:]]/}
        [ -n "$need" ] || continue
        [ -d "$upstream_dir/$need" ] ||
          die "$(basename "${match[0]}")/needs names '$need', which is not a folder of $upstream_dir"
        printf '%s\n' "${selected[@]}" | grep -qxF "$upstream_dir/$need" || selected+=("$upstream_dir/$need")
      done < "${match[0]}/needs"
    fi
  done
  mapfile -t folders < <(printf '%s\n' "${selected[@]}" | LC_ALL=C sort)
fi
patches=()   # absolute paths
labels=()    # PR-folder/file, for messages
for pr in "${folders[@]}"; do
  pr_name=$(basename "$pr")
  found=()
  if [ -f "$pr/series" ]; then
    lineno=0
    while IFS= read -r entry || [ -n "$entry" ]; do
      lineno=$((lineno + 1))
      entry=${entry%%#*}                                    # a comment, and the blanks around
      entry=${entry#"${entry%%[![:space:]]*}"}; entry=${entry%"${entry##*[![:space:]]}"}
      [ -n "$entry" ] || continue
      case $entry in */*) die "$pr_name/series:$lineno: '$entry' must be a file name in $pr_name/, not a path" ;; esac
      [ -f "$pr/$entry" ] || die "$pr_name/series:$lineno: '$entry' does not exist in $pr"
      found+=("$entry")
    done < "$pr/series"
    [ ${#found[@]} -gt 0 ] || die "$pr_name/series lists no patches"
    # A patch file the series does not list is most likely forgotten: say so, apply the series.
    for f in "$pr"/*.patch; do
      [ -e "$f" ] || continue
      printf '%s\n' "${found[@]}" | grep -qxF "$(basename "$f")" ||
        echo "$prog: warning: $pr_name/$(basename "$f") is not listed in $pr_name/series and is not applied" >&2
    done
  else
    while IFS= read -r f; do found+=("$f"); done < <(cd "$pr" && ls -1 -- *.patch 2>/dev/null | LC_ALL=C sort)
    [ ${#found[@]} -gt 0 ] || die "$pr_name/ has neither a series file nor *.patch files (each upstream/*/ folder is one pull request)"
  fi
  for f in "${found[@]}"; do patches+=("$pr/$f"); labels+=("$pr_name/$f"); done
done

if [ ${#patches[@]} -eq 0 ]; then
  echo "$prog: no pull request folders in $upstream_dir; TREE stays at BASE ${base_commit:0:12}"
  exit 0
fi

# --- Apply. From here on, any exit that is not success puts TREE back at the start commit. ---
start=$head
done_ok=0
rollback() {
  [ $done_ok = 1 ] && return
  # git am --abort restores the state before the current `git am` (and fails harmlessly when
  # none is in progress); the reset undoes the patches that earlier `git am` calls committed.
  git -C "$tree" am --abort >/dev/null 2>&1 || true
  git -C "$tree" reset -q --hard "$start" >/dev/null 2>&1 || true
  if [ "$(git -C "$tree" rev-parse HEAD 2>/dev/null)" = "$start" ] &&
     [ -z "$(git -C "$tree" status --porcelain --untracked-files=normal)" ]; then
    echo "$prog: TREE '$tree' is back at ${start:0:12}, clean" >&2
  else
    echo "$prog: could not restore TREE '$tree' to ${start:0:12}; check it by hand" >&2
  fi
}
trap rollback EXIT
trap 'exit 130' INT TERM

# The hunk header of FILE's hunk whose old range starts at LINE, from the patch text, so that the
# error shows which hunk it is, not only where it should have gone.
hunk_header() {
  awk -v file="$2" -v line="$3" '
    /^diff --git / { infile = ($3 == "a/" file || $4 == "b/" file); next }
    infile && /^@@ / { split($2, r, ","); if (substr(r[1], 2) == line) { print; exit } }
  ' "$1"
}

applied=()
for i in "${!patches[@]}"; do
  patch=${patches[$i]} label=${labels[$i]}
  before=$(git -C "$tree" rev-parse HEAD)
  # The committer in the environment too: GIT_COMMITTER_* in the caller's environment would
  # beat -c user.name. --no-3way: the patches must apply to the pinned BASE as they are, not by
  # a merge; --committer-date-is-author-date: the same BASE and series give the same commit ids.
  if ! out=$(GIT_COMMITTER_NAME=$name GIT_COMMITTER_EMAIL=$email \
             git -C "$tree" -c user.name="$name" -c user.email="$email" -c commit.gpgsign=false \
               am --no-3way --committer-date-is-author-date "$patch" 2>&1); then
    # git apply says "error: patch failed: FILE:LINE" for a hunk that does not match (LINE: where
    # the hunk starts in the old file); other failures (missing file, corrupt patch) get their
    # first "error:" line.
    where=$(printf '%s\n' "$out" | sed -n 's/^error: patch failed: \(.*\):\([0-9][0-9]*\)$/\1:\2/p' | head -1)
    if [ -n "$where" ]; then
      hunk=$(hunk_header "$patch" "${where%:*}" "${where##*:}")
      reason="hunk at $where does not apply${hunk:+ ($hunk)}"
    else
      reason=$(printf '%s\n' "$out" | sed -n 's/^error: //p' | head -1)
      [ -n "$reason" ] || reason=$(printf '%s\n' "$out" | grep -v '^\s*$' | head -1)
    fi
    {
      onto="BASE ${base_commit:0:12}"
      [ "$i" -eq 0 ] || onto="$onto + the $i patch(es) before it"
      echo "$prog: PR ${label%%/*}: patch ${label#*/} does not apply on $onto: $reason"
      # git's own lines, less its advice to --continue/--skip: this script aborts instead.
      printf '%s\n' "$out" | grep -v -e '^hint:' -e 'git am --continue' -e 'git am --skip' \
        -e 'git am --abort' | sed 's/^/    git am: /'
    } >&2
    exit 1
  fi
  while IFS= read -r c; do applied+=("$c $label"); done < <(git -C "$tree" rev-list --reverse "$before"..HEAD)
done

done_ok=1
echo "$prog: applied ${#applied[@]} commit(s) from ${#patches[@]} patch(es) on ${base_commit:0:12} in $tree:"
for entry in "${applied[@]}"; do
  c=${entry%% *}
  printf '  %s  %-40s %s\n' "$(git -C "$tree" rev-parse --short=12 "$c")" "${entry#* }" \
    "$(git -C "$tree" log -1 --format=%s "$c")"
done
