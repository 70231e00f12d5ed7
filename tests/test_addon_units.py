"""The add-on's parts that need no Blender: enum numbers Blender's menus keep, the binary
lookup's order and messages, the one-line missing-module messages, the worker-thread job, and
the staging folder that keeps an earlier A/B's files until a new one is complete."""
from __future__ import annotations

import os
import stat
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest

from conftest import REPO

from light_tree_ab import enum_numbers, locate, optional_imports, variants
from light_tree_ab.ab_blend import STAGING_PREFIX, Staging
from light_tree_ab.background_job import BackgroundJob, Progress


def test_enum_numbers_survive_a_float_and_are_distinct_per_socket():
    import numpy as np
    for name, spec in variants.SOCKETS.items():
        numbers = [enum_numbers.enum_number(v) for v in spec.values]
        assert len(set(numbers)) == len(numbers), name
        assert all(0 <= n < enum_numbers.LIMIT for n in numbers), (name, numbers)
        # What Blender's menu does to the number: through a 32-bit float and back.
        assert [int(np.float32(n)) for n in numbers] == numbers
        # 0.1's numbers did not survive it (the bug this fixes), so they must be told apart.
        legacy = [enum_numbers.legacy_number(v) for v in spec.values]
        assert any(int(np.float32(n)) != n for n in legacy)
        assert not set(legacy) & set(numbers)


def test_enum_numbers_are_frozen():
    """A .blend stores these numbers: changing the scheme would change saved choices."""
    assert {v: enum_numbers.enum_number(v) for v in ("unscaled", "scaled", "exact", "mean",
                                                    "sin_theta", "false", "true")} == {
        "unscaled": 4038433, "scaled": 14961958, "exact": 14068800, "mean": 16314624,
        "sin_theta": 15245505, "false": 13461681, "true": 16535428}
    assert enum_numbers.legacy_number("exact") == 1775676165   # the item of the log


def _executable(path: Path, content: bytes = b"#!/bin/sh\n", mode: int = 0o755) -> Path:
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_bytes(content)
    path.chmod(mode)
    return path


@pytest.fixture
def isolated(monkeypatch, tmp_path):
    """No LTAB_BUILD_DIR, no `cycles` on PATH, the add-on not in a project checkout."""
    monkeypatch.delenv("LTAB_BUILD_DIR", raising=False)
    monkeypatch.setenv("PATH", str(tmp_path / "empty-path"))
    monkeypatch.setattr(locate, "REPO_ROOT", tmp_path / "not-a-project")
    return tmp_path


def test_lookup_order_set_paths_then_bundle_then_build_then_path(isolated, monkeypatch):
    tmp = isolated
    scene, prefs = _executable(tmp / "scene" / "cycles"), _executable(tmp / "prefs" / "cycles")
    package = tmp / "ext" / "light_tree_ab"
    bundled = _executable(locate.bundled_binary(package))
    build = _executable(tmp / "build" / "patched" / "bin" / "cycles")
    on_path = _executable(tmp / "empty-path" / "cycles")
    monkeypatch.setenv("LTAB_BUILD_DIR", str(tmp / "build"))
    set_paths = [("scene", str(scene)), ("prefs", str(prefs))]
    assert locate.find(set_paths, [package]) == scene
    assert locate.find([("scene", ""), ("prefs", str(prefs))], [package]) == prefs
    unset = [("scene", ""), ("prefs", "")]
    assert locate.find(unset, [package]) == bundled
    bundled.unlink()
    assert locate.find(unset, [package]) == build
    build.unlink()
    assert locate.find(unset, [package]) == on_path


def test_a_set_path_that_does_not_work_is_an_error_not_a_fallback(isolated):
    package = isolated / "ext" / "light_tree_ab"
    _executable(locate.bundled_binary(package))
    with pytest.raises(locate.BinaryNotFound) as e:
        locate.find([("scene", ""), ("Preferences", str(isolated / "nope"))], [package])
    assert "Preferences" in str(e.value) and str(isolated / "nope") in str(e.value)
    assert "\n" not in str(e.value)


def test_not_found_names_every_place_and_what_to_do(isolated):
    package = isolated / "ext" / "light_tree_ab"
    with pytest.raises(locate.BinaryNotFound) as e:
        locate.find([("scene", ""), ("Preferences", "")], [package])
    text = str(e.value)
    assert "\n" not in text
    for part in ("scene: not set", "Preferences: not set",
                 f"bundled {locate.bundled_binary(package)}: missing",
                 "not a project checkout", "PATH: no `cycles`", "extension zip", "make build",
                 locate.PREFERENCES_HINT):
        assert part in text, (part, text)
    assert e.value.looked and e.value.advice      # the panel draws these parts


def test_bundled_binary_gets_the_executable_bit_blenders_installer_drops(isolated):
    package = isolated / "ext" / "light_tree_ab"
    bundled = _executable(locate.bundled_binary(package), mode=0o644)
    assert locate.find([("scene", "")], [package]) == bundled
    assert stat.S_IMODE(bundled.stat().st_mode) == 0o755


def test_project_build_only_inside_a_checkout(isolated, monkeypatch):
    path, how = locate.project_binary()
    assert path is None and "not a project checkout" in how
    monkeypatch.setattr(locate, "REPO_ROOT", REPO)
    assert locate.project_binary()[0] == REPO / "build" / "patched" / "bin" / "cycles"


def test_missing_module_message_is_one_line_with_the_install_command(monkeypatch):
    monkeypatch.setattr(sys, "path", [p for p in sys.path if "dist-packages" not in p])
    assert optional_imports.missing(["json", "no_such_module_ltab"]) == ["no_such_module_ltab"]
    monkeypatch.setitem(optional_imports.PACKAGES, "no_such_module_ltab",
                        ("python3-no-such", "no-such-ltab"))
    with pytest.raises(optional_imports.MissingModule) as e:
        optional_imports.require("The A/B", ["numpy", "no_such_module_ltab"])
    text = str(e.value)
    assert "\n" not in text and text.startswith("The A/B needs no_such_module_ltab")
    assert f"{sys.executable} -m pip install no-such-ltab" in text   # not Debian's Python
    monkeypatch.setattr(sys, "path", sys.path + ["/usr/lib/python3/dist-packages"])
    assert optional_imports.install_command(["numpy", "matplotlib"]) == \
        "apt install python3-numpy python3-matplotlib"


def test_modules_register_imports_need_no_optional_module():
    """Every module register() imports (the Blender side with the venv's bpy) imports in a
    Python where numpy, OpenImageIO and matplotlib cannot be imported."""
    code = f"""
import sys
class Block:
    def find_spec(self, name, path=None, target=None):
        if name.split(".")[0] in ("numpy", "OpenImageIO", "matplotlib"):
            raise ImportError(name)
sys.meta_path.insert(0, Block())
sys.path.insert(0, {str(REPO / "addon")!r})
import light_tree_ab, importlib
for name in light_tree_ab._MODULES:
    importlib.import_module("light_tree_ab." + name)
print("OK", sorted(m for m in sys.modules if m.split(".")[0] in ("numpy", "OpenImageIO", "matplotlib")))
"""
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr[-2000:]
    assert proc.stdout.strip().splitlines()[-1] == "OK []"


def test_background_job_reports_progress_cancels_and_hands_errors_over():
    started = threading.Event()

    def work(progress, cancelled):
        for i in range(1000):
            progress(Progress(i, 1000, f"step {i}"))
            started.set()
            if cancelled():
                raise RuntimeError("render cancelled")
            time.sleep(0.01)
        return "done"

    job = BackgroundJob(work)
    assert not job.finished          # not started yet: not finished either
    job.start()
    started.wait(5)
    time.sleep(0.05)
    p = job.progress
    assert 0 < p.done < 1000 and p.fraction == p.done / 1000 and not job.finished
    job.cancel()
    job.join(5)
    assert job.finished and job.cancelling and isinstance(job.error, RuntimeError)
    assert BackgroundJob(lambda progress, cancelled: 42).start().join() is None


def test_staging_commits_whole_runs_with_the_umask_and_discards_cancelled_ones(tmp_path):
    out = tmp_path / "out"
    out.mkdir()
    (out / "reference-abc.exr").write_bytes(b"cached")
    (out / "report.md").write_text("earlier run")
    old_umask = os.umask(0o027)
    try:
        stage = Staging(out)
        # The cached reference is there for the run to find, without a copy.
        assert (stage.dir / "reference-abc.exr").stat().st_ino == \
            (out / "reference-abc.exr").stat().st_ino
        fd = os.open(stage.dir / "report.md", os.O_CREAT | os.O_WRONLY, 0o600)  # as mkstemp
        os.write(fd, b"new run")
        os.close(fd)
        assert (out / "report.md").read_text() == "earlier run"   # nothing published yet
        stage.commit()
        assert (out / "report.md").read_text() == "new run"
        assert stat.S_IMODE((out / "report.md").stat().st_mode) == 0o640   # 0o666 & ~0o027
        cancelled = Staging(out)
        (cancelled.dir / "report.md").write_text("cancelled run")
        cancelled.discard()
    finally:
        os.umask(old_umask)
    assert (out / "report.md").read_text() == "new run"
    assert (out / "reference-abc.exr").read_bytes() == b"cached"
    assert not list(out.glob(STAGING_PREFIX + "*"))


@pytest.mark.parametrize("umask", [0o022, 0o027, 0o077])
def test_atomic_writes_get_the_users_umask_and_replace_whole(tmp_path, umask):
    """Like any file the user saves (0o666 less the umask), not mkstemp's 0o600; an existing
    file is replaced whole and no temporary is left."""
    from light_tree_ab.export.xml_writer import write_bytes_atomic, write_text_atomic
    (tmp_path / "report.md").write_text("earlier")
    old_umask = os.umask(umask)
    try:
        write_text_atomic(tmp_path / "report.md", "new")
        write_bytes_atomic(tmp_path / "picture.png", b"\x89PNG")
    finally:
        os.umask(old_umask)
    for name in ("report.md", "picture.png"):
        assert stat.S_IMODE((tmp_path / name).stat().st_mode) == 0o666 & ~umask, name
    assert (tmp_path / "report.md").read_text() == "new"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["picture.png", "report.md"]
    with pytest.raises(FileNotFoundError):
        write_text_atomic(tmp_path / "no-such-folder" / "x.md", "text")


def test_an_error_is_one_line_and_a_bug_names_its_exception(capsys):
    """errors.one_line(): an expected failure says its own line; anything else is named as an
    internal error, its traceback on stderr (the console), so a render never ends silently."""
    from light_tree_ab import errors, runner
    assert errors.one_line(runner.RenderError("cycles exited with status 1")) == \
        "cycles exited with status 1"
    assert errors.one_line(ValueError("scene 'S' has no camera")) == "scene 'S' has no camera"
    assert capsys.readouterr().err == ""
    try:
        {}["homogeneous_volume"]
    except KeyError as e:
        line = errors.one_line(e)
    assert line == "internal error KeyError: 'homogeneous_volume' (traceback in the console)"
    err = capsys.readouterr().err
    assert err.startswith("Traceback") and "KeyError" in err
