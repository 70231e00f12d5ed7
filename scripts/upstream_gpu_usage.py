#!/usr/bin/env python3
"""The GPU compilers' own resource usage of each kernel, as scripts/upstream_gpu.sh logs it.

    python scripts/upstream_gpu_usage.py tsv LOG...
        One tab-separated line per kernel of each log: target, kernel, registers (CUDA: those
        ptxas uses; HIP: VGPRs), SGPRs (HIP), stack (CUDA: the stack frame in bytes; HIP: the
        scratch size in bytes per lane), spills (CUDA: bytes stored / loaded; HIP: VGPRs /
        SGPRs spilled), occupancy (HIP: waves per SIMD). A log is told apart by its lines:
        `ptxas -v` (nvcc --ptxas-options=-v) or clang's -Rpass-analysis=kernel-resource-usage.
    python scripts/upstream_gpu_usage.py table BEFORE.tsv AFTER.tsv [KERNEL,...]
        A Markdown table of the kernels named (a name matches every kernel that contains it;
        default: integrator_shade_surface, integrator_shade_volume, integrator_shade_light,
        integrator_shade_background, integrator_intersect_closest) and of every other kernel
        whose numbers differ, before and after.

Exit 1 with one line if a log holds no kernel or a table's file is not such a TSV.
"""
from __future__ import annotations

import re
import sys
from dataclasses import dataclass
from pathlib import Path

FIELDS = ["target", "kernel", "registers", "sgprs", "stack", "spills", "occupancy"]
DEFAULT_KERNELS = ["integrator_shade_surface", "integrator_shade_volume",
                   "integrator_shade_light", "integrator_shade_background",
                   "integrator_intersect_closest"]


class UsageError(Exception):
    """A one-line reason."""


@dataclass
class Usage:
    target: str
    kernel: str
    registers: str = ""
    sgprs: str = ""
    stack: str = ""
    spills: str = ""
    occupancy: str = ""

    def row(self) -> list[str]:
        return [getattr(self, f) for f in FIELDS]


_PTX_ENTRY = re.compile(r"Compiling entry function '([^']+)' for '([^']+)'")
_PTX_PROPS = re.compile(r"Function properties for (\S+)")
_PTX_STACK = re.compile(r"(\d+) bytes stack frame, (\d+) bytes spill stores, (\d+) bytes spill loads")
_PTX_REGS = re.compile(r"Used (\d+) registers")
_HIP = re.compile(r"remark:\s+(Function Name|SGPRs|VGPRs|AGPRs|ScratchSize \[bytes/lane\]|"
                  r"Occupancy \[waves/SIMD\]|SGPRs Spill|VGPRs Spill|LDS Size \[bytes/block\]): "
                  r"(\S+)")


def parse_ptxas(text: str) -> list[Usage]:
    """Kernels of `ptxas -v` output: each entry function with its registers and stack frame."""
    found: dict[str, Usage] = {}
    current = props = None
    for line in text.splitlines():
        m = _PTX_ENTRY.search(line)
        if m:
            current = found.setdefault(m.group(1), Usage(m.group(2), m.group(1)))
            continue
        m = _PTX_PROPS.search(line)
        if m:
            props = found.get(m.group(1))
            continue
        m = _PTX_STACK.search(line)
        if m and props is not None:
            props.stack = m.group(1)
            props.spills = f"{m.group(2)} / {m.group(3)}"
            props = None
            continue
        m = _PTX_REGS.search(line)
        if m and current is not None:
            current.registers = m.group(1)
            current = None
    return list(found.values())


def parse_hip(text: str, target: str) -> list[Usage]:
    """Kernels of clang's -Rpass-analysis=kernel-resource-usage remarks."""
    found: list[Usage] = []
    spills: list[dict[str, str]] = []
    for line in text.splitlines():
        m = _HIP.search(line)
        if not m:
            continue
        key, value = m.groups()
        if key == "Function Name":
            found.append(Usage(target, value))
            spills.append({})
        elif not found:
            continue
        elif key == "VGPRs":
            found[-1].registers = value
        elif key == "SGPRs":
            found[-1].sgprs = value
        elif key.startswith("ScratchSize"):
            found[-1].stack = value
        elif key.startswith("Occupancy"):
            found[-1].occupancy = value
        elif key.endswith("Spill"):
            spills[-1][key] = value
    for u, spilled in zip(found, spills):
        u.spills = f"{spilled.get('VGPRs Spill', '?')} / {spilled.get('SGPRs Spill', '?')}"
    return found


def parse_log(path: Path) -> list[Usage]:
    text = path.read_text(errors="replace")
    if "ptxas info" in text:
        usages = parse_ptxas(text)
    else:
        m = re.search(r"(gfx[0-9a-f]+)", path.name)
        usages = parse_hip(text, m.group(1) if m else "amdgcn")
    usages = [u for u in usages if u.kernel.startswith("kernel_")] or usages
    if not usages:
        raise UsageError(f"{path}: no kernel resource usage (neither ptxas -v lines nor "
                         f"kernel-resource-usage remarks)")
    return usages


def read_tsv(path: Path) -> dict[tuple[str, str], Usage]:
    try:
        lines = path.read_text().splitlines()
    except OSError as e:
        raise UsageError(f"{path}: {e.strerror}") from None
    if not lines or lines[0].split("\t") != FIELDS:
        raise UsageError(f"{path}: not a resource-usage TSV (its header must be: "
                         f"{' '.join(FIELDS)})")
    rows = {}
    for line in lines[1:]:
        cells = line.split("\t")
        if len(cells) != len(FIELDS):
            raise UsageError(f"{path}: a line of {len(cells)} cells, not {len(FIELDS)}: {line}")
        u = Usage(*cells)
        rows[(u.target, u.kernel)] = u
    return rows


def table(before: dict, after: dict, names: list[str]) -> list[str]:
    def shown(u: Usage) -> str:
        parts = [f"{u.registers} regs"]
        if u.sgprs:
            parts.append(f"{u.sgprs} SGPRs")
        parts.append(f"{u.stack} B {'scratch/lane' if u.sgprs else 'stack'}")
        parts.append(f"spills {u.spills}")
        return ", ".join(parts)

    out = ["| target | kernel | before | after |", "|---|---|---|---|"]
    for key in sorted(set(before) | set(after)):
        b, a = before.get(key), after.get(key)
        named = any(n in key[1] for n in names)
        differs = b is None or a is None or b.row()[2:] != a.row()[2:]
        if not (named or differs):
            continue
        cells = [shown(u) if u else "—" for u in (b, a)]
        if differs and b and a:
            cells[1] = f"**{cells[1]}**"
        out.append(f"| {key[0]} | {key[1].removeprefix('kernel_gpu_')} | {cells[0]} | "
                   f"{cells[1]} |")
    return out


def main(argv: list[str]) -> int:
    if argv in (["-h"], ["--help"]):
        print(__doc__.strip())
        return 0
    if argv[:1] == ["tsv"] and len(argv) > 1:
        print("\t".join(FIELDS))
        for log in argv[1:]:
            for u in parse_log(Path(log)):
                print("\t".join(u.row()))
        return 0
    if argv[:1] == ["table"] and len(argv) in (3, 4):
        names = argv[3].split(",") if len(argv) == 4 else DEFAULT_KERNELS
        print("\n".join(table(read_tsv(Path(argv[1])), read_tsv(Path(argv[2])), names)))
        return 0
    raise UsageError("usage: upstream_gpu_usage.py tsv LOG... | table BEFORE.tsv AFTER.tsv "
                     "[KERNEL,...]")


if __name__ == "__main__":
    try:
        sys.exit(main(sys.argv[1:]))
    except UsageError as e:
        print(f"upstream_gpu_usage: error: {e}", file=sys.stderr)
        sys.exit(1)
