#!/usr/bin/env python3
"""Bring the pinned real-world .blend files into a local cache.

usage: python scripts/real_blends/fetch_blends.py [--mirror DIR] [--cache DIR]

The exporter is tested on .blend files that other people made and published
(add-on test suites, demo scenes, render-engine comparisons), of many Blender
versions and kinds; pins.json beside this script lists them: repository, commit,
path, sha256, size, licence, the Blender version that saved each, what it
exercises. The files themselves are not in git: they are binary, several MB in
all, not ours, and under their own licences (GPL, Apache, MIT, zlib), so we
fetch them for local testing instead of redistributing them.

Source: the bare git snapshots that the session's fetch tool leaves under the
mirror directory (default /work/.mirror), one per repository, named
OWNER+NAME/repo (or OWNER+NAME/repo/.git). Each file is read from its pinned
commit with `git cat-file`, so a newer snapshot still works.

Cache (default $LTAB_REAL_BLENDS, else ~/.cache/light-tree-ab/real-blends):
  NAME.blend                      a file that needs no other file;
  NAME/<path in repo>             a file with linked libraries or textures, and
                                  those (pins with "library_of": NAME) beside it
                                  in the same relative places, so that "//..."
                                  paths inside it resolve;
  index.json                      name -> cached path, saved_by and kinds of
                                  every file that is not a library.

Files already cached with the right sha256 are skipped (no mirror needed).
Every file is read and checked before any is written, and each is written to a
temporary name and renamed, so a failure leaves no partial file. On a missing
mirror, commit or file, or a checksum mismatch it prints one line saying what to
do and exits 1.
"""
import argparse
import hashlib
import json
import os
import subprocess
import sys
import tempfile
from pathlib import Path

HERE = Path(__file__).resolve().parent
# The tests read the cache from $LTAB_REAL_BLENDS too, so honour it here as the default.
DEFAULT_CACHE = Path(os.environ.get("LTAB_REAL_BLENDS") or Path.home() / ".cache" / "light-tree-ab" / "real-blends")


class Failure(Exception):
    pass


def cache_path(pin, groups, cache):
    """Where a pin lives in the cache (see the layout in the docstring)."""
    group = pin.get("library_of") or (pin["name"] if pin["name"] in groups else None)
    if group is None:
        return cache / (pin["name"] + Path(pin["path"]).suffix)
    return cache / group / pin["path"]


def find_git_dir(mirror, repo):
    """The bare git directory that `fetch github:OWNER/NAME` made for repo.

    fetch names the folder OWNER+NAME as it was typed, so match it without
    regard to case; a snapshot is either a bare repo or a clone with .git.
    """
    want = repo.replace("/", "+").lower()
    tops = [mirror / repo.replace("/", "+")]
    if mirror.is_dir():
        tops += [d for d in mirror.iterdir() if d.name.lower() == want]
    for top in tops:
        for d in (top / "repo" / ".git", top / "repo", top / ".git", top):
            if (d / "HEAD").is_file() and (d / "objects").is_dir():
                return d
    return None


def git(git_dir, *args):
    return subprocess.run(["git", f"--git-dir={git_dir}", *args], capture_output=True)


def read_pinned(pin, mirror, target):
    """The pinned bytes from the mirror, checked; raises Failure with the advice line."""
    repo, where = pin["repo"], f'{pin["repo"]}:{pin["path"]}'
    manual = f"or put the file (sha256 {pin['sha256']}) at {target}"
    git_dir = find_git_dir(mirror, repo)
    if git_dir is None:
        raise Failure(f"no mirror of {repo} under {mirror}: fetch github:{repo} with the session's fetch tool, {manual}")
    if git(git_dir, "cat-file", "-e", pin["commit"] + "^{commit}").returncode:
        raise Failure(f"mirror {git_dir} lacks commit {pin['commit']} for {where}: fetch github:{repo} again, {manual}")
    blob = git(git_dir, "cat-file", "blob", f'{pin["commit"]}:{pin["path"]}')
    if blob.returncode:
        # Snapshots leave out files of 4 MiB and more (none is pinned) and Git LFS content.
        raise Failure(f"{where} at {pin['commit'][:12]} is not in the mirror {git_dir}: check the pin's path and commit "
                      f"(snapshots omit files of 4 MiB and more), {manual}")
    data = blob.stdout
    got = hashlib.sha256(data).hexdigest()
    if got != pin["sha256"]:
        what = "a Git LFS pointer" if data.startswith(b"version https://git-lfs") else f"sha256 {got[:16]}…, {len(data)} bytes"
        raise Failure(f"checksum mismatch for {where} at {pin['commit'][:12]} (got {what}; pinned {pin['sha256'][:16]}…, "
                      f"{pin['bytes']} bytes): re-check and re-pin it in pins.json, {manual}")
    return data


def write_atomic(path, data):
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".part")
    try:
        with os.fdopen(fd, "wb") as f:
            f.write(data)
        os.chmod(tmp, 0o644)  # mkstemp makes it 0600; these are ordinary readable files
        os.replace(tmp, path)
    except BaseException:
        os.unlink(tmp)
        raise


def sha256_of(path):
    try:
        return hashlib.sha256(path.read_bytes()).hexdigest()
    except OSError:
        return None


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter, usage=argparse.SUPPRESS)
    ap.add_argument("--mirror", type=Path, default=Path("/work/.mirror"), help="where fetch put the git snapshots (default /work/.mirror)")
    ap.add_argument("--cache", type=Path, default=DEFAULT_CACHE, help=f"cache folder (default {DEFAULT_CACHE})")
    ap.add_argument("--pins", type=Path, default=HERE / "pins.json", help=argparse.SUPPRESS)
    args = ap.parse_args(argv)

    pins = json.loads(args.pins.read_text())
    groups = {p["library_of"] for p in pins if p.get("library_of")}
    todo = []  # (pin, target, bytes) for files not yet cached
    for pin in pins:
        target = cache_path(pin, groups, args.cache)
        if sha256_of(target) == pin["sha256"]:
            print(f"cached  {pin['name']:36} {target}")
            continue
        try:
            todo.append((pin, target, read_pinned(pin, args.mirror, target)))
        except Failure as e:
            print(f"error: {e}", file=sys.stderr)
            return 1
    for pin, target, data in todo:
        write_atomic(target, data)
        print(f"fetched {pin['name']:36} {target}")

    index = {p["name"]: {"path": str(cache_path(p, groups, args.cache)), "saved_by": p["saved_by"], "kinds": p["kinds"]}
             for p in pins if not p.get("library_of")}
    write_atomic(args.cache / "index.json", (json.dumps(index, indent=1) + "\n").encode())
    return 0


if __name__ == "__main__":
    sys.exit(main())
