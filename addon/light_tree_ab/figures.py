"""Side-by-side pictures of variant renders with false-colour error maps (matplotlib, Agg)."""
from __future__ import annotations

import io
import re
from pathlib import Path
from typing import Any, Optional, Sequence

import numpy as np

from . import compare
from .export.xml_writer import write_bytes_atomic

# (row, column, size) of a square window in image pixels, from the top left.
Box = tuple[int, int, int]


def error_scale(maps: Sequence[np.ndarray]) -> tuple[float, float]:
    """The colour scale (vmin, vmax) of per-pixel relMSE maps: 1st to 99.5th percentile of
    their positive values, at least a decade."""
    positive = np.concatenate([m[m > 0].ravel() for m in maps] or [np.array([1e-6])])
    if not positive.size:
        return 1e-6, 1.0
    vmin = max(float(np.percentile(positive, 1)), 1e-8)
    return vmin, max(float(np.percentile(positive, 99.5)), vmin * 10)


# Inches: a panel's width, the colour bar's, the gap between panels, the margins (the top one
# for the figure's title and a panel's two-line title, the right one for the bar's labels), and
# the room between the rows for the error maps' titles.
PANEL, BAR, GAP, LEFT, RIGHT, TOP, BOTTOM, BETWEEN = 3.0, 0.15, 0.15, 0.1, 0.6, 0.8, 0.1, 0.35
DPI = 110


# The height of one more line of an 8-point panel title, in inches.
TITLE_LINE = 0.14


def figure_size(n: int, rows: int, h: int, w: int,
                title_lines: int = 1) -> tuple[float, float]:
    """The figure's (width, height) in inches for n panels a row of h×w images, whose longest
    label (see `wrap_label()`) takes `title_lines` lines."""
    return (LEFT + n * (PANEL + GAP) + BAR + RIGHT,
            top_margin(title_lines) + rows * PANEL * h / w + (rows - 1) * BETWEEN + BOTTOM)


def top_margin(title_lines: int) -> float:
    return TOP + TITLE_LINE * max(title_lines - 1, 0)


def figure(images: Sequence[tuple[str, np.ndarray]], reference: Optional[np.ndarray] = None,
           title: str = "", box: Optional[Box] = None,
           scale: Optional[tuple[float, float]] = None) -> Any:
    """The matplotlib Figure of side_by_side(). Every panel, render or error map, is the same
    size: the colour bar has a column of its own beside the error maps."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.colors import LogNorm
    from matplotlib.patches import Rectangle

    rows = 2 if reference is not None else 1
    n = len(images)
    h, w = images[0][1].shape[:2]
    labels = [wrap_label(label) for label, _ in images]
    title_lines = max(label.count("\n") + 1 for label in labels)
    fig_w, fig_h = figure_size(n, rows, h, w, title_lines)
    panel_h = PANEL * h / w
    fig, axes = plt.subplots(rows, n + 1, figsize=(fig_w, fig_h), squeeze=False,
                             gridspec_kw={"width_ratios": [1.0] * n + [BAR / PANEL]})
    # Cells of the panels' own aspect: every panel fills its cell, none is shrunk to fit.
    fig.subplots_adjust(left=LEFT / fig_w, right=1 - RIGHT / fig_w, bottom=BOTTOM / fig_h,
                        top=1 - top_margin(title_lines) / fig_h, wspace=GAP / ((n * PANEL + BAR) / (n + 1)),
                        hspace=BETWEEN / panel_h)
    maps = [compare.relative_error_map(img, reference) for _, img in images] if rows == 2 else []
    vmin, vmax = scale or (error_scale(maps) if maps else (0.0, 1.0))

    def mark(ax: Any) -> None:
        if box is not None:
            y, x, size = box
            ax.add_patch(Rectangle((x - 0.5, y - 0.5), size, size, fill=False, lw=1.0,
                                   edgecolor="cyan"))

    for i, ((_, img), label) in enumerate(zip(images, labels)):
        ax = axes[0][i]
        ax.imshow(compare.to_srgb8(img), interpolation="nearest")
        err = f"\nrelMSE {compare.relmse(img, reference):.4g}" if reference is not None else ""
        ax.set_title(label + err, fontsize=8)
        ax.axis("off")
        mark(ax)
        if maps:
            ax = axes[1][i]
            im = ax.imshow(np.maximum(maps[i], vmin), norm=LogNorm(vmin=vmin, vmax=vmax),
                           cmap="inferno", interpolation="nearest")
            ax.set_title("per-pixel relMSE", fontsize=8)
            ax.axis("off")
            mark(ax)
    axes[0][n].axis("off")
    if maps:
        fig.colorbar(im, cax=axes[1][n])
    if title:
        fig.suptitle(title, fontsize=9)
    return fig


def wrap_label(label: str, width: int = int(PANEL * 14)) -> str:
    """A panel title broken into lines of at most about `width` characters (8-point text is
    about 14 characters an inch) between a setting's assignments (before each socket name), so
    that a long setting does not run over its neighbours' titles."""
    parts = re.split(r"(?<=[ _])(?=light_tree_|background_|use_light_tree)", label)
    lines = [parts[0]]
    for part in parts[1:]:
        if len(lines[-1]) + len(part) > width:
            lines.append(part)
        else:
            lines[-1] += part
    return "\n".join(lines)


def side_by_side(path: Path, images: Sequence[tuple[str, np.ndarray]],
                 reference: Optional[np.ndarray] = None, title: str = "",
                 box: Optional[Box] = None,
                 scale: Optional[tuple[float, float]] = None) -> Path:
    """Top row: the renders; bottom row (with a reference): per-pixel relMSE, log scale,
    one colour scale shared by all maps so that the panels compare (`scale`, else
    error_scale() of these maps). `box`: a window outlined on every panel."""
    import matplotlib.pyplot as plt
    fig = figure(images, reference, title, box, scale)
    buf = io.BytesIO()
    try:
        fig.savefig(buf, format="png", dpi=DPI)
    finally:
        plt.close(fig)
    write_bytes_atomic(path, buf.getvalue())
    return path
