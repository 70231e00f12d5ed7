"""Light-tree build time against emitter count (`bench.py --build-time`): the whole-process
wall time of a 1-sample 8×8 render with N emissive triangles minus the same scene with a
diffuse shader instead (no light, no tree), paired and in alternating order, for each energy
variant and the unpatched control.
"""
from __future__ import annotations

import math
import sys
import tempfile
from datetime import datetime, timezone
from pathlib import Path

import numpy as np

from light_tree_ab import runner
from light_tree_ab.export.xml_writer import CyclesXML, camera_look_at, write_text_atomic

from . import BenchError, parser, plots, tables

REPO = runner.REPO_ROOT


def build_time_scene(n: int, emissive: bool, path: Path, textured: bool = False) -> Path:
    """n separate emissive triangles in a grid facing a floor, 8×8 camera; with `emissive`
    off, the same triangles with a diffuse shader (no light at all). With `textured`, the
    emission colour is a Checker texture in object space (not a constant: `exact` evaluates it
    at 16 points of every triangle when it builds the tree)."""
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


def run(argv: list[str]) -> Path:
    """`bench.py --build-time …`: the table, CSV and plot; the output folder."""
    from tqdm import tqdm

    ap = parser("bench.py --build-time", "Light-tree build time against emitter count.")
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
    tables.write_csv(out / "build_time.csv", rows)
    plots.build_time(out / "build_time.png", rows, [lab for lab, _b, _v in settings])
    print("\n".join(md))
    return out
