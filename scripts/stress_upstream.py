#!/usr/bin/env python3
"""Run the stress matrix (scripts/scenes/stress_scenes.py) on the unpatched control at its
defaults and print which cases upstream 4.3.2 gets wrong: a non-zero exit, NaN/Inf pixels, or
invalid input accepted without an error. Informational (the tests check the patched build).

    python scripts/stress_upstream.py [--binary build/unpatched/bin/cycles]
"""
from __future__ import annotations

import argparse
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "addon"))

from light_tree_ab import compare, runner  # noqa: E402
from scenes import stress_scenes  # noqa: E402


def main(argv: list[str]) -> int:
    ap = argparse.ArgumentParser(prog="stress_upstream.py", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--binary", type=Path, default=runner.default_binary("unpatched"))
    args = ap.parse_args(argv)
    binary = runner.check_binary(args.binary)
    failures = []
    with tempfile.TemporaryDirectory() as tmp_name:
        tmp = Path(tmp_name)
        for name, case in sorted(stress_scenes.VALID.items()):
            xml = stress_scenes.write_case(case, tmp / f"{name}.xml")
            try:
                runner.render(runner.RenderJob(xml, tmp / "out.exr", 2, 1, binary=binary))
                img = compare.read_rgb(tmp / "out.exr")
                bad = int(img.size - np.count_nonzero(np.isfinite(img)))
                if bad:
                    failures.append((name, f"{bad} non-finite pixel values"))
            except runner.RenderError as e:
                failures.append((name, str(e)))
        for name, (case, _) in sorted(stress_scenes.INVALID.items()):
            xml = stress_scenes.write_case(case, tmp / f"{name}.xml")
            proc = subprocess.run([str(binary), "--background", "--samples", "1", "--width", "8",
                                   "--height", "8", "--output", str(tmp / "inv.exr"), str(xml)],
                                  capture_output=True, text=True, timeout=120)
            if proc.returncode == 0:
                img = compare.read_rgb(tmp / "inv.exr")
                bad = int(img.size - np.count_nonzero(np.isfinite(img)))
                failures.append((name, "accepted without an error" +
                                 (f", {bad} non-finite pixel values" if bad else "")))
    total = len(stress_scenes.VALID) + len(stress_scenes.INVALID)
    print(f"{binary}: {len(failures)} of {total} stress cases fail")
    for name, why in failures:
        print(f"| {name} | {why} |")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
