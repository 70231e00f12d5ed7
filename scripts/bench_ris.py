#!/usr/bin/env python3
"""Benchmark (not a test): resampled light selection (`light_selection_ris_candidates`, patch
0024, build/oracle) against upstream's light tree, the light tree off and the oracle selection.

Lines, rendered by seed in alternating order at equal samples, one render thread each: `tree`
(the defaults, build/patched), `off` (`use_light_tree=false`), `ris M` for each M of
--candidates (build/oracle: M light tree candidates per surface shading point, one kept by its
unshadowed contribution, one shadow ray), and `oracle` (`light_selection_oracle`, build/oracle;
scenes of more than 64 emitters: n/a). Per scene and mode it prints and writes
(results/bench_ris/<UTC date>/): each line's relMSE against the cached reference (the unpatched
control), the equal-time efficiency 1 / (relMSE × Cycles' render time) of each M as a ratio to
the better of tree and tree off (paired over seeds, ± a 95 % interval; passing at ≥ 0.95), and
at equal samples the fraction of the tree-to-oracle gap each M closes,
(relMSE tree − relMSE M) / (relMSE tree − relMSE oracle). Files: table.md, table.csv, summary.md
(which M passes every row; per scene the best M and the gap it closes) and ris-curve.png
(efficiency against the tree over M per scene and mode; tree off and the oracle's equal-sample
error ratio as lines).

    python scripts/bench_ris.py [--candidates 1,2,4,8,16] [--seeds 8] [--samples 16]
        [--scenes blend_files/a.blend,weak_sun_grey,...] [--modes direct,full]
"""
from __future__ import annotations

import math
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "addon"))
sys.path.insert(0, str(Path(__file__).resolve().parent))  # benchmark/, scenes/

from light_tree_ab import compare, runner  # noqa: E402
from light_tree_ab.baselines import TREE_OFF  # noqa: E402
from light_tree_ab.export.xml_writer import write_text_atomic  # noqa: E402
from benchmark import BenchError, parser, run_cli  # noqa: E402
from benchmark.paired import (Line, add_arguments, checked_arguments, output_folder,  # noqa: E402
                              run_description, scene_mode_runs)
from benchmark.plots import save_png, _pyplot  # noqa: E402
from bench_selection import ORACLE_LIMIT, PASS_RATIO, fmt  # noqa: E402

ALLOWED = (1, 2, 4, 8, 16)      # what the light manager accepts (0 is off)
SOCKET = "light_selection_ris_candidates"
# The two scenes of a kind the .blend suite lacks (issue 25), built in.
EXTRA_SCENES = ("weak_sun_grey", "dusk_lamps")


def parse_candidates(text: str) -> list[int]:
    try:
        values = [int(v) for v in text.split(",")]
    except ValueError:
        raise BenchError(f"--candidates takes numbers separated by commas, e.g. 1,2,4; got "
                         f"{text!r}") from None
    bad = [v for v in values if v not in ALLOWED]
    if bad or not values:
        raise BenchError(f"--candidates: {bad or text!r} not allowed; allowed: "
                         f"{', '.join(map(str, ALLOWED))}")
    return sorted(set(values))


def gap_closed(rel_tree: float, rel_m: float, rel_oracle: float) -> float:
    """The fraction of the tree-to-oracle gap in relMSE at equal samples that M closes: 1 at the
    oracle's error, 0 at the tree's, negative where M is worse than the tree; NaN where the
    oracle is not better than the tree by at least 2 % of its error (no gap to close: a scene
    of one emitter, where both pick it always)."""
    gap = rel_tree - rel_oracle
    return (rel_tree - rel_m) / gap if gap > 0.02 * rel_tree else math.nan


def plot_curves(path: Path, curves: list[dict], candidates: list[int]) -> None:
    """One panel per scene and mode: each M's efficiency over the tree's (log scale), tree off's
    as a dotted line, and the oracle's equal-sample relMSE ratio (tree / oracle) as a dashed
    line: what a selection as good as the oracle's would give at the tree's cost."""
    plt = _pyplot()
    cols = 4
    rows = math.ceil(len(curves) / cols)
    fig, axes = plt.subplots(rows, cols, figsize=(3.2 * cols, 2.4 * rows), squeeze=False)
    for ax, c in zip(axes.flat, curves):
        eff, ci = np.array(c["eff"]), np.array(c["ci"])
        ax.errorbar(candidates, eff, yerr=ci, marker="o", ms=3, lw=1.2, capsize=2,
                    label="RIS M / tree")
        ax.axhline(1.0, color="k", lw=0.6)
        ax.axhline(c["off"], color="tab:green", ls=":", lw=1.2, label="tree off / tree")
        if not math.isnan(c["oracle"]):
            ax.axhline(c["oracle"], color="tab:red", ls="--", lw=1.0,
                       label="oracle (equal samples)")
        ax.set_xscale("log", base=2)
        ax.set_yscale("log")
        ax.set_xticks(candidates)
        ax.set_xticklabels([str(m) for m in candidates])
        ax.set_title(f"{c['scene']} ({c['mode']})", fontsize=8)
        ax.tick_params(labelsize=7)
    for ax in list(axes.flat)[len(curves):]:
        ax.axis("off")
    axes.flat[0].legend(fontsize=6, loc="best")
    fig.supxlabel("candidates M", fontsize=9)
    fig.supylabel("equal-time efficiency / tree's", fontsize=9)
    fig.tight_layout()
    save_png(fig, path)


def measure(args, candidates: list[int]) -> list[dict]:
    """Render every line on every scene and mode; one row (a dict) per scene and mode."""
    scenes, modes = checked_arguments(args)
    binary = runner.check_binary(runner.default_binary())
    oracle_binary = runner.check_binary(runner.default_binary("oracle"))
    ref_binary = runner.check_binary(runner.default_binary("unpatched"))
    lines = {"tree": Line({}, {}, binary), "off": Line({}, TREE_OFF.integrator, binary)}
    for m in candidates:
        lines[f"ris {m}"] = Line({}, {SOCKET: m}, oracle_binary)
    lines["oracle"] = Line({}, {"light_selection_oracle": True}, oracle_binary)
    rows = []
    for scene, mode, _, runs in scene_mode_runs(
            args, scenes, modes, lines, args.out, ref_binary,
            skip=lambda name, e: name == "oracle" and ORACLE_LIMIT in str(e)):
        eff = {k: r.efficiencies() for k, r in runs.items()}
        row = {"scene": scene, "mode": mode,
               "better": "tree" if np.mean(eff["tree"]) >= np.mean(eff["off"]) else "off"}
        for k, r in runs.items():
            key = k.replace(" ", "")
            row[f"relmse_{key}"], row[f"relmse_{key}_ci"] = compare.mean_ci(r.errors)
            row[f"time_{key}"] = float(np.mean(r.times))
        for k in [f"ris {m}" for m in candidates] + ["off"]:
            key = k.replace(" ", "")
            row[f"eff_{key}_tree"], row[f"eff_{key}_tree_ci"] = compare.paired_ratio_ci(
                eff[k], eff["tree"])
            row[f"eff_{key}_better"], row[f"eff_{key}_better_ci"] = compare.paired_ratio_ci(
                eff[k], eff[row["better"]])
        rows.append(row)
        print(f"{scene} {mode}: " + ", ".join(
            f"M={m} {row[f'eff_ris{m}_better']:.2f}x the better" for m in candidates), flush=True)
    return rows


def read_rows(path: Path) -> list[dict]:
    import csv
    with open(path, newline="") as f:
        return [{k: (v if k in ("scene", "mode", "better") else float(v)) for k, v in r.items()}
                for r in csv.DictReader(f)]


def write_outputs(out: Path, rows: list[dict], candidates: list[int], description: str) -> None:
    """table.md, table.csv, summary.md and ris-curve.png from the rows; printed as well."""
    import csv
    import io
    nan = math.nan
    head = ["scene", "mode", "relMSE tree", "relMSE off", "relMSE oracle",
            *[f"relMSE M={m}" for m in candidates],
            *[f"M={m} / better" for m in candidates], "better", "best M",
            "gap closed by best M", f"gap closed by M={candidates[-1]}",
            "render s tree", *[f"render s M={m}" for m in candidates]]
    md = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    summary, curves = [], []
    passes = {m: [] for m in candidates}
    for r in rows:
        o = r.get("relmse_oracle", nan)
        vs = {m: (r[f"eff_ris{m}_better"], r[f"eff_ris{m}_better_ci"]) for m in candidates}
        for m in candidates:
            passes[m].append(vs[m][0] >= PASS_RATIO)
        best = max(candidates, key=lambda m: vs[m][0])
        gaps = {m: gap_closed(r["relmse_tree"], r[f"relmse_ris{m}"], o) for m in candidates}
        has_oracle = not math.isnan(o)
        md.append("| " + " | ".join([
            r["scene"], r["mode"], fmt(r["relmse_tree"], r["relmse_tree_ci"], 4),
            fmt(r["relmse_off"], r["relmse_off_ci"], 4),
            fmt(o, r["relmse_oracle_ci"], 4) if has_oracle else "n/a (> 64 emitters)",
            *[fmt(r[f"relmse_ris{m}"], r[f"relmse_ris{m}_ci"], 4) for m in candidates],
            *[fmt(*vs[m]) + ("" if vs[m][0] >= PASS_RATIO else " **no**") for m in candidates],
            r["better"], str(best), f"{gaps[best]:.2f}", f"{gaps[candidates[-1]]:.2f}",
            f"{r['time_tree']:.2f}", *[f"{r[f'time_ris{m}']:.2f}" for m in candidates]]) + " |")
        summary.append(f"| {r['scene']} | {r['mode']} | {best} | {fmt(*vs[best])} "
                       f"({r['better']}) | {gaps[best]:.2f} |")
        curves.append({"scene": r["scene"], "mode": r["mode"],
                       "eff": [r[f"eff_ris{m}_tree"] for m in candidates],
                       "ci": [r[f"eff_ris{m}_tree_ci"] for m in candidates],
                       "off": r["eff_off_tree"],
                       "oracle": r["relmse_tree"] / o if has_oracle else nan})
    every = [m for m, p in passes.items() if all(p)]
    conclusion = (f"M passing every row (efficiency ≥ {PASS_RATIO} × the better of tree and "
                  f"tree off): {', '.join(map(str, every)) if every else 'none'}; "
                  + "; ".join(f"M={m}: {sum(p)} of {len(p)} rows" for m, p in passes.items()))
    header = (f"{description}; ± is a 95 % interval over seeds (paired for ratios); off: "
              f"{TREE_OFF.description}; RIS M: `{SOCKET}` = M, oracle: `light_selection_oracle` "
              f"(both build/oracle); efficiency = 1 / (relMSE × Cycles' render time); gap "
              f"closed = (relMSE tree − relMSE M) / (relMSE tree − relMSE oracle) at equal "
              f"samples. {conclusion}.\n\n")
    write_text_atomic(out / "table.md", header + "\n".join(md) + "\n")
    write_text_atomic(out / "summary.md", conclusion + ".\n\n| scene | mode | best M | "
                      "efficiency / better | gap to the oracle closed |\n|---|---|---|---|---|\n"
                      + "\n".join(summary) + "\n")
    keys = list(dict.fromkeys(k for r in rows for k in r))
    buf = io.StringIO()
    w = csv.DictWriter(buf, fieldnames=keys, restval="nan")
    w.writeheader()
    w.writerows(rows)
    write_text_atomic(out / "table.csv", buf.getvalue())
    write_text_atomic(out / "description.txt", description + "\n")
    if curves:
        plot_curves(out / "ris-curve.png", curves, candidates)
    print("\n" + header + "\n".join(md))


def main(argv: list[str]) -> int:
    ap = parser("bench_ris.py", __doc__)
    blends = sorted(str(p) for p in (runner.REPO_ROOT / "blend_files").glob("*.blend"))
    ap.add_argument("--scenes", default=",".join([*blends, *EXTRA_SCENES]),
                    help="comma-separated .blend files or built-in scenes (default: the suite "
                         "and " + ", ".join(EXTRA_SCENES) + ")")
    ap.add_argument("--candidates", default=",".join(map(str, ALLOWED)),
                    help="the values of M, comma-separated (allowed: 1, 2, 4, 8, 16)")
    ap.add_argument("--merge", default=None,
                    help="comma-separated output folders of earlier runs (same candidates): "
                         "their rows in one table and plot in --out, nothing rendered")
    add_arguments(ap, reference_samples=2048)
    args = ap.parse_args(argv)
    candidates = parse_candidates(args.candidates)
    args.out = output_folder(args, "bench_ris")
    if args.merge:
        rows, descriptions = [], set()
        for folder in args.merge.split(","):
            path = Path(folder) / "table.csv"
            if not path.is_file():
                raise BenchError(f"--merge: {path} does not exist (a bench_ris.py output folder "
                                 f"has table.csv)")
            rows += read_rows(path)
            descriptions.add((Path(folder) / "description.txt").read_text().strip())
        missing = [m for m in candidates if f"relmse_ris{m}" not in rows[0]]
        if missing:
            raise BenchError(f"--merge: the runs have no M={missing[0]}; pass their --candidates")
        write_outputs(args.out, rows, candidates, " / ".join(sorted(descriptions)))
        return 0
    rows = measure(args, candidates)
    write_outputs(args.out, rows, candidates, f"{run_description(args)} (unpatched)")
    return 0


if __name__ == "__main__":
    run_cli("bench_ris", main, sys.argv[1:])
