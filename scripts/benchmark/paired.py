"""Equal-sample lines of one scene rendered seed by seed against a cached reference, the part
`bench_exact.py` and `bench_selection.py` share: the scene's XML (built-in or an exported
.blend), the reference (the unpatched control, which the patched defaults reproduce bit for
bit, so references stay valid while the series changes), each line's per-seed relMSE, render
time and 32×32 region errors, in alternating order so that drift on a shared machine falls on
every line alike, and the regions where one line is worse than another beyond their interval.
"""
from __future__ import annotations

import hashlib
import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from light_tree_ab import compare, runner
from scenes import builtin_scenes

from . import BenchError

# Integrator overrides per mode, clamping off in both (runner.UNCLAMPED).
MODES = {"direct": {"max_bounce": 0, **runner.UNCLAMPED}, "full": dict(runner.UNCLAMPED)}
REGION = 32


@dataclass(frozen=True)
class Line:
    """What one line renders: variant sockets, upstream Integrator sockets, and the binary."""
    sockets: dict[str, str]
    integrator: dict[str, object]
    binary: Path


@dataclass
class Runs:
    """One line's per-seed results (seed order)."""
    errors: list[float] = field(default_factory=list)
    times: list[float] = field(default_factory=list)
    regions: list[np.ndarray] = field(default_factory=list)
    first: np.ndarray | None = None     # seed 1's image, for the side-by-side

    def efficiencies(self) -> list[float]:
        """Per seed, 1 / (relMSE × render time): equal-time efficiency."""
        return [1.0 / (e * t) for e, t in zip(self.errors, self.times)]


def add_arguments(ap, reference_samples: int) -> None:
    """The arguments every equal-sample benchmark takes: modes, seeds, samples, reference
    samples, size, output folder and reference cache."""
    ap.add_argument("--modes", default="direct,full")
    ap.add_argument("--seeds", type=int, default=8)
    ap.add_argument("--samples", type=int, default=16)
    ap.add_argument("--reference-samples", type=int, default=reference_samples)
    ap.add_argument("--width", type=int, default=160)
    ap.add_argument("--height", type=int, default=128)
    ap.add_argument("--out", type=Path, default=None)
    ap.add_argument("--cache", type=Path, default=runner.REPO_ROOT / "results" / "references",
                    help="reference cache folder")


def checked_arguments(args) -> tuple[list[str], list[str]]:
    """The scenes (`--scenes`) and modes of an equal-sample benchmark's arguments, checked, and
    at least two seeds (for the intervals); a BenchError names what is wrong."""
    scenes = args.scenes.split(",")
    check_scenes(scenes)
    modes = args.modes.split(",")
    check_modes(modes)
    if args.seeds < 2:
        raise BenchError("--seeds must be at least 2 (confidence intervals)")
    return scenes, modes


def run_description(args) -> str:
    """The start of a table's header: seeds, samples, size, threads, reference samples."""
    return (f"{args.seeds} seeds, {args.samples} spp, {args.width}x{args.height}, one render "
            f"thread, reference {args.reference_samples} spp")


def output_folder(args, name: str) -> Path:
    """--out, or results/NAME/<UTC date>; made, with the reference cache."""
    from datetime import datetime, timezone
    stamp = datetime.now(timezone.utc).strftime("%Y-%m-%d")
    out = args.out or runner.REPO_ROOT / "results" / name / stamp
    out.mkdir(parents=True, exist_ok=True)
    args.cache.mkdir(parents=True, exist_ok=True)
    return out


def check_scenes(tokens: list[str]) -> None:
    for s in tokens:
        if not (s in builtin_scenes.SCENES or (s.endswith(".blend") and Path(s).is_file())):
            raise BenchError(f"unknown scene '{s}'; allowed: "
                             f"{', '.join(sorted(builtin_scenes.SCENES))} or an existing .blend "
                             f"file")


def check_modes(modes: list[str]) -> None:
    for m in modes:
        if m not in MODES:
            raise BenchError(f"unknown mode '{m}'; allowed: {', '.join(MODES)}")


def scene_xml(token: str, folder: Path, width: int, height: int) -> tuple[str, Path]:
    """(name, XML path) of a built-in scene or a .blend exported through the add-on's exporter,
    as the benchmark suite exports it."""
    if token.endswith(".blend"):
        from . import suite
        try:
            return Path(token).name, suite.prepare_scene(token, folder / "scenes", width,
                                                         height).xml
        except BenchError as e:
            raise runner.RenderError(str(e)) from None
    return token, builtin_scenes.write_scene(token, folder / f"{token}.xml", width, height)


def reference(xml: Path, scene: str, mode: str, samples: int, cache: Path,
              ref_binary: Path) -> np.ndarray:
    """The cached reference of `scene` in `mode`, keyed by the XML, the binary and the settings."""
    extra = MODES[mode]
    key = hashlib.sha256(xml.read_bytes() + ref_binary.read_bytes() + repr(
        (extra, samples)).encode()).hexdigest()[:16]
    path = cache / f"{scene}-{mode}-{key}.exr"
    if not path.exists():
        print(f"{scene}/{mode}: reference {samples} spp", flush=True)
        runner.render(runner.RenderJob(xml, path, samples, 7919, binary=ref_binary,
                                       extra_integrator=extra))
    return compare.read_rgb(path)


def region_errors(img: np.ndarray, ref: np.ndarray) -> np.ndarray:
    """Per-region relMSE on a grid of REGION×REGION blocks (partial blocks dropped)."""
    err = compare.relative_error_map(img, ref)
    h, w = (err.shape[0] // REGION) * REGION, (err.shape[1] // REGION) * REGION
    return err[:h, :w].reshape(h // REGION, REGION, w // REGION, REGION).mean(axis=(1, 3))


def regions_worse(cand: list[np.ndarray], base: list[np.ndarray]) -> np.ndarray:
    """The regions (per-seed region_errors() of two lines, same seeds) where the candidate's
    mean exceeds the base's by more than the 95 % CI of the paired per-seed difference."""
    diff = np.stack(cand) - np.stack(base)
    half = 1.96 * diff.std(axis=0, ddof=1) / math.sqrt(len(cand))
    return diff.mean(axis=0) > half


def kept_exr(out: Path, scene: str, mode: str, name: str, seed: int = 0) -> Path:
    """The EXR run_lines() renders a line's seed index `seed` to in `out`; it keeps index 0
    (seed 1) and deletes the others."""
    return out / f"{scene}-{mode}-{name}-{seed}.exr"


def run_lines(xml: Path, scene: str, mode: str, lines: dict[str, Line], ref: np.ndarray,
              seeds: int, samples: int, out: Path, skip=None, threads: int = 0,
              clock=lambda result: result.render_time) -> dict[str, Runs]:
    """Render every line at `samples` for seeds 1..`seeds`, the order reversed on odd seeds,
    with `threads` render threads (0: all cores). Keeps seed 1's EXR of each line in `out`
    (kept_exr()). `skip(name, error)`: called when a line's render fails with a RenderError; it
    returns True to drop that line (e.g. the oracle over its emitter limit) or False to
    re-raise. `clock(RenderResult)`: a render's time (default: the
    render time the patched binary prints)."""
    runs = {name: Runs() for name in lines}
    dropped: set[str] = set()
    for seed in range(seeds):
        order = list(lines) if seed % 2 == 0 else list(lines)[::-1]
        for name in order:
            if name in dropped:
                continue
            line = lines[name]
            exr = kept_exr(out, scene, mode, name, seed)
            try:
                res = runner.render(runner.RenderJob(
                    xml, exr, samples, seed + 1, line.sockets, binary=line.binary,
                    threads=threads, extra_integrator={**MODES[mode], **line.integrator}))
            except runner.RenderError as e:
                if skip is None or not skip(name, e):
                    raise
                dropped.add(name)
                continue
            img = compare.read_rgb(exr)
            r = runs[name]
            r.errors.append(compare.relmse(img, ref))
            r.times.append(clock(res))
            r.regions.append(region_errors(img, ref))
            if r.first is None:
                r.first = img
            if seed:
                exr.unlink()
    for name in dropped:
        del runs[name]
    return runs


def scene_mode_runs(args, scenes: list[str], modes: list[str], lines: dict[str, Line],
                    out: Path, ref_binary: Path, skip=None):
    """For each scene and mode, in order: (scene name, mode, reference, run_lines() of `lines`
    at args' seeds and samples, one render thread); the scene exported into `out` at args' size,
    the reference cached in args.cache."""
    for token in scenes:
        scene, xml = scene_xml(token, out, args.width, args.height)
        for mode in modes:
            ref = reference(xml, scene, mode, args.reference_samples, args.cache, ref_binary)
            yield scene, mode, ref, run_lines(xml, scene, mode, lines, ref, args.seeds,
                                              args.samples, out, skip=skip, threads=1)
