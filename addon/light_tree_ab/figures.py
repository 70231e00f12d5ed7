"""Side-by-side pictures of variant renders with false-colour error maps (matplotlib, Agg)."""
from __future__ import annotations

import io
from pathlib import Path
from typing import Optional, Sequence

import numpy as np

from . import compare
from .export.xml_writer import write_bytes_atomic


def side_by_side(path: Path, images: Sequence[tuple[str, np.ndarray]],
                 reference: Optional[np.ndarray] = None, title: str = "") -> Path:
    """Top row: the renders; bottom row (with a reference): per-pixel relMSE, log scale,
    one colour scale shared by all maps so that the panels compare."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.colors import LogNorm

    rows = 2 if reference is not None else 1
    n = len(images)
    h, w = images[0][1].shape[:2]
    fig_w = 3.2 * n
    fig, axes = plt.subplots(rows, n, figsize=(fig_w, rows * 3.2 * h / w + 0.6), squeeze=False)
    maps = [compare.relative_error_map(img, reference) for _, img in images] if rows == 2 else []
    if maps:
        positive = np.concatenate([m[m > 0].ravel() for m in maps] or [np.array([1e-6])])
        vmin = max(float(np.percentile(positive, 1)), 1e-8) if positive.size else 1e-6
        vmax = max(float(np.percentile(positive, 99.5)), vmin * 10) if positive.size else 1.0
    for i, (label, img) in enumerate(images):
        ax = axes[0][i]
        ax.imshow(compare.to_srgb8(img), interpolation="nearest")
        err = f"\nrelMSE {compare.relmse(img, reference):.4g}" if reference is not None else ""
        ax.set_title(label + err, fontsize=8)
        ax.axis("off")
        if maps:
            ax = axes[1][i]
            im = ax.imshow(np.maximum(maps[i], vmin), norm=LogNorm(vmin=vmin, vmax=vmax),
                           cmap="inferno", interpolation="nearest")
            ax.set_title("per-pixel relMSE", fontsize=8)
            ax.axis("off")
    if maps:
        fig.colorbar(im, ax=list(axes[1]), shrink=0.8, fraction=0.02)
    if title:
        fig.suptitle(title, fontsize=9)
    buf = io.BytesIO()
    try:
        fig.savefig(buf, format="png", dpi=110)
    finally:
        plt.close(fig)
    write_bytes_atomic(path, buf.getvalue())
    return path
