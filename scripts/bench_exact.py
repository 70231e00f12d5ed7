#!/usr/bin/env python3
"""Benchmark (not a test): a variant against the default on the built-in scenes; by default
`light_tree_energy=exact` against `scaled`.

For each scene and mode (direct light only, and the scene's own bounces): a cached high-sample
reference, then K seeds of each variant at equal samples, in alternating order. Prints and
writes (results/bench_exact/<UTC date>/): relMSE mean with a 95 % confidence interval over
seeds, render time (the patched binary's own "Render time", same process), efficiency
1 / (relMSE × time) and the exact/scaled ratios with paired-seed confidence intervals, and the
32×32 regions where `exact` is worse than `scaled` beyond their confidence interval. Light tree
off (`use_light_tree=false`, Cycles' flat distribution) is rendered with the same seeds: its
relMSE, both variants' efficiency ratios against it, and the regions where the candidate is
worse than both the base and tree off.

    python scripts/bench_exact.py [--seeds 8] [--samples 16] [--scenes narrow_spread,figure1]
    python scripts/bench_exact.py --scenes blend_files/narrow_spread.blend,blend_files/area.blend
    python scripts/bench_exact.py --socket light_tree_point_realign --values false,true
"""
from __future__ import annotations

import sys
from datetime import datetime, timezone
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "addon"))
sys.path.insert(0, str(Path(__file__).resolve().parent))  # benchmark/, scenes/

from light_tree_ab import compare, figures, runner, variants  # noqa: E402
from scenes import builtin_scenes  # noqa: E402
from benchmark import BenchError, parser, run_cli  # noqa: E402
from benchmark.paired import (Line, add_arguments, checked_arguments,  # noqa: E402
                              reference, regions_worse, run_lines, scene_xml)
from benchmark.tables import write_rows_csv  # noqa: E402
from light_tree_ab.baselines import TREE_OFF  # noqa: E402
from light_tree_ab.export.xml_writer import write_text_atomic  # noqa: E402

def main(argv: list[str]) -> int:
    ap = parser("bench_exact.py", __doc__)   # bad input: a BenchError, one line
    ap.add_argument("--scenes", default=",".join(sorted(builtin_scenes.SCENES)))
    add_arguments(ap, reference_samples=2048)
    ap.add_argument("--socket", default="light_tree_energy", choices=sorted(variants.SOCKETS))
    ap.add_argument("--values", default="scaled,exact",
                    help="BASE,CANDIDATE: the ratios are candidate against base")
    args = ap.parse_args(argv)
    VARIANTS = tuple(args.values.split(","))
    try:
        if len(VARIANTS) != 2:
            raise ValueError(f"--values takes two values, got {args.values!r}")
        variants.check(args.socket, VARIANTS)
    except ValueError as e:
        raise BenchError(str(e)) from None
    base_v, cand_v = VARIANTS
    scenes, modes = checked_arguments(args)
    binary = runner.check_binary(runner.default_binary())
    # References: the unpatched control at its only setting, which the patched default
    # reproduces bit for bit (tested); so they stay valid while the series changes.
    ref_binary = runner.check_binary(runner.default_binary("unpatched"))
    stamp = datetime.now(timezone.utc).strftime("%Y-%m-%d")
    out = args.out or runner.REPO_ROOT / "results" / "bench_exact" / f"{stamp}-{args.socket}"
    cache = args.cache
    out.mkdir(parents=True, exist_ok=True)
    cache.mkdir(parents=True, exist_ok=True)

    rows = []
    b, c = base_v, cand_v
    off = TREE_OFF.short
    lines = [f"| scene | mode | relMSE {b} | relMSE {c} | relMSE ratio {b}/{c} | "
             f"time ratio {c}/{b} | efficiency ratio {c}/{b} | 32×32 regions worse | "
             f"relMSE {off} | efficiency ratio {b}/{off} | efficiency ratio {c}/{off} | "
             f"32×32 regions worse than {b} and {off} |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    # What each line renders: the variant sockets and the upstream ones on top of the mode's.
    settings = {**{v: Line({args.socket: v}, {}, binary) for v in VARIANTS},
                off: Line({}, TREE_OFF.integrator, binary)}
    for token in scenes:
        scene, xml = scene_xml(token, out, args.width, args.height)
        for mode in modes:
            ref = reference(xml, scene, mode, args.reference_samples, cache, ref_binary)
            # File names: the tree-off line under its key, as the A/B tools name it.
            named = {(TREE_OFF.key if v == off else v): line for v, line in settings.items()}
            runs = run_lines(xml, scene, mode, named, ref, args.seeds, args.samples, out)
            runs = {(off if k == TREE_OFF.key else k): r for k, r in runs.items()}
            err = {v: r.errors for v, r in runs.items()}
            tim = {v: r.times for v, r in runs.items()}
            reg = {v: r.regions for v, r in runs.items()}
            first = {v: r.first for v, r in runs.items()}
            rel_ratio, rel_ci = compare.paired_ratio_ci(err[base_v], err[cand_v])
            time_ratio, time_ci = compare.paired_ratio_ci(tim[cand_v], tim[base_v])
            eff = {v: r.efficiencies() for v, r in runs.items()}
            eff_ratio, eff_ci = compare.paired_ratio_ci(eff[cand_v], eff[base_v])
            base_off, base_off_ci = compare.paired_ratio_ci(eff[base_v], eff[off])
            cand_off, cand_off_ci = compare.paired_ratio_ci(eff[cand_v], eff[off])
            worse_base = regions_worse(reg[cand_v], reg[base_v])
            worse = int(np.sum(worse_base))
            worse_both = int(np.sum(worse_base & regions_worse(reg[cand_v], reg[off])))
            total = worse_base.size
            ms, cs = compare.mean_ci(err[base_v])
            me, ce = compare.mean_ci(err[cand_v])
            mo, co = compare.mean_ci(err[off])
            rows.append([scene, mode, ms, cs, me, ce, rel_ratio, rel_ci, time_ratio, time_ci,
                         eff_ratio, eff_ci, worse, total, mo, co, base_off, base_off_ci,
                         cand_off, cand_off_ci, worse_both])
            line = (f"| {scene} | {mode} | {ms:.4f} ± {cs:.4f} | {me:.4f} ± {ce:.4f} | "
                    f"{rel_ratio:.2f} ± {rel_ci:.2f} | {time_ratio:.3f} ± {time_ci:.3f} | "
                    f"{eff_ratio:.2f} ± {eff_ci:.2f} | {worse} of {total} | "
                    f"{mo:.4f} ± {co:.4f} | {base_off:.2f} ± {base_off_ci:.2f} | "
                    f"{cand_off:.2f} ± {cand_off_ci:.2f} | {worse_both} of {total} |")
            lines.append(line)
            print(line, flush=True)
            figures.side_by_side(out / f"{scene}-{mode}.png",
                                 [(v, first[v]) for v in settings], ref,
                                 f"{scene} ({mode}), {args.samples} spp, seed 1")
    header = (f"{args.socket}: {cand_v} vs {base_v}, {args.seeds} seeds, {args.samples} spp, "
              f"{args.width}x{args.height}, reference {args.reference_samples} spp; ± is a 95 % "
              f"confidence interval over seeds (paired for ratios); an efficiency ratio above 1 "
              f"favours its first line; {off}: {TREE_OFF.description}\n\n")
    table = header + "\n".join(lines) + "\n"
    write_text_atomic(out / "table.md", table)
    write_rows_csv(out / "table.csv", [
        "scene", "mode", f"relmse_{b}", "ci", f"relmse_{c}", "ci", f"relmse_ratio_{b}_over_{c}",
        "ci", f"time_ratio_{c}_over_{b}", "ci", f"efficiency_ratio_{c}_over_{b}", "ci",
        "regions_worse", "regions", "relmse_tree_off", "ci",
        f"efficiency_ratio_{b}_over_tree_off", "ci", f"efficiency_ratio_{c}_over_tree_off", "ci",
        f"regions_worse_than_{b}_and_tree_off"], rows)
    print("\n" + table)
    return 0


if __name__ == "__main__":
    run_cli("bench_exact", main, sys.argv[1:])
