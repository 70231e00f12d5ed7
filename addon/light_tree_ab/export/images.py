"""Images of texture nodes → files the standalone reads: a file on disk by its path relative to
the scene, a packed or generated image written next to the scene (`images/`, float as EXR,
else PNG), each image once. Needs `bpy` (paths, saving).
"""
from __future__ import annotations

import os
from pathlib import Path
from typing import Any, Optional


class ImageFiles:
    def __init__(self, folder: Path) -> None:
        self.folder = folder
        self._images: dict[int, Optional[str]] = {}   # datablock pointer → file or None

    def image_path(self, image: Any, node: str) -> Optional[str]:
        """The file for `image`, relative to the scene; None where none can be written."""
        key = image.as_pointer()
        if key not in self._images:
            self._images[key] = self._image_file(image)
        return self._images[key]

    def _image_file(self, image: Any) -> Optional[str]:
        import bpy
        if image.source == "FILE" and image.packed_file is None:
            path = bpy.path.abspath(image.filepath, library=image.library)
            if os.path.isfile(path):
                return os.path.relpath(path, self.folder)
        if image.source not in ("FILE", "GENERATED"):
            return None
        # Packed or generated: write the pixels next to the scene, float as EXR.
        ext, fmt = (".exr", "OPEN_EXR") if image.is_float else (".png", "PNG")
        name = "".join(c if c.isalnum() else "_" for c in image.name) + ext
        target = self.folder / "images" / name
        target.parent.mkdir(parents=True, exist_ok=True)
        copy = image.copy()
        try:
            copy.filepath_raw = str(target)
            copy.file_format = fmt
            copy.save()
        except RuntimeError:
            return None
        finally:
            bpy.data.images.remove(copy)
        return os.path.relpath(target, self.folder)
