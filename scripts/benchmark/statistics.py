"""The numbers of the tables: per line and ladder step the relMSE, time and efficiency
1/(relMSE·time) with 95 % intervals over seeds, the efficiency ratio vs light tree off (paired
by seed), and against the default at each of its ladder points the equal-time relMSE ratio and
the equal-error time ratio (log-log interpolation between ladder points, 95 % percentile
bootstrap over seeds, paired).
"""
from __future__ import annotations

import math

import numpy as np

from light_tree_ab import compare

from .lines import DEFAULT, TREE_OFF_LINE

BOOTSTRAP = 1000
# A ratio is reported where its target (the default's time or error at a ladder point) lies
# inside the variant's ladder or at most this factor beyond its ends; further out a log-log
# extrapolation says nothing (e.g. stock bpy's fixed per-render overhead at small sizes).
MAX_EXTRAPOLATION = 1.5
RATIO_FIELDS = ["scene", "variant", "at_default_spp", "equal_time_relmse_ratio", "et_lo",
                "et_hi", "equal_error_time_ratio", "ee_lo", "ee_hi", "extrapolated"]


def loglog_interp(x: float, xs, ys) -> tuple[float, float]:
    """y at x on the piecewise-linear curve through (log xs, log ys), extrapolated along the
    end segments; returns (y, how far x lies outside xs as a factor, 1 inside)."""
    lx, ly = np.log(np.asarray(xs, float)), np.log(np.asarray(ys, float))
    order = np.argsort(lx)
    lx, ly = lx[order], ly[order]
    t = math.log(x)
    outside = math.exp(max(lx[0] - t, t - lx[-1], 0.0))
    if len(lx) == 1:
        return float(ys[0]), outside
    if t < lx[0] or t > lx[-1]:
        i = 0 if t < lx[0] else len(lx) - 2
        if lx[i + 1] == lx[i]:
            return float(math.exp(ly[i])), outside
        slope = (ly[i + 1] - ly[i]) / (lx[i + 1] - lx[i])
        return float(math.exp(ly[i] + slope * (t - lx[i]))), outside
    return float(math.exp(np.interp(t, lx, ly))), outside


def ratios_at(err_d, tim_d, err_v, tim_v, k: int) -> tuple[float, float, float, float]:
    """At the default's ladder point k: the variant's relMSE at the default's time over the
    default's relMSE (equal time), and the variant's time to the default's relMSE over the
    default's time (equal error); with how far each target lies outside the variant's
    ladder (a factor, 1 inside)."""
    e_v, x1 = loglog_interp(tim_d[k], tim_v, err_v)
    t_v, x2 = loglog_interp(err_d[k], err_v, tim_v)
    return e_v / err_d[k], t_v / tim_d[k], x1, x2


def bootstrap_ratios(E_d, T_d, E_v, T_v, k: int, rng) -> tuple[list, list]:
    """95 % percentile intervals of both ratios, resampling seeds (paired: the same seed
    indices for both variants and every ladder step). E_*, T_*: arrays [spp, seed]."""
    n = E_d.shape[1]
    et, ee = [], []
    for _ in range(BOOTSTRAP):
        idx = rng.integers(0, n, n)
        a, b, _x1, _x2 = ratios_at(E_d[:, idx].mean(1), T_d[:, idx].mean(1), E_v[:, idx].mean(1),
                             T_v[:, idx].mean(1), k)
        et.append(a)
        ee.append(b)
    return [float(v) for v in np.percentile(et, [2.5, 97.5])], \
        [float(v) for v in np.percentile(ee, [2.5, 97.5])]


def summarize(scene_names: list[str], data: dict, ladder: list[int]) -> tuple[list, list]:
    """(table rows, ratio rows) of every scene's lines (data: scene -> label -> "relmse" and
    "time" as [spp][seed]), in the order of the scenes and their lines."""
    rows, ratio_rows = [], []
    rng = np.random.default_rng(12345)
    for name in scene_names:
        d = data[name]
        E_d, T_d = np.array(d[DEFAULT]["relmse"]), np.array(d[DEFAULT]["time"])
        eff_off = 1.0 / (np.array(d[TREE_OFF_LINE]["relmse"]) * np.array(d[TREE_OFF_LINE]["time"]))
        for lab, v in d.items():
            E, T = np.array(v["relmse"], float), np.array(v["time"], float)
            for k, spp in enumerate(ladder):
                e_m, e_ci = compare.mean_ci(list(E[k]))
                t_m, t_ci = compare.mean_ci(list(T[k]))
                eff = [1.0 / (e * t) for e, t in zip(E[k], T[k])]
                f_m, f_ci = compare.mean_ci(eff)
                # Paired by seed: the same seed index renders both at this ladder step.
                off_m, off_ci = compare.paired_ratio_ci(eff, list(eff_off[k]))
                rows.append({"scene": name, "variant": lab, "spp": spp,
                             "relmse": e_m, "relmse_ci": e_ci, "time_s": t_m, "time_ci": t_ci,
                             "efficiency": f_m, "efficiency_ci": f_ci,
                             "efficiency_ratio_vs_tree_off": off_m,
                             "efficiency_ratio_vs_tree_off_ci": off_ci})
            if lab == DEFAULT:
                continue
            me, mt = E.mean(1), T.mean(1)
            for k, spp in enumerate(ladder):
                et, ee, x1, x2 = ratios_at(E_d.mean(1), T_d.mean(1), me, mt, k)
                et_ci, ee_ci = bootstrap_ratios(E_d, T_d, E, T, k, rng)
                row = {"scene": name, "variant": lab, "at_default_spp": spp,
                       "equal_time_relmse_ratio": et, "et_lo": et_ci[0], "et_hi": et_ci[1],
                       "equal_error_time_ratio": ee, "ee_lo": ee_ci[0], "ee_hi": ee_ci[1],
                       "extrapolated": int(max(x1, x2) > 1.0)}
                # Too far outside the variant's ladder: no number (empty in the CSV).
                if x1 > MAX_EXTRAPOLATION:
                    row.update(equal_time_relmse_ratio="", et_lo="", et_hi="")
                if x2 > MAX_EXTRAPOLATION:
                    row.update(equal_error_time_ratio="", ee_lo="", ee_hi="")
                ratio_rows.append(row)
    return rows, ratio_rows
