"""Getting the base source and applying the series: a bad tarball or a patch that does not
apply stops everything with a message that names it, and leaves nothing half-made."""
from __future__ import annotations

import os
import shutil
import subprocess
from pathlib import Path

from conftest import REPO

TARBALL = "blender_4.3.2+dfsg.orig.tar.xz"


def fake_apt(folder: Path) -> Path:
    """An apt-get that 'downloads' a corrupted tarball (and, like the real one, exits 100)."""
    folder.mkdir(parents=True, exist_ok=True)
    apt = folder / "apt-get"
    apt.write_text("#!/bin/sh\nfor a in \"$@\"; do [ \"$a\" = source ] && "
                   f"{{ echo not-a-tarball > '{TARBALL}'; exit 100; }}; done\nexit 0\n")
    apt.chmod(0o755)
    return folder


def env_with(tmp_path: Path, **extra: str) -> dict:
    env = dict(os.environ, PATH=f"{fake_apt(tmp_path / 'bin')}:{os.environ['PATH']}",
               LTAB_CACHE=str(tmp_path / "cache"), DEBIAN_MIRROR="http://mirror.invalid/debian")
    env.pop("CYCLES_BASE_SOURCE", None)
    env.update(extra)
    return env


def test_corrupted_download_is_a_checksum_error(tmp_path):
    dest = tmp_path / "src"
    proc = subprocess.run([str(REPO / "scripts/get_source.sh"), str(dest)],
                          env=env_with(tmp_path), capture_output=True, text=True, timeout=120)
    assert proc.returncode != 0
    assert "checksum mismatch" in proc.stderr and "nothing was unpacked or built" in proc.stderr
    assert not dest.exists() and not Path(f"{dest}.tmp").exists()


def test_corrupted_cached_copy_builds_nothing(tmp_path):
    cache = tmp_path / "cache"
    cache.mkdir()
    (cache / TARBALL).write_bytes(b"\xfd7zXZ truncated")
    build = tmp_path / "build"
    proc = subprocess.run([str(REPO / "scripts/build.sh")],
                          env=env_with(tmp_path, BUILD_DIR=str(build), LTAB_SKIP_DEPS="1"),
                          capture_output=True, text=True, timeout=300)
    assert proc.returncode != 0
    assert "checksum mismatch" in proc.stderr
    assert not (build / "patched").exists() and not (build / "unpatched").exists()
    assert not (build / "src" / "unpatched").exists()


def test_patch_that_does_not_apply_is_named(tmp_path):
    src = tmp_path / "base"
    (src / "intern/cycles/scene").mkdir(parents=True)
    (src / "intern/cycles/scene/light_tree.cpp").write_text("/* not the 4.3.2 file */\n")
    series = tmp_path / "series_dir"
    series.mkdir()
    name = next(p.name for p in sorted((REPO / "cycles_patch").glob("*.patch"))
                if "light_tree.cpp" in p.read_text() and "energy" in p.name)
    shutil.copy(REPO / "cycles_patch" / name, series / name)
    (series / "series").write_text(f"{name}\n")
    dest = tmp_path / "patched"
    proc = subprocess.run([str(REPO / "scripts/apply_series.sh"), str(src), str(dest)],
                          env=dict(os.environ, SERIES_DIR=str(series)), capture_output=True,
                          text=True, timeout=60)
    assert proc.returncode == 1
    assert f"patch {name} does not apply" in proc.stderr
    assert "rejected hunks" in proc.stderr or "can't find file" in proc.stderr
    assert not dest.exists() and not Path(f"{dest}.tmp").exists()


def test_series_file_lists_every_patch():
    listed = [l for l in (REPO / "cycles_patch/series").read_text().split() if l]
    present = sorted(p.name for p in (REPO / "cycles_patch").glob("*.patch"))
    assert listed == present


def test_user_tree_that_is_not_blender_is_refused(tmp_path):
    proc = subprocess.run([str(REPO / "scripts/get_source.sh"), str(tmp_path / "d")],
                          env=env_with(tmp_path, CYCLES_BASE_SOURCE=str(tmp_path)),
                          capture_output=True, text=True, timeout=60)
    assert proc.returncode != 0
    assert "is not a Blender source tree" in proc.stderr
