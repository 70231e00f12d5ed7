"""Shared fixtures: the two builds (made by `make build`, which `make test` runs first)."""
from __future__ import annotations

import os
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO / "addon"))
sys.path.insert(0, str(REPO / "scripts"))   # the scene fixtures (scripts/scenes/)

from light_tree_ab import compare, runner  # noqa: E402
from scenes import builtin_scenes  # noqa: E402

BUILD = Path(os.environ.get("LTAB_BUILD_DIR", REPO / "build"))


@pytest.fixture(scope="session")
def patched() -> Path:
    """The patched build; LTAB_CYCLES_BINARY names another copy of it (the version matrix's
    5.2 run, inside the trixie root, uses the relocatable bundle of `make bundle`)."""
    return runner.check_binary(os.environ.get("LTAB_CYCLES_BINARY")
                               or BUILD / "patched" / "bin" / "cycles")


@pytest.fixture(scope="session")
def unpatched() -> Path:
    return runner.check_binary(BUILD / "unpatched" / "bin" / "cycles")


@pytest.fixture(scope="session")
def oracle() -> Path:
    """The measurement build (`light_selection_oracle`, `light_selection_tree_share`)."""
    return runner.check_binary(BUILD / "oracle" / "bin" / "cycles")


@pytest.fixture(scope="session")
def scene_dir(tmp_path_factory) -> Path:
    """Every built-in scene, small (64×48), written once per session."""
    folder = tmp_path_factory.mktemp("scenes")
    for name in builtin_scenes.SCENES:
        builtin_scenes.write_scene(name, folder / f"{name}.xml", 64, 48)
    return folder


def render(binary: Path, scene: Path, out: Path, variant: dict | None = None, samples: int = 2,
           seed: int = 3):
    runner.render(runner.RenderJob(scene, out, samples, seed, variant or {}, binary=binary))
    return compare.read_rgb(out)


def run_small_bench(script: Path, scene: str, out: Path, seeds: int, samples: int,
                    reference_samples: int, timeout: int) -> tuple[Path, str]:
    """One benchmark script (bench_exact.py, bench_selection.py) on one scene in `direct` mode
    at 32x32, its references cached under `out`: (its output folder, its stdout)."""
    import subprocess
    import sys
    proc = subprocess.run([sys.executable, str(script), "--scenes", scene, "--modes", "direct",
                           "--seeds", str(seeds), "--samples", str(samples),
                           "--reference-samples", str(reference_samples), "--width", "32",
                           "--height", "32", "--out", str(out / "run"), "--cache",
                           str(out / "cache")], capture_output=True, text=True, timeout=timeout)
    assert proc.returncode == 0, proc.stderr[-2000:]
    return out / "run", proc.stdout


def pytest_terminal_summary(terminalreporter):
    """Print the stress matrix's size in every run (CI's log shows it)."""
    from light_tree_ab import variants
    from scenes import stress_scenes
    settings = 1 + sum(len(s.values) - 1 for s in variants.SOCKETS.values())
    terminalreporter.write_line(
        f"stress matrix: {len(stress_scenes.VALID)} valid + {len(stress_scenes.INVALID)} "
        f"invalid cases, each valid one under {settings} variant settings")


# The bpy module, once this process has imported it and made Blender data, prints its leak check
# at interpreter exit ("Error: Not freed memory blocks: N, total unfreed memory …"): after
# pytest's summary, and reading like a failure though it is Blender's own bookkeeping of blocks
# its module never frees. So a run with bpy in it ends right after pytest is done, with
# pytest's status, skipping the interpreter's exit handlers (bpy's among them).
def pytest_sessionfinish(session, exitstatus):
    session.config._ltab_exitstatus = int(exitstatus)


def _exit_before_bpy_reports(config) -> None:
    if "bpy" in sys.modules and hasattr(config, "_ltab_exitstatus"):
        sys.stdout.flush()
        sys.stderr.flush()
        os._exit(config._ltab_exitstatus)


def pytest_configure(config):
    # Cleanups run last to first: registered first, this one runs after every other.
    config.add_cleanup(lambda: _exit_before_bpy_reports(config))
