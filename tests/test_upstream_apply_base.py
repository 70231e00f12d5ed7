"""Every pull request of upstream/ applies on its own to blender/cycles at upstream/BASE, with
`git am` as a reviewer applies it (scripts/upstream_apply.sh TREE PR: the folder, and the ones
its `needs` file names first), and its blender/ form applies to a blender/blender layout of the
same commit (BASE's src/ as intern/cycles/).

These need a local git copy of blender/cycles that holds BASE: $LTAB_CYCLES_MIRROR, default the
`fetch` tool's /work/.mirror/blender+cycles/repo. Without one (CI has no GitHub access) they
skip, saying so; docs/upstream.md records a run with it."""
from __future__ import annotations

import os
import subprocess
from pathlib import Path

import pytest

from conftest import REPO

MIRROR = Path(os.environ.get("LTAB_CYCLES_MIRROR", "/work/.mirror/blender+cycles/repo"))
BASE = next(l.split("=", 1)[1] for l in (REPO / "upstream" / "BASE").read_text().splitlines()
            if l.startswith("commit="))
PRS = sorted(p.name for p in (REPO / "upstream").iterdir() if p.is_dir())


def _has_base() -> bool:
    return MIRROR.is_dir() and subprocess.run(
        ["git", "-C", str(MIRROR), "cat-file", "-e", f"{BASE}^{{commit}}"],
        capture_output=True).returncode == 0


pytestmark = pytest.mark.skipif(
    not _has_base(), reason=f"no blender/cycles copy holding BASE {BASE[:12]} at {MIRROR} "
                            f"(set LTAB_CYCLES_MIRROR; the `fetch` tool makes one)")


def _env(tmp_path: Path) -> dict:
    home = tmp_path / "home"
    home.mkdir(exist_ok=True)
    return dict(os.environ, HOME=str(home), GIT_CONFIG_NOSYSTEM="1",
                GIT_AUTHOR_NAME="Fixture", GIT_AUTHOR_EMAIL="fixture@example.invalid",
                GIT_COMMITTER_NAME="Fixture", GIT_COMMITTER_EMAIL="fixture@example.invalid")


@pytest.fixture(scope="module")
def base_tree(tmp_path_factory) -> Path:
    tree = tmp_path_factory.mktemp("cycles") / "cycles"
    subprocess.run(["git", "clone", "-q", "--no-checkout", str(MIRROR), str(tree)], check=True)
    subprocess.run(["git", "-C", str(tree), "checkout", "-q", BASE], check=True)
    return tree


@pytest.mark.parametrize("pr", PRS)
def test_pull_request_applies_alone_to_base(pr, base_tree, tmp_path):
    tree = tmp_path / "tree"
    subprocess.run(["git", "clone", "-q", "--shared", str(base_tree), str(tree)], check=True)
    subprocess.run(["git", "-C", str(tree), "checkout", "-q", BASE], check=True)
    proc = subprocess.run([str(REPO / "scripts" / "upstream_apply.sh"), str(tree), pr],
                          capture_output=True, text=True, timeout=300, env=_env(tmp_path))
    assert proc.returncode == 0, proc.stderr
    needs = (REPO / "upstream" / pr / "needs")
    folders = [pr] + ([l.strip() for l in needs.read_text().splitlines() if l.strip()
                       and not l.startswith("#")] if needs.is_file() else [])
    count = sum(len(list((REPO / "upstream" / f).glob("[0-9][0-9][0-9][0-9]-*.patch")))
                for f in folders)
    assert f"applied {count} commit(s)" in proc.stdout


@pytest.mark.parametrize("pr", PRS)
def test_blender_form_applies_to_a_blender_layout_of_base(pr, base_tree, tmp_path):
    """blender/blender's intern/cycles/ is the standalone's src/: a tree with BASE's src/ there
    stands in for the blender/blender commit that BASE was synced from."""
    env = _env(tmp_path)
    tree = tmp_path / "blender"
    (tree / "intern").mkdir(parents=True)
    subprocess.run(f"git -C {base_tree} archive {BASE} src | tar -x -C {tree / 'intern'}",
                   shell=True, check=True)
    (tree / "intern" / "src").rename(tree / "intern" / "cycles")
    for args in (["init", "-q"], ["add", "-A"], ["commit", "-qm", "base"]):
        subprocess.run(["git", "-C", str(tree), *args], check=True, env=env, capture_output=True)
    needs = (REPO / "upstream" / pr / "needs")
    folders = ([l.strip() for l in needs.read_text().splitlines() if l.strip()
                and not l.startswith("#")] if needs.is_file() else []) + [pr]
    patches = [str(p) for f in folders
               for p in sorted((REPO / "upstream" / f / "blender").glob("*.patch"))]
    assert patches
    proc = subprocess.run(["git", "-C", str(tree), "am", "--no-3way", *patches],
                          capture_output=True, text=True, env=env, timeout=300)
    assert proc.returncode == 0, proc.stdout + proc.stderr
