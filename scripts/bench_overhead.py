#!/usr/bin/env python3
"""Benchmark (not a test): the cost per sample of the patched build at its default variants
against the unpatched control, on one built-in scene, paired A B A B … in one run; or, with
`--variant socket=value`, of the patched build at that variant against its own defaults.

The cost per sample is a difference over the whole process, c(S_hi) − c(S_lo) over S_hi − S_lo
samples, so scene loading, kernel set-up and the tree build cancel and both binaries are measured
the same way (the unpatched one does not print its render time). c is by default the number of
instructions the process executes (`--measure instructions`: valgrind's callgrind, its total
Ir, at 16 and 64 samples, 80x60 pixels, as a render runs about 50 times slower under callgrind):
it does not depend on what else runs on the machine, and it moves little between runs of one
binary (thread scheduling). `--measure cpu` takes the render
process's CPU time (user + system, from the OS's accounting of the finished child) and `wall`
the wall clock, at 4 and 36 samples: both move by several percent between runs on a shared
machine, as much as the differences this measures. Each pair is (measured, baseline) in
alternating order; the table gives the ratio's min / median / max and the geometric mean of the
ratios with a 95 % confidence interval (t over the log ratios), and for instructions the
instructions per sample of each.

    python scripts/bench_overhead.py [--pairs 2] [--lo 16] [--hi 64] [--threads 1] [--out DIR]
        [--scene figure1] [--width 80 --height 60] [--variant light_tree_energy=exact]
        [--measure instructions|cpu|wall]
"""
from __future__ import annotations

import argparse
import csv
import math
import re
import resource
import shutil
import statistics
import subprocess
import sys
import tempfile
from datetime import datetime, timezone
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "addon"))

from light_tree_ab import runner, variants  # noqa: E402
from scenes import builtin_scenes  # noqa: E402
from light_tree_ab.export.xml_writer import write_text_atomic  # noqa: E402


def _children_cpu_seconds() -> float:
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


def callgrind_instructions(binary: Path, scene: Path, samples: int, tmp: Path, threads: int,
                           setting: dict[str, str]) -> int:
    """The instructions (callgrind's total Ir) of one render of `scene` by `binary`, all of the
    process's threads together."""
    job = runner.RenderJob(scene, tmp / "render.exr", samples, seed=1, variant=setting,
                           binary=binary, threads=threads)
    wrapper = runner.wrapper_xml(job, tmp)
    width, height = runner.camera_resolution(scene)
    out = tmp / "callgrind.out"
    cmd = ["valgrind", "--tool=callgrind", f"--callgrind-out-file={out}", "--dump-line=no",
           str(binary), "--width", str(width), "--height", str(height), "--threads",
           str(threads), "--background", "--samples", str(samples), "--output",
           str(job.output), str(wrapper)]
    proc = subprocess.run(cmd, capture_output=True, text=True)
    if proc.returncode != 0 or not job.output.is_file():
        tail = (proc.stdout + proc.stderr).strip().splitlines()[-3:]
        raise runner.RenderError(f"callgrind run of {binary} failed (status "
                                 f"{proc.returncode}): {' / '.join(tail)}")
    return callgrind_total(out.read_text())


def callgrind_total(text: str) -> int:
    """The total Ir of a callgrind output file (its `totals:` line, or `summary:`)."""
    m = re.search(r"^(?:totals|summary):\s+(\d+)", text, re.M)
    if not m:
        raise runner.RenderError("callgrind wrote no totals line")
    return int(m.group(1))


def per_sample_cost(binary: Path, scene: Path, lo: int, hi: int, tmp: Path,
                    threads: int, setting: dict[str, str], measure: str = "instructions"
                    ) -> float:
    """Instructions, or CPU or wall seconds, per sample: (c(hi) - c(lo)) / (hi - lo)."""
    costs = {}
    for samples in (lo, hi):
        if measure == "instructions":
            costs[samples] = callgrind_instructions(binary, scene, samples, tmp, threads, setting)
            continue
        cpu_before = _children_cpu_seconds()
        res = runner.render(runner.RenderJob(scene, tmp / f"{binary.parent.parent.name}.exr",
                                             samples, seed=1, variant=setting, binary=binary,
                                             threads=threads))
        costs[samples] = (_children_cpu_seconds() - cpu_before) if measure == "cpu" else \
            res.wall_time
    return (costs[hi] - costs[lo]) / (hi - lo)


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
    ap.add_argument("--pairs", type=int, default=None,
                    help="pairs of measurements (default 2 for instructions, 9 for times)")
    ap.add_argument("--lo", type=int, default=None,
                    help="the smaller sample count (default 16 for instructions, 4 for times)")
    ap.add_argument("--hi", type=int, default=None,
                    help="the larger sample count (default 64 for instructions, 36 for times)")
    ap.add_argument("--threads", type=int, default=1,
                    help="render threads (1 leaves a core for the rest of the machine: less noise)")
    ap.add_argument("--scene", default="figure1", choices=sorted(builtin_scenes.SCENES))
    ap.add_argument("--width", type=int, default=None,
                    help="image width (default 80 for instructions, 320 for times)")
    ap.add_argument("--height", type=int, default=None,
                    help="image height (default 60 for instructions, 240 for times)")
    ap.add_argument("--variant", default=None, metavar="SOCKET=VALUE",
                    help="measure this variant of the patched build against its defaults instead "
                         "of the defaults against the unpatched build")
    ap.add_argument("--measure", choices=("instructions", "cpu", "wall"), default="instructions",
                    help="count the process's instructions with callgrind (default), or time "
                         "its CPU time or the wall clock")
    ap.add_argument("--out", type=Path, default=runner.REPO_ROOT / "results" / "bench_overhead")
    args = ap.parse_args(argv)
    counting = args.measure == "instructions"
    args.pairs = args.pairs if args.pairs is not None else (2 if counting else 9)
    args.lo = args.lo if args.lo is not None else (16 if counting else 4)
    args.hi = args.hi if args.hi is not None else (64 if counting else 36)
    # Under callgrind a render runs about 50 times slower: a smaller image, the same per-pixel
    # work (the light tree runs once per shading point, whatever the resolution).
    args.width = args.width if args.width is not None else (80 if counting else 320)
    args.height = args.height if args.height is not None else (60 if counting else 240)
    if not 0 < args.lo < args.hi or args.pairs < 1:
        ap.error("need 0 < --lo < --hi and --pairs >= 1")
    if counting and shutil.which("valgrind") is None:
        ap.error("--measure instructions needs valgrind (apt install valgrind)")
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
            scene = builtin_scenes.write_scene(args.scene, tmp / "scene.xml", args.width,
                                               args.height)
            for i in range(args.pairs):
                order = [a, b] if i % 2 == 0 else [b, a]
                c = {label: per_sample_cost(binary, scene, args.lo, args.hi, tmp, args.threads,
                                            s, args.measure)
                     for label, binary, s in order}
                rows.append((i, c[a[0]], c[b[0]], c[a[0]] / c[b[0]]))
                if counting:
                    print(f"pair {i}: {a[0]} {c[a[0]]:.0f} instructions/spp  {b[0]} "
                          f"{c[b[0]]:.0f} instructions/spp  ratio {rows[-1][3]:.5f}", flush=True)
                else:
                    print(f"pair {i}: {a[0]} {c[a[0]] * 1e3:.2f} ms/spp  {b[0]} "
                          f"{c[b[0]] * 1e3:.2f} ms/spp  ratio {rows[-1][3]:.4f}", flush=True)
        ratios = [r[3] for r in rows]
        gmean, lo_ci, hi_ci = geometric_mean_ci(ratios)
        stamp = datetime.now(timezone.utc).strftime("%Y-%m-%dT%H:%M:%SZ")
        what = (f"Patched {a[0]} / patched default" if setting
                else "Patched (default variants) / unpatched")
        unit = {"instructions": "instructions (callgrind Ir)", "cpu": "CPU time",
                "wall": "wall time"}[args.measure]
        table = (f"{what}, {unit} per sample, scene {args.scene} {args.width}x{args.height}, "
                 f"{args.pairs} pairs, "
                 f"({args.hi} spp - {args.lo} spp) / {args.hi - args.lo}, {args.threads} "
                 f"thread(s) ({stamp})\n\n")
        if counting:
            table += (f"| {a[0]} instructions/spp | {b[0]} instructions/spp | ratio min | "
                      "ratio median | ratio max |\n|---|---|---|---|---|\n"
                      f"| {statistics.median(r[1] for r in rows):.0f} | "
                      f"{statistics.median(r[2] for r in rows):.0f} | {min(ratios):.5f} | "
                      f"{statistics.median(ratios):.5f} | {max(ratios):.5f} |\n")
        else:
            table += ("| ratio min | ratio median | ratio max | geometric mean (95 % CI) |\n"
                      "|---|---|---|---|\n"
                      f"| {min(ratios):.4f} | {statistics.median(ratios):.4f} | "
                      f"{max(ratios):.4f} | {gmean:.4f} ({lo_ci:.4f}–{hi_ci:.4f}) |\n")
        print("\n" + table)
        with open(args.out / "pairs.csv.tmp", "w", newline="") as f:
            w = csv.writer(f)
            per = "per_spp" if counting else "s_per_spp"
            w.writerow(["pair", f"a_{per}", f"b_{per}", "ratio"])
            w.writerows(rows)
        (args.out / "pairs.csv.tmp").replace(args.out / "pairs.csv")
        write_text_atomic(args.out / "summary.md", table)
        return 0
    except (runner.RenderError, OSError) as e:
        print(f"bench_overhead: error: {e}", file=sys.stderr)
        return 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
