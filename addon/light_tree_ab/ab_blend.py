"""The A/B of a Blender scene: export its evaluated depsgraph, render the variants, write the
report. Shared by `scripts/ab_render.py` (headless) and the add-on's A/B operator. Needs `bpy`
only through the depsgraph it is given.
"""
from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Callable, Optional

from . import ab, report, runner
from .export.scene import ExportResult, export_depsgraph


@dataclass
class ABOutput:
    result: ab.ABResult
    export: ExportResult
    files: dict[str, Path]


def check_output_folder(out: Path) -> None:
    """Fail early, in one line, on a folder that cannot be written."""
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as e:
        raise runner.RenderError(f"cannot create output folder {out}: {e.strerror}") from None
    if not os.access(out, os.W_OK | os.X_OK):
        raise runner.RenderError(f"output folder is not writable: {out}")


def run(depsgraph: Any, out: Path, requested: dict[str, list[str]], samples: int, seeds: int,
        reference_samples: int, binary: Path, source: str,
        progress: Optional[Callable[[str], None]] = None,
        cancel: Optional[Callable[[], bool]] = None) -> ABOutput:
    runner.check_binary(binary)
    check_output_folder(out)
    exported = export_depsgraph(depsgraph, out / "scene.xml")
    job = ab.ABJob(exported.path, out, exported.light_kinds, requested, samples, seeds,
                   reference_samples, binary)
    result = ab.run(job, progress, cancel)
    files = report.write(result, source, exported.warnings)
    return ABOutput(result, exported, files)
