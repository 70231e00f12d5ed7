"""Where the patched Cycles binary is, in the order render-engine add-ons look for their
renderer (the POV-Ray add-on: its Preferences path, then what ships with it, then the system):

1. a path the user set: the scene's override, then the add-on's Preferences. A path that is set
   but unusable is an error naming it; it never falls through to another binary silently;
2. the bundled binary, `cycles_bundle/cycles` inside the installed extension (`make extension`);
3. the project's build: `$LTAB_BUILD_DIR/patched/bin/cycles`, or `build/patched/bin/cycles` when
   the add-on runs from a project checkout;
4. `cycles` on `PATH`.

No `bpy`: the add-on's side (preferences.py) gathers the set paths and package folders.
"""
from __future__ import annotations

import os
import shutil
import stat
from pathlib import Path
from typing import Sequence

from .runner import REPO_ROOT, RenderError

BUNDLE_DIR = "cycles_bundle"
PREFERENCES_HINT = "Edit > Preferences > Add-ons > Cycles Light Tree A/B"


class BinaryNotFound(RenderError):
    """No usable patched binary. One line (str) for scripts; the parts for the panel."""

    def __init__(self, summary: str, looked: Sequence[str], advice: Sequence[str]) -> None:
        self.summary, self.looked, self.advice = summary, list(looked), list(advice)
        where = f" (looked at {'; '.join(self.looked)})" if self.looked else ""
        advice_text = ", or ".join(self.advice)
        super().__init__(f"{summary}{where}. {advice_text[:1].upper()}{advice_text[1:]}")


def bundled_binary(package_dir: Path) -> Path:
    return package_dir / BUNDLE_DIR / "cycles"


def project_binary() -> tuple[Path | None, str]:
    """The project build's binary and how it was chosen; None outside a project checkout."""
    if os.environ.get("LTAB_BUILD_DIR"):
        return Path(os.environ["LTAB_BUILD_DIR"]) / "patched" / "bin" / "cycles", "LTAB_BUILD_DIR"
    if (REPO_ROOT / "cycles_patch").is_dir():
        return REPO_ROOT / "build" / "patched" / "bin" / "cycles", "project build"
    return None, "project build (not a project checkout; LTAB_BUILD_DIR not set)"


def _usable(path: Path) -> bool:
    return path.is_file() and os.access(path, os.X_OK)


def _make_executable(path: Path) -> None:
    """Blender's extension installer unpacks with zipfile, which drops the executable bit: set
    it on the bundled binary at first use (r -> r+x for whoever may read it)."""
    if path.is_file() and not os.access(path, os.X_OK):
        mode = path.stat().st_mode
        try:
            path.chmod(mode | ((mode & (stat.S_IRUSR | stat.S_IRGRP | stat.S_IROTH)) >> 2))
        except OSError:
            pass  # not ours to change: reported as not executable below


def find(set_paths: Sequence[tuple[str, str]], package_dirs: Sequence[Path]) -> Path:
    """The binary to run. `set_paths`: (where, path) in priority order, empty path = not set;
    `package_dirs`: installed add-on folders whose bundle may hold one."""
    for where, value in set_paths:
        if not value:
            continue
        path = Path(value).expanduser()
        if _usable(path):
            return path
        state = "not executable" if path.is_file() else "no such file"
        raise BinaryNotFound(f"patched Cycles set in {where} is unusable: {path} ({state})",
                             [], ["fix or clear that path"])
    looked = [f"{where}: not set" for where, _ in set_paths]
    for folder in package_dirs:
        path = bundled_binary(folder)
        _make_executable(path)
        if _usable(path):
            return path
        looked.append(f"bundled {path}: " + ("not executable" if path.is_file() else "missing"))
    path, how = project_binary()
    if path is not None and _usable(path):
        return path
    looked.append(how if path is None else f"{how} {path}: missing")
    on_path = shutil.which("cycles")
    if on_path:
        return Path(on_path)
    looked.append("PATH: no `cycles`")
    raise BinaryNotFound("patched Cycles not found", looked,
                         ["install the linux-x64 extension zip (`make extension`)",
                          "build it (`make build` in the project)",
                          f"set its path in {PREFERENCES_HINT}"])
