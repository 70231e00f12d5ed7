#!/usr/bin/env python3
"""Write a pull request of upstream/ from its commits, twice: for the standalone blender/cycles
(the commits as they are) and for blender/blender, whose `intern/cycles/` is the standalone's
`src/` (and `intern/cycles/test/` its `src/test/`).

    python scripts/upstream_export.py export TREE REVS PR_DIR
        TREE: a blender/cycles checkout; REVS: the PR's commits (e.g. BASE..pr02). Writes
        PR_DIR/NNNN-*.patch (`git format-patch --zero-commit --no-signature`, the author of
        PATCH_AUTHOR) and PR_DIR/blender/NNNN-*.patch, replacing the patches there.
    python scripts/upstream_export.py check [PR_DIR ...]
        Each PR_DIR/blender/ (default: every upstream/*/) holds exactly the blender/blender form
        of PR_DIR's patches. Exit 1 with one line naming the first that does not.

The blender/blender form changes the paths only: `src/X` becomes `intern/cycles/X` in the
`diff --git`, `---`/`+++`, rename/copy lines, the diffstat and its `create mode` lines. A patch
that touches a file outside `src/` (the standalone's own build files and examples) has no
blender/blender form: an error.
"""
from __future__ import annotations

import re
import subprocess
import sys
import tempfile
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
UPSTREAM = REPO / "upstream"
STANDALONE, BLENDER = "src/", "intern/cycles/"


class ExportError(Exception):
    """A one-line reason the export or the check failed."""


def _path(path: str, where: str) -> str:
    if not path.startswith(STANDALONE):
        raise ExportError(f"{where}: '{path}' is outside {STANDALONE}, so it has no "
                          f"blender/blender path (blender/blender's {BLENDER} is the "
                          f"standalone's {STANDALONE})")
    return BLENDER + path[len(STANDALONE):]


_DIFF_GIT = re.compile(r"^diff --git a/(\S+) b/(\S+)$")
_FILE_LINE = re.compile(r"^(---|\+\+\+) ([ab])/(\S+)$")
_RENAME = re.compile(r"^(rename|copy) (from|to) (\S+)$")
_MODE = re.compile(r"^ (create|delete) mode (\d+) (\S+)$")
_STAT = re.compile(r"^ (\S+)( +)\| (.*)$")


def to_blender(text: str, name: str = "patch") -> str:
    """The patch `text` (a `git format-patch` file of blender/cycles) for blender/blender."""
    head, sep, rest = text.partition("\n---\n")
    if not sep:
        raise ExportError(f"{name}: no '---' line after the message: not a git format-patch file")
    stat, sep, diff = rest.partition("\ndiff --git ")
    if not sep:
        raise ExportError(f"{name}: no 'diff --git' line: the patch changes nothing")
    diff = "diff --git " + diff
    # The diffstat: paths renamed, the '|' column aligned again as git aligns it.
    lines = stat.split("\n")
    rows = [(i, m) for i, m in ((i, _STAT.match(l)) for i, l in enumerate(lines)) if m]
    renamed = {i: _path(m.group(1), name) for i, m in rows}
    width = max((len(p) for p in renamed.values()), default=0)
    for i, m in rows:
        lines[i] = f" {renamed[i].ljust(width)} | {m.group(3)}"
    for i, line in enumerate(lines):
        mode = _MODE.match(line)
        if mode:
            lines[i] = f" {mode.group(1)} mode {mode.group(2)} {_path(mode.group(3), name)}"
    out = []
    in_hunk = False
    for line in diff.split("\n"):
        m = _DIFF_GIT.match(line)
        if m:
            in_hunk = False
            out.append(f"diff --git a/{_path(m.group(1), name)} b/{_path(m.group(2), name)}")
            continue
        if line.startswith("@@"):
            in_hunk = True
        elif not in_hunk:
            m = _FILE_LINE.match(line)
            if m:
                line = f"{m.group(1)} {m.group(2)}/{_path(m.group(3), name)}"
            m = _RENAME.match(line)
            if m:
                line = f"{m.group(1)} {m.group(2)} {_path(m.group(3), name)}"
        out.append(line)
    return head + "\n---\n" + "\n".join(lines) + "\n" + "\n".join(out)


def patches(pr_dir: Path) -> list[Path]:
    found = sorted(pr_dir.glob("[0-9][0-9][0-9][0-9]-*.patch"))
    if not found:
        raise ExportError(f"{pr_dir} holds no NNNN-*.patch files")
    return found


def check(pr_dir: Path) -> None:
    blender = pr_dir / "blender"
    want = {p.name: to_blender(p.read_text(), f"{pr_dir.name}/{p.name}") for p in patches(pr_dir)}
    have = {p.name: p for p in blender.glob("*.patch")} if blender.is_dir() else {}
    for name, text in want.items():
        if name not in have:
            raise ExportError(f"{pr_dir.name}/blender/{name} is missing (run "
                              f"scripts/upstream_export.py export)")
        if have[name].read_text() != text:
            raise ExportError(f"{pr_dir.name}/blender/{name} is not the blender/blender form of "
                              f"{pr_dir.name}/{name} (run scripts/upstream_export.py export)")
    extra = sorted(set(have) - set(want))
    if extra:
        raise ExportError(f"{pr_dir.name}/blender/{extra[0]} has no standalone patch in "
                          f"{pr_dir.name}/")


def _author() -> tuple[str, str]:
    line = next((l for l in (REPO / "PATCH_AUTHOR").read_text().splitlines()
                 if l.strip() and not l.startswith("#")), "")
    m = re.fullmatch(r"(.+) <([^>]+)>", line)
    if not m:
        raise ExportError(f"PATCH_AUTHOR must hold one line 'Name <email>', not '{line}'")
    return m.group(1), m.group(2)


def export(tree: Path, revs: str, pr_dir: Path) -> list[str]:
    name, email = _author()
    with tempfile.TemporaryDirectory() as tmp:
        cmd = ["git", "-C", str(tree), "-c", f"user.name={name}", "-c", f"user.email={email}",
               "format-patch", "-q", "--no-signature", "--zero-commit", "-o", tmp, revs]
        run = subprocess.run(cmd, capture_output=True, text=True)
        if run.returncode != 0:
            raise ExportError(f"git format-patch {revs} in {tree} failed: "
                              f"{(run.stderr.strip().splitlines() or ['?'])[-1]}")
        made = sorted(Path(tmp).glob("*.patch"))
        if not made:
            raise ExportError(f"{revs} in {tree} holds no commits")
        texts = {}
        for p in made:
            text = re.sub(r"^From: .*$", f"From: {name} <{email}>", p.read_text(), count=1,
                          flags=re.M)
            texts[p.name] = (text, to_blender(text, p.name))
    (pr_dir / "blender").mkdir(parents=True, exist_ok=True)
    for old in [*pr_dir.glob("[0-9][0-9][0-9][0-9]-*.patch"),
                *(pr_dir / "blender").glob("*.patch")]:
        old.unlink()
    for file, (standalone, blender) in texts.items():
        (pr_dir / file).write_text(standalone)
        (pr_dir / "blender" / file).write_text(blender)
    return sorted(texts)


def main(argv: list[str]) -> int:
    if argv in (["-h"], ["--help"]):
        print(__doc__.strip())
        return 0
    if argv[:1] == ["export"] and len(argv) == 4:
        tree, revs, pr_dir = Path(argv[1]), argv[2], Path(argv[3])
        written = export(tree, revs, pr_dir)
        print(f"upstream_export: wrote {len(written)} patch(es) to {pr_dir} and {pr_dir}/blender")
        return 0
    if argv[:1] == ["check"]:
        dirs = [Path(a) for a in argv[1:]] or sorted(
            p for p in UPSTREAM.iterdir() if p.is_dir() and not p.name.startswith("."))
        for d in dirs:
            check(d)
        print(f"upstream_export: blender/ of {len(dirs)} PR folder(s) up to date")
        return 0
    raise ExportError("usage: upstream_export.py export TREE REVS PR_DIR | check [PR_DIR ...]")


if __name__ == "__main__":
    try:
        sys.exit(main(sys.argv[1:]))
    except ExportError as e:
        print(f"upstream_export: error: {e}", file=sys.stderr)
        sys.exit(1)
