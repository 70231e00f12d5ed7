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

Writes OUT (default results/bench/<UTC date>/): table.md and table.csv (relMSE mean ± 95 % CI
over seeds, render time, efficiency 1/(relMSE·time) per scene, variant and samples),
ratios.csv (equal-time relMSE ratios and equal-error time ratios against the default,
interpolated in log-log between ladder points, 95 % bootstrap intervals over seeds),
convergence-<scene>.png (relMSE against time, log-log, one line per variant), results.json.

    python scripts/bench.py [--quick] [--scenes figure1,blend_files/point.blend]
        [--variants light_tree_energy=scaled,exact] [--samples 4,16,64,256] [--seeds 3]
        [--reference-samples 2048] [--width 160 --height 128] [--out DIR]
"""
from __future__ import annotations

import argparse
import csv
import hashlib
import io
import json
import math
import os
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass, field
from datetime import datetime, timezone
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "addon"))

from light_tree_ab import compare, runner, variants  # noqa: E402
from scenes import builtin_scenes  # noqa: E402
from light_tree_ab.baselines import TREE_OFF  # noqa: E402
from light_tree_ab.export.xml_writer import write_bytes_atomic, write_text_atomic  # noqa: E402

REPO = runner.REPO_ROOT
STOCK = "stock bpy 4.3.0"
DEFAULT = "default"
TREE_OFF_LINE = TREE_OFF.label   # rendered for every scene, beside the default
QUICK = {"scenes": "narrow_spread,sun_sky,blend_files/point.blend", "samples": "4,16",
         "seeds": 2, "reference_samples": 128, "width": 48, "height": 36}
# The default run: the .blend suite of blend_files/ (made by scripts/make_scenes.py). The
# built-in XML scenes (builtin_scenes) are there by name for --scenes.
FULL_SCENES = ",".join(f"blend_files/{p.name}" for p in sorted((REPO / "blend_files").glob(
    "*.blend")))
BOOTSTRAP = 1000
# A ratio is reported where its target (the default's time or error at a ladder point) lies
# inside the variant's ladder or at most this factor beyond its ends; further out a log-log
# extrapolation says nothing (e.g. stock bpy's fixed per-render overhead at small sizes).
MAX_EXTRAPOLATION = 1.5


class BenchError(Exception):
    """Bad input or a failed step: one line for the user."""


# -- .blend helpers, run in a subprocess with the bpy module ---------------------------------
def _blend_worker(argv: list[str]) -> int:
    """`bench.py --blend-worker export|stock JSON`: prints one JSON line on stdout."""
    import bpy  # noqa: F401  (the venv's module)
    mode, args = argv[0], json.loads(argv[1])
    bpy.ops.wm.open_mainfile(filepath=args["blend"], load_ui=False)
    scene = bpy.context.scene
    r = scene.render
    pct = max(1, int(min(args["width"] / r.resolution_x, args["height"] / r.resolution_y) * 100))
    r.resolution_percentage = pct
    if mode == "export":
        from light_tree_ab.export.scene import export_depsgraph
        res = export_depsgraph(bpy.context.evaluated_depsgraph_get(), args["xml"])
        out = {"width": res.width, "height": res.height, "kinds": sorted(res.light_kinds),
               "warnings": res.warnings, "percentage": pct}
    else:
        scene.cycles.device = "CPU"
        scene.cycles.samples = args["samples"]
        scene.cycles.seed = args["seed"]
        # As every other render of the benchmark (runner.UNCLAMPED): no sample clamping.
        scene.cycles.sample_clamp_direct = 0.0
        scene.cycles.sample_clamp_indirect = 0.0
        scene.cycles.use_animated_seed = False
        scene.cycles.use_denoising = False   # not expressible in the export either
        r.use_compositing = False
        r.use_sequencer = False
        r.image_settings.file_format = "OPEN_EXR"
        r.image_settings.color_depth = "32"
        start = time.perf_counter()
        bpy.ops.render.render()
        elapsed = time.perf_counter() - start
        bpy.data.images["Render Result"].save_render(filepath=args["exr"])
        out = {"time": elapsed}
    print("BENCH-JSON " + json.dumps(out), flush=True)
    return 0


def _run_worker(mode: str, args: dict) -> dict:
    cmd = [sys.executable, str(Path(__file__).resolve()), "--blend-worker", mode,
           json.dumps(args)]
    proc = subprocess.run(cmd, capture_output=True, text=True)
    for line in proc.stdout.splitlines():
        if line.startswith("BENCH-JSON "):
            if proc.returncode == 0:
                return json.loads(line[len("BENCH-JSON "):])
    tail = [l for l in (proc.stderr + proc.stdout).splitlines() if l.strip()]
    raise BenchError(f"bpy {mode} of {args['blend']} failed (status {proc.returncode}): "
                     f"{tail[-1] if tail else 'no output'}")


# -- scenes ----------------------------------------------------------------------------------
@dataclass
class Scene:
    name: str
    xml: Path
    kinds: frozenset
    blend: Path | None = None
    warnings: list = field(default_factory=list)
    size: tuple = (0, 0)    # the bench's --width/--height (a .blend fits its resolution in it)


def prepare_scene(token: str, folder: Path, width: int, height: int) -> Scene:
    if token.endswith(".blend"):
        blend = (REPO / token) if not Path(token).is_absolute() else Path(token)
        if not blend.is_file():
            blend = Path(token).resolve()
        name = blend.stem + ".blend"
        xml = folder / blend.stem / "scene.xml"
        xml.parent.mkdir(parents=True, exist_ok=True)
        info = _run_worker("export", {"blend": str(blend), "xml": str(xml), "width": width,
                                      "height": height})
        return Scene(name, xml, frozenset(info["kinds"]), blend, info["warnings"], (width, height))
    xml = folder / f"{token}.xml"
    builtin_scenes.write_scene(token, xml, width, height)
    return Scene(token, xml, builtin_scenes.SCENES[token][1])


# -- statistics ------------------------------------------------------------------------------
def loglog_interp(x: float, xs, ys) -> tuple[float, float]:
    """y at x on the piecewise-linear curve through (log xs, log ys), extrapolated along the
    end segments; returns (y, how far x lies outside xs as a factor, 1 inside)."""
    lx, ly = np.log(np.asarray(xs, float)), np.log(np.asarray(ys, float))
    order = np.argsort(lx)
    lx, ly = lx[order], ly[order]
    t = math.log(x)
    outside = math.exp(max(lx[0] - t, t - lx[-1], 0.0))
    if len(lx) == 1:
        return float(ys[0]), outside
    if t < lx[0] or t > lx[-1]:
        i = 0 if t < lx[0] else len(lx) - 2
        if lx[i + 1] == lx[i]:
            return float(math.exp(ly[i])), outside
        slope = (ly[i + 1] - ly[i]) / (lx[i + 1] - lx[i])
        return float(math.exp(ly[i] + slope * (t - lx[i]))), outside
    return float(math.exp(np.interp(t, lx, ly))), outside


def ratios_at(err_d, tim_d, err_v, tim_v, k: int) -> tuple[float, float, float, float]:
    """At the default's ladder point k: the variant's relMSE at the default's time over the
    default's relMSE (equal time), and the variant's time to the default's relMSE over the
    default's time (equal error); with how far each target lies outside the variant's
    ladder (a factor, 1 inside)."""
    e_v, x1 = loglog_interp(tim_d[k], tim_v, err_v)
    t_v, x2 = loglog_interp(err_d[k], err_v, tim_v)
    return e_v / err_d[k], t_v / tim_d[k], x1, x2


def bootstrap_ratios(E_d, T_d, E_v, T_v, k: int, rng) -> tuple[list, list]:
    """95 % percentile intervals of both ratios, resampling seeds (paired: the same seed
    indices for both variants and every ladder step). E_*, T_*: arrays [spp, seed]."""
    n = E_d.shape[1]
    et, ee = [], []
    for _ in range(BOOTSTRAP):
        idx = rng.integers(0, n, n)
        a, b, _x1, _x2 = ratios_at(E_d[:, idx].mean(1), T_d[:, idx].mean(1), E_v[:, idx].mean(1),
                             T_v[:, idx].mean(1), k)
        et.append(a)
        ee.append(b)
    return [float(v) for v in np.percentile(et, [2.5, 97.5])], \
        [float(v) for v in np.percentile(ee, [2.5, 97.5])]


# -- the run ---------------------------------------------------------------------------------
def parse(argv: list[str]) -> argparse.Namespace:
    class Parser(argparse.ArgumentParser):
        def error(self, message: str):  # one line, exit 1
            raise BenchError(message)

    ap = Parser(prog="bench.py", description=__doc__.splitlines()[0])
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
    q = QUICK if args.quick else {"scenes": FULL_SCENES, "samples": "4,16,64,256", "seeds": 3,
                                  "reference_samples": 2048, "width": 160, "height": 128}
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


def variant_label(socket: str | None, value: str | None) -> str:
    return DEFAULT if socket is None else f"{socket}={value}"


def cell_path(out: Path, scene: str, label: str, spp: int, seed: int) -> Path:
    safe = TREE_OFF.key if label == TREE_OFF_LINE else label.replace("=", "-").replace(" ", "_")
    return out / "cells" / scene / f"{safe}-{spp}spp-seed{seed}.json"


def run(args: argparse.Namespace) -> Path:
    from tqdm import tqdm

    binary = runner.check_binary(runner.default_binary())
    ref_binary = runner.check_binary(runner.default_binary("unpatched"))
    stamp = datetime.now(timezone.utc).strftime("%Y-%m-%d")
    out = args.out or REPO / "results" / "bench" / stamp
    for folder in (out, args.cache):
        try:
            folder.mkdir(parents=True, exist_ok=True)
        except OSError as e:
            raise BenchError(f"cannot create folder {folder}: {e.strerror}") from None
        if not os.access(folder, os.W_OK | os.X_OK):
            raise BenchError(f"folder is not writable: {folder}")
    bin_hash = hashlib.sha256(binary.read_bytes()).hexdigest()[:16]
    ref_hash = hashlib.sha256(ref_binary.read_bytes()).hexdigest()
    scenes = [prepare_scene(s, out / "scenes", args.width, args.height)
              for s in args.scene_list]

    plan = []   # (scene, [variants]) with the skipped toggles noted
    skipped = []
    for sc in scenes:
        vs = [(None, None)]
        for n, v in args.variant_list:
            if variants.can_change(n, sc.kinds, v):
                vs.append((n, v))
            else:
                skipped.append((sc.name, variant_label(n, v)))
        plan.append((sc, vs))
    total = sum(len(vs) + 1 + (1 if sc.blend and not args.no_stock else 0) for sc, vs in plan) \
        * len(args.ladder) * args.seeds
    bar = tqdm(total=total, desc="bench", unit="cell", dynamic_ncols=True, file=sys.stderr)
    data = {}   # scene -> label -> {"relmse": [spp][seed], "time": [spp][seed]}
    for sc, vs in plan:
        xml_bytes = sc.xml.read_bytes()
        key = hashlib.sha256(xml_bytes + ref_hash.encode() + repr(
            (args.reference_samples, args.width, args.height, runner.UNCLAMPED)).encode()
        ).hexdigest()[:16]
        ref_path = args.cache / f"bench-{Path(sc.name).stem}-{key}.exr"
        if not ref_path.exists():
            bar.set_postfix_str(f"{sc.name}: reference {args.reference_samples} spp")
            runner.render(runner.RenderJob(sc.xml, ref_path, args.reference_samples, 7919,
                                           binary=ref_binary, extra_integrator=runner.UNCLAMPED))
        ref = compare.read_rgb(ref_path)
        cell_key = hashlib.sha256(xml_bytes + bin_hash.encode() + key.encode()).hexdigest()[:16]
        labels = [variant_label(n, v) for n, v in vs]
        labels.insert(1, TREE_OFF_LINE)
        if sc.blend and not args.no_stock:
            labels.append(STOCK)
        data[sc.name] = {lab: {"relmse": [[None] * args.seeds for _ in args.ladder],
                               "time": [[None] * args.seeds for _ in args.ladder]}
                         for lab in labels}
        for k, spp in enumerate(args.ladder):
            for seed in range(args.seeds):
                order = labels if seed % 2 == 0 else labels[::-1]  # alternate against drift
                for lab in order:
                    path = cell_path(out, sc.name, lab, spp, seed)
                    cell = None
                    if path.exists():
                        try:
                            cell = json.loads(path.read_text())
                            if cell.get("key") != cell_key:
                                cell = None
                        except (OSError, ValueError):
                            cell = None
                    if cell is None:
                        bar.set_postfix_str(f"{sc.name} {lab} {spp} spp seed {seed}")
                        cell = render_cell(sc, lab, vs, spp, seed, binary, ref, out)
                        cell["key"] = cell_key
                        path.parent.mkdir(parents=True, exist_ok=True)
                        write_text_atomic(path, json.dumps(cell) + "\n")
                    data[sc.name][lab]["relmse"][k][seed] = cell["relmse"]
                    data[sc.name][lab]["time"][k][seed] = cell["time"]
                    bar.update(1)
    bar.close()
    write_outputs(out, args, scenes, data, skipped)
    return out


def render_cell(sc: Scene, lab: str, vs, spp: int, seed: int, binary: Path, ref, out: Path):
    with tempfile.TemporaryDirectory(prefix=".bench-", dir=out) as tmp:
        exr = Path(tmp) / "cell.exr"
        if lab == STOCK:
            res = _run_worker("stock", {"blend": str(sc.blend), "exr": str(exr),
                                        "width": sc.size[0], "height": sc.size[1],
                                        "samples": spp, "seed": seed + 1})
            t = res["time"]
        else:
            n, v = dict((variant_label(a, b), (a, b)) for a, b in vs).get(lab, (None, None))
            integrator = TREE_OFF.integrator if lab == TREE_OFF_LINE else {}
            res = runner.render(runner.RenderJob(sc.xml, exr, spp, seed + 1,
                                                 {n: v} if n else {}, binary=binary,
                                                 extra_integrator={**runner.UNCLAMPED,
                                                                   **integrator}))
            if res.render_time is None:
                raise BenchError(f"{binary} printed no 'Render time'; is it the patched build?")
            t = res.render_time
        img = compare.read_rgb(exr)
        if img.shape != ref.shape:
            raise BenchError(f"{sc.name} {lab}: image {img.shape[1]}x{img.shape[0]} does not "
                             f"match the reference {ref.shape[1]}x{ref.shape[0]}")
        return {"scene": sc.name, "variant": lab, "samples": spp, "seed": seed + 1,
                "relmse": compare.relmse(img, ref), "time": t}


def write_outputs(out: Path, args, scenes, data, skipped) -> None:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    rows, ratio_rows = [], []
    rng = np.random.default_rng(12345)
    for sc in scenes:
        d = data[sc.name]
        E_d, T_d = np.array(d[DEFAULT]["relmse"]), np.array(d[DEFAULT]["time"])
        eff_off = 1.0 / (np.array(d[TREE_OFF_LINE]["relmse"]) * np.array(d[TREE_OFF_LINE]["time"]))
        fig, ax = plt.subplots(figsize=(6.4, 4.8), dpi=100)
        for lab, v in d.items():
            E, T = np.array(v["relmse"], float), np.array(v["time"], float)
            me = E.mean(1)
            mt = T.mean(1)
            for k, spp in enumerate(args.ladder):
                e_m, e_ci = compare.mean_ci(list(E[k]))
                t_m, t_ci = compare.mean_ci(list(T[k]))
                eff = [1.0 / (e * t) for e, t in zip(E[k], T[k])]
                f_m, f_ci = compare.mean_ci(eff)
                # Paired by seed: the same seed index renders both at this ladder step.
                off_m, off_ci = compare.paired_ratio_ci(eff, list(eff_off[k]))
                rows.append({"scene": sc.name, "variant": lab, "spp": spp,
                             "relmse": e_m, "relmse_ci": e_ci, "time_s": t_m, "time_ci": t_ci,
                             "efficiency": f_m, "efficiency_ci": f_ci,
                             "efficiency_ratio_vs_tree_off": off_m,
                             "efficiency_ratio_vs_tree_off_ci": off_ci})
            ci = np.array([compare.mean_ci(list(E[k]))[1] for k in range(len(args.ladder))])
            style = ({"linestyle": "--", "color": "black"} if lab == STOCK else
                     {"linestyle": ":", "color": "grey"} if lab == TREE_OFF_LINE else {})
            ax.errorbar(mt, me, yerr=ci, marker="o", markersize=3, capsize=2,
                        label=TREE_OFF.short if lab == TREE_OFF_LINE else lab, **style)
            if lab == DEFAULT:
                continue
            for k, spp in enumerate(args.ladder):
                et, ee, x1, x2 = ratios_at(E_d.mean(1), T_d.mean(1), me, mt, k)
                et_ci, ee_ci = bootstrap_ratios(E_d, T_d, E, T, k, rng)
                row = {"scene": sc.name, "variant": lab, "at_default_spp": spp,
                       "equal_time_relmse_ratio": et, "et_lo": et_ci[0], "et_hi": et_ci[1],
                       "equal_error_time_ratio": ee, "ee_lo": ee_ci[0], "ee_hi": ee_ci[1],
                       "extrapolated": int(max(x1, x2) > 1.0)}
                # Too far outside the variant's ladder: no number (empty in the CSV).
                if x1 > MAX_EXTRAPOLATION:
                    row.update(equal_time_relmse_ratio="", et_lo="", et_hi="")
                if x2 > MAX_EXTRAPOLATION:
                    row.update(equal_error_time_ratio="", ee_lo="", ee_hi="")
                ratio_rows.append(row)
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("render time (s)")
        ax.set_ylabel("relMSE")
        ax.set_title(f"{sc.name}: {args.width}x{args.height}, {args.seeds} seeds, "
                     f"spp {args.ladder[0]}–{args.ladder[-1]}", fontsize=10)
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8)
        fig.tight_layout()
        _save_png(fig, out / f"convergence-{Path(sc.name).stem}{'-blend' if sc.blend else ''}.png")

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
    write_text_atomic(out / "table.md", "\n".join(md) + "\n")
    _write_csv(out / "table.csv", rows)
    _write_csv(out / "ratios.csv", ratio_rows,
               fields=["scene", "variant", "at_default_spp", "equal_time_relmse_ratio", "et_lo",
                       "et_hi", "equal_error_time_ratio", "ee_lo", "ee_hi", "extrapolated"])
    write_text_atomic(out / "results.json", json.dumps(
        {"settings": {"width": args.width, "height": args.height, "seeds": args.seeds,
                      "ladder": args.ladder, "reference_samples": args.reference_samples},
         "scenes": {sc.name: {"kinds": sorted(sc.kinds), "warnings": sc.warnings}
                    for sc in scenes},
         "cells": data, "skipped": skipped}, indent=1) + "\n")
    print("\n".join(md))


def _write_csv(path: Path, rows: list[dict], fields: list[str] | None = None) -> None:
    buf = io.StringIO()
    w = csv.DictWriter(buf, fieldnames=fields or list(rows[0]) if (fields or rows) else [])
    w.writeheader()
    w.writerows(rows)
    write_text_atomic(path, buf.getvalue())


def _save_png(fig, path: Path) -> None:
    """Render a matplotlib figure and write it atomically; the figure is closed."""
    import matplotlib.pyplot as plt
    buf = io.BytesIO()
    fig.savefig(buf, format="png")
    plt.close(fig)
    write_bytes_atomic(path, buf.getvalue())


# -- light-tree build time against emitter count --------------------------------------------
def build_time_scene(n: int, emissive: bool, path: Path, textured: bool = False) -> Path:
    """n separate emissive triangles in a grid facing a floor, 8×8 camera; with `emissive`
    off, the same triangles with a diffuse shader (no light at all). With `textured`, the
    emission colour is a Checker texture in object space (not a constant: `exact` evaluates it
    at 16 points of every triangle when it builds the tree)."""
    from light_tree_ab.export.xml_writer import CyclesXML, camera_look_at
    doc = CyclesXML()
    doc.element("integrator", max_bounce=0, use_adaptive_sampling=False)
    with doc.transform(camera_look_at((0.0, -6.0, 2.0), (0.0, 0.0, 1.0))):
        doc.element("camera", type="perspective", fov=math.radians(50.0), width=8, height=8,
                    nearclip=0.1, farclip=100.0)
    doc.shader("floor", [("diffuse_bsdf", "d", {"color": (0.6, 0.6, 0.6)})],
               [("d bsdf", "output surface")])
    if emissive and textured:
        doc.shader("tris", [("texture_coordinate", "coord", {}),
                            ("checker_texture", "tex", {"color1": (1.0, 0.9, 0.8),
                                                        "color2": (0.05, 0.05, 0.05),
                                                        "scale": 1.5}),
                            ("emission", "e", {"strength": 2.0})],
                   [("coord object", "tex vector"), ("tex color", "e color"),
                    ("e emission", "output surface")])
    elif emissive:
        doc.shader("tris", [("emission", "e", {"color": (1.0, 0.9, 0.8), "strength": 2.0})],
                   [("e emission", "output surface")])
    else:
        doc.shader("tris", [("diffuse_bsdf", "d", {"color": (0.8, 0.8, 0.8)})],
                   [("d bsdf", "output surface")])
    with doc.state(shader="floor", interpolation="flat"):
        doc.mesh([(-5, -5, 0), (5, -5, 0), (5, 5, 0), (-5, 5, 0)], [(0, 1, 2, 3)])
    m = math.ceil(math.sqrt(n))
    i = np.arange(n)
    cx, cy = (i % m) / m * 6.0 - 3.0, (i // m) / m * 6.0 - 3.0
    d = 4.0 / m
    # Triangles of varied size and tilt, facing down: distinct emitters, varied energies.
    sz = d * (0.3 + 0.6 * ((i * 2654435761) % 1000) / 1000.0)
    tilt = 0.3 * sz * np.sin(i * 0.7)
    z = np.full(n, 3.0)
    P = np.stack([np.stack([cx, cy, z + tilt], 1), np.stack([cx, cy + sz, z], 1),
                  np.stack([cx + sz, cy, z - tilt], 1)], 1).reshape(-1, 3)
    faces = np.arange(3 * n).reshape(n, 3)
    with doc.state(shader="tris", interpolation="flat"):
        doc.mesh(np.round(P, 6).tolist(), faces.tolist())
    path.parent.mkdir(parents=True, exist_ok=True)
    doc.write(path)
    return path


def run_build_time(argv: list[str]) -> Path:
    from tqdm import tqdm

    class Parser(argparse.ArgumentParser):
        def error(self, message: str):
            raise BenchError(message)

    ap = Parser(prog="bench.py --build-time")
    ap.add_argument("--build-time", action="store_true")
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--emitters", default=None, help="emissive triangle counts, e.g. 1000,10000")
    ap.add_argument("--repeats", type=int, default=None)
    ap.add_argument("--textured", action="store_true",
                    help="Checker-textured emission (exact then evaluates every triangle)")
    ap.add_argument("--out", type=Path, default=None)
    args = ap.parse_args(argv)
    args.emitters = args.emitters or ("1000,10000" if args.quick else "1000,10000,100000")
    args.repeats = args.repeats or (2 if args.quick else 3)
    try:
        counts = [int(c) for c in args.emitters.split(",")]
    except ValueError:
        raise BenchError(f"--emitters must be comma-separated integers, got '{args.emitters}'")
    if min(counts) < 1 or max(counts) > 10**7:
        raise BenchError("--emitters must be between 1 and 10^7")
    if args.repeats < 1:
        raise BenchError("--repeats must be at least 1")
    binary = runner.check_binary(runner.default_binary())
    ref_binary = runner.check_binary(runner.default_binary("unpatched"))
    stamp = datetime.now(timezone.utc).strftime("%Y-%m-%d")
    out = args.out or REPO / "results" / "bench" / f"{stamp}-build-time"
    out.mkdir(parents=True, exist_ok=True)
    settings = [(f"light_tree_energy={v}" if v != "scaled" else "default (scaled)", binary,
                 {"light_tree_energy": v} if v != "scaled" else {})
                for v in ("scaled", "unscaled", "exact")] + [("unpatched", ref_binary, {})]
    rows = []
    bar = tqdm(total=len(counts) * len(settings) * 2 * args.repeats, desc="build time",
               unit="render", file=sys.stderr, dynamic_ncols=True)
    with tempfile.TemporaryDirectory(prefix=".bench-", dir=out) as tmp:
        for n in counts:
            on = build_time_scene(n, True, Path(tmp) / f"on-{n}.xml", args.textured)
            off = build_time_scene(n, False, Path(tmp) / f"off-{n}.xml")
            walls = {lab: {"on": [], "off": [], "rt_on": [], "rt_off": []}
                     for lab, _b, _v in settings}
            for r in range(args.repeats):
                order = settings if r % 2 == 0 else settings[::-1]
                for lab, b, var in order:
                    for which, xml in (("on", on), ("off", off)):
                        res = runner.render(runner.RenderJob(xml, Path(tmp) / "o.exr", 1, 1,
                                                             var, binary=b))
                        walls[lab][which].append(res.wall_time)
                        if res.render_time is not None:
                            walls[lab]["rt_" + which].append(res.render_time)
                        bar.update(1)
            for lab, _b, _v in settings:
                w = walls[lab]
                diff = [a - b for a, b in zip(w["on"], w["off"])]
                rt = ([a - b for a, b in zip(w["rt_on"], w["rt_off"])] if w["rt_on"]
                      else [])
                rows.append({"emitters": n, "variant": lab,
                             "wall_on_s": float(np.median(w["on"])),
                             "wall_off_s": float(np.median(w["off"])),
                             "build_s": float(np.median(diff)),
                             "build_min_s": float(min(diff)), "build_max_s": float(max(diff)),
                             "render_time_diff_s": float(np.median(rt)) if rt else math.nan})
    bar.close()
    md = [f"Light-tree build: whole-process wall time of a 1-sample 8x8 render with N emissive "
          f"triangles{' (Checker-textured emission)' if args.textured else ''} minus the same scene with a diffuse shader instead (median of "
          f"{args.repeats} paired runs, [min, max] of the differences); the last column is the "
          f"same difference of the 'Render time' the patched binary prints\n",
          "| emitters | variant | wall, emissive (s) | wall, diffuse (s) | build (s) [min, max] "
          "| render-time diff (s) |", "|---|---|---|---|---|---|"]
    for r in rows:
        rt = "n/a" if math.isnan(r["render_time_diff_s"]) else f"{r['render_time_diff_s']:.4f}"
        md.append(f"| {r['emitters']} | {r['variant']} | {r['wall_on_s']:.3f} | "
                  f"{r['wall_off_s']:.3f} | {r['build_s']:.4f} [{r['build_min_s']:.4f}, "
                  f"{r['build_max_s']:.4f}] | {rt} |")
    write_text_atomic(out / "build_time.md", "\n".join(md) + "\n")
    _write_csv(out / "build_time.csv", rows)
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6.4, 4.8), dpi=100)
    for lab, _b, _v in settings:
        mine = [r for r in rows if r["variant"] == lab]
        x = [r["emitters"] for r in mine]
        y = [max(r["build_s"], 1e-4) for r in mine]
        lo = [y_ - max(r["build_min_s"], 1e-4) for y_, r in zip(y, mine)]
        hi = [max(r["build_max_s"], 1e-4) - y_ for y_, r in zip(y, mine)]
        ax.errorbar(x, y, yerr=[np.maximum(lo, 0), np.maximum(hi, 0)], marker="o", capsize=2,
                    label=lab, linestyle="--" if lab == "unpatched" else "-")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("emissive triangles")
    ax.set_ylabel("wall time, emissive minus diffuse (s)")
    ax.set_title("light-tree build time against emitter count\n(a difference <= 0, i.e. "
                 "below the noise, is drawn at 1e-4 s)", fontsize=9)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    _save_png(fig, out / "build_time.png")
    print("\n".join(md))
    return out


def main(argv: list[str]) -> int:
    if argv[:1] == ["--blend-worker"]:
        return _blend_worker(argv[1:])
    start = time.perf_counter()
    try:
        out = run_build_time(argv) if "--build-time" in argv else run(parse(argv))
    except (BenchError, runner.RenderError, OSError, ValueError) as e:
        print(f"bench: error: {str(e).strip().splitlines()[-1] if str(e).strip() else e}",
              file=sys.stderr)
        return 1
    print(f"bench: wrote {out} in {time.perf_counter() - start:.0f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
