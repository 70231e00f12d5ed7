"""The real-Blender tests (`make test-blender`, inside the trixie root of scripts/in_trixie.sh):
the extension zip of `make extension` installed once per run with Blender's own command into a
fresh HOME, the project read-only at /project without its build."""
from __future__ import annotations

import os
import shutil
from pathlib import Path

import pytest

from blender_cli import EXTENSION, install_extension

PROJECT = Path("/project")


@pytest.fixture(scope="session")
def installed() -> Path:
    """The installed extension's folder."""
    zip_path = Path(os.environ["LTAB_ZIP"])
    proc = install_extension(zip_path)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert (EXTENSION / "cycles_bundle" / "cycles").is_file(), proc.stdout
    return EXTENSION


@pytest.fixture(scope="session")
def no_project_build() -> None:
    """What the root offers besides the zip: no project build, no binary on PATH."""
    build = PROJECT / "build"
    assert not build.exists() or not any(build.iterdir()), "the project build is visible"
    assert "LTAB_BUILD_DIR" not in os.environ
    assert shutil.which("cycles") is None


def copy_blend(name: str, folder: Path) -> Path:
    folder.mkdir(parents=True, exist_ok=True)
    return Path(shutil.copy(PROJECT / "blend_files" / f"{name}.blend", folder / f"{name}.blend"))
