"""The scenes of a run: a built-in XML scene by name (scripts/scenes/builtin_scenes.py), or a
.blend exported through the add-on's exporter at the largest percentage of its resolution that
fits the bench's size. The default run takes the whole .blend suite of blend_files/.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

from light_tree_ab import runner
from scenes import builtin_scenes

from . import blend

REPO = runner.REPO_ROOT
# The .blend suite of blend_files/ (made by scripts/make_scenes.py). The built-in XML scenes
# (builtin_scenes) are there by name for --scenes.
FULL_SCENES = ",".join(f"blend_files/{p.name}" for p in sorted((REPO / "blend_files").glob(
    "*.blend")))


@dataclass
class Scene:
    name: str
    xml: Path
    kinds: frozenset
    blend: Path | None = None
    warnings: list = field(default_factory=list)
    size: tuple = (0, 0)    # the bench's --width/--height (a .blend fits its resolution in it)


def blend_path(token: str) -> Path:
    """A .blend token: relative to the project, else to the working folder."""
    path = (REPO / token) if not Path(token).is_absolute() else Path(token)
    return path if path.is_file() else Path(token).resolve()


def prepare_scene(token: str, folder: Path, width: int, height: int) -> Scene:
    if token.endswith(".blend"):
        path = blend_path(token)
        name = path.stem + ".blend"
        xml = folder / path.stem / "scene.xml"
        xml.parent.mkdir(parents=True, exist_ok=True)
        info = blend.run("export", {"blend": str(path), "xml": str(xml), "width": width,
                                    "height": height})
        return Scene(name, xml, frozenset(info["kinds"]), path, info["warnings"], (width, height))
    xml = folder / f"{token}.xml"
    builtin_scenes.write_scene(token, xml, width, height)
    return Scene(token, xml, builtin_scenes.SCENES[token][1])
