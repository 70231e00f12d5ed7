#!/usr/bin/env python3
"""Benchmark (not a test): settings of the variant sockets against upstream's light tree, the
light tree off and the oracle selection, on the .blend suite.

Lines, rendered by seed in alternating order at equal samples, one render thread each:
`tree` (the defaults: upstream's light tree), `off` (`use_light_tree=false`, Cycles' flat
distribution), each `--setting` (one assignment of variant sockets, the same for every scene),
and `oracle` (`light_selection_oracle` in build/oracle: at each surface point, each light
picked by an estimate of its unoccluded contribution there; scenes of more than 64 emitters say
n/a). For each scene, mode and setting it prints and writes (results/bench_selection/<UTC
date>/): relMSE of every line against a cached reference (the unpatched control), with a 95 %
interval over seeds; the setting's equal-time efficiency (1 / (relMSE × render time)) as a ratio
to the tree's, to tree off's and to the better of the two (paired intervals), passing where that
last ratio is at least 0.95; the 32×32 regions where the setting is worse than both the tree
and tree off beyond their intervals; and each line's oracle fraction, relMSE(oracle) / relMSE
at equal samples: how close its one-sample choice comes to the oracle's (the oracle's own cost,
many light samples per point, is left out: it is a bound, not a method).
Files: table.md and table.csv (every column), summary.md (the pass column, regions and oracle
fractions: narrow enough for a README), and a side-by-side PNG per scene and mode.

    python scripts/bench_selection.py [--seeds 8] [--samples 16] [--scenes blend_files/a.blend,...]
    python scripts/bench_selection.py --setting "light_tree_world=irradiance" \\
        --setting "light_tree_world=irradiance light_tree_energy=exact"
"""
from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "addon"))
sys.path.insert(0, str(Path(__file__).resolve().parent))  # benchmark/, scenes/

from light_tree_ab import compare, figures, runner, variants  # noqa: E402
from light_tree_ab.baselines import TREE_OFF  # noqa: E402
from light_tree_ab.export.xml_writer import write_text_atomic  # noqa: E402
from benchmark import BenchError, parser, run_cli  # noqa: E402
from benchmark.paired import (Line, add_arguments, checked_arguments, output_folder,  # noqa: E402
                              run_description, regions_worse, scene_mode_runs)
from benchmark.tables import write_rows_csv  # noqa: E402

DEFAULT_SETTING = ("light_tree_world=irradiance light_tree_energy=exact "
                   "light_tree_single_flat=true")
# The setting must be at least this efficient as the better of the tree and tree off.
PASS_RATIO = 0.95
ORACLE_LIMIT = "weighs at most 64 lights"   # the oracle binary's error above its limit


def parse_setting(text: str) -> dict[str, str]:
    """One assignment `socket=value ...` (one value per socket)."""
    try:
        parsed = variants.parse_assignments(text)
    except ValueError as e:
        raise BenchError(str(e)) from None
    many = [k for k, v in parsed.items() if len(v) != 1]
    if many or not parsed:
        raise BenchError(f"--setting takes one value per socket, e.g. '{DEFAULT_SETTING}'; "
                         f"got {text!r}")
    return {k: v[0] for k, v in parsed.items()}


def fmt(value: float, ci: float, digits: int = 2) -> str:
    return f"{value:.{digits}f} ± {ci:.{digits}f}"


def main(argv: list[str]) -> int:
    ap = parser("bench_selection.py", __doc__)
    blends = sorted(str(p) for p in (runner.REPO_ROOT / "blend_files").glob("*.blend"))
    ap.add_argument("--scenes", default=",".join(blends),
                    help="comma-separated .blend files or built-in scenes (default: the suite)")
    add_arguments(ap, reference_samples=2048)
    ap.add_argument("--setting", action="append", default=None,
                    help=f"an assignment of variant sockets (repeatable; default "
                         f"'{DEFAULT_SETTING}')")
    ap.add_argument("--no-oracle", action="store_true", help="leave the oracle line out")
    args = ap.parse_args(argv)
    settings = [parse_setting(s) for s in (args.setting or [DEFAULT_SETTING])]
    scenes, modes = checked_arguments(args)
    binary = runner.check_binary(runner.default_binary())
    ref_binary = runner.check_binary(runner.default_binary("unpatched"))
    lines = {"tree": Line({}, {}, binary), "off": Line({}, TREE_OFF.integrator, binary)}
    names = []
    for s in settings:
        name = variants.label(s)
        if name in lines or name == "default":
            raise BenchError(f"--setting {s} is the default or given twice")
        lines[name] = Line(s, {}, binary)
        names.append(name)
    if not args.no_oracle:
        oracle_binary = runner.check_binary(runner.default_binary("oracle"))
        lines["oracle"] = Line({}, {"light_selection_oracle": True}, oracle_binary)

    out = output_folder(args, "bench_selection")

    def over_limit(name: str, error: runner.RenderError) -> bool:
        return name == "oracle" and ORACLE_LIMIT in str(error)

    header_cells = ["scene", "mode", "setting", "relMSE tree", "relMSE off", "relMSE setting",
                    "relMSE oracle", "efficiency ratio setting/tree", "setting/off",
                    "setting/better", f"≥ {PASS_RATIO}", "32×32 regions worse than both",
                    "oracle fraction tree", "off", "setting"]
    md = ["| " + " | ".join(header_cells) + " |", "|" + "---|" * len(header_cells)]
    # The same rows, narrow enough for the README: the pass criterion and the oracle fractions.
    many = len(names) > 1
    short_cells = ["scene", "mode", *(["setting"] if many else []), "efficiency setting/better",
                   f"≥ {PASS_RATIO}", "32×32 regions worse than both", "oracle fraction tree",
                   "off", "setting"]
    short = ["| " + " | ".join(short_cells) + " |", "|" + "---|" * len(short_cells)]
    rows = []
    passes = []
    for scene, mode, ref, runs in scene_mode_runs(args, scenes, modes, lines, out,
                                                  ref_binary, skip=over_limit):
        eff = {k: r.efficiencies() for k, r in runs.items()}
        rel = {k: compare.mean_ci(r.errors) for k, r in runs.items()}
        oracle = runs.get("oracle")
        for name in names:
            vs_tree = compare.paired_ratio_ci(eff[name], eff["tree"])
            vs_off = compare.paired_ratio_ci(eff[name], eff["off"])
            # The better of the two by mean efficiency on this scene and mode.
            better = "tree" if np.mean(eff["tree"]) >= np.mean(eff["off"]) else "off"
            vs_better = vs_tree if better == "tree" else vs_off
            passed = vs_better[0] >= PASS_RATIO
            passes.append(passed)
            worse = regions_worse(runs[name].regions, runs["tree"].regions) & \
                regions_worse(runs[name].regions, runs["off"].regions)
            fractions = {k: (compare.paired_ratio_ci(oracle.errors, runs[k].errors)
                             if oracle else None) for k in ("tree", "off", name)}
            o = rel.get("oracle")
            cells = [scene, mode, name, fmt(*rel["tree"], 4), fmt(*rel["off"], 4),
                     fmt(*rel[name], 4),
                     fmt(*o, 4) if o else "not run" if args.no_oracle else
                     "n/a (> 64 emitters)",
                     fmt(*vs_tree), fmt(*vs_off), f"{fmt(*vs_better)} ({better})",
                     "yes" if passed else "**no**",
                     f"{int(worse.sum())} of {worse.size}"]
            cells += [fmt(*fractions[k]) if fractions[k] else "n/a" for k in
                      ("tree", "off", name)]
            md.append("| " + " | ".join(cells) + " |")
            short.append("| " + " | ".join([*cells[:3 if many else 2], *cells[9:]]) + " |")
            print(md[-1], flush=True)
            rows.append([scene, mode, name, *rel["tree"], *rel["off"], *rel[name],
                         *(o or (float("nan"),) * 2), *vs_tree, *vs_off, better,
                         *vs_better, int(passed), int(worse.sum()), worse.size,
                         *[x for k in ("tree", "off", name)
                           for x in (fractions[k] or (float("nan"),) * 2)]])
        figures.side_by_side(out / f"{scene}-{mode}.png",
                             [(k, r.first) for k, r in runs.items()], ref,
                             f"{scene} ({mode}), {args.samples} spp, seed 1")
    summary = (f"{sum(passes)} of {len(passes)} scene × mode × setting rows pass "
               f"(efficiency ≥ {PASS_RATIO} × the better of tree and tree off)")
    header = (f"{run_description(args)} (unpatched); ± is a 95 % "
              f"interval over seeds (paired for ratios); off: {TREE_OFF.description}; oracle: "
              f"`light_selection_oracle` (build/oracle), fraction = relMSE(oracle) / relMSE at "
              f"equal samples. {summary}.\n\n")
    table = header + "\n".join(md) + "\n"
    write_text_atomic(out / "table.md", table)
    used = "; ".join(" ".join(f"{k}={v}" for k, v in s.items()) for s in settings)
    write_text_atomic(out / "summary.md", f"Setting: `{used}`. {summary}.\n\n"
                      + "\n".join(short) + "\n")
    write_rows_csv(out / "table.csv", [
        "scene", "mode", "setting", "relmse_tree", "ci", "relmse_off", "ci", "relmse_setting",
        "ci", "relmse_oracle", "ci", "eff_setting_over_tree", "ci", "eff_setting_over_off", "ci",
        "better", "eff_setting_over_better", "ci", "pass", "regions_worse_than_both", "regions",
        "oracle_fraction_tree", "ci", "oracle_fraction_off", "ci", "oracle_fraction_setting",
        "ci"], rows)
    print("\n" + table)
    return 0


if __name__ == "__main__":
    run_cli("bench_selection", main, sys.argv[1:])
