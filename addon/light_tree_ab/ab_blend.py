"""The A/B of a Blender scene: export its evaluated depsgraph, render the variants, write the
report. Shared by `scripts/ab_render.py` (headless) and the add-on's A/B operator (which
exports on Blender's main thread and renders in a worker thread: `render()` needs no `bpy`).

A run works in a staging folder inside the output folder and moves its files into place only
when everything is written: a failed or cancelled run leaves the files of the earlier run as
they were, all of them consistent with its report.
"""
from __future__ import annotations

import os
import shutil
import tempfile
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Callable, Optional

from . import ab, report, runner
from .background_job import Progress

STAGING_PREFIX = ".ltab-ab-"


@dataclass
class ABOutput:
    result: ab.ABResult
    export: Any                     # export.scene.ExportResult
    files: dict[str, Path]          # report.json, report.md, side_by_side.png (crop.png), in
                                    # the output folder
    seed0: list[Path]               # each row's seed-0 EXR (tree off too), in the output folder
    summary: list[str]              # the report's table, a line per row (report.console_lines)
    headline: list[str]             # the report's opening sentences (report.headline)


def check_output_folder(out: Path) -> None:
    """Fail early, in one line, on a folder that cannot be written."""
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as e:
        raise runner.RenderError(f"cannot create output folder {out}: {e.strerror}") from None
    if not os.access(out, os.W_OK | os.X_OK):
        raise runner.RenderError(f"output folder is not writable: {out}")


class Staging:
    """A hidden folder in `out` that becomes the run's files on `commit()`. Cached references
    are hard-linked in, so that the run finds them; files it makes get the user's umask on
    commit, whatever made them (a tool may create its files 0600)."""

    def __init__(self, out: Path) -> None:
        check_output_folder(out)
        self.out = out
        self.dir = Path(tempfile.mkdtemp(prefix=STAGING_PREFIX, dir=out))
        for ref in out.glob("reference-*.exr"):
            try:
                os.link(ref, self.dir / ref.name)
            except OSError:   # a file system without hard links
                shutil.copy2(ref, self.dir / ref.name)
        # A file made the ordinary way carries the mode the user's umask gives.
        probe = self.dir / ".mode"
        probe.touch()
        self._mode = probe.stat().st_mode & 0o777
        probe.unlink()

    def final(self, path: Path) -> Path:
        return self.out / path.relative_to(self.dir)

    def commit(self) -> None:
        for path in sorted(self.dir.iterdir()):
            if path.is_file():
                path.chmod(self._mode)
                os.replace(path, self.final(path))
        self.discard()

    def discard(self) -> None:
        shutil.rmtree(self.dir, ignore_errors=True)


def export_scene(depsgraph: Any, staging: Staging) -> Any:
    """Blender's part (main thread): the evaluated depsgraph as Cycles XML in the staging folder."""
    from .export.scene import export_depsgraph
    return export_depsgraph(depsgraph, staging.dir / "scene.xml")


def render(exported: Any, staging: Staging, requested: dict[str, list[str]], samples: int,
           seeds: int, reference_samples: int, binary: Path, source: str,
           progress: Optional[Callable[[Progress], None]] = None,
           cancel: Optional[Callable[[], bool]] = None) -> ABOutput:
    """Render, compare and report (no `bpy`), then commit the staging folder."""
    job = ab.ABJob(exported.path, staging.dir, exported.light_kinds, requested, samples, seeds,
                   reference_samples, binary)
    assignments, _ = ab.plan(requested, exported.light_kinds)
    # Steps: the reference unless cached, every variant and light tree off × seed, the report.
    total = (not ab.reference_path(job).exists()) + seeds * (len(assignments) + 1) + 1
    steps = iter(range(total))
    report_progress = progress or (lambda p: None)
    result = ab.run(job, lambda text: report_progress(Progress(next(steps), total, text)), cancel)
    report_progress(Progress(total - 1, total, "writing the report"))
    data = report.as_dict(result, source, exported.warnings)
    files = report.write(result, data)
    staging.commit()
    report_progress(Progress(total, total, "done"))
    return ABOutput(result, exported, {k: staging.final(p) for k, p in files.items()},
                    [staging.final(v.files[0]) for v in result.rendered],
                    report.console_lines(data), data["headline"])


def export_for_render(scene: Any, staging: Staging) -> Any:
    """The scene as a final render evaluates it (render_depsgraph.py), written into staging."""
    from . import render_depsgraph
    return render_depsgraph.export(scene, lambda depsgraph: export_scene(depsgraph, staging))


def run(scene: Any, out: Path, requested: dict[str, list[str]], samples: int, seeds: int,
        reference_samples: int, binary: Path, source: str,
        progress: Optional[Callable[[Progress], None]] = None,
        cancel: Optional[Callable[[], bool]] = None) -> ABOutput:
    """Export and render in one go (the headless script)."""
    runner.check_binary(binary)
    staging = Staging(out)
    try:
        exported = export_for_render(scene, staging)
        return render(exported, staging, requested, samples, seeds, reference_samples, binary,
                      source, progress, cancel)
    finally:
        staging.discard()
