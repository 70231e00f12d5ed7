#!/usr/bin/env python3
"""`make demo`: render the built-in Figure-1-like XML scene (point, spot, area, sun, mesh and sky
lights together) with the patched Cycles under each variant, against a cached high-sample
reference, and write the EXRs, a side-by-side PNG with error maps and a summary under
results/demo/.

    python scripts/demo.py [--samples 16] [--reference-samples 256] [--out results/demo]

One seed: the relMSE it prints is a single sample of a noisy quantity, not a benchmark.
"""
from __future__ import annotations

import argparse
import hashlib
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "addon"))

from light_tree_ab import compare, figures, runner, variants  # noqa: E402
from scenes import builtin_scenes  # noqa: E402
from light_tree_ab.export.xml_writer import write_text_atomic  # noqa: E402

VARIANTS = [("default (scaled, sin_theta)", {}),
            ("light_tree_energy=unscaled", {"light_tree_energy": "unscaled"}),
            ("background_energy=mean", {"background_energy": "mean"})]


def main(argv: list[str]) -> int:
    ap = argparse.ArgumentParser(prog="demo.py", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--scene", default="figure1", choices=sorted(builtin_scenes.SCENES))
    ap.add_argument("--samples", type=int, default=16)
    ap.add_argument("--reference-samples", type=int, default=256)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--width", type=int, default=320)
    ap.add_argument("--height", type=int, default=240)
    ap.add_argument("--out", type=Path, default=runner.REPO_ROOT / "results" / "demo")
    ap.add_argument("--binary", type=Path, default=runner.default_binary())
    args = ap.parse_args(argv)
    if args.samples < 1 or args.reference_samples < 1:
        ap.error("--samples and --reference-samples must be at least 1")

    try:
        runner.check_binary(args.binary)
        args.out.mkdir(parents=True, exist_ok=True)
        scene = builtin_scenes.write_scene(args.scene, args.out / f"{args.scene}.xml",
                                           args.width, args.height)
        key = hashlib.sha256(scene.read_bytes() + args.binary.read_bytes()
                             + f"{args.reference_samples} {runner.UNCLAMPED}".encode()
                             ).hexdigest()[:12]
        ref_path = args.out / f"reference-{key}.exr"
        if not ref_path.exists():
            print(f"demo: reference, {args.reference_samples} spp (cached as {ref_path.name})")
            runner.render(runner.RenderJob(scene, ref_path, args.reference_samples, seed=12345,
                                           binary=args.binary,
                                           extra_integrator=runner.UNCLAMPED))
        reference = compare.read_rgb(ref_path)

        images, lines = [], []
        for label, assignment in VARIANTS:
            out = args.out / f"{args.scene}_{variants.label(assignment)}.exr"
            res = runner.render(runner.RenderJob(scene, out, args.samples, args.seed, assignment,
                                                 binary=args.binary,
                                                 extra_integrator=runner.UNCLAMPED))
            img = compare.read_rgb(out)
            images.append((label, img))
            lines.append(f"| {label} | {compare.relmse(img, reference):.5f} | "
                         f"{compare.rmse(img, reference):.5f} | {res.render_time:.2f} |")
            print(f"demo: {label:32s} relMSE {compare.relmse(img, reference):.5f}  "
                  f"render {res.render_time:.2f} s -> {out.name}")
        png = figures.side_by_side(args.out / f"{args.scene}_side_by_side.png", images, reference,
                                   f"{args.scene}: {args.samples} spp, seed {args.seed}; reference "
                                   f"{args.reference_samples} spp")
        table = ("| variant | relMSE | RMSE | render time (s) |\n|---|---|---|---|\n"
                 + "\n".join(lines) + "\n")
        write_text_atomic(args.out / "summary.md",
                          f"# Demo: {args.scene}, {args.samples} spp, one seed ({args.seed})\n\n"
                          f"Reference: {args.reference_samples} spp. One seed: not a benchmark.\n\n"
                          + table)
        print(f"demo: wrote {png}")
        return 0
    except (runner.RenderError, OSError, ValueError) as e:
        print(f"demo: error: {e}", file=sys.stderr)
        return 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
