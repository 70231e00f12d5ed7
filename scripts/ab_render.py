#!/usr/bin/env python3
"""Headless A/B of the light tree variants on a .blend: export, render each variant × seed with
the patched Cycles, and light tree off (`use_light_tree=false`, the flat distribution of Cycles
without the tree) with the same samples and seeds, compare with a cached reference, write EXRs,
report.json, report.md, a side-by-side PNG and an enlarged crop of where the variants differ
most, and print the report's opening sentences and its table.

    python scripts/ab_render.py SCENE.blend [--variants light_tree_energy=unscaled,scaled]
        [--samples 16] [--seeds 4] [--reference-samples 512] [--out DIR] [--binary PATH]
    blender -b SCENE.blend -P scripts/ab_render.py -- [the same options]

With the `bpy` module (the project's venv) the .blend is the first argument; inside Blender it
is the file Blender opened (a first argument, if given, is opened instead). Default variants:
every non-default value of every socket. The binary: --binary, else the lookup of the add-on
(an installed Light Tree A/B's Preferences path and bundled binary, the project build, PATH).
Errors are one line on stderr, exit status 1, checked before anything renders (numpy,
OpenImageIO and matplotlib first); files of an earlier run are replaced only by complete new
ones.
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "addon"))

import bpy  # noqa: E402

# Nothing here imports numpy, OpenImageIO or matplotlib: main() checks them first.
from light_tree_ab import errors, optional_imports, runner, variants  # noqa: E402


def _arguments() -> list[str]:
    """Blender passes its own arguments; ours follow `--`. The module gets sys.argv as is."""
    if bpy.app.binary_path and "--" in sys.argv:
        return sys.argv[sys.argv.index("--") + 1:]
    return [] if bpy.app.binary_path else sys.argv[1:]


def parse(argv: list[str]) -> argparse.Namespace:
    ap = argparse.ArgumentParser(prog="ab_render.py", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("blend", nargs="?" if bpy.app.binary_path else None, type=Path,
                    help="the .blend to render (inside Blender: the open file by default)")
    ap.add_argument("--variants", action="append", default=[],
                    help="socket=value[,value…]; repeat or separate by spaces "
                         f"(sockets: {', '.join(variants.SOCKETS)})")
    ap.add_argument("--samples", type=int, default=16,
                    help="samples per pixel of every measured render (default 16)")
    ap.add_argument("--seeds", type=int, default=4,
                    help="independent seeds per variant (default 4)")
    ap.add_argument("--reference-samples", type=int, default=512,
                    help="samples of the reference, rendered once at the defaults and cached "
                         "(default 512)")
    ap.add_argument("--out", type=Path, default=None,
                    help="output folder (default: results/ab/<blend name>)")
    ap.add_argument("--percentage", type=int, default=None,
                    help="render at this percentage of the scene's resolution")
    ap.add_argument("--binary", type=Path, default=None,
                    help="the patched Cycles (default: the add-on's lookup, see above)")
    return ap.parse_args(argv)


def _open(blend: Path) -> None:
    if not blend.is_file():
        raise runner.RenderError(f"cannot read {blend}: no such file")
    try:
        bpy.ops.wm.open_mainfile(filepath=str(blend), load_ui=False)
    except RuntimeError as e:
        first = str(e).strip().splitlines()[-1] if str(e).strip() else "unknown error"
        raise runner.RenderError(f"cannot read {blend}: {first.removeprefix('Error: ')}") from None


def main(argv: list[str]) -> int:
    args = parse(argv)
    try:
        optional_imports.require("ab_render.py", optional_imports.AB)
        from light_tree_ab import ab_blend, preferences
        requested = (variants.parse_assignments(" ".join(args.variants)) if args.variants
                     else {name: list(s.values) for name, s in variants.SOCKETS.items()})
        if min(args.samples, args.seeds, args.reference_samples) < 1:
            raise ValueError("--samples, --seeds and --reference-samples must be at least 1")
        binary = runner.check_binary(args.binary) if args.binary else preferences.binary()
        if args.blend is not None:
            _open(args.blend.resolve())
        if args.percentage is not None:
            if not 1 <= args.percentage <= 1000:
                raise ValueError("--percentage must be between 1 and 1000")
            bpy.context.scene.render.resolution_percentage = args.percentage
        source = Path(bpy.data.filepath).name if bpy.data.filepath else "untitled"
        out = args.out or runner.REPO_ROOT / "results" / "ab" / Path(source).stem
        done = ab_blend.run(bpy.context.scene, out, requested,
                            args.samples, args.seeds, args.reference_samples, binary, source,
                            progress=lambda p: print(f"ab_render: [{p.done}/{p.total}] {p.text}",
                                                     flush=True))
    except Exception as e:  # noqa: BLE001  (one line and status 1; a bug's traceback too)
        print(f"ab_render: error: {errors.one_line(e)}", file=sys.stderr)
        return 1
    for line in done.headline:
        print(f"ab_render: {line}")
    for warning in done.export.warnings:
        print(f"ab_render: warning: {warning}")
    for s in done.result.skipped:
        print(f"ab_render: not rendered: {s.socket}={s.value}: {s.reason}")
    for line in done.summary:
        print(f"ab_render: {line}")
    print(f"ab_render: wrote {done.files['md']}, "
          + ", ".join(done.files[k].name for k in ("json", "png", "crop") if k in done.files))
    return 0


if __name__ == "__main__":
    # Inside Blender too, SystemExit ends Blender with this status.
    sys.exit(main(_arguments()))
