"""The benchmark's pictures (matplotlib, Agg), written atomically: per scene relMSE against
render time (log-log, one line per benchmark line with its 95 % interval over seeds), and the
light-tree build time against emitter count.
"""
from __future__ import annotations

import io
from pathlib import Path

import numpy as np

from light_tree_ab import compare
from light_tree_ab.baselines import TREE_OFF
from light_tree_ab.export.xml_writer import write_bytes_atomic

from .lines import STOCK, TREE_OFF_LINE


def _pyplot():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


def save_png(fig, path: Path) -> None:
    """Render a matplotlib figure and write it atomically; the figure is closed."""
    plt = _pyplot()
    buf = io.BytesIO()
    fig.savefig(buf, format="png")
    plt.close(fig)
    write_bytes_atomic(path, buf.getvalue())


def convergence(path: Path, lines: dict, ladder: list[int], title: str) -> None:
    """lines: label -> {"relmse", "time"} as [spp][seed]; stock dashed black, light tree off
    dotted grey."""
    plt = _pyplot()
    fig, ax = plt.subplots(figsize=(6.4, 4.8), dpi=100)
    for lab, v in lines.items():
        E, T = np.array(v["relmse"], float), np.array(v["time"], float)
        ci = np.array([compare.mean_ci(list(E[k]))[1] for k in range(len(ladder))])
        style = ({"linestyle": "--", "color": "black"} if lab == STOCK else
                 {"linestyle": ":", "color": "grey"} if lab == TREE_OFF_LINE else {})
        ax.errorbar(T.mean(1), E.mean(1), yerr=ci, marker="o", markersize=3, capsize=2,
                    label=TREE_OFF.short if lab == TREE_OFF_LINE else lab, **style)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("render time (s)")
    ax.set_ylabel("relMSE")
    ax.set_title(title, fontsize=10)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    save_png(fig, path)


def build_time(path: Path, rows: list[dict], labels: list[str]) -> None:
    """rows: build_time's table rows; one line per label, the unpatched control dashed."""
    plt = _pyplot()
    fig, ax = plt.subplots(figsize=(6.4, 4.8), dpi=100)
    for lab in labels:
        mine = [r for r in rows if r["variant"] == lab]
        x = [r["emitters"] for r in mine]
        y = [max(r["build_s"], 1e-4) for r in mine]
        lo = [y_ - max(r["build_min_s"], 1e-4) for y_, r in zip(y, mine)]
        hi = [max(r["build_max_s"], 1e-4) - y_ for y_, r in zip(y, mine)]
        ax.errorbar(x, y, yerr=[np.maximum(lo, 0), np.maximum(hi, 0)], marker="o", capsize=2,
                    label=lab, linestyle="--" if lab == "unpatched" else "-")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("emissive triangles")
    ax.set_ylabel("wall time, emissive minus diffuse (s)")
    ax.set_title("light-tree build time against emitter count\n(a difference <= 0, i.e. "
                 "below the noise, is drawn at 1e-4 s)", fontsize=9)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    save_png(fig, path)


def mixture(path: Path, curves: dict, shares: list[float], threshold: float) -> None:
    """bench_mixture.py's picture: per scene, the mixture's efficiency bound over the better of
    the tree and tree off against the tree's share α, one line per mode, with its 95 %
    interval; the pass threshold dashed."""
    plt = _pyplot()
    fig, axes = plt.subplots(1, len(curves), figsize=(3.2 * len(curves), 3.4), dpi=100,
                             squeeze=False, sharey=True)
    for ax, (scene, modes) in zip(axes[0], curves.items()):
        for mode, ratios in modes.items():
            ax.errorbar(shares, [r[0] for r in ratios], yerr=[r[1] for r in ratios],
                        marker="o", markersize=3, capsize=2, label=mode)
        ax.axhline(threshold, linestyle="--", color="black", linewidth=0.8)
        ax.set_title(scene, fontsize=9)
        ax.set_xlabel("tree's share α")
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8)
    axes[0][0].set_ylabel("efficiency bound / better of tree, off")
    fig.tight_layout()
    save_png(fig, path)
