"""The shape of both patch series, checked offline (issues 13 and 23): one author for every
patch, the upstream pull requests' titles and messages in Blender's style (`Cycles: ` or
`Fix: Cycles: `, bodies of 5 to 20 lines) naming nothing of this project, no `noinline` added
against upstream's inlining tuning, their C++ formatted as upstream formats it (clang-format with
the project's .clang-format, which restates upstream's settings), and each PR folder's README
saying how to apply it to blender/blender beside the scenes/ its numbers came from. The applied
tree itself is checked in a session with the fetched tree: `git clang-format --diff BASE`
(docs/upstream.md)."""
from __future__ import annotations

import re
import shutil
import subprocess
from dataclasses import dataclass, field
from pathlib import Path

import pytest

from conftest import REPO

CLANG_FORMAT = shutil.which("clang-format")
STYLE = REPO / ".clang-format"
SERIES_432 = sorted((REPO / "cycles_patch").glob("*.patch"))
UPSTREAM = sorted((REPO / "upstream").glob("*/*.patch"))
AUTHOR = next(l for l in (REPO / "PATCH_AUTHOR").read_text().splitlines()
              if l.strip() and not l.startswith("#"))
# Names of this project that an upstream message must not carry (issue 13: "no paths or names
# of this project"): its scripts, scenes, tools and words for its own things.
PROJECT_WORDS = re.compile(r"bench_\w+|\w+\.py\b|blend_files|\.blend\b|Figure[- ]?1|figure1|"
                           r"stress matrix|Light Tree A/B|light-tree-ab|ltab|cycles_patch|"
                           r"4\.3\.2 series|issue #?\d+", re.I)
# Names of this project's own tools and series that a PR's README must not carry either (it may
# name .blend and .py files: the scenes it ships, Blender's render_report.py).
README_PROJECT_WORDS = re.compile(r"Light Tree A/B|light-tree-ab|ltab|cycles_patch|blend_files|"
                                  r"bench_\w+|upstream_\w+\.(py|sh)|scripts/|4\.3\.2 series|"
                                  r"issue #?\d+", re.I)
CPP = (".cpp", ".h", ".hpp", ".cc")
PR_DIRS = sorted(p for p in (REPO / "upstream").iterdir() if p.is_dir())


@dataclass
class FileDiff:
    path: str
    new: bool
    hunks: list[list[str]] = field(default_factory=list)   # each hunk's lines, with +/-/space


@dataclass
class Patch:
    author: str
    subject: str
    body: list[str]
    files: list[FileDiff]


def parse(path: Path) -> Patch:
    text = path.read_text()
    head, _, rest = text.partition("\n\n")
    fields: dict[str, str] = {}
    key = ""
    for line in head.splitlines():
        if line.startswith(" ") and key:
            fields[key] += line          # a folded header line
        elif ": " in line:
            key, _, value = line.partition(": ")
            fields[key] = value
    subject = re.sub(r"^\[PATCH[^\]]*\]\s*", "", fields["Subject"])
    message, _, diff = rest.partition("\n---\n")
    files: list[FileDiff] = []
    lines = diff.splitlines()
    for i, line in enumerate(lines):
        if line.startswith("diff --git "):
            files.append(FileDiff(line.split(" b/", 1)[1], False))
        elif line.startswith("--- /dev/null") and files:
            files[-1].new = True
        elif line.startswith("@@") and files:
            files[-1].hunks.append([])
        elif files and files[-1].hunks and line[:1] in ("+", "-", " ") and \
                not line.startswith(("+++ ", "--- ")):
            files[-1].hunks[-1].append(line)
    return Patch(fields["From"], subject, message.splitlines(), files)


@pytest.mark.parametrize("path", SERIES_432 + UPSTREAM, ids=lambda p: p.name[:40])
def test_every_patch_of_both_series_has_the_one_author(path):
    assert parse(path).author == AUTHOR


@pytest.mark.parametrize("path", UPSTREAM, ids=lambda p: p.parent.name + "/" + p.name[:30])
def test_upstream_title_is_an_imperative_cycles_title(path):
    """`Cycles: ` and an imperative verb, or `Fix: Cycles: ` and what was broken (Blender's fix
    titles describe the bug: "Fix: Cycles: Build failure when ...")."""
    subject = parse(path).subject
    assert subject.startswith(("Cycles: ", "Fix: Cycles: ")), subject
    assert len(subject) <= 80, f"{len(subject)} characters: {subject}"
    if subject.startswith("Fix: "):
        return
    # The verb after the last "Area: " prefix: imperative, not "Adds", "Added", "Adding".
    verb = re.split(r": ", subject)[-1].split()[0]
    assert not re.search(r"(ed|ing)$", verb) and not re.fullmatch(r"[A-Za-z]+[^s]s", verb), \
        f"'{verb}' is not an imperative verb: {subject}"


def body_lines(p: Patch) -> list[str]:
    """The message below the title, without the blank lines around it."""
    lines = list(p.body)
    while lines and not lines[0].strip():
        lines.pop(0)
    while lines and not lines[-1].strip():
        lines.pop()
    return lines


@pytest.mark.parametrize("path", UPSTREAM, ids=lambda p: p.parent.name + "/" + p.name[:30])
def test_upstream_message_is_5_to_20_lines(path):
    """What and why, the formula, the numbers; the long story goes in the PR's README."""
    n = len(body_lines(parse(path)))
    assert 5 <= n <= 20, f"the message body has {n} lines"


@pytest.mark.parametrize("path", UPSTREAM, ids=lambda p: p.parent.name + "/" + p.name[:30])
def test_upstream_code_adds_no_noinline(path):
    """abf3c61d0 tuned the kernel's inlining (it removed `noinline` from light_tree_sample())."""
    added = [l for f in parse(path).files for h in f.hunks for l in h if l.startswith("+")]
    assert not [l for l in added if "noinline" in l]


def test_no_disk_share_of_one_ninetieth():
    """The disk's share of a 2.2 m square light of 5 degree spread 3 m away is pi r^2 / (3 A),
    1/269; 1/90 was pi r^2 / A."""
    for f in sorted((REPO / "upstream").rglob("*")):
        if f.is_file() and f.suffix in (".patch", ".md"):
            assert "1/90" not in f.read_text(errors="replace"), f


def test_the_sky_fix_names_where_the_check_was_lost():
    """The sky type check was dropped in 0304df60d, when only the two scattering models existed;
    10d4bb7ce brought Preetham and Hosek / Wilkie back without it."""
    [path] = sorted((REPO / "upstream").glob("*sky*/0*.patch"))
    p = parse(path)
    assert p.subject.startswith("Fix: Cycles: ")
    assert "10d4bb7ce" in "\n".join(p.body)


@pytest.mark.parametrize("pr", PR_DIRS, ids=lambda p: p.name)
def test_readme_says_how_to_apply_to_blender_and_ships_its_scenes(pr):
    text = (pr / "README.md").read_text()
    assert "blender/blender" in text and "git am" in text and "intern/cycles" in text
    assert "blender/" in text and (pr / "blender").is_dir()
    found = README_PROJECT_WORDS.search(text)
    assert not found, f"'{found.group(0)}' in {pr.name}/README.md"
    scenes = sorted(p.name for p in (pr / "scenes").iterdir()) if (pr / "scenes").is_dir() else []
    assert scenes, f"{pr.name}/scenes/ is missing or empty"
    missing = [s for s in scenes if s not in text]
    assert not missing, f"{pr.name}/README.md does not name {missing}"


@pytest.mark.parametrize("path", UPSTREAM, ids=lambda p: p.parent.name + "/" + p.name[:30])
def test_upstream_message_names_nothing_of_this_project_and_fits_72_columns(path):
    p = parse(path)
    for line in [p.subject, *p.body]:
        found = PROJECT_WORDS.search(line)
        assert not found, f"'{found.group(0)}' in: {line}"
    long = [line for line in p.body if len(line) > 72]
    assert not long, long


def _clang_format(code: str, lines: list[tuple[int, int]] | None = None,
                  name: str = "x.cpp") -> str:
    cmd = [CLANG_FORMAT, f"--style=file:{STYLE}", f"--assume-filename={name}"]
    cmd += [f"--lines={a}:{b}" for a, b in lines or []]
    return subprocess.run(cmd, input=code, capture_output=True, text=True, check=True).stdout


def unformatted(f: FileDiff) -> list[str]:
    """The added lines of `f` that clang-format would change: a new file as a whole; a change
    hunk by hunk, each hunk's new side formatted only on its added lines (its context keeps
    the indentation the hunk starts at)."""
    bad = []
    if f.new:
        code = "\n".join(l[1:] for h in f.hunks for l in h if l[0] == "+") + "\n"
        if _clang_format(code, name=f.path) != code:
            bad.append(f"{f.path}: the new file is not clang-formatted")
        return bad
    for hunk in f.hunks:
        new = [l for l in hunk if l[0] != "-"]
        # A preprocessor line's indentation (IndentPPDirectives) depends on the #if nesting
        # around the hunk, which the hunk does not show: left to the in-session tree check.
        added = [i + 1 for i, l in enumerate(new) if l[0] == "+" and
                 not l[1:].lstrip().startswith("#")]
        if not added:
            continue
        if not any(_hunk_is_formatted(*start, f.path) for start in _starts(new, added)):
            first = next(l for l in new if l[0] == "+")
            bad.append(f"{f.path}: hunk at '{first[1:].strip()[:60]}' is not clang-formatted")
    return bad


def _hunk_is_formatted(new: list[str], added: list[int], name: str) -> bool:
    code = "\n".join(l[1:] for l in new) + "\n"
    # clang-format drops blank lines at the end of a file, which a hunk's context may end with.
    return _clang_format(code, [(i, i) for i in added], name).rstrip("\n") == code.rstrip("\n")


def _starts(new: list[str], added: list[int]):
    """The hunk as it is, then from each place before its first added line where a statement,
    a block or a comment ends. A hunk's context may start inside a call's arguments (clang-format
    would align the added lines after them) or inside a comment: the added lines are formatted
    where the code around them starts, if at one of these places they are left as they are.
    From such a place, a block is opened at the indentation the rest starts at, so that
    clang-format indents it as it is indented in the file."""
    yield new, added
    first_added = added[0] - 1
    for end, line in enumerate(new[:first_added]):
        if not line[1:].rstrip().endswith((";", "{", "}", "*/")):
            continue
        rest = new[end + 1:]
        # The indentation of the first line with code: a blank line after the statement has none.
        code = next((l[1:] for l in rest if l[1:].strip()), "")
        indent = len(code) - len(code.lstrip())
        opener = [" " + " " * max(indent - 2, 0) + "{"] if indent >= 2 else []
        shift = end + 1 - len(opener)
        yield opener + rest, [i - shift for i in added]


@pytest.mark.parametrize("path", UPSTREAM, ids=lambda p: p.parent.name + "/" + p.name[:30])
def test_upstream_code_is_clang_formatted(path):
    assert CLANG_FORMAT, "clang-format is missing (scripts/install_deps.sh installs it)"
    p = parse(path)
    bad = [b for f in p.files if f.path.endswith(CPP) for b in unformatted(f)]
    assert not bad, bad
    for f in p.files:
        for hunk in f.hunks:
            for line in hunk:
                if line[0] == "+" and f.path.endswith(CPP):
                    assert "\t" not in line and line == line.rstrip(), (f.path, line)


def test_the_format_check_finds_a_badly_formatted_hunk():
    """A negative control: the same check on a hunk whose added line is misformatted."""
    assert CLANG_FORMAT, "clang-format is missing (scripts/install_deps.sh installs it)"
    good = FileDiff("src/scene/x.cpp", False, [[" void f()", " {", "+  int x = 1;", " }"]])
    bad = FileDiff("src/scene/x.cpp", False, [[" void f()", " {", "+  int  x=1 ;", " }"]])
    assert unformatted(good) == []
    assert len(unformatted(bad)) == 1
    # A hunk whose context starts inside a call's arguments: formatted, and not.
    tail = ["                     b,", "                     c);"]
    good = FileDiff("src/scene/x.cpp", False, [[*map(" ".__add__, tail),
                                                 "+  if (x) {", "+    y *= z;", "+  }", " }"]])
    bad = FileDiff("src/scene/x.cpp", False, [[*map(" ".__add__, tail),
                                                "+  if (x) {", "+    y  *=z;", "+  }", " }"]])
    assert unformatted(good) == []
    assert len(unformatted(bad)) == 1
    # A hunk whose context closes an inner block, leaves a blank line before the change and
    # ends with a blank line.
    head = ["      y *= 2.0f; /* why */", "    }", ""]
    good = FileDiff("src/scene/x.cpp", False, [[*map(" ".__add__, head),
                                                 "+    if (x && !z) {", "       y *= z;", "     }",
                                                 " "]])
    bad = FileDiff("src/scene/x.cpp", False, [[*map(" ".__add__, head),
                                                "+    if (x&&!z) {", "       y *= z;", "     }",
                                                " "]])
    assert unformatted(good) == []
    assert len(unformatted(bad)) == 1
    # A hunk whose context starts inside a comment.
    good = FileDiff("src/scene/x.cpp", False, [[" *", " * License. */", " ", "+/* A. */", " "]])
    bad = FileDiff("src/scene/x.cpp", False, [[" *", " * License. */", " ", "+ /* A. */", " "]])
    assert unformatted(good) == []
    assert len(unformatted(bad)) == 1
