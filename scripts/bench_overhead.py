#!/usr/bin/env python3
"""Benchmark (not a test): render time per sample of the patched build at its default variants
against the unpatched control, on the demo scene, paired A B A B … in one run; or, with
`--variant socket=value`, of the patched build at that variant against its own defaults.

Per-sample time is measured by differencing: t(S_hi) − t(S_lo) over S_hi − S_lo samples of the
whole process, so scene loading, kernel set-up and the tree build cancel and both binaries are
timed the same way (the unpatched one does not print its render time). t is the render process's
CPU time (user + system, from the OS's accounting of the finished child) by default, which other
programs on the machine disturb less than wall time; `--clock wall` times the wall clock. Each
pair is (measured, baseline) in alternating order; the table gives the ratio's min / median / max
and the geometric mean of the ratios with a 95 % confidence interval (t over the log ratios).

    python scripts/bench_overhead.py [--pairs 9] [--lo 4] [--hi 36] [--threads 1] [--out DIR]
        [--scene figure1] [--variant light_tree_energy=exact] [--clock cpu|wall]
"""
from __future__ import annotations

import argparse
import csv
import math
import resource
import statistics
import sys
import tempfile
import time
from datetime import datetime, timezone
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "addon"))

from light_tree_ab import runner, variants  # noqa: E402
from scenes import builtin_scenes  # noqa: E402
from light_tree_ab.export.xml_writer import write_text_atomic  # noqa: E402


def _children_cpu_seconds() -> float:
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


def per_sample_time(binary: Path, scene: Path, lo: int, hi: int, tmp: Path,
                    threads: int, setting: dict[str, str], clock: str = "cpu") -> float:
    times = {}
    for samples in (lo, hi):
        cpu_before = _children_cpu_seconds()
        res = runner.render(runner.RenderJob(scene, tmp / f"{binary.parent.parent.name}.exr",
                                             samples, seed=1, variant=setting, binary=binary,
                                             threads=threads))
        times[samples] = (_children_cpu_seconds() - cpu_before) if clock == "cpu" else \
            res.wall_time
    return (times[hi] - times[lo]) / (hi - lo)


def geometric_mean_ci(ratios: list[float]) -> tuple[float, float, float]:
    """Geometric mean of the ratios and its 95 % confidence interval (normal quantile for
    many pairs, Student's t for few), from the mean and spread of the log ratios."""
    if not ratios or min(ratios) <= 0:
        # A non-positive per-sample time (the differencing lost to noise) has no logarithm.
        return math.nan, math.nan, math.nan
    logs = [math.log(r) for r in ratios]
    mean = statistics.fmean(logs)
    if len(logs) < 2:
        return math.exp(mean), math.nan, math.nan
    # 97.5th percentiles (a two-sided 95 % interval) of Student's t for 1..29 degrees of
    # freedom, then the normal's.
    t975 = [12.71, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228, 2.201, 2.179,
            2.160, 2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086, 2.080, 2.074, 2.069, 2.064,
            2.060, 2.056, 2.052, 2.048, 2.045]
    dof = len(logs) - 1
    half = (t975[dof - 1] if dof <= len(t975) else 1.96) * statistics.stdev(logs) / \
        math.sqrt(len(logs))
    return math.exp(mean), math.exp(mean - half), math.exp(mean + half)


def main(argv: list[str]) -> int:
    ap = argparse.ArgumentParser(prog="bench_overhead.py", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--pairs", type=int, default=9)
    ap.add_argument("--lo", type=int, default=4)
    ap.add_argument("--hi", type=int, default=36)
    ap.add_argument("--threads", type=int, default=1,
                    help="render threads (1 leaves a core for the rest of the machine: less noise)")
    ap.add_argument("--scene", default="figure1", choices=sorted(builtin_scenes.SCENES))
    ap.add_argument("--variant", default=None, metavar="SOCKET=VALUE",
                    help="time this variant of the patched build against its defaults instead "
                         "of the defaults against the unpatched build")
    ap.add_argument("--clock", choices=("cpu", "wall"), default="cpu",
                    help="time the render process's CPU time (default) or the wall clock")
    ap.add_argument("--out", type=Path, default=runner.REPO_ROOT / "results" / "bench_overhead")
    args = ap.parse_args(argv)
    if not 0 < args.lo < args.hi or args.pairs < 1:
        ap.error("need 0 < --lo < --hi and --pairs >= 1")
    setting = {}
    if args.variant is not None:
        try:
            setting = {k: v[0] for k, v in variants.parse_assignments(args.variant).items()}
        except ValueError as e:
            ap.error(str(e))
    # (label, binary, variant setting) of the measured build A and the baseline B.
    try:
        patched = runner.check_binary(runner.default_binary("patched"))
        if setting:
            a = (args.variant, patched, setting)
            b = ("default", patched, {})
        else:
            a = ("patched", patched, {})
            b = ("unpatched", runner.check_binary(runner.default_binary("unpatched")), {})
        args.out.mkdir(parents=True, exist_ok=True)
        rows = []
        with tempfile.TemporaryDirectory() as tmp_name:
            tmp = Path(tmp_name)
            scene = builtin_scenes.write_scene(args.scene, tmp / "scene.xml")
            for i in range(args.pairs):
                order = [a, b] if i % 2 == 0 else [b, a]
                t = {label: per_sample_time(binary, scene, args.lo, args.hi, tmp, args.threads,
                                            s, args.clock)
                     for label, binary, s in order}
                rows.append((i, t[a[0]], t[b[0]], t[a[0]] / t[b[0]]))
                print(f"pair {i}: {a[0]} {t[a[0]] * 1e3:.2f} ms/spp  {b[0]} "
                      f"{t[b[0]] * 1e3:.2f} ms/spp  ratio {rows[-1][3]:.4f}", flush=True)
        ratios = [r[3] for r in rows]
        gmean, lo_ci, hi_ci = geometric_mean_ci(ratios)
        stamp = datetime.now(timezone.utc).strftime("%Y-%m-%dT%H:%M:%SZ")
        what = (f"Patched {a[0]} / patched default" if setting
                else "Patched (default variants) / unpatched")
        table = (f"{what} render time per sample, scene "
                 f"{args.scene} 320x240, {args.pairs} pairs, {args.lo}->{args.hi} spp, "
                 f"{args.threads} thread(s), {args.clock} time ({stamp})\n\n"
                 "| ratio min | ratio median | ratio max | geometric mean (95 % CI) |\n"
                 "|---|---|---|---|\n"
                 f"| {min(ratios):.4f} | {statistics.median(ratios):.4f} | {max(ratios):.4f} | "
                 f"{gmean:.4f} ({lo_ci:.4f}–{hi_ci:.4f}) |\n")
        print("\n" + table)
        with open(args.out / "pairs.csv.tmp", "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(["pair", "a_s_per_spp", "b_s_per_spp", "ratio"])
            w.writerows(rows)
        (args.out / "pairs.csv.tmp").replace(args.out / "pairs.csv")
        write_text_atomic(args.out / "summary.md", table)
        return 0
    except (runner.RenderError, OSError) as e:
        print(f"bench_overhead: error: {e}", file=sys.stderr)
        return 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
