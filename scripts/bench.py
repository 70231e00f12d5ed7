#!/usr/bin/env python3
"""Convergence benchmark: scene × variant × samples ladder × seeds, against a cached reference.

For each scene: a reference rendered by the unpatched control build (which the patched build at
default variants reproduces bit for bit, so the references stay valid while the series
changes), cached under a hash of the scene file, the control binary and the settings; then
every cell (variant, samples, seed) rendered by the patched build, its relMSE against the
reference and the binary's own "Render time". Each finished cell is one JSON file under
OUT/cells/ and is skipped on a rerun with the same settings (resumable). A scene given as a
.blend is exported through the add-on's exporter, and stock `bpy` Cycles (CPU, the file's own
settings at its default light tree, same resolution, samples and seed) is one more line, timed
by the subprocess around its render call.

Every scene also gets a light-tree-off line (`use_light_tree=false`, Cycles' flat
distribution, same binary and seeds), and every line its efficiency ratio against it.

Writes OUT (default results/bench/<UTC date>/): table.md and table.csv (relMSE mean ± 95 % CI
over seeds, render time, efficiency 1/(relMSE·time) and the efficiency ratio vs light tree off
per scene, variant and samples),
ratios.csv (equal-time relMSE ratios and equal-error time ratios against the default,
interpolated in log-log between ladder points, 95 % bootstrap intervals over seeds),
convergence-<scene>.png (relMSE against time, log-log, one line per variant), results.json.

    python scripts/bench.py [--quick] [--scenes figure1,blend_files/point.blend]
        [--variants light_tree_energy=scaled,exact] [--samples 4,16,64,256] [--seeds 3]
        [--reference-samples 2048] [--width 160 --height 128] [--out DIR]
    python scripts/bench.py --build-time [--emitters 1000,10000,100000] [--repeats 3]

Its parts (scenes, runs, references, statistics, tables, plots, the build-time benchmark) are
the modules of scripts/benchmark/.
"""
from __future__ import annotations

import argparse
import hashlib
import os
import sys
import time
from datetime import datetime, timezone
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "addon"))

from light_tree_ab import compare, runner, variants  # noqa: E402
from scenes import builtin_scenes  # noqa: E402
from benchmark import BenchError, blend, build_time, lines, parser, plots  # noqa: E402
from benchmark import references, runs, statistics, suite, tables  # noqa: E402

REPO = runner.REPO_ROOT
QUICK = {"scenes": "narrow_spread,sun_sky,blend_files/point.blend", "samples": "4,16",
         "seeds": 2, "reference_samples": 128, "width": 48, "height": 36}


def parse(argv: list[str]) -> argparse.Namespace:
    ap = parser("bench.py", __doc__)
    ap.add_argument("--quick", action="store_true",
                    help="3 small scenes, 2 ladder steps, 2 seeds, 48×36 (a minute or two)")
    ap.add_argument("--scenes", default=None,
                    help="comma-separated built-in scene names and .blend paths")
    ap.add_argument("--variants", action="append", default=[],
                    help="socket=value[,value…], repeatable (default: every value of every "
                         "socket); each non-default value is one variant against the default")
    ap.add_argument("--samples", default=None, help="the ladder, e.g. 4,16,64,256,1024")
    ap.add_argument("--seeds", type=int, default=None)
    ap.add_argument("--reference-samples", type=int, default=None)
    ap.add_argument("--width", type=int, default=None)
    ap.add_argument("--height", type=int, default=None)
    ap.add_argument("--no-stock", action="store_true", help="no stock bpy line for .blend scenes")
    ap.add_argument("--out", type=Path, default=None)
    ap.add_argument("--cache", type=Path, default=REPO / "results" / "references",
                    help="reference cache folder")
    ap.add_argument("--build-time", action="store_true",
                    help="instead: light-tree build time against emitter count (--emitters "
                         "1000,10000,100000, --repeats 3, --out; writes build_time.md/csv/png)")
    args = ap.parse_args(argv)
    q = QUICK if args.quick else {"scenes": suite.FULL_SCENES, "samples": "4,16,64,256",
                                  "seeds": 3, "reference_samples": 2048, "width": 160,
                                  "height": 128}
    for key, value in q.items():
        if getattr(args, key) is None:
            setattr(args, key, value)
    try:
        args.ladder = [int(s) for s in args.samples.split(",")]
    except ValueError:
        raise BenchError(f"--samples must be comma-separated integers, got '{args.samples}'")
    if not args.ladder or min(args.ladder) < 1 or args.ladder != sorted(set(args.ladder)):
        raise BenchError(f"--samples must be increasing positive integers, got '{args.samples}'")
    if args.seeds < 2:
        raise BenchError("--seeds must be at least 2 (confidence intervals)")
    if args.reference_samples < 2 * args.ladder[-1]:
        raise BenchError(f"--reference-samples must be at least twice the largest ladder step "
                         f"({2 * args.ladder[-1]})")
    if not (1 <= args.width <= 4096 and 1 <= args.height <= 4096):
        raise BenchError("--width and --height must be between 1 and 4096")
    names = builtin_scenes.SCENES
    args.scene_list = [s for s in args.scenes.split(",") if s]
    if not args.scene_list:
        raise BenchError("--scenes is empty")
    for s in args.scene_list:
        if s.endswith(".blend"):
            if not ((REPO / s).is_file() or Path(s).is_file()):
                raise BenchError(f"scene file not found: {s}")
        elif s not in names:
            raise BenchError(f"unknown scene '{s}'; allowed: {', '.join(names)} or a .blend path")
    try:
        requested = (variants.parse_assignments(" ".join(args.variants)) if args.variants
                     else {n: list(s.values) for n, s in variants.SOCKETS.items()})
    except ValueError as e:
        raise BenchError(str(e)) from None
    args.variant_list = [(n, v) for n, vals in requested.items() for v in vals
                         if v != variants.SOCKETS[n].default]
    return args


def _writable(folder: Path) -> None:
    try:
        folder.mkdir(parents=True, exist_ok=True)
    except OSError as e:
        raise BenchError(f"cannot create folder {folder}: {e.strerror}") from None
    if not os.access(folder, os.W_OK | os.X_OK):
        raise BenchError(f"folder is not writable: {folder}")


def run(args: argparse.Namespace) -> Path:
    from tqdm import tqdm

    binary = runner.check_binary(runner.default_binary())
    ref_binary = runner.check_binary(runner.default_binary("unpatched"))
    stamp = datetime.now(timezone.utc).strftime("%Y-%m-%d")
    out = args.out or REPO / "results" / "bench" / stamp
    for folder in (out, args.cache):
        _writable(folder)
    bin_hash = hashlib.sha256(binary.read_bytes()).hexdigest()[:16]
    ref_hash = hashlib.sha256(ref_binary.read_bytes()).hexdigest()
    scenes = [suite.prepare_scene(s, out / "scenes", args.width, args.height)
              for s in args.scene_list]
    plan, skipped = lines.plan(scenes, args.variant_list)
    stock = not args.no_stock
    total = (sum(len(lines.labels(sc, vs, stock)) for sc, vs in plan)
             * len(args.ladder) * args.seeds)
    bar = tqdm(total=total, desc="bench", unit="cell", dynamic_ncols=True, file=sys.stderr)
    data = {}   # scene -> label -> {"relmse": [spp][seed], "time": [spp][seed]}
    for sc, vs in plan:
        xml_bytes = sc.xml.read_bytes()
        key = references.key(xml_bytes, ref_hash, args.reference_samples, args.width,
                             args.height)
        ref_path = references.path(args.cache, sc.name, key)
        if not ref_path.exists():
            bar.set_postfix_str(f"{sc.name}: reference {args.reference_samples} spp")
            references.render(sc.xml, ref_path, args.reference_samples, ref_binary)
        data[sc.name] = runs.measure(sc, lines.labels(sc, vs, stock), vs, args.ladder,
                                     args.seeds, binary, compare.read_rgb(ref_path),
                                     runs.cell_key(xml_bytes, bin_hash, key), out, bar)
    bar.close()
    rows, ratio_rows = statistics.summarize([sc.name for sc in scenes], data, args.ladder)
    for sc in scenes:
        png = f"convergence-{Path(sc.name).stem}{'-blend' if sc.blend else ''}.png"
        plots.convergence(out / png, data[sc.name], args.ladder,
                          f"{sc.name}: {args.width}x{args.height}, {args.seeds} seeds, "
                          f"spp {args.ladder[0]}–{args.ladder[-1]}")
    print("\n".join(tables.write(out, args, scenes, data, rows, ratio_rows, skipped)))
    return out


def main(argv: list[str]) -> int:
    if argv[:1] == ["--blend-worker"]:
        return blend.worker(argv[1:])
    start = time.perf_counter()
    try:
        out = build_time.run(argv) if "--build-time" in argv else run(parse(argv))
    except (BenchError, runner.RenderError, OSError, ValueError) as e:
        print(f"bench: error: {str(e).strip().splitlines()[-1] if str(e).strip() else e}",
              file=sys.stderr)
        return 1
    print(f"bench: wrote {out} in {time.perf_counter() - start:.0f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
