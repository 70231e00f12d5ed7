"""The Python modules the add-on needs only for some of its work, and how to say one is missing.

Registration needs none of them. The exporter (F12 and the A/B) needs numpy; the A/B's metrics
and pictures need OpenImageIO and matplotlib too. Blender's Python is either Debian's system
Python (Debian's `blender` package: install the `python3-…` package) or the one Blender ships
(blender.org builds: its own `python -m pip`). No `bpy`.
"""
from __future__ import annotations

import importlib
import importlib.util
import sys
from typing import Sequence

# Module -> (Debian package, PyPI name).
PACKAGES = {
    "numpy": ("python3-numpy", "numpy"),
    "OpenImageIO": ("python3-openimageio", "OpenImageIO"),
    "matplotlib": ("python3-matplotlib", "matplotlib"),
}
EXPORT = ("numpy",)
AB = ("numpy", "OpenImageIO", "matplotlib")


class MissingModule(ImportError):
    """One line: what needs which modules and the command that installs them."""


def _debian_python() -> bool:
    return any(p.startswith("/usr/lib/python3/dist-packages") for p in sys.path)


def install_command(modules: Sequence[str]) -> str:
    if _debian_python():
        return "apt install " + " ".join(PACKAGES[m][0] for m in modules)
    return f"{sys.executable} -m pip install " + " ".join(PACKAGES[m][1] for m in modules)


def missing(modules: Sequence[str]) -> list[str]:
    """The modules that do not import, in the given order. A module that fails because another
    one is missing (OpenImageIO's binding imports numpy) counts that one instead."""
    absent: list[str] = []
    for name in modules:
        try:
            importlib.import_module(name)
        except ImportError as e:
            culprit = e.name if e.name in PACKAGES else name
            if culprit not in absent:
                absent.append(culprit)
    return absent


def absent_without_import(modules: Sequence[str]) -> list[str]:
    """Cheap check for drawing the panel: modules Python cannot even find (no import)."""
    return [m for m in modules if m not in sys.modules and importlib.util.find_spec(m) is None]


def message(what: str, modules: Sequence[str]) -> str:
    names = " and ".join([", ".join(modules[:-1]), modules[-1]] if len(modules) > 1 else modules)
    return (f"{what} needs {names}, which Blender's Python ({sys.executable}) cannot import; "
            f"install: {install_command(modules)}")


def require(what: str, modules: Sequence[str]) -> None:
    """Raise MissingModule naming `what` and the install command if any module is missing."""
    absent = missing(modules)
    if absent:
        raise MissingModule(message(what, absent))
