"""One line for any failure of a render or an A/B, for the UI and the console.

Expected failures (a binary that is missing or fails, a scene the exporter refuses, a file that
cannot be written, a module that is absent) already say in their own line what is wrong and
what to do. Anything else is a bug of the add-on: it still ends only that render, with a line
that names the exception, and its traceback goes to the console for a bug report. Nothing of it
may escape into Blender's render job (a Python exception there leaves Blender's render state
to its own error path).
"""
from __future__ import annotations

import traceback

from .runner import RenderError

EXPECTED = (RenderError, ValueError, OSError, ImportError)


def one_line(error: BaseException) -> str:
    """The message to show; an unexpected error's traceback is printed to the console."""
    if isinstance(error, EXPECTED):
        return str(error) or type(error).__name__
    traceback.print_exception(type(error), error, error.__traceback__)
    text = str(error).strip().splitlines()[0] if str(error).strip() else ""
    return (f"internal error {type(error).__name__}" + (f": {text}" if text else "")
            + " (traceback in the console)")
