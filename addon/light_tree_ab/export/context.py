"""What the pieces of one scene export share: the XML document being written, its folder, the
warnings (each once) and the light kinds found (what the variant toggles act on). No `bpy`.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from .xml_writer import CyclesXML


@dataclass
class ExportContext:
    doc: CyclesXML
    folder: Path                                   # the scene file's; images go below it
    warnings: list[str] = field(default_factory=list)
    kinds: set[str] = field(default_factory=set)
    # Lights the light tree holds as emitters (the world's only where it is one; portals not),
    # for the kind "single_emitter" (see `scene.export_scene`).
    lights: int = 0

    def warn(self, text: str) -> None:
        if text not in self.warnings:
            self.warnings.append(text)


def rows(matrix: Any) -> list[list[float]]:
    """A Blender matrix as plain row lists."""
    return [[float(v) for v in row] for row in matrix]
