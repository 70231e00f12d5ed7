#!/usr/bin/env python3
"""Benchmark (not a test): whether a defensive mixture of the light tree and the flat
distribution, with one fixed share for every scene, is at least 0.95 × as efficient as the
better of the two.

The mixture picks emitter i with probability α·P_tree(i) + (1 − α)·P_flat(i) and weighs by it:
the one-sample MIS of the two selections with the balance heuristic (Hesterberg 1995). Its
second moment is at most either selection's divided by its share, so a fixed α guarantees no
more than 1/α of the tree's error and 1/(1 − α) of tree off's; this measures what it does.

Lines, rendered by seed in alternating order at equal samples, one render thread each: `tree`
(the defaults, or --setting's sockets), `off` (`use_light_tree=false`), and `mix α` for each
--shares value, rendered by build/oracle with `light_selection_oracle` and
`light_selection_tree_share=α` (the oracle's per-emitter machinery, which evaluates every
emitter's two probabilities at every surface point; scenes of more than 64 emitters say n/a).
Its render time is the measuring stick's, not a mixture's, so the efficiency is a bound: a
mixture with α > 0 traverses the tree once per light sample (to sample it, or to evaluate the
tree's probability of the flat pick) and once per MIS weight, as the tree does, so its time per
sample is at least the tree's; α = 0 is the flat distribution, at tree off's time. The bound
is 1 / (relMSE(mix α) × that time), paired by seed, over the better of the tree and tree off;
the table also gives that least time itself, the tree's render time over tree off's.
α = 1 and α = 0, always rendered, are the tree's and tree off's selections drawn through the
same machinery. At several samples per pixel they need not have the tree's and tree off's
error: Cycles' stratified sampler ties each emitter's light samples to the slice of the
selection dimension it gets, so the error depends on the order of the emitters (the tree's
traversal, the scene's for tree off, the tree's emitter array here). So the bound is also
given over the better of the two ends, a comparison free of that order.

Files (results/bench_mixture/<UTC date>/): table.md and table.csv, and mixture.png (each
scene's bound over the better of tree and tree off against α, one line per mode).

    python scripts/bench_mixture.py [--shares 0.25,0.5,0.75,0.9] [--seeds 8] [--samples 16] \\
        [--scenes blend_files/a.blend,...] [--modes direct,full] [--setting "socket=value ..."]
"""
from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "addon"))
sys.path.insert(0, str(Path(__file__).resolve().parent))  # benchmark/, scenes/

from light_tree_ab import compare, runner  # noqa: E402
from light_tree_ab.baselines import TREE_OFF  # noqa: E402
from light_tree_ab.export.xml_writer import write_text_atomic  # noqa: E402
from benchmark import BenchError, parser, plots, run_cli  # noqa: E402
from benchmark.paired import (Line, add_arguments, checked_arguments, output_folder,  # noqa: E402
                              run_description, scene_mode_runs)
from benchmark.tables import write_rows_csv  # noqa: E402
from bench_selection import ORACLE_LIMIT, PASS_RATIO, fmt, parse_setting  # noqa: E402

DEFAULT_SHARES = "0.25,0.5,0.75,0.9"


def parse_shares(text: str) -> list[float]:
    """The shares to render, sorted, with the ends 0 and 1 added."""
    try:
        shares = [float(s) for s in text.split(",")]
    except ValueError:
        raise BenchError(f"--shares takes comma-separated numbers in [0, 1], e.g. "
                         f"'{DEFAULT_SHARES}'; got {text!r}") from None
    bad = [s for s in shares if not 0.0 <= s <= 1.0]
    if bad or len(set(shares)) != len(shares):
        raise BenchError(f"--shares must be distinct numbers in [0, 1]; got {text!r}")
    return sorted({0.0, 1.0, *shares})


def mix_name(share: float) -> str:
    return f"mix-{share:g}"


def bound(runs: dict, share: float) -> list[float]:
    """Per seed, 1 / (relMSE(mix) × the least time a mixture of this share takes): the tree's
    for a share above 0, tree off's at 0."""
    clock = runs["tree"].times if share > 0.0 else runs["off"].times
    return [1.0 / (e * t) for e, t in zip(runs[mix_name(share)].errors, clock)]


def main(argv: list[str]) -> int:
    ap = parser("bench_mixture.py", __doc__)
    ap.add_argument("--scenes", default="blend_files/figure1.blend,blend_files/sun_env.blend,"
                    "blend_files/sun_lamps.blend,blend_files/interior.blend",
                    help="comma-separated .blend files or built-in scenes of at most 64 "
                         "emitters (default: the four where no setting passes)")
    ap.add_argument("--shares", default=DEFAULT_SHARES,
                    help=f"the tree's shares α to measure besides 0 and 1 (default "
                         f"{DEFAULT_SHARES})")
    ap.add_argument("--setting", default=None,
                    help="variant sockets for the tree line and the mixture's tree (default: "
                         "upstream's tree)")
    add_arguments(ap, reference_samples=1024)
    args = ap.parse_args(argv)
    shares = parse_shares(args.shares)
    sockets = parse_setting(args.setting) if args.setting else {}
    scenes, modes = checked_arguments(args)
    binary = runner.check_binary(runner.default_binary())
    oracle_binary = runner.check_binary(runner.default_binary("oracle"))
    ref_binary = runner.check_binary(runner.default_binary("unpatched"))
    lines = {"tree": Line(sockets, {}, binary), "off": Line({}, TREE_OFF.integrator, binary)}
    for s in shares:
        lines[mix_name(s)] = Line(sockets, {"light_selection_oracle": True,
                                            "light_selection_tree_share": s}, oracle_binary)

    out = output_folder(args, "bench_mixture")

    def over_limit(name: str, error: runner.RenderError) -> bool:
        return name.startswith("mix-") and ORACLE_LIMIT in str(error)

    inner = shares[1:-1]
    cells = ["scene", "mode", "relMSE tree", "relMSE off", "time per sample tree / off",
             *[f"relMSE {mix_name(s)}" for s in shares],
             *[f"bound {mix_name(s)} / better" for s in shares], f"shares ≥ {PASS_RATIO}",
             *[f"bound {mix_name(s)} / better end" for s in inner],
             f"shares ≥ {PASS_RATIO} × better end"]
    md = ["| " + " | ".join(cells) + " |", "|" + "---|" * len(cells)]
    rows, curves = [], {}
    for scene, mode, ref, runs in scene_mode_runs(args, scenes, modes, lines, out,
                                                  ref_binary, skip=over_limit):
        if mix_name(shares[0]) not in runs:
            md.append("| " + " | ".join([scene, mode, *["n/a (> 64 emitters)"] *
                                         (len(cells) - 2)]) + " |")
            print(md[-1], flush=True)
            continue
        eff = {k: r.efficiencies() for k, r in runs.items()}
        better = "tree" if np.mean(eff["tree"]) >= np.mean(eff["off"]) else "off"
        rel = {k: compare.mean_ci(r.errors) for k, r in runs.items()}
        ratios = [compare.paired_ratio_ci(bound(runs, s), eff[better]) for s in shares]
        passing = [f"{s:g}" for s, r in zip(shares, ratios) if r[0] >= PASS_RATIO]
        # The same against the ends, which pick through the same per-emitter machinery: free
        # of the stratification that ties the selection to the order of the emitters.
        end = 1.0 if np.mean(bound(runs, 1.0)) >= np.mean(bound(runs, 0.0)) else 0.0
        to_end = [compare.paired_ratio_ci(bound(runs, s), bound(runs, end)) for s in inner]
        passing_end = [f"{s:g}" for s, r in zip(inner, to_end) if r[0] >= PASS_RATIO]
        # The render time (same samples) of the tree over tree off's, paired by seed: what any
        # mixture with α > 0 pays at least.
        time = compare.paired_ratio_ci(runs["tree"].times, runs["off"].times)
        row = [scene, mode, fmt(*rel["tree"], 4), fmt(*rel["off"], 4), fmt(*time),
               *[fmt(*rel[mix_name(s)], 4) for s in shares],
               *[f"{fmt(*r)} ({better})" for r in ratios], ", ".join(passing) or "none",
               *[f"{fmt(*r)} ({mix_name(end)})" for r in to_end],
               ", ".join(passing_end) or "none"]
        md.append("| " + " | ".join(row) + " |")
        print(md[-1], flush=True)
        rows.append([scene, mode, better, *rel["tree"], *rel["off"], *time,
                     *[x for s in shares for x in rel[mix_name(s)]],
                     *[x for r in ratios for x in r], end,
                     *[x for r in to_end for x in r]])
        curves.setdefault(scene, {})[mode] = ratios
    header = (f"{run_description(args)} (unpatched); tree: "
              f"{' '.join(f'{k}={v}' for k, v in sockets.items()) or 'the defaults'}; off: "
              f"{TREE_OFF.description}; mix α: `light_selection_tree_share=α` (build/oracle); "
              f"bound = efficiency of the mixture at the least time it can take (the tree's; "
              f"tree off's for α = 0) over the better of tree and tree off, and over the "
              f"better of its ends (mix 0 and mix 1: the same selections, drawn through the "
              f"same per-emitter machinery); ± is a 95 % interval over seeds, paired for "
              f"ratios.\n\n")
    table = header + "\n".join(md) + "\n"
    write_text_atomic(out / "table.md", table)
    write_rows_csv(out / "table.csv", [
        "scene", "mode", "better", "relmse_tree", "ci", "relmse_off", "ci",
        "time_tree_over_off", "ci",
        *[c for s in shares for c in (f"relmse_mix_{s:g}", "ci")],
        *[c for s in shares for c in (f"bound_mix_{s:g}_over_better", "ci")], "better_end",
        *[c for s in inner for c in (f"bound_mix_{s:g}_over_better_end", "ci")]], rows)
    if curves:
        plots.mixture(out / "mixture.png", curves, shares, PASS_RATIO)
    print("\n" + table)
    return 0


if __name__ == "__main__":
    run_cli("bench_mixture", main, sys.argv[1:])
