"""A/B rendering of the light tree variants on one exported scene (no `bpy`).

For each variant assignment (one socket set to one value, the others at their defaults; the
all-default assignment, upstream's tree, is what the ratios are against) and each of K seeds, render with the patched binary;
render one high-sample reference at the defaults (all variants are unbiased, so they share it),
cached by a hash of the scene, binary and settings; measure relMSE and RMSE against it and the
render time the binary prints. A toggle that cannot change the scene (variants.can_change) is
not rendered: it is listed with the reason. A toggle whose seed-0 render is bit-identical to the
default's is not rendered further: it is listed (`ABResult.same_pixels`), not measured. The
light-tree-off baseline (baselines.TREE_OFF) is rendered beside them, same binary, samples and
seeds, and every row gets its efficiency ratio against it.

Error model for the ratios: Monte Carlo error (relMSE) falls as 1/time, so relMSE × time is a
variant's constant and efficiency = 1 / (relMSE × time). The equal-time error ratio (variant's
relMSE at the default's time over the default's) and the equal-error time ratio (time the
variant needs for the default's relMSE over the default's time) both follow from it, as does
the efficiency ratio against light tree off (the variant's efficiency over tree off's).
"""
from __future__ import annotations

import hashlib
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable, Optional

import numpy as np

from . import baselines, compare, runner, variants

REFERENCE_SEED = 1_000_003   # not among the seeds 0..K-1 of the measured renders


@dataclass
class Skipped:
    socket: str
    value: str
    reason: str


@dataclass
class VariantResult:
    label: str
    assignment: dict[str, str]            # variant sockets (the patch series')
    integrator: dict[str, object] = field(default_factory=dict)  # upstream sockets (a baseline)
    key: str = ""                         # file-name stem; variants.label(assignment) if empty
    files: list[Path] = field(default_factory=list)
    render_times: list[float] = field(default_factory=list)
    relmse: list[float] = field(default_factory=list)
    rmse: list[float] = field(default_factory=list)

    @property
    def time(self) -> float:
        return float(np.mean(self.render_times))

    @property
    def efficiency(self) -> float:
        e = float(np.mean(self.relmse))
        return 1.0 / (e * self.time) if e > 0 and self.time > 0 else math.inf


@dataclass
class ABJob:
    scene: Path                           # exported Cycles XML
    out: Path
    light_kinds: set[str]
    requested: dict[str, list[str]]       # socket → values to try
    samples: int = 16
    seeds: int = 4
    reference_samples: int = 512
    binary: Path = field(default_factory=runner.default_binary)
    threads: int = 0


@dataclass
class ABResult:
    job: ABJob
    reference: Path
    variants: list[VariantResult]         # the defaults first, then those that differ from it
    skipped: list[Skipped]
    identical: list[str]                  # labels whose seed-0 image equals the default's
    tree_off: VariantResult               # baselines.TREE_OFF
    # Variants whose seed-0 image equals the default's: rendered once, left out of the rest.
    same_pixels: list[VariantResult] = field(default_factory=list)

    @property
    def rendered(self) -> list[VariantResult]:
        """Every row, in the report's order: the defaults, light tree off, the variants."""
        return [self.variants[0], self.tree_off, *self.variants[1:]]


def plan(requested: dict[str, list[str]], kinds: set[str]) -> tuple[list[dict[str, str]],
                                                                  list[Skipped]]:
    """The assignments to render (baseline first) and the toggles left out, with why."""
    assignments: list[dict[str, str]] = [{}]
    skipped: list[Skipped] = []
    for socket, values in requested.items():
        variants.check(socket, [])   # an unknown socket is an error
        spec = variants.SOCKETS[socket]
        for value in values:
            if value == spec.default:
                continue
            if value not in spec.values:
                # The binary offers it (the add-on asks the binary), but variants.SOCKETS does
                # not describe it yet: which lights it acts on is unknown, and the runner
                # refuses values the table lacks.
                skipped.append(Skipped(socket, value, f"variants.SOCKETS does not list "
                                                      f"{socket}={value} yet"))
                continue
            if not variants.can_change(socket, kinds, value):
                acted_on = ", ".join(sorted(spec.classes.get(value, {})))
                skipped.append(Skipped(socket, value,
                                       f"the scene has no light {socket}={value} acts on ({acted_on}); "
                                       f"its lights: {', '.join(sorted(kinds)) or 'none'}"))
                continue
            assignments.append({socket: value})
    return assignments, skipped


def reference_path(job: ABJob) -> Path:
    binary = runner.check_binary(job.binary)
    key = hashlib.sha256(job.scene.read_bytes() + binary.read_bytes()
                         + f"{job.reference_samples} {runner.UNCLAMPED}".encode()).hexdigest()[:12]
    return job.out / f"reference-{key}.exr"


def run(job: ABJob, progress: Optional[Callable[[str], None]] = None,
        cancel: Optional[Callable[[], bool]] = None) -> ABResult:
    say = progress or (lambda text: None)
    if job.samples < 1 or job.seeds < 1 or job.reference_samples < 1:
        raise ValueError("samples, seeds and reference samples must be at least 1")
    runner.check_binary(job.binary)
    assignments, skipped = plan(job.requested, job.light_kinds)
    ref = reference_path(job)
    if not ref.exists():
        say(f"reference: {job.reference_samples} spp (cached as {ref.name})")
        runner.render(runner.RenderJob(job.scene, ref, job.reference_samples, REFERENCE_SEED,
                                       binary=job.binary, threads=job.threads,
                                       extra_integrator=runner.UNCLAMPED), cancel=cancel)
    reference = compare.read_rgb(ref)
    results = [VariantResult(_label(a), a) for a in assignments]
    base_line = baselines.TREE_OFF
    tree_off = VariantResult(base_line.label, {}, base_line.integrator, base_line.key)
    # Seeds in the outer loop: every variant sees the same machine state, and a cancelled run
    # still has all variants for the seeds it finished.
    same: list[VariantResult] = []
    for seed in range(job.seeds):
        for res in [results[0], tree_off, *results[1:]]:
            out = job.out / f"{res.key or variants.label(res.assignment)}_seed{seed}.exr"
            say(f"{res.label}: seed {seed + 1}/{job.seeds}, {job.samples} spp")
            r = runner.render(runner.RenderJob(job.scene, out, job.samples, seed, res.assignment,
                                               binary=job.binary, threads=job.threads,
                                               extra_integrator={**runner.UNCLAMPED,
                                                                 **res.integrator}),
                              cancel=cancel)
            img = compare.read_rgb(out)
            res.files.append(out)
            res.render_times.append(r.render_time if r.render_time is not None else r.wall_time)
            res.relmse.append(compare.relmse(img, reference))
            res.rmse.append(compare.rmse(img, reference))
        if seed == 0:
            # A variant with the default's pixels at seed 0 took the same samples: it does not
            # change this scene, and its further seeds would only repeat the default's.
            base = compare.read_rgb(results[0].files[0])
            same = [r for r in results[1:]
                    if compare.bit_identical(compare.read_rgb(r.files[0]), base)]
            off_same = compare.bit_identical(compare.read_rgb(tree_off.files[0]), base)
            results = [r for r in results if all(r is not x for x in same)]
    identical = [tree_off.label] * off_same + [r.label for r in same]
    return ABResult(job, ref, results, skipped, identical, tree_off, same)


def _label(assignment: dict[str, str]) -> str:
    """'default', or the socket that differs from it: short enough for a picture's title."""
    return ", ".join(f"{k}={v}" for k, v in assignment.items()) or "default"


def ratios(result: VariantResult, baseline: VariantResult) -> tuple[float, float]:
    """(equal-time relMSE ratio, equal-error time ratio) of `result` against `baseline`; under
    relMSE ∝ 1/time both are the baseline's efficiency over the variant's."""
    r = baseline.efficiency / result.efficiency if result.efficiency else math.inf
    return r, r


def efficiency_ratio(result: VariantResult, against: VariantResult) -> float:
    """How many times as efficient `result` is as `against` (above 1: better); under
    relMSE ∝ 1/time, the inverse of its equal-time relMSE ratio against it."""
    return result.efficiency / against.efficiency if against.efficiency else math.inf


def efficiency_ratio_ci(result: VariantResult, against: VariantResult) -> tuple[float, float,
                                                                                float]:
    """efficiency_ratio() and its 95 % interval (lo, hi) over the seeds, paired (seed i of both
    rows): the delta method on the means of both rows' relMSE and render time
    (compare.paired_product_ratio_ci), taken on the log of the ratio, so that the bounds stay
    positive and the interval of the inverse ratio is the inverse interval."""
    ratio = efficiency_ratio(result, against)
    if not against.efficiency or not math.isfinite(result.efficiency):
        return ratio, math.nan, math.nan
    _, half = compare.paired_product_ratio_ci([against.relmse, against.render_times],
                                              [result.relmse, result.render_times])
    # paired_product_ratio_ci's half-width is 1.96 · ratio · (standard error of log ratio).
    z_se = half / ratio
    return ratio, ratio * math.exp(-z_se), ratio * math.exp(z_se)
