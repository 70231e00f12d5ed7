#!/usr/bin/env python3
"""Benchmark (not a test): how much the error of the light tree and of tree off depends on the
order in which the scene lists its lights.

Cycles picks the light with the third dimension of its light sample and places the sample on
the light with the first two. Its samplers stratify the three together, so the light whose slice
of the third dimension comes first gets other points of the first two than the one whose slice
comes last: at several samples per pixel the error depends on the order of the emitters in the
flat distribution (the scene's order) and, less, in the tree. A selection's error measured at
16 spp therefore carries this order besides its probabilities. At one sample per pixel and seed,
each pixel's sample is a uniform point and the order cannot matter.

For each scene and mode this renders `tree` (the defaults) and `off` (`use_light_tree=false`)
from the scene's XML as exported and from the same XML with its light elements reversed (moved
to the end of the file in the opposite order), by seed in alternating order, one render thread,
and prints and writes (results/bench_light_order/<UTC date>/table.md) each line's relMSE in both
orders and their ratio, reversed over exported, with 95 % intervals over seeds (the `lights`
column counts the light elements moved, portals included).

    python scripts/bench_light_order.py [--scenes blend_files/sun_lamps.blend,...] [--seeds 8] \\
        [--samples 16] [--modes direct,full]
"""
from __future__ import annotations

import sys
import xml.etree.ElementTree as ET
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "addon"))
sys.path.insert(0, str(Path(__file__).resolve().parent))  # benchmark/, scenes/

from light_tree_ab import compare, runner  # noqa: E402
from light_tree_ab.baselines import TREE_OFF  # noqa: E402
from light_tree_ab.export.xml_writer import write_text_atomic  # noqa: E402
from benchmark import parser, run_cli  # noqa: E402
from benchmark.paired import (Line, add_arguments, checked_arguments, output_folder,  # noqa: E402
                              run_description, reference, run_lines, scene_xml)
from bench_selection import fmt  # noqa: E402


def reversed_lights(xml: Path) -> tuple[Path, int]:
    """A copy of the scene (next to it, so relative image paths hold) whose top-level states
    holding a light come last and in reverse order; and the number of them."""
    tree = ET.parse(xml)
    root = tree.getroot()
    states = [e for e in list(root) if e.tag == "state" and e.find("light") is not None]
    for e in states:
        root.remove(e)
    root.extend(reversed(states))
    out = xml.with_name(xml.stem + "-reversed.xml")
    write_text_atomic(out, ET.tostring(root, encoding="unicode"))
    return out, len(states)


def main(argv: list[str]) -> int:
    ap = parser("bench_light_order.py", __doc__)
    ap.add_argument("--scenes", default="blend_files/sun_lamps.blend,blend_files/figure1.blend,"
                    "blend_files/interior.blend",
                    help="comma-separated .blend files or built-in scenes")
    add_arguments(ap, reference_samples=1024)
    args = ap.parse_args(argv)
    scenes, modes = checked_arguments(args)
    binary = runner.check_binary(runner.default_binary())
    ref_binary = runner.check_binary(runner.default_binary("unpatched"))
    lines = {"tree": Line({}, {}, binary), "off": Line({}, TREE_OFF.integrator, binary)}
    out = output_folder(args, "bench_light_order")

    cells = ["scene", "mode", "lights", "relMSE tree", "tree reversed", "ratio",
             "relMSE off", "off reversed", "ratio"]
    md = ["| " + " | ".join(cells) + " |", "|" + "---|" * len(cells)]
    for token in scenes:
        scene, xml = scene_xml(token, out, args.width, args.height)
        flipped, count = reversed_lights(xml)
        for mode in modes:
            ref = reference(xml, scene, mode, args.reference_samples, args.cache, ref_binary)
            runs = {}
            for order, x in (("exported", xml), ("reversed", flipped)):
                (out / order).mkdir(exist_ok=True)
                runs[order] = run_lines(x, scene, mode, lines, ref, args.seeds, args.samples,
                                        out / order, threads=1)
            row = [scene, mode, str(count)]
            for name in lines:
                a, b = (runs[o][name].errors for o in ("exported", "reversed"))
                row += [fmt(*compare.mean_ci(a), 4), fmt(*compare.mean_ci(b), 4),
                        fmt(*compare.paired_ratio_ci(b, a))]
            md.append("| " + " | ".join(row) + " |")
            print(md[-1], flush=True)
    header = (f"{run_description(args)} (unpatched, exported order); "
              f"tree: the defaults; off: {TREE_OFF.description}; reversed: the scene's lights "
              f"listed in the opposite order; ratio: reversed over exported, paired by seed; ± "
              f"is a 95 % interval over seeds.\n\n")
    table = header + "\n".join(md) + "\n"
    write_text_atomic(out / "table.md", table)
    print("\n" + table)
    return 0


if __name__ == "__main__":
    run_cli("bench_light_order", main, sys.argv[1:])
