"""The A/B report: `report.json` (every number), `report.md` (the table a person reads) and the
side-by-side PNG (seed-0 renders, false-colour per-pixel relMSE maps). Written atomically:
a failed run leaves the previous report as it was. No `bpy`.
"""
from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Any

from . import compare, figures, variants
from .ab import ABResult, VariantResult, efficiency_ratio, ratios
from .baselines import TREE_OFF
from .export.xml_writer import write_text_atomic


def _num(x: float) -> Any:
    return None if x is None or (isinstance(x, float) and not math.isfinite(x)) else x


def _row(v: VariantResult, result: ABResult) -> dict:
    relmse, relmse_ci = compare.mean_ci(v.relmse)
    rmse, rmse_ci = compare.mean_ci(v.rmse)
    t, t_ci = compare.mean_ci(v.render_times)
    equal_time, equal_error = ratios(v, result.variants[0])
    return {"label": v.label, "assignment": v.assignment,
            "render_time_s": t, "render_time_ci95_s": _num(t_ci),
            "relmse": relmse, "relmse_ci95": _num(relmse_ci),
            "rmse": rmse, "rmse_ci95": _num(rmse_ci),
            "efficiency": _num(v.efficiency),
            "equal_time_relmse_ratio": _num(equal_time),
            "equal_error_time_ratio": _num(equal_error),
            "efficiency_ratio_vs_tree_off": _num(efficiency_ratio(v, result.tree_off)),
            "per_seed": {"relmse": v.relmse, "rmse": v.rmse, "render_time_s": v.render_times},
            "files": [f.name for f in v.files],
            "identical_to_default": v.label in result.identical}


def as_dict(result: ABResult, source: str, warnings: list[str]) -> dict:
    job = result.job
    tree_off = {**_row(result.tree_off, result), "integrator": TREE_OFF.integrator,
                "description": TREE_OFF.description}
    return {"source": source, "scene_xml": job.scene.name, "binary": str(job.binary),
            "samples": job.samples, "seeds": job.seeds,
            "reference_samples": job.reference_samples, "reference": result.reference.name,
            "light_kinds": sorted(job.light_kinds), "defaults": variants.defaults(),
            "variants": [_row(v, result) for v in result.variants],
            "tree_off": tree_off,
            "not_rendered": [{"socket": s.socket, "value": s.value, "reason": s.reason}
                             for s in result.skipped],
            "export_warnings": warnings}


def _fmt(x: Any, digits: int = 4) -> str:
    if x is None:
        return "–"
    return f"{x:.{digits}g}"


def _table_rows(data: dict) -> list[dict]:
    """The table's order: the default, light tree off, the variants."""
    return [data["variants"][0], data["tree_off"], *data["variants"][1:]]


def markdown(data: dict, png_name: str) -> str:
    lines = [f"# Light tree A/B: {data['source']}", "",
             f"{data['samples']} spp × {data['seeds']} seeds per variant; reference "
             f"{data['reference_samples']} spp at the defaults (`{data['reference']}`), "
             f"every render with sample clamping off; "
             f"default = " + ", ".join(f"{k}={v}" for k, v in data["defaults"].items()) + ". "
             f"Lights in the scene: {', '.join(data['light_kinds']) or 'none'}.", "",
             "| variant | render time (s) | relMSE (± 95 % CI) | RMSE (± 95 % CI) | efficiency "
             "1/(relMSE·t) | equal-time relMSE ratio | equal-error time ratio | efficiency "
             "ratio vs light tree off |",
             "|---|---|---|---|---|---|---|---|"]
    for v in _table_rows(data):
        same = " (pixels identical to default)" if v["identical_to_default"] else ""
        lines.append(f"| {v['label']}{same} | {_fmt(v['render_time_s'], 3)} | "
                     f"{_fmt(v['relmse'])} ± {_fmt(v['relmse_ci95'], 2)} | "
                     f"{_fmt(v['rmse'])} ± {_fmt(v['rmse_ci95'], 2)} | "
                     f"{_fmt(v['efficiency'])} | {_fmt(v['equal_time_relmse_ratio'], 3)} | "
                     f"{_fmt(v['equal_error_time_ratio'], 3)} | "
                     f"{_fmt(v['efficiency_ratio_vs_tree_off'], 3)} |")
    lines += ["", "The equal-time relMSE ratio and the equal-error time ratio are against the "
              "default row and assume relMSE ∝ 1/time (Monte Carlo): below 1 the row is better. "
              "The efficiency ratio vs light tree off is the row's efficiency over that of "
              "light tree off: above 1 the row is more efficient than Cycles without the tree. "
              f"Light tree off: {data['tree_off']['description']}. "
              "Render time is what the patched binary prints "
              "(path tracing: the session skips scene loading, device updates and the light "
              "tree build), mean over seeds.", ""]
    if data["not_rendered"]:
        lines += ["## Not rendered", ""]
        lines += [f"- `{s['socket']}={s['value']}`: {s['reason']}, so the toggle cannot change "
                  f"the image." for s in data["not_rendered"]] + [""]
    if data["export_warnings"]:
        lines += ["## Exporter warnings", ""] + [f"- {w}" for w in data["export_warnings"]] + [""]
    lines += [f"![side by side]({png_name})", ""]
    return "\n".join(lines)


def console_lines(data: dict) -> list[str]:
    """One line per row of the report's table, in its words (the console's summary)."""
    rows = _table_rows(data)
    width = max(len(v["label"]) for v in rows)
    return [f"{v['label']:{width}s}  relMSE {_fmt(v['relmse'])} ± {_fmt(v['relmse_ci95'], 2)}  "
            f"render time {_fmt(v['render_time_s'], 3)} s  "
            f"equal-time relMSE ratio {_fmt(v['equal_time_relmse_ratio'], 3)}  "
            f"efficiency ratio vs light tree off {_fmt(v['efficiency_ratio_vs_tree_off'], 3)}"
            for v in rows]


def write(result: ABResult, data: dict) -> dict[str, Path]:
    """Write report.json, report.md (`data`: as_dict() of `result`) and side_by_side.png into
    the job's folder."""
    out = result.job.out
    source = data["source"]
    png = out / "side_by_side.png"
    reference = compare.read_rgb(result.reference)
    titles = {result.tree_off.label: TREE_OFF.short}
    figures.side_by_side(png, [(titles.get(v.label, v.label), compare.read_rgb(v.files[0]))
                               for v in result.rendered],
                         reference, f"{source}: {result.job.samples} spp, seed 0; reference "
                                    f"{result.job.reference_samples} spp")
    write_text_atomic(out / "report.json", json.dumps(data, indent=2) + "\n")
    write_text_atomic(out / "report.md", markdown(data, png.name))
    return {"json": out / "report.json", "md": out / "report.md", "png": png}
