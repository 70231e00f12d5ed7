"""Image metrics of a render against a reference (design: relMSE, RMSE, bit-identity).

relMSE = mean((x − r)² / (r² + 0.01)) over pixels and RGB channels, the relative error the
project reports everywhere; RMSE = sqrt(mean((x − r)²)). Images are read with OpenImageIO.
"""
from __future__ import annotations

import math
import os
from pathlib import Path
from typing import Sequence

import numpy as np

RELMSE_EPSILON = 0.01


def read_rgb(path: os.PathLike | str) -> np.ndarray:
    """An EXR (or any OIIO-readable image) as float32 H×W×3."""
    import OpenImageIO as oiio
    inp = oiio.ImageInput.open(str(path))
    if inp is None:
        raise OSError(f"cannot read image {path}: {oiio.geterror()}")
    try:
        pixels = inp.read_image(oiio.FLOAT)
    finally:
        inp.close()
    if pixels is None or pixels.ndim != 3 or pixels.shape[2] < 3:
        raise OSError(f"{path} is not an RGB image")
    return np.ascontiguousarray(pixels[:, :, :3], dtype=np.float32)


def relmse(x: np.ndarray, ref: np.ndarray) -> float:
    _check_shapes(x, ref)
    x64, r64 = x.astype(np.float64), ref.astype(np.float64)
    return float(np.mean((x64 - r64) ** 2 / (r64 ** 2 + RELMSE_EPSILON)))


def rmse(x: np.ndarray, ref: np.ndarray) -> float:
    _check_shapes(x, ref)
    return float(np.sqrt(np.mean((x.astype(np.float64) - ref.astype(np.float64)) ** 2)))


def relative_error_map(x: np.ndarray, ref: np.ndarray) -> np.ndarray:
    """Per-pixel relMSE (mean over channels): what the false-colour maps show."""
    _check_shapes(x, ref)
    x64, r64 = x.astype(np.float64), ref.astype(np.float64)
    return np.mean((x64 - r64) ** 2 / (r64 ** 2 + RELMSE_EPSILON), axis=2)


def bit_identical(a: np.ndarray, b: np.ndarray) -> bool:
    return a.shape == b.shape and a.tobytes() == b.tobytes()


def mean_ci(values: Sequence[float], z: float = 1.96) -> tuple[float, float]:
    """Mean and the half-width of its normal-approximation 95 % confidence interval."""
    n = len(values)
    if n == 0:
        return math.nan, math.nan
    mean = float(np.mean(values))
    if n == 1:
        return mean, math.nan
    return mean, z * float(np.std(values, ddof=1)) / math.sqrt(n)


def paired_ratio_ci(num: list[float], den: list[float]) -> tuple[float, float]:
    """Ratio of means and the half-width of its 95 % CI, by the delta method on paired seeds
    (num[i] and den[i] from the same seed)."""
    return paired_product_ratio_ci([num], [den])


def paired_product_ratio_ci(nums: Sequence[Sequence[float]],
                            dens: Sequence[Sequence[float]]) -> tuple[float, float]:
    """Π mean(nums[j]) / Π mean(dens[k]) and the half-width of its 95 % CI, by the delta method
    on paired seeds (element i of every sequence from seed i): paired_ratio_ci for a ratio of
    products of means, e.g. an efficiency ratio 1/(relMSE·t) over 1/(relMSE·t), where the
    relMSE and the render time of both rows vary from seed to seed."""
    x = np.asarray([*nums, *dens], dtype=np.float64)
    m = x.mean(axis=1)
    if np.any(m == 0):
        return math.nan, math.nan
    ratio = float(np.prod(m[:len(nums)]) / np.prod(m[len(nums):]))
    if x.shape[1] < 2:
        return ratio, math.nan
    # d log(ratio) / d mean: +1/m for a numerator, −1/m for a denominator.
    g = np.concatenate([1 / m[:len(nums)], -1 / m[len(nums):]])
    var_log = float(g @ np.atleast_2d(np.cov(x, ddof=1)) @ g) / x.shape[1]
    return ratio, float(1.96 * abs(ratio) * math.sqrt(max(var_log, 0.0)))


def largest_difference_window(maps: Sequence[np.ndarray], base: np.ndarray,
                              size: int) -> tuple[int, int, int]:
    """(row, column, index into `maps`) of the size×size window (clamped to the image) where
    the mean of one of `maps` differs most from the mean of `base` (per-pixel relMSE maps)."""
    size = min(size, *base.shape[:2])

    def window_means(a: np.ndarray) -> np.ndarray:
        c = np.pad(np.cumsum(np.cumsum(a.astype(np.float64), 0), 1), ((1, 0), (1, 0)))
        return (c[size:, size:] - c[:-size, size:] - c[size:, :-size] + c[:-size, :-size]) \
            / (size * size)

    b = window_means(base)
    diffs = np.stack([np.abs(window_means(m) - b) for m in maps])
    i, y, x = np.unravel_index(int(np.argmax(diffs)), diffs.shape)
    return int(y), int(x), int(i)


def to_srgb8(linear: np.ndarray, exposure: float = 0.0) -> np.ndarray:
    """Display transform for pictures: exposure, clamp, sRGB OETF, 8 bit."""
    v = np.clip(linear * (2.0 ** exposure), 0.0, 1.0)
    srgb = np.where(v <= 0.0031308, 12.92 * v, 1.055 * np.power(v, 1 / 2.4) - 0.055)
    return (srgb * 255.0 + 0.5).astype(np.uint8)


def render_test_fraction(a: np.ndarray, b: np.ndarray, threshold: float = 0.016) -> float:
    """The share of pixels that Cycles' render tests count as failed between two linear
    renders: pixels whose sRGB display value (clamped to [0, 1], `to_srgb8()`) differs by more
    than `threshold` in some channel. `tests/python/modules/render_report.py` fails a test when
    this share is above 1 %."""
    _check_shapes(a, b)
    diff = np.abs(to_srgb8(a).astype(np.int16) - to_srgb8(b).astype(np.int16)) / 255.0
    return float(np.mean(np.max(diff, axis=-1) > threshold))


def _check_shapes(x: np.ndarray, ref: np.ndarray) -> None:
    if x.shape != ref.shape:
        raise ValueError(f"image sizes differ: {x.shape} vs reference {ref.shape}")


def mean_relative_difference(a: np.ndarray, b: np.ndarray) -> float:
    """(mean(a) − mean(b)) / mean(b) over all pixels and channels: a global brightness bias."""
    _check_shapes(a, b)
    mb = float(np.mean(b, dtype=np.float64))
    return (float(np.mean(a, dtype=np.float64)) - mb) / mb


def block_z_scores(a_seeds: np.ndarray, b_seeds: np.ndarray, block: int = 8) -> np.ndarray:
    """Per block×block tile and channel: the difference of the seed-averaged tile means of two
    renderers, in standard errors. Inputs are K×H×W×3 stacks of independent seeds.

    The standard error of a tile mean comes from the per-pixel variances over seeds, pooled
    over the tile's pixels (path-traced pixels are independent: Cycles' filter importance-
    samples each sample into one pixel), which gives 64·(K−1) degrees of freedom per tile
    instead of K−1: a 5σ threshold then means what it says."""
    if a_seeds.shape[1:] != b_seeds.shape[1:]:
        raise ValueError(f"image sizes differ: {a_seeds.shape[1:]} vs {b_seeds.shape[1:]}")
    if min(len(a_seeds), len(b_seeds)) < 2:
        raise ValueError("standard errors need at least two seeds per renderer")
    _, h, w, c = a_seeds.shape
    hb, wb = h // block, w // block

    def tiles(x: np.ndarray) -> np.ndarray:
        x = x[:hb * block, :wb * block].astype(np.float64)
        return x.reshape(hb, block, wb, block, c)

    def mean_and_var(stack: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        k = len(stack)
        m = tiles(stack.mean(axis=0)).mean(axis=(1, 3))
        # Variance of the seed mean per pixel, summed over the tile, over the pixel count².
        v = tiles(stack.var(axis=0, ddof=1) / k).sum(axis=(1, 3)) / (block * block) ** 2
        return m, v

    ma, va = mean_and_var(a_seeds)
    mb, vb = mean_and_var(b_seeds)
    # Noise-free tiles (a directly seen constant world) have no standard error: there a float
    # rounding difference (1e-5 relative) is the scale, so that only a real difference counts.
    se = np.maximum(np.sqrt(va + vb), 1e-5 * np.maximum(np.abs(ma), np.abs(mb)))
    diff = np.abs(ma - mb)
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(se > 0, diff / se, np.where(diff == 0, 0.0, np.inf))
