"""The A/B report: `report.json` (every number), `report.md` (the sentences and the table a
person reads), the side-by-side PNG (seed-0 renders, false-colour per-pixel relMSE maps) and
`crop.png` (the window where a variant's error differs most from the default's, enlarged).
Written atomically: a failed run leaves the previous report as it was. No `bpy`.
"""
from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Any, Optional

import numpy as np

from . import compare, figures, variants
from .ab import ABResult, VariantResult, efficiency_ratio_ci, ratios
from .baselines import TREE_OFF
from .export.xml_writer import write_text_atomic

CROP = 32   # the side of the enlarged window, in pixels of the render


def _num(x: float) -> Any:
    return None if x is None or (isinstance(x, float) and not math.isfinite(x)) else x


def _row(v: VariantResult, result: ABResult) -> dict:
    relmse, relmse_ci = compare.mean_ci(v.relmse)
    rmse, rmse_ci = compare.mean_ci(v.rmse)
    t, t_ci = compare.mean_ci(v.render_times)
    equal_time, equal_error = ratios(v, result.variants[0])
    vs_default, *vs_default_ci = efficiency_ratio_ci(v, result.variants[0])
    vs_off, *vs_off_ci = efficiency_ratio_ci(v, result.tree_off)
    return {"label": v.label, "assignment": v.assignment,
            "render_time_s": t, "render_time_ci95_s": _num(t_ci),
            "relmse": relmse, "relmse_ci95": _num(relmse_ci),
            "rmse": rmse, "rmse_ci95": _num(rmse_ci),
            "efficiency": _num(v.efficiency),
            "equal_time_relmse_ratio": _num(equal_time),
            "equal_error_time_ratio": _num(equal_error),
            # The row's efficiency over the default's (the inverse of the equal-time relMSE
            # ratio) and over light tree off's; ci95: [lo, hi], paired by seed.
            "efficiency_ratio_vs_default": _num(vs_default),
            "efficiency_ratio_vs_default_ci95": [_num(x) for x in vs_default_ci],
            "efficiency_ratio_vs_tree_off": _num(vs_off),
            "efficiency_ratio_vs_tree_off_ci95": [_num(x) for x in vs_off_ci],
            "per_seed": {"relmse": v.relmse, "rmse": v.rmse, "render_time_s": v.render_times},
            "files": [f.name for f in v.files],
            "identical_to_default": v.label in result.identical}


def _mean_error_map(v: VariantResult, reference: np.ndarray) -> np.ndarray:
    return np.mean([compare.relative_error_map(compare.read_rgb(f), reference) for f in v.files],
                   axis=0)


def crop_window(result: ABResult, reference: np.ndarray) -> Optional[dict]:
    """The CROP×CROP window where the per-pixel relMSE map (mean over seeds) of a variant
    differs most from the default's: its place, the variant and both windows' relMSE. None
    where no variant was rendered."""
    if len(result.variants) < 2:
        return None
    base = _mean_error_map(result.variants[0], reference)
    maps = [_mean_error_map(v, reference) for v in result.variants[1:]]
    y, x, i = compare.largest_difference_window(maps, base, CROP)
    size = min(CROP, *base.shape)
    return {"row": y, "column": x, "size": size, "variant": result.variants[1 + i].label,
            "relmse_variant": float(maps[i][y:y + size, x:x + size].mean()),
            "relmse_default": float(base[y:y + size, x:x + size].mean()),
            "png": "crop.png"}


def as_dict(result: ABResult, source: str, warnings: list[str]) -> dict:
    job = result.job
    tree_off = {**_row(result.tree_off, result), "integrator": TREE_OFF.integrator,
                "description": TREE_OFF.description}
    data = {"source": source, "scene_xml": job.scene.name, "binary": str(job.binary),
            "samples": job.samples, "seeds": job.seeds,
            "reference_samples": job.reference_samples, "reference": result.reference.name,
            "light_kinds": sorted(job.light_kinds), "defaults": variants.defaults(),
            "variants": [_row(v, result) for v in result.variants],
            "tree_off": tree_off,
            "same_pixels_as_default": [{"label": v.label, "assignment": v.assignment,
                                        "files": [f.name for f in v.files]}
                                       for v in result.same_pixels],
            "not_rendered": [{"socket": s.socket, "value": s.value, "reason": s.reason}
                             for s in result.skipped],
            "export_warnings": warnings,
            "crop": crop_window(result, compare.read_rgb(result.reference))}
    data["headline"] = headline(data)
    return data


def _fmt(x: Any, digits: int = 4) -> str:
    if x is None:
        return "–"
    return f"{x:.{digits}g}"


def _ratio(v: dict, key: str) -> tuple[Optional[float], Optional[float], Optional[float]]:
    """A row's efficiency ratio vs `key` ('default', 'tree_off') and its interval's bounds."""
    return (v[f"efficiency_ratio_vs_{key}"], *v[f"efficiency_ratio_vs_{key}_ci95"])


def _interval(lo: Optional[float], hi: Optional[float]) -> str:
    """'[lo, hi]', '[–]' without an interval."""
    if lo is None or hi is None:
        return "[–]"
    return f"[{lo:.3g}, {hi:.3g}]"


def _verdict(v: dict, key: str) -> str:
    _, lo, hi = _ratio(v, key)
    if lo is None or hi is None:
        return "no interval (one seed)"
    if lo > 1:
        return "a gain beyond its interval"
    if hi < 1:
        return "a loss beyond its interval"
    return "1× is inside its interval"


def _as_efficient(v: dict, key: str, against: str) -> str:
    ratio, lo, hi = _ratio(v, key)
    return f"{_fmt(ratio, 3)}× as efficient as {against}, {_interval(lo, hi)}"


def _acts_on(v: dict, kinds: list[str]) -> str:
    (socket, value), = v["assignment"].items()
    touched = [k for k in kinds if k in variants.SOCKETS[socket].classes.get(value, {})]
    return ", ".join(touched)


def headline(data: dict) -> list[str]:
    """The report's opening: per variant, what it rescales in this scene and how many times as
    efficient (1/(relMSE·t)) it is as the defaults and as light tree off, with 95 % intervals;
    the defaults against light tree off; the toggles with the default's pixels."""
    base = data["variants"][0]
    lines = [f"`default` (upstream's light tree): "
             f"{_as_efficient(base, 'tree_off', 'light tree off')}, {_verdict(base, 'tree_off')}."]
    for v in data["variants"][1:]:
        (socket, _), = v["assignment"].items()
        acts = ("samples the scene's one emitter without the tree"
                if variants.SOCKETS[socket].keeps_probabilities else
                f"rescales the tree energy of {_acts_on(v, data['light_kinds'])}")
        lines.append(f"`{v['label']}` ({acts}): "
                     f"{_as_efficient(v, 'default', 'the defaults')}, {_verdict(v, 'default')}; "
                     f"{_as_efficient(v, 'tree_off', 'light tree off')}.")
    if data["same_pixels_as_default"]:
        lines.append("Same pixels as the defaults (seed 0 bit-identical, not rendered further): "
                     + ", ".join(f"`{v['label']}`" for v in data["same_pixels_as_default"]) + ".")
    return lines


def _table_rows(data: dict) -> list[dict]:
    """The table's order: the default, light tree off, the variants."""
    return [data["variants"][0], data["tree_off"], *data["variants"][1:]]


def _ratio_cell(v: dict, key: str, itself: bool) -> str:
    """A row's efficiency ratio and its interval; '1' against itself."""
    ratio, lo, hi = _ratio(v, key)
    return "1" if itself else f"{_fmt(ratio, 3)} {_interval(lo, hi)}"


def markdown(data: dict, png_name: str) -> str:
    lines = [f"# Light tree A/B: {data['source']}", ""]
    lines += [f"- {s}" for s in data["headline"]] + [""]
    lines += [f"{data['samples']} spp × {data['seeds']} seeds per variant; reference "
              f"{data['reference_samples']} spp at the defaults (`{data['reference']}`), "
              f"every render with sample clamping off; "
              f"default = " + ", ".join(f"{k}={v}" for k, v in data["defaults"].items()) + ". "
              f"Lights in the scene: {', '.join(data['light_kinds']) or 'none'}.", "",
              "| variant | render time (s) | relMSE (± 95 % CI) | RMSE (± 95 % CI) | efficiency "
              "1/(relMSE·t) | efficiency ratio vs defaults [95 % CI] | equal-time relMSE ratio | "
              "equal-error time ratio | efficiency ratio vs light tree off [95 % CI] |",
              "|---|---|---|---|---|---|---|---|---|"]
    for i, v in enumerate(_table_rows(data)):
        same = " (pixels identical to default)" if v["identical_to_default"] else ""
        lines.append(f"| {v['label']}{same} | {_fmt(v['render_time_s'], 3)} | "
                     f"{_fmt(v['relmse'])} ± {_fmt(v['relmse_ci95'], 2)} | "
                     f"{_fmt(v['rmse'])} ± {_fmt(v['rmse_ci95'], 2)} | "
                     f"{_fmt(v['efficiency'])} | {_ratio_cell(v, 'default', i == 0)} | "
                     f"{_fmt(v['equal_time_relmse_ratio'], 3)} | "
                     f"{_fmt(v['equal_error_time_ratio'], 3)} | "
                     f"{_ratio_cell(v, 'tree_off', i == 1)} |")
    lines += ["", "The efficiency ratios are the row's efficiency over that of the defaults or of "
              "light tree off: above 1 the row is more efficient; the interval is a 95 % one "
              "over the seeds, paired (the delta method on the means of both rows' relMSE and "
              "render time, on the log of the ratio). The equal-time relMSE ratio and the "
              "equal-error time ratio are against the default row and assume relMSE ∝ 1/time "
              "(Monte Carlo): below 1 the row is better. "
              f"Light tree off: {data['tree_off']['description']}. "
              "Render time is what the patched binary prints "
              "(path tracing: the session skips scene loading, device updates and the light "
              "tree build), mean over seeds.", ""]
    if data["same_pixels_as_default"]:
        lines += ["## Same pixels as the defaults", ""]
        lines += [f"- `{v['label']}`: its seed-0 render (`{v['files'][0]}`) is bit-identical to "
                  f"the default's, so it does not change this scene; not rendered further, not "
                  f"in the table or the pictures." for v in data["same_pixels_as_default"]] + [""]
    if data["not_rendered"]:
        lines += ["## Not rendered", ""]
        lines += [f"- `{s['socket']}={s['value']}`: {s['reason']}, so the toggle cannot change "
                  f"the image." for s in data["not_rendered"]] + [""]
    if data["export_warnings"]:
        lines += ["## Exporter warnings", ""] + [f"- {w}" for w in data["export_warnings"]] + [""]
    lines += [f"![side by side]({png_name})", ""]
    crop = data["crop"]
    if crop:
        y, x, s = crop["row"], crop["column"], crop["size"]
        lines += ["## Where the variants differ most", "",
                  f"The {s}×{s} window at columns {x}–{x + s - 1}, rows {y}–{y + s - 1} (from "
                  f"the top left; outlined in cyan above) is where a variant's per-pixel relMSE "
                  f"map, mean over seeds, differs most from the default's: `{crop['variant']}` "
                  f"{crop['relmse_variant']:.4g} against {crop['relmse_default']:.4g} there. "
                  f"Every row's seed-0 render and error map of that window, enlarged, on the "
                  f"same colour scale:", "", f"![where the variants differ most]({crop['png']})",
                  ""]
    return "\n".join(lines)


def console_lines(data: dict) -> list[str]:
    """One line per row of the report's table, in its words (the console's summary)."""
    rows = _table_rows(data)
    width = max(len(v["label"]) for v in rows)
    return [f"{v['label']:{width}s}  relMSE {_fmt(v['relmse'])} ± {_fmt(v['relmse_ci95'], 2)}  "
            f"render time {_fmt(v['render_time_s'], 3)} s  "
            f"equal-time relMSE ratio {_fmt(v['equal_time_relmse_ratio'], 3)}  "
            f"efficiency ratio vs light tree off {_ratio_cell(v, 'tree_off', i == 1)}"
            for i, v in enumerate(rows)]


def write(result: ABResult, data: dict) -> dict[str, Path]:
    """Write report.json, report.md (`data`: as_dict() of `result`), side_by_side.png and, with
    a variant rendered, crop.png into the job's folder."""
    out = result.job.out
    source = data["source"]
    png = out / "side_by_side.png"
    reference = compare.read_rgb(result.reference)
    titles = {result.tree_off.label: TREE_OFF.short}
    images = [(titles.get(v.label, v.label), compare.read_rgb(v.files[0]))
              for v in result.rendered]
    scale = figures.error_scale([compare.relative_error_map(img, reference) for _, img in images])
    crop = data["crop"]
    box = (crop["row"], crop["column"], crop["size"]) if crop else None
    spp = f"{result.job.samples} spp, seed 0; reference {result.job.reference_samples} spp"
    figures.side_by_side(png, images, reference, f"{source}: {spp}", box, scale)
    files = {"json": out / "report.json", "md": out / "report.md", "png": png}
    if crop:
        y, x, s = box
        files["crop"] = figures.side_by_side(
            out / crop["png"], [(label, img[y:y + s, x:x + s]) for label, img in images],
            reference[y:y + s, x:x + s],
            f"{source}: the {s}×{s} window at columns {x}–{x + s - 1}, rows {y}–{y + s - 1}, "
            f"enlarged; {spp}", scale=scale)
    write_text_atomic(out / "report.json", json.dumps(data, indent=2) + "\n")
    write_text_atomic(out / "report.md", markdown(data, png.name))
    return files
