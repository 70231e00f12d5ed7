#!/usr/bin/env python3
"""Fidelity of the exporter: render a .blend with stock Blender Cycles (the `bpy` module) and
with the patched standalone through the exporter, at default variants, over K seeds, and
compare: the mean relative difference of the images and, per 8×8 block and channel, the
difference of the block means in standard errors (estimated from the seeds).

    python scripts/fidelity.py SCENE.blend [...] [--samples 16] [--seeds 6]
        [--percentage 30 | --size PIXELS] [--out DIR] [--json FILE] [--binary PATH]
        [--stock-cache DIR]
        [--out DIR] [--json FILE]

Both sides render what is compared, whatever the file was saved for: the scene's render engine
is set to Cycles (a file saved for EEVEE or another engine's add-on would otherwise render the
"stock" side with that engine) on the CPU, with the sample clamps off, no denoising, no adaptive
sampling and no path guiding (`PINNED`); the exporter reads the same settings, so the patched
side renders them too. The JSON row records the engine the file named and what was pinned.

`--stock-cache` keeps each stock render under a hash of everything it depends on (this
Blender build, the file and the files it reads, resolution, samples, seed, the pinned settings)
and reuses it: the version matrix's warm runs render only the patched side.

Prints one line per scene; `--json` writes every number (tests/test_fidelity.py reads it).
Exit status 1 on an error (one line on stderr), not on a disagreement: judging is the test's.
A scene the exporter refuses (export/compat.py) is a row with `refused`, not an error.
"""
from __future__ import annotations

import argparse
import hashlib
import json
import os
import shutil
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "addon"))

import bpy  # noqa: E402
import numpy as np  # noqa: E402

from light_tree_ab import compare, errors, render_depsgraph, runner  # noqa: E402
from light_tree_ab.export import compat  # noqa: E402
from light_tree_ab.export.scene import export_depsgraph  # noqa: E402

# What both sides render with (Cycles' own settings, set on the scene before the export).
PINNED = {"device": "CPU", "sample_clamp_direct": 0.0, "sample_clamp_indirect": 0.0,
          "use_denoising": False, "use_adaptive_sampling": False, "use_guiding": False}


def pin_settings(scene: bpy.types.Scene, samples: int) -> dict:
    """Render the scene with Cycles under PINNED and `samples`; what the file had instead."""
    changed = {}
    if scene.render.engine != "CYCLES":
        changed["engine"] = scene.render.engine
        scene.render.engine = "CYCLES"
    for name, value in {**PINNED, "samples": samples}.items():
        if getattr(scene.cycles, name) != value:
            changed[name] = getattr(scene.cycles, name)
            setattr(scene.cycles, name, value)
    return changed
from light_tree_ab.export.xml_writer import write_text_atomic  # noqa: E402


def _stock_render(scene: bpy.types.Scene, seed: int, path: Path) -> None:
    scene.cycles.seed = seed
    scene.cycles.use_animated_seed = False
    scene.render.image_settings.file_format = "OPEN_EXR"
    scene.render.image_settings.color_depth = "32"
    scene.render.image_settings.exr_codec = "ZIP"
    scene.render.use_compositing = False
    scene.render.use_sequencer = False
    scene.render.filepath = str(path)
    bpy.ops.render.render(write_still=True)


def _stock_key(blend: Path, scene: bpy.types.Scene, samples: int, seed: int) -> str:
    """What a stock render depends on: this Blender build, the file and every library and
    image file it reads, the resolution, samples, seed and the pinned settings."""
    h = hashlib.sha256(blend.read_bytes())
    for block in [*bpy.data.libraries, *bpy.data.images]:
        path = Path(bpy.path.abspath(block.filepath)) if block.filepath else None
        if path is not None and path.is_file():
            h.update(path.read_bytes())
    r = scene.render
    h.update(json.dumps([bpy.app.version_string, str(bpy.app.build_hash), samples, seed,
                         r.resolution_x, r.resolution_y, r.resolution_percentage,
                         sorted(PINNED.items())]).encode())
    return h.hexdigest()[:24]


def stock_render(scene: bpy.types.Scene, seed: int, path: Path, samples: int, blend: Path,
                 cache: Path | None) -> None:
    """The stock render of one seed, from `cache` where this exact render was made before
    (Cycles' CPU render is deterministic for a build, scene and seed)."""
    cached = cache / f"{_stock_key(blend, scene, samples, seed)}.exr" if cache else None
    if cached is not None and cached.is_file():
        shutil.copyfile(cached, path)
        return
    _stock_render(scene, seed, path)
    if cached is not None:
        cached.parent.mkdir(parents=True, exist_ok=True)
        tmp = cached.with_suffix(f".tmp{os.getpid()}")
        shutil.copyfile(path, tmp)
        tmp.replace(cached)


def _percentage(render: bpy.types.RenderSettings, size: int) -> int:
    """The resolution percentage at which the longer side is about `size` pixels."""
    return max(1, min(100, round(100 * size / max(render.resolution_x, render.resolution_y))))


def compare_scene(blend: Path, out: Path, samples: int, seeds: int, percentage: int | None,
                  binary: Path, size: int | None = None,
                  stock_cache: Path | None = None) -> dict:
    try:
        bpy.ops.wm.open_mainfile(filepath=str(blend), load_ui=False)
    except RuntimeError as e:
        raise runner.RenderError(f"cannot read {blend}: {str(e).strip().splitlines()[-1]}") \
            from None
    scene = bpy.context.scene
    scene.render.resolution_percentage = (percentage if size is None
                                          else _percentage(scene.render, size))
    file_settings = pin_settings(scene, samples)
    out.mkdir(parents=True, exist_ok=True)
    row = {"scene": blend.name, "blender": bpy.app.version_string,
           "file_settings": file_settings}
    try:
        # What a final render evaluates (render levels, render amounts, hidden for render).
        exported = render_depsgraph.export(
            scene, lambda depsgraph: export_depsgraph(depsgraph, out / "scene.xml"))
    except compat.Unsupported as e:
        return {**row, "refused": str(e)}
    stock, ours, t_stock, t_ours = [], [], [], []
    for seed in range(seeds):
        path = out / f"stock_seed{seed}.exr"
        stock_render(scene, seed, path, samples, blend, stock_cache)
        stock.append(compare.read_rgb(path))
        res = runner.render(runner.RenderJob(exported.path, out / f"patched_seed{seed}.exr",
                                             samples, seed, binary=binary))
        ours.append(compare.read_rgb(res.output))
        t_ours.append(res.render_time)
    a, b = np.stack(ours), np.stack(stock)
    z = compare.block_z_scores(a, b)
    worst = np.unravel_index(int(np.argmax(z)), z.shape)
    return {**row, "width": int(a.shape[2]), "height": int(a.shape[1]),
            "samples": samples, "seeds": seeds, "light_kinds": sorted(exported.light_kinds),
            "warnings": exported.warnings,
            "mean_patched": float(a.mean()), "mean_stock": float(b.mean()),
            "mean_relative_difference": compare.mean_relative_difference(a.mean(0), b.mean(0)),
            "max_block_z": float(z.max()), "blocks": int(z.size),
            "worst_block": {"row": int(worst[0]), "col": int(worst[1]),
                            "channel": int(worst[2])}}


def main(argv: list[str]) -> int:
    ap = argparse.ArgumentParser(prog="fidelity.py", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("blends", nargs="+", type=Path)
    ap.add_argument("--samples", type=int, default=16)
    ap.add_argument("--seeds", type=int, default=6)
    ap.add_argument("--percentage", type=int, default=30)
    ap.add_argument("--stock-cache", type=Path,
                    default=Path(os.environ["LTAB_STOCK_CACHE"]) if os.environ.get(
                        "LTAB_STOCK_CACHE") else None,
                    help="keep and reuse the stock renders here (default: $LTAB_STOCK_CACHE, "
                         "or none)")
    ap.add_argument("--size", type=int, default=None,
                    help="render with the longer side about this many pixels (real files come "
                         "at any resolution); overrides --percentage")
    ap.add_argument("--out", type=Path, default=runner.REPO_ROOT / "results" / "fidelity")
    ap.add_argument("--json", type=Path, default=None)
    ap.add_argument("--binary", type=Path, default=runner.default_binary())
    args = ap.parse_args(argv)
    try:
        runner.check_binary(args.binary)
        rows = []
        for blend in args.blends:
            if not blend.is_file():
                raise runner.RenderError(f"cannot read {blend}: no such file")
            row = compare_scene(blend.resolve(), args.out / blend.stem, args.samples, args.seeds,
                                args.percentage, args.binary, args.size, args.stock_cache)
            rows.append(row)
            if "refused" in row:
                print(f"fidelity: {row['scene']:20s} refused: {row['refused']}", flush=True)
                continue
            print(f"fidelity: {row['scene']:20s} {row['width']}x{row['height']} "
                  f"mean rel. diff {100 * row['mean_relative_difference']:+.3f} %  "
                  f"max |block z| {row['max_block_z']:.2f} of {row['blocks']}", flush=True)
        if args.json:
            args.json.parent.mkdir(parents=True, exist_ok=True)
            write_text_atomic(args.json, json.dumps(rows, indent=2) + "\n")
    except Exception as e:  # noqa: BLE001  (one line and status 1; a bug's traceback too)
        print(f"fidelity: error: {errors.one_line(e)}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
