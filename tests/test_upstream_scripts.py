"""scripts/upstream_apply.sh on a tiny git repository and a fake upstream/ folder (offline: no
blender/cycles tree needed): a patch that does not apply stops everything with one message that
names the PR folder, the patch and the hunk, and leaves the tree at its starting commit, clean;
patches that apply become commits in folder order, then series order, committed by PATCH_AUTHOR."""
from __future__ import annotations

import os
import re
import subprocess
from pathlib import Path

import pytest

from conftest import REPO

APPLY = REPO / "scripts" / "upstream_apply.sh"
LINES = [f"line {i}" for i in range(1, 21)]


def git(repo: Path, *args: str, env: dict | None = None) -> str:
    return subprocess.run(["git", "-C", str(repo), *args], check=True, capture_output=True,
                          text=True, env=env).stdout.strip()


def patch_author() -> tuple[str, str]:
    line = next(l for l in (REPO / "PATCH_AUTHOR").read_text().splitlines()
                if l and not l.startswith("#"))
    name, email = re.fullmatch(r"(.+) <([^>]+)>", line).groups()
    return name, email


@pytest.fixture
def env(tmp_path) -> dict:
    """No user or system git configuration (CI has none either; am.threeWay and the like must
    not change the result), and an identity for the fixture's own commits only."""
    home = tmp_path / "home"
    home.mkdir()
    return dict(os.environ, HOME=str(home), GIT_CONFIG_NOSYSTEM="1",
                GIT_AUTHOR_NAME="Fixture", GIT_AUTHOR_EMAIL="fixture@example.invalid",
                GIT_COMMITTER_NAME="Fixture", GIT_COMMITTER_EMAIL="fixture@example.invalid",
                GIT_AUTHOR_DATE="2026-07-13T12:00:00Z", GIT_COMMITTER_DATE="2026-07-13T12:00:00Z")


def make_patch(work: Path, out: Path, subject: str, edits: dict[str, list[str]], env: dict,
               context_edits: dict[str, list[str]] | None = None) -> Path:
    """A `git format-patch` file of `edits` (file → new lines) on work's HEAD. With
    context_edits, the patch is made on top of those changes (then dropped), so its context does
    not match HEAD: a patch that does not apply."""
    base = git(work, "rev-parse", "HEAD", env=env)
    if context_edits:
        for name, lines in context_edits.items():
            (work / name).write_text("\n".join(lines) + "\n")
        git(work, "commit", "-qam", "context", env=env)
    for name, lines in edits.items():
        (work / name).write_text("\n".join(lines) + "\n")
    git(work, "add", "-A", env=env)
    git(work, "commit", "-qm", subject, env=env)
    out.mkdir(parents=True, exist_ok=True)
    made = git(work, "format-patch", "-1", "-o", str(out), env=env)
    git(work, "reset", "-q", "--hard", base, env=env)
    return Path(made)


@pytest.fixture
def setup(tmp_path, env):
    """tree: a repository at its base commit; upstream: BASE pinning it and two PR folders."""
    tree = tmp_path / "tree"
    tree.mkdir()
    git(tree, "init", "-q", env=env)
    (tree / "a.txt").write_text("\n".join(LINES) + "\n")
    (tree / "b.txt").write_text("\n".join(LINES) + "\n")
    git(tree, "add", "-A", env=env)
    git(tree, "commit", "-qm", "base", env=env)
    base = git(tree, "rev-parse", "HEAD", env=env)

    upstream = tmp_path / "upstream"
    upstream.mkdir()
    (upstream / "BASE").write_text(f"repository=https://example.invalid/cycles\ncommit={base}\n"
                                   "date=2026-07-13\n")
    work = tmp_path / "work"
    git(tmp_path, "clone", "-q", str(tree), str(work), env=env)
    first = upstream / "001-first"
    make_patch(work, first, "Cycles: first", {"a.txt": ["changed 1"] + LINES[1:]}, env)
    # 002-second: its series applies 0002 before 0001 (not name order); both apply.
    second = upstream / "002-second"
    p1 = make_patch(work, second, "Cycles: second A", {"new.txt": ["new"]}, env)
    p2 = make_patch(work, second, "Cycles: second B",
                    {"a.txt": LINES[:15] + ["changed 16"] + LINES[16:]}, env)
    p1 = p1.rename(second / "0001-second-a.patch")
    p2 = p2.rename(second / "0002-second-b.patch")
    (second / "series").write_text("# B first\n0002-second-b.patch\n\n0001-second-a.patch\n")
    return {"tree": tree, "base": base, "upstream": upstream, "work": work}


def add_failing_pr(setup, env) -> tuple[Path, str]:
    """003-third: a patch whose context (line 10 of b.txt) differs from the tree's."""
    bad = make_patch(setup["work"], setup["upstream"] / "003-third", "Cycles: third",
                     {"b.txt": LINES[:10] + ["changed 11"] + LINES[11:]}, env,
                     context_edits={"b.txt": LINES[:9] + ["not line 10"] + LINES[10:]})
    hunk = next(l for l in bad.read_text().splitlines() if l.startswith("@@ "))
    return bad, hunk


def run_apply(setup, env, tree: Path | None = None, prs: tuple[str, ...] = (), **extra: str):
    return subprocess.run([str(APPLY), str(tree or setup["tree"]), *prs], capture_output=True,
                          text=True, timeout=120,
                          env=dict(env, UPSTREAM_DIR=str(setup["upstream"]), **extra))


def assert_untouched(setup, env):
    assert git(setup["tree"], "rev-parse", "HEAD", env=env) == setup["base"]
    assert git(setup["tree"], "status", "--porcelain", "--untracked-files=all", env=env) == ""
    gitdir = setup["tree"] / ".git"
    assert not (gitdir / "rebase-apply").exists() and not (gitdir / "rebase-merge").exists()


def test_failing_patch_names_pr_patch_and_hunk_and_rolls_back(setup, env):
    bad, hunk = add_failing_pr(setup, env)
    proc = run_apply(setup, env)
    assert proc.returncode == 1, proc.stderr
    first = next(l for l in proc.stderr.splitlines() if l.startswith("upstream_apply:"))
    assert "PR 003-third" in first and bad.name in first
    start = re.match(r"@@ -(\d+)", hunk).group(1)
    assert f"b.txt:{start}" in first and hunk in first
    assert "back at" in proc.stderr
    assert_untouched(setup, env)
    # The rollback had work to do: the three earlier patches were committed before the failure.
    reflog = git(setup["tree"], "reflog", "--format=%gs", env=env)
    assert "Cycles: first" in reflog and "Cycles: second A" in reflog


def test_corrupt_patch_is_reported_and_rolls_back(setup, env):
    pr = setup["upstream"] / "003-corrupt"
    pr.mkdir()
    (pr / "0001-corrupt.patch").write_text("From: X <x@example.invalid>\nSubject: [PATCH] x\n\n"
                                           "---\ndiff --git a/a.txt b/a.txt\n--- a/a.txt\n"
                                           "+++ b/a.txt\n@@ -1,3 +1,3 @@\n garbage\n")
    proc = run_apply(setup, env)
    assert proc.returncode == 1
    assert "PR 003-corrupt: patch 0001-corrupt.patch does not apply" in proc.stderr
    assert_untouched(setup, env)


def test_patches_apply_in_folder_then_series_order_committed_by_patch_author(setup, env):
    proc = run_apply(setup, env)
    assert proc.returncode == 0, proc.stderr
    subjects = git(setup["tree"], "log", "--reverse", "--format=%s", f"{setup['base']}..HEAD",
                   env=env).splitlines()
    assert subjects == ["Cycles: first", "Cycles: second B", "Cycles: second A"]
    name, email = patch_author()
    committers = set(git(setup["tree"], "log", "--format=%cn <%ce>", f"{setup['base']}..HEAD",
                         env=env).splitlines())
    assert committers == {f"{name} <{email}>"}
    assert "applied 3 commit(s)" in proc.stdout and "002-second/0002-second-b.patch" in proc.stdout
    # The same BASE and series give the same commit ids (committer date = author date).
    head = git(setup["tree"], "rev-parse", "HEAD", env=env)
    git(setup["tree"], "reset", "-q", "--hard", setup["base"], env=env)
    assert run_apply(setup, env).returncode == 0
    assert git(setup["tree"], "rev-parse", "HEAD", env=env) == head


def test_named_pull_requests_apply_alone(setup, env):
    """A PR named by its folder or its number applies on its own; another folder's failing patch
    and its blender/ copies are not applied."""
    add_failing_pr(setup, env)
    copy = setup["upstream"] / "002-second" / "blender"
    copy.mkdir()
    (copy / "0001-second-a.patch").write_text("not a patch\n")
    for prs in (("002",), ("002-second",), ("002", "002-second")):
        proc = run_apply(setup, env, prs=prs)
        assert proc.returncode == 0, proc.stderr
        subjects = git(setup["tree"], "log", "--reverse", "--format=%s",
                       f"{setup['base']}..HEAD", env=env).splitlines()
        assert subjects == ["Cycles: second B", "Cycles: second A"], prs
        git(setup["tree"], "reset", "-q", "--hard", setup["base"], env=env)
    proc = run_apply(setup, env, prs=("001", "002"))
    assert proc.returncode == 0, proc.stderr
    assert "applied 3 commit(s)" in proc.stdout


def test_a_pull_request_that_needs_another_applies_it_first(setup, env):
    """003-third builds on 001-first (its `needs` file): naming 003 applies 001, then 003."""
    third = setup["upstream"] / "003-third"
    make_patch(setup["work"], third, "Cycles: third", {"b.txt": ["changed 1"] + LINES[1:]}, env)
    (third / "needs").write_text("# the first\n001-first\n")
    proc = run_apply(setup, env, prs=("003",))
    assert proc.returncode == 0, proc.stderr
    subjects = git(setup["tree"], "log", "--reverse", "--format=%s", f"{setup['base']}..HEAD",
                   env=env).splitlines()
    assert subjects == ["Cycles: first", "Cycles: third"]
    git(setup["tree"], "reset", "-q", "--hard", setup["base"], env=env)
    (third / "needs").write_text("009-none\n")
    proc = run_apply(setup, env, prs=("003",))
    assert proc.returncode == 1
    assert "003-third/needs names '009-none', which is not a folder" in proc.stderr
    assert_untouched(setup, env)


@pytest.mark.parametrize("name, count", [("004", 0), ("00", 0), ("second", 0)])
def test_unknown_pull_request_is_one_clear_error(setup, env, name, count):
    proc = run_apply(setup, env, prs=(name,))
    assert proc.returncode == 1
    assert f"PR '{name}' names {count} folders" in proc.stderr
    assert "001-first" in proc.stderr and len(proc.stderr.strip().splitlines()) == 1
    assert_untouched(setup, env)


def test_refuses_a_tree_off_base_or_dirty(setup, env):
    (setup["tree"] / "a.txt").write_text("local edit\n")
    proc = run_apply(setup, env)
    assert proc.returncode == 1 and "has local changes" in proc.stderr
    assert (setup["tree"] / "a.txt").read_text() == "local edit\n"   # left as it was
    git(setup["tree"], "checkout", "-q", "a.txt", env=env)

    git(setup["tree"], "commit", "-q", "--allow-empty", "-m", "later", env=env)
    later = git(setup["tree"], "rev-parse", "HEAD", env=env)
    proc = run_apply(setup, env)
    assert proc.returncode == 1 and "not at the BASE commit" in proc.stderr
    assert git(setup["tree"], "rev-parse", "HEAD", env=env) == later


@pytest.mark.parametrize("base_text, message", [
    ("repository=x\ncommit=abc\ndate=2026-07-13\n", "commit must be 40 lowercase hex digits"),
    ("repository=x\ndate=2026-07-13\n", "no commit= line"),
    ("repository=x\ncommit={base}\ndate=2026-07-13\nbranch=main\n",
     "unknown key 'branch' (allowed keys: repository, commit, date)"),
])
def test_bad_base_file_is_one_clear_error(setup, env, tmp_path, base_text, message):
    base_file = tmp_path / "BASE.bad"
    base_file.write_text(base_text.format(base=setup["base"]))
    proc = run_apply(setup, env, UPSTREAM_BASE=str(base_file))
    assert proc.returncode == 1
    assert message in proc.stderr and len(proc.stderr.strip().splitlines()) == 1
    assert_untouched(setup, env)


def test_pr_folder_without_patches_is_an_error(setup, env):
    (setup["upstream"] / "000-empty").mkdir()
    proc = run_apply(setup, env)
    assert proc.returncode == 1 and "000-empty/ has neither a series file nor *.patch" in proc.stderr
    assert_untouched(setup, env)


def test_build_refuses_a_tree_that_is_not_blender_cycles(tmp_path):
    """upstream_build.sh on a Blender-layout tree: one line saying what it expected, nothing on
    stdout (which carries only the binary path) and no build folder made."""
    (tmp_path / "intern" / "cycles").mkdir(parents=True)
    (tmp_path / "CMakeLists.txt").write_text("")
    proc = subprocess.run([str(REPO / "scripts" / "upstream_build.sh"), str(tmp_path)],
                          capture_output=True, text=True, timeout=60,
                          env=dict(os.environ, LTAB_SKIP_DEPS="1"))
    assert proc.returncode == 1 and proc.stdout == ""
    assert "not a blender/cycles checkout: no src/app/cycles_standalone.cpp" in proc.stderr
    assert "scripts/build.sh" in proc.stderr and len(proc.stderr.strip().splitlines()) == 1
    assert not (tmp_path / "build").exists()
