"""The benchmark's tables, written atomically: table.md (printed too), table.csv, ratios.csv
and results.json (settings, scenes, every cell's numbers, the skipped toggles).
"""
from __future__ import annotations

import csv
import io
import json
from pathlib import Path

from light_tree_ab.baselines import TREE_OFF
from light_tree_ab.export.xml_writer import write_text_atomic

from .statistics import MAX_EXTRAPOLATION, RATIO_FIELDS


def write_csv(path: Path, rows: list[dict], fields: list[str] | None = None) -> None:
    buf = io.StringIO()
    w = csv.DictWriter(buf, fieldnames=fields or list(rows[0]) if (fields or rows) else [])
    w.writeheader()
    w.writerows(rows)
    write_text_atomic(path, buf.getvalue())


def write_rows_csv(path: Path, header: list[str], rows: list[list]) -> None:
    """A CSV of plain rows under one header line (repeated names such as "ci" allowed)."""
    buf = io.StringIO()
    w = csv.writer(buf)
    w.writerow(header)
    w.writerows(rows)
    write_text_atomic(path, buf.getvalue())


def markdown(args, rows: list[dict], ratio_rows: list[dict], skipped: list) -> list[str]:
    header = (f"bench.py: {args.width}x{args.height} (a .blend: the largest percentage of its "
              f"resolution that fits), {args.seeds} seeds, ladder {','.join(map(str, args.ladder))} "
              f"spp, reference {args.reference_samples} spp by the unpatched control; ± is a 95 % "
              f"confidence interval over seeds; time is the renderer's own render time\n")
    md = [header, "| scene | variant | spp | relMSE | time (s) | efficiency 1/(relMSE·s) | "
          "efficiency ratio vs light tree off |", "|---|---|---|---|---|---|---|"]
    for r in rows:
        md.append(f"| {r['scene']} | {r['variant']} | {r['spp']} | {r['relmse']:.4g} ± "
                  f"{r['relmse_ci']:.2g} | {r['time_s']:.3f} ± {r['time_ci']:.3f} | "
                  f"{r['efficiency']:.4g} ± {r['efficiency_ci']:.2g} | "
                  f"{r['efficiency_ratio_vs_tree_off']:.3f} ± "
                  f"{r['efficiency_ratio_vs_tree_off_ci']:.3f} |")
    md += ["", f"Light tree off: {TREE_OFF.description}. The efficiency ratio vs light tree off "
           "is a line's efficiency over tree off's at the same samples (above 1: more "
           "efficient than Cycles without the tree), ± its 95 % interval over seeds, paired."]
    md += ["", "Against the default at each of its ladder points (log-log interpolation between "
           "ladder points; [95 % bootstrap interval over seeds, paired]; * = extrapolated past "
           f"the variant's ladder, by at most {MAX_EXTRAPOLATION}×, beyond which no number: "
           "'outside'). Equal-time relMSE ratio < 1 and equal-error time ratio < 1 favour the "
           "variant.", "",
           "| scene | variant | at default spp | equal-time relMSE ratio | "
           "equal-error time ratio |", "|---|---|---|---|---|"]
    for r in ratio_rows:
        star = "*" if r["extrapolated"] else ""
        et = ("outside" if r["et_lo"] == "" else f"{r['equal_time_relmse_ratio']:.3f} "
              f"[{r['et_lo']:.3f}, {r['et_hi']:.3f}]")
        ee = ("outside" if r["ee_lo"] == "" else f"{r['equal_error_time_ratio']:.3f} "
              f"[{r['ee_lo']:.3f}, {r['ee_hi']:.3f}]")
        md.append(f"| {r['scene']} | {r['variant']} | {r['at_default_spp']}{star} | {et} | "
                  f"{ee} |")
    if skipped:
        md += ["", "Not rendered (the toggle rescales no emitter of the scene, so the render is "
               "bit-identical to the default): " + "; ".join(f"{s} {v}" for s, v in skipped)]
    return md


def write(out: Path, args, scenes, data: dict, rows: list[dict], ratio_rows: list[dict],
          skipped: list) -> list[str]:
    """Write the four files; the markdown lines, for the console."""
    md = markdown(args, rows, ratio_rows, skipped)
    write_text_atomic(out / "table.md", "\n".join(md) + "\n")
    write_csv(out / "table.csv", rows)
    write_csv(out / "ratios.csv", ratio_rows, fields=RATIO_FIELDS)
    write_text_atomic(out / "results.json", json.dumps(
        {"settings": {"width": args.width, "height": args.height, "seeds": args.seeds,
                      "ladder": args.ladder, "reference_samples": args.reference_samples},
         "scenes": {sc.name: {"kinds": sorted(sc.kinds), "warnings": sc.warnings}
                    for sc in scenes},
         "cells": data, "skipped": skipped}, indent=1) + "\n")
    return md
