"""scripts/upstream_export.py offline: the blender/blender form of a standalone patch (paths
only), that every upstream/*/blender/ is that form of its PR's patches, and the export of a tiny
repository's commits. Whether the forms apply to blender/cycles at BASE is checked in a session
with the fetched tree (docs/upstream.md)."""
from __future__ import annotations

import os
import subprocess
import sys

import pytest

from conftest import REPO

sys.path.insert(0, str(REPO / "scripts"))
import upstream_export  # noqa: E402

SCRIPT = REPO / "scripts" / "upstream_export.py"
PATCH = """From 0000000000000000000000000000000000000000 Mon Sep 17 00:00:00 2001
From: A <a@example.invalid>
Date: Thu, 17 Dec 2026 12:08:55 +0000
Subject: [PATCH] Cycles: Do a thing

Why.
---
 src/scene/light.cpp        | 2 +-
 src/test/CMakeLists.txt    | 1 +
 src/test/x_test.cpp        | 3 +++
 3 files changed, 5 insertions(+), 1 deletion(-)
 create mode 100644 src/test/x_test.cpp

diff --git a/src/scene/light.cpp b/src/scene/light.cpp
index 3050001d3..479233957 100644
--- a/src/scene/light.cpp
+++ b/src/scene/light.cpp
@@ -1,3 +1,3 @@
 a
--- a/src/scene/light.cpp
+b
 c
diff --git a/src/test/CMakeLists.txt b/src/test/CMakeLists.txt
index 1ddb0b890..da8d5733b 100644
--- a/src/test/CMakeLists.txt
+++ b/src/test/CMakeLists.txt
@@ -1,2 +1,3 @@
 x
+  x_test.cpp
 y
diff --git a/src/test/x_test.cpp b/src/test/x_test.cpp
new file mode 100644
index 000000000..5e23815c2
--- /dev/null
+++ b/src/test/x_test.cpp
@@ -0,0 +1,3 @@
+1
+2
+3
"""


def test_blender_form_moves_src_to_intern_cycles_and_nothing_else():
    out = upstream_export.to_blender(PATCH)
    assert "diff --git a/intern/cycles/scene/light.cpp b/intern/cycles/scene/light.cpp" in out
    assert "--- a/intern/cycles/test/CMakeLists.txt\n+++ b/intern/cycles/test/CMakeLists.txt" in out
    assert "--- /dev/null\n+++ b/intern/cycles/test/x_test.cpp" in out
    assert " create mode 100644 intern/cycles/test/x_test.cpp" in out
    # The diffstat's '|' column aligned again; its numbers kept.
    assert " intern/cycles/test/CMakeLists.txt | 1 +\n" in out
    assert " intern/cycles/scene/light.cpp     | 2 +-\n" in out
    # A removed line that looks like a file header stays as it is, and so does the message.
    assert "\n--- a/src/scene/light.cpp\n+b\n" in out
    assert out.startswith(PATCH.split("---\n")[0])
    assert "src/" not in out.replace("--- a/src/scene/light.cpp\n+b", "")


def test_a_file_outside_src_has_no_blender_form():
    bad = PATCH.replace("src/test/x_test.cpp", "examples/x.xml")
    with pytest.raises(upstream_export.ExportError, match="'examples/x.xml' is outside src/"):
        upstream_export.to_blender(bad)


def test_every_pull_request_ships_its_blender_form():
    """The check CI runs: upstream/*/blender/ holds the blender/blender form of each patch."""
    proc = subprocess.run([sys.executable, str(SCRIPT), "check"], capture_output=True, text=True,
                          timeout=60)
    assert proc.returncode == 0, proc.stderr
    prs = [p for p in (REPO / "upstream").iterdir() if p.is_dir()]
    assert prs and all((p / "blender").is_dir() for p in prs)


def test_check_names_a_stale_blender_patch(tmp_path):
    pr = tmp_path / "01-x"
    (pr / "blender").mkdir(parents=True)
    (pr / "0001-x.patch").write_text(PATCH)
    (pr / "blender" / "0001-x.patch").write_text(PATCH)
    proc = subprocess.run([sys.executable, str(SCRIPT), "check", str(pr)], capture_output=True,
                          text=True, timeout=60)
    assert proc.returncode == 1
    assert proc.stderr.strip() == ("upstream_export: error: 01-x/blender/0001-x.patch is not the "
                                   "blender/blender form of 01-x/0001-x.patch (run "
                                   "scripts/upstream_export.py export)")


def test_export_writes_both_forms_with_patch_author(tmp_path):
    env = dict(os.environ, HOME=str(tmp_path), GIT_CONFIG_NOSYSTEM="1",
               GIT_AUTHOR_NAME="Someone", GIT_AUTHOR_EMAIL="s@example.invalid",
               GIT_COMMITTER_NAME="Someone", GIT_COMMITTER_EMAIL="s@example.invalid")
    tree = tmp_path / "tree"
    (tree / "src").mkdir(parents=True)
    (tree / "src" / "a.cpp").write_text("a\n")

    def git(*args):
        return subprocess.run(["git", "-C", str(tree), *args], check=True, capture_output=True,
                              text=True, env=env).stdout.strip()

    git("init", "-q")
    git("add", "-A")
    git("commit", "-qm", "base")
    (tree / "src" / "a.cpp").write_text("b\n")
    git("commit", "-qam", "Cycles: Change a")
    pr = tmp_path / "01-a"
    pr.mkdir()
    (pr / "0009-stale.patch").write_text("old\n")
    proc = subprocess.run([sys.executable, str(SCRIPT), "export", str(tree), "HEAD~1..HEAD",
                           str(pr)], capture_output=True, text=True, timeout=60, env=env)
    assert proc.returncode == 0, proc.stderr
    assert sorted(p.name for p in pr.glob("*.patch")) == ["0001-Cycles-Change-a.patch"]
    text = (pr / "0001-Cycles-Change-a.patch").read_text()
    author = next(l for l in (REPO / "PATCH_AUTHOR").read_text().splitlines()
                  if l.strip() and not l.startswith("#"))
    assert f"From: {author}\n" in text and "diff --git a/src/a.cpp" in text
    assert text.startswith("From 0000000000000000000000000000000000000000 ")
    blender = (pr / "blender" / "0001-Cycles-Change-a.patch").read_text()
    assert blender == upstream_export.to_blender(text)
    upstream_export.check(pr)
