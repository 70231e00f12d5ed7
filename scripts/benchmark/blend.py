"""A .blend in a subprocess with the bpy module (one Blender per step: a file opened in bpy
cannot be closed again): exported through the add-on's exporter, or rendered by stock Cycles
for the stock-bpy line. `bench.py --blend-worker export|stock JSON` runs `worker()`; `run()`
starts it and reads back its one JSON line.
"""
from __future__ import annotations

import json
import subprocess
import sys
import time
from pathlib import Path

from . import BenchError

BENCH = Path(__file__).resolve().parents[1] / "bench.py"
_PREFIX = "BENCH-JSON "


def worker(argv: list[str]) -> int:
    """In the subprocess: open the .blend at the bench's size, export or render it, print one
    JSON line on stdout."""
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
    print(_PREFIX + json.dumps(out), flush=True)
    return 0


def run(mode: str, args: dict) -> dict:
    """Run `worker()` in a fresh Python; its JSON, or a BenchError with its last line."""
    cmd = [sys.executable, str(BENCH), "--blend-worker", mode, json.dumps(args)]
    proc = subprocess.run(cmd, capture_output=True, text=True)
    for line in proc.stdout.splitlines():
        if line.startswith(_PREFIX):
            if proc.returncode == 0:
                return json.loads(line[len(_PREFIX):])
    tail = [l for l in (proc.stderr + proc.stdout).splitlines() if l.strip()]
    raise BenchError(f"bpy {mode} of {args['blend']} failed (status {proc.returncode}): "
                     f"{tail[-1] if tail else 'no output'}")
