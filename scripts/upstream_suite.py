#!/usr/bin/env python3
"""Benchmark (not a test): the 4.3.2 suite on blender/cycles main's binary, without and with the
pull requests of upstream/, the renders issue 13 asks of `upstream_build.sh`'s builds.

    python scripts/upstream_suite.py --base BASE_CYCLES --pr PR_CYCLES [--scenes a.blend,...]
        [--changes KIND,...] [--names BASE,PR] [--map-resolution N] [--seeds 4]
        [--samples 16] [--reference-samples 1024] [--render-test-samples N] [--width 160]
        [--height 128] [--threads 1] [--save-scenes DIR] [--out DIR]

BASE_CYCLES / PR_CYCLES: what `scripts/upstream_build.sh` printed for a checkout at
upstream/BASE and for one with `scripts/upstream_apply.sh` applied (or for two checkouts a pull
request apart: --names labels them, default "main,main + PRs"). Each scene, a .blend exported
through the add-on (the benchmark suite's export, 4.3.2 XML) or a built-in scene, is rewritten in
main's syntax (`scripts/upstream_xml.py`); a .xml file is taken as it is, in main's syntax (e.g.
`scripts/upstream_scenes.py`'s). Each is rendered at --width x --height in full-path mode with
clamping off, on --threads render threads, seed by seed in alternating order:
- a scene with none of the light kinds of --changes (the kinds the PRs change, default
  area_spread: PR 02's spread-limited area lights; background and sky_sun: PR 03's sky models
  without a disc and PR 04's world, its strength counted once and its sky texture's Sun disc)
  must render bit-identical pixels with and without the PRs;
- a scene with one of them is measured where seed 1 renders differently (else it is reported
  bit-identical as above, but not required to be): the PRs' equal-time efficiency against the
  base, 1 / (relMSE × render time), paired over seeds, relMSE against a reference of the base
  at --reference-samples (all threads). With --reference-samples 0 there is no reference: the
  relMSE comes from pairs of seeds (pair_runs()), paired over the pairs, which costs no
  reference render at a large size.
  The render time is Cycles' own: the "Rendered N samples in T seconds" of its render
  scheduler's report, which the standalone prints with --log-level info (scene load and
  image writing not included).
  For such a scene it also writes <scene>-equal-time.png: seed 1 of the base at --samples beside
  seed 1 of the PRs at the samples of the same render time (the mean times of the runs), with
  their relMSE maps, and counts the pixels Cycles' render tests would call changed between the
  two builds at the same seed and samples (--render-test-samples, default --samples;
  `compare.render_test_fraction()`: sRGB differing by more than 0.016; `render_report.py` fails
  a test above 1 %).
With --save-scenes DIR, the main-syntax XML of each scene as it was rendered goes to
DIR/<scene>.xml, and the .blend it was exported from, if any, beside it.
It prints and writes table.md / table.csv (results/upstream_suite/<UTC date>/ by default).
Exit status 1 if a scene without the kinds of --changes is not bit-identical.
"""
from __future__ import annotations

import math
import re
import shutil
import sys
import xml.etree.ElementTree as ET
from datetime import datetime, timezone
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "addon"))
sys.path.insert(0, str(Path(__file__).resolve().parent))

from light_tree_ab import compare, figures, runner, variants  # noqa: E402
from light_tree_ab.export.xml_writer import write_text_atomic  # noqa: E402
from benchmark import BenchError, parser  # noqa: E402
from benchmark.paired import Line, MODES, Runs, check_scenes, kept_exr, run_lines  # noqa: E402
from benchmark import suite  # noqa: E402
from benchmark.tables import write_csv  # noqa: E402
import upstream_xml  # noqa: E402

import numpy as np  # noqa: E402


_RENDERED = re.compile(r"Rendered (\d+) samples in ([0-9.eE+-]+) seconds")


def render_time(result: runner.RenderResult) -> float:
    """Cycles' own render time of a render by a binary of `logging_binary()`: the render
    scheduler's "Rendered N samples in T seconds"."""
    found = _RENDERED.findall(result.log)
    if not found:
        raise BenchError(f"{result.output.name}: the render printed no 'Rendered N samples in T "
                         f"seconds' line (is the binary one of logging_binary()?)")
    return float(found[-1][1])


def logging_binary(binary: Path, folder: Path, label: str) -> Path:
    """A launcher of `binary` with --log-level info, at which main's standalone prints its
    render scheduler's report (`Session::run_main_render_loop()`), render time included."""
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / f"{_file_label(label)}-cycles"
    write_text_atomic(path, f'#!/bin/sh\nexec "{binary.resolve()}" --log-level info "$@"\n')
    path.chmod(0o755)
    return path


def pair_runs(xml: Path, scene: str, lines: dict[str, Line], seeds: int, samples: int,
              out: Path, threads: int) -> tuple[dict[str, Runs], np.ndarray]:
    """Each line's relMSE without a reference, from pairs of its seeds. Both lines are unbiased
    estimates of the same image, so for seeds a and b of one line (a - b)^2 / 2 is an unbiased
    estimate of a render's variance, its squared error, at each pixel; over the pixels, relMSE
    = mean((a - b)^2 / 2 / (m^2 + 0.01)), m the mean of all renders of both lines. Seeds 1..
    `seeds` are rendered in alternating order as run_lines() does (seed 1's EXRs kept); pair k is
    seeds 2k-1 and 2k, its time their mean render time. Returns the runs, one entry a pair, and
    m."""
    images: dict[str, list[np.ndarray]] = {name: [] for name in lines}
    times: dict[str, list[float]] = {name: [] for name in lines}
    for seed in range(seeds):
        for name in (list(lines) if seed % 2 == 0 else list(lines)[::-1]):
            exr = kept_exr(out, scene, "full", name, seed)
            res = runner.render(runner.RenderJob(xml, exr, samples, seed + 1,
                                                 binary=lines[name].binary, threads=threads,
                                                 extra_integrator=MODES["full"]))
            images[name].append(compare.read_rgb(exr).astype(np.float64))
            times[name].append(render_time(res))
            if seed:
                exr.unlink()
    mean = np.mean([img for imgs in images.values() for img in imgs], axis=0)
    denominator = mean ** 2 + compare.RELMSE_EPSILON
    runs = {}
    for name in lines:
        r = Runs(first=images[name][0].astype(np.float32))
        for k in range(seeds // 2):
            a, b = images[name][2 * k], images[name][2 * k + 1]
            r.errors.append(float(np.mean((a - b) ** 2 / 2.0 / denominator)))
            r.times.append(0.5 * (times[name][2 * k] + times[name][2 * k + 1]))
        runs[name] = r
    return runs, mean.astype(np.float32)


def main_xml_kinds(text: str) -> frozenset:
    """The light kinds of --changes that a scene in main's XML holds: area_spread (an area light
    of spread below 180 degrees), background (a background light), sky_sun (a sky texture with
    its Sun disc)."""
    root = ET.fromstring(text)
    kinds = set()
    for light in root.iter("light"):
        kind = light.get("light_type", "point")
        if kind == "area" and float(light.get("spread", math.pi)) < math.pi - 1e-6:
            kinds.add("area_spread")
        elif kind == "background":
            kinds.add("background")
    for sky in root.iter("sky_texture"):
        if sky.get("sun_disc", "true") == "true":
            kinds.add("sky_sun")
    return frozenset(kinds)


def _identical(xml: Path, scene: str, seed: int, lines: dict[str, Line], samples: int,
               out: Path, threads: int) -> bool:
    """Whether both binaries render seed `seed` of the scene bit for bit alike."""
    images = []
    for name, line in lines.items():
        exr = out / f"{scene}-{_file_label(name)}-{seed}.exr"
        runner.render(runner.RenderJob(xml, exr, samples, seed, binary=line.binary,
                                       threads=threads, extra_integrator=MODES["full"]))
        images.append(compare.read_rgb(exr))
        exr.unlink()
    return compare.bit_identical(*images)


def _equal_time_picture(xml: Path, scene: str, lines: dict[str, Line], ref: np.ndarray,
                        base_img: np.ndarray, samples: int, times: dict[str, float],
                        out: Path, threads: int) -> tuple[int, Path]:
    """Seed 1 of both builds at equal render time: the base at `samples` (`base_img`, the runs'
    own) and the PRs at the samples their mean time per render buys. Returns those samples and
    the PNG. `lines` is ordered base, PRs."""
    (base_name, _), (pr_name, pr_line) = lines.items()
    pr_samples = max(1, round(samples * times[base_name] / times[pr_name]))
    pr_exr = out / f"{scene}-equal-time-{_file_label(pr_name)}.exr"
    runner.render(runner.RenderJob(xml, pr_exr, pr_samples, 1, binary=pr_line.binary,
                                   threads=threads, extra_integrator=MODES["full"]))
    pr_img = compare.read_rgb(pr_exr)
    png = figures.side_by_side(
        out / f"{scene}-equal-time.png",
        [(f"{base_name}, {samples} spp", base_img),
         (f"{pr_name}, {pr_samples} spp (equal render time)", pr_img)],
        reference=ref, title=f"{scene}: seed 1, full paths, clamping off")
    return pr_samples, png


def _with_map_resolution(text: str, resolution: int) -> str:
    """The scene with its world light's importance map at `resolution` (main's XML)."""
    root = ET.fromstring(text)
    for light in root.iter("light"):
        if light.get("light_type") == "background":
            light.set("map_resolution", str(resolution))
    return ET.tostring(root, encoding="unicode")


def _with_size(text: str, width: int, height: int) -> str:
    """A main-syntax scene with its camera at `width` x `height`."""
    root = ET.fromstring(text)
    cameras = [c for c in root.iter("camera") if "width" in c.attrib]
    if not cameras:
        raise BenchError("a .xml scene needs a <camera width=... height=...>")
    for camera in cameras:
        camera.set("width", str(width))
        camera.set("height", str(height))
    return ET.tostring(root, encoding="unicode") + "\n"


def _file_label(name: str) -> str:
    return name.replace(" ", "").replace("+", "_")


def main(argv: list[str]) -> int:
    blends = sorted(str(p) for p in (runner.REPO_ROOT / "blend_files").glob("*.blend"))
    ap = parser("upstream_suite", __doc__)
    ap.add_argument("--base", type=Path, required=True, help="main's cycles at upstream/BASE")
    ap.add_argument("--pr", type=Path, required=True, help="main's cycles with the PRs")
    ap.add_argument("--scenes", default=",".join(blends))
    ap.add_argument("--changes", default="area_spread,background,sky_sun",
                    help="light kinds the PRs change (scenes with none must be bit-identical)")
    ap.add_argument("--names", default="main,main + PRs", help="labels of --base and --pr")
    ap.add_argument("--map-resolution", type=int, default=None,
                    help="the world light's map_resolution for every scene (0: automatic, "
                         "Blender's default 1024); default: the scene's own")
    ap.add_argument("--seeds", type=int, default=4)
    ap.add_argument("--samples", type=int, default=16)
    ap.add_argument("--reference-samples", type=int, default=1024,
                    help="0: no reference, the error from pairs of seeds (pair_runs())")
    ap.add_argument("--render-test-samples", type=int, default=0,
                    help="the samples of the render-test measure (default: --samples)")
    ap.add_argument("--width", type=int, default=160)
    ap.add_argument("--height", type=int, default=128)
    ap.add_argument("--threads", type=int, default=1, help="render threads (0: all cores)")
    ap.add_argument("--save-scenes", type=Path, default=None,
                    help="copy each scene's main XML (and its .blend) here")
    ap.add_argument("--out", type=Path, default=None)
    args = ap.parse_args(argv)
    tokens = args.scenes.split(",")
    check_scenes([t for t in tokens if not t.endswith(".xml")])
    missing = [t for t in tokens if t.endswith(".xml") and not Path(t).is_file()]
    if missing:
        raise BenchError(f"--scenes: no such scene file: {missing[0]}")
    changes = frozenset(args.changes.split(","))
    unknown = sorted(changes - set(variants.ALL_KINDS))
    if unknown:
        raise BenchError(f"--changes: unknown light kind '{unknown[0]}'; allowed: "
                         f"{', '.join(variants.ALL_KINDS)}")
    names = args.names.split(",")
    if len(names) != 2 or len(set(names)) != 2 or not all(n.strip() for n in names):
        raise BenchError(f"--names takes two different labels separated by a comma, not "
                         f"'{args.names}'")
    if args.map_resolution is not None and args.map_resolution < 0:
        raise BenchError(f"--map-resolution must be 0 (automatic) or a positive number of "
                         f"pixels, not {args.map_resolution}")
    if args.seeds < 2:
        raise BenchError("--seeds must be at least 2 (confidence intervals)")
    if args.threads < 0:
        raise BenchError(f"--threads must be 0 (all cores) or more, not {args.threads}")
    if args.reference_samples == 0 and args.seeds % 2:
        raise BenchError(f"--reference-samples 0 pairs the seeds: --seeds must be even, not "
                         f"{args.seeds}")
    if args.reference_samples < 0 or args.render_test_samples < 0:
        raise BenchError("--reference-samples and --render-test-samples must not be negative")
    base, pr = runner.check_binary(args.base), runner.check_binary(args.pr)
    out = args.out or (runner.REPO_ROOT / "results" / "upstream_suite" /
                       datetime.now(timezone.utc).strftime("%Y-%m-%d"))
    out.mkdir(parents=True, exist_ok=True)

    base_name, pr_name = names
    base = logging_binary(base, out / "bin", base_name)
    pr = logging_binary(pr, out / "bin", pr_name)
    lines = {base_name: Line({}, {}, base), pr_name: Line({}, {}, pr)}
    cells = ["scene", "kinds changed", "seeds bit-identical", f"relMSE {base_name}",
             f"relMSE {pr_name}", f"render s {base_name}", f"render s {pr_name}",
             "efficiency ratio", "render-test pixels changed", "equal-time picture"]
    md = ["| " + " | ".join(cells) + " |", "|" + "---|" * len(cells)]
    rows, failures = [], 0
    for token in tokens:
        if token.endswith(".xml"):
            source = Path(token)
            text = _with_size(source.read_text(), args.width, args.height)
            sc = suite.Scene(source.name, source, main_xml_kinds(text),
                             size=(args.width, args.height))
            xml = out / "scenes" / f"{source.stem}-main.xml"
            xml.parent.mkdir(parents=True, exist_ok=True)
        else:
            sc = suite.prepare_scene(token, out / "scenes", args.width, args.height)
            xml = sc.xml.with_name(f"{Path(sc.xml).stem}-main.xml")
            text = upstream_xml.convert(sc.xml.read_text(), str(sc.xml))
        if args.map_resolution is not None:
            text = _with_map_resolution(text, args.map_resolution)
        write_text_atomic(xml, text)
        if args.save_scenes:
            args.save_scenes.mkdir(parents=True, exist_ok=True)
            stem = sc.name.removesuffix(".blend").removesuffix(".xml")
            write_text_atomic(args.save_scenes / f"{stem}.xml", text)
            if sc.blend:
                shutil.copyfile(sc.blend, args.save_scenes / sc.blend.name)
        changed_kinds = sorted(sc.kinds & changes)
        row = {"scene": sc.name, "kinds_changed": " ".join(changed_kinds)}
        kinds_text = ", ".join(changed_kinds) or "none"
        if changed_kinds and not _identical(xml, sc.name, 1, lines, args.samples, out,
                                            args.threads):
            if args.reference_samples:
                ref_path = out / f"{sc.name}-reference.exr"
                runner.render(runner.RenderJob(xml, ref_path, args.reference_samples, 7919,
                                               binary=base, extra_integrator=MODES["full"]))
                ref = compare.read_rgb(ref_path)
                runs = run_lines(xml, sc.name, "full", lines, ref,
                                 args.seeds, args.samples, out, threads=args.threads,
                                 clock=render_time)
            else:
                runs, ref = pair_runs(xml, sc.name, lines, args.seeds, args.samples, out,
                                      args.threads)
            eff = {k: r.efficiencies() for k, r in runs.items()}
            ratio = compare.paired_ratio_ci(eff[pr_name], eff[base_name])
            rel = {k: compare.mean_ci(r.errors) for k, r in runs.items()}
            t = {k: sum(r.times) / len(r.times) for k, r in runs.items()}
            seed1 = {k: compare.read_rgb(kept_exr(out, sc.name, "full", k)) for k in lines}
            if args.render_test_samples:
                seed1_rt = {}
                for k, line in lines.items():
                    exr = out / f"{sc.name}-render-test-{_file_label(k)}.exr"
                    runner.render(runner.RenderJob(xml, exr, args.render_test_samples, 1,
                                                   binary=line.binary, threads=args.threads,
                                                   extra_integrator=MODES["full"]))
                    seed1_rt[k] = compare.read_rgb(exr)
                changed = compare.render_test_fraction(seed1_rt[base_name], seed1_rt[pr_name])
            else:
                changed = compare.render_test_fraction(seed1[base_name], seed1[pr_name])
            pr_samples, png = _equal_time_picture(xml, sc.name, lines, ref, seed1[base_name],
                                                  args.samples, t, out, args.threads)
            row.update(relmse_main=rel[base_name][0], relmse_pr=rel[pr_name][0],
                       time_main=t[base_name], time_pr=t[pr_name], ratio=ratio[0],
                       ratio_ci=ratio[1], render_test_changed=changed,
                       equal_time_samples=pr_samples)
            text = [kinds_text, "—", f"{rel[base_name][0]:.4f} ± {rel[base_name][1]:.4f}",
                    f"{rel[pr_name][0]:.4f} ± {rel[pr_name][1]:.4f}",
                    f"{t[base_name]:.2f}", f"{t[pr_name]:.2f}",
                    f"{ratio[0]:.2f} ± {ratio[1]:.2f}", f"{100 * changed:.1f} %",
                    f"{png.name} ({args.samples} / {pr_samples} spp)"]
        else:
            same = sum(_identical(xml, sc.name, seed, lines, args.samples, out, args.threads)
                       for seed in range(1, args.seeds + 1))
            if not changed_kinds:
                failures += same != args.seeds
            row.update(identical=same, seeds=args.seeds)
            flag = "" if same == args.seeds or changed_kinds else " **no**"
            text = [kinds_text, f"{same} of {args.seeds}{flag}", "", "", "", "", "", "", ""]
        rows.append(row)
        md.append("| " + " | ".join([sc.name, *text]) + " |")
        print(md[-1], flush=True)
    threads = "all cores" if args.threads == 0 else f"{args.threads} render thread(s)"
    error = (f"relMSE against {args.reference_samples} spp of {base_name}; ± is a 95 % interval "
             f"over seeds (paired for the ratio)" if args.reference_samples else
             f"relMSE from the {args.seeds // 2} pairs of seeds (pair_runs(): no reference); ± "
             f"is a 95 % interval over the pairs (paired for the ratio)")
    rt = args.render_test_samples or args.samples
    header = (f"{args.seeds} seeds, {args.samples} spp, {args.width}x{args.height} (a .blend: "
              f"the largest part of its resolution that fits), full paths, clamping off, "
              f"{threads}, Cycles' render time; {error}; render-test pixels at seed 1, {rt} "
              f"spp.\n\n")
    write_text_atomic(out / "table.md", header + "\n".join(md) + "\n")
    write_csv(out / "table.csv", rows, fields=["scene", "kinds_changed", "identical", "seeds",
                                               "relmse_main", "relmse_pr", "time_main",
                                               "time_pr", "ratio", "ratio_ci",
                                               "render_test_changed", "equal_time_samples"])
    return 1 if failures else 0


if __name__ == "__main__":
    try:
        sys.exit(main(sys.argv[1:]))
    except (BenchError, runner.RenderError, upstream_xml.ConvertError) as e:
        print(f"upstream_suite: error: {e}", file=sys.stderr)
        sys.exit(1)
