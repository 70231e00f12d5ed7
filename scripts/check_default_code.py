#!/usr/bin/env python3
"""Compare the light tree code of the patched CPU kernel with the unpatched one's.

The series specialises the traversal at compile time: every light tree function has a template
parameter `extended`, and `light_tree_sample()` / `light_tree_pdf()` switch to the `extended`
instantiation only where the scene needs it (`kernel/light/tree.h`). So the patched build's
`extended = false` instantiations must be the unpatched functions: the same size and the same
stack frame, except that `light_tree_sample` and `light_tree_pdf` hold the switch (a flag test and
an out-of-line call, at most DISPATCH_BYTES). This prints both builds' sizes and frames of every
light tree symbol, then the other kernel functions whose size differs, and exits 1 (after
"default traversal: FAILED") where a default instantiation is not the unpatched code.

    python scripts/check_default_code.py [--build build]
    python scripts/check_default_code.py --objects UNPATCHED.o PATCHED.o

--objects compares two given kernel objects instead, e.g. blender/cycles main's
`src/kernel/device/cpu/CMakeFiles/cycles_kernel_cpu.dir/kernel_avx2.cpp.o` of a build at
upstream/BASE and one with the upstream pull requests (whose specialisation is
`has_spread_lights`).
"""
from __future__ import annotations

import argparse
import re
import subprocess
import sys
from dataclasses import dataclass
from pathlib import Path

KERNEL_OBJECT = "intern/cycles/kernel/CMakeFiles/cycles_kernel.dir/device/cpu/kernel.cpp.o"
# Light tree functions of kernel/light/tree.h (the names nm prints, demangled).
TREE_FUNCTION = re.compile(r"(?:^|\s)ccl::(light_tree_\w+|get_left_probability)<")
# The switch to the extended traversal: a load, a compare, a branch, and the call with its eight
# arguments moved into place (measured 35-108 bytes with GCC 12 -O2 -march=native).
DISPATCH_BYTES = 128
DISPATCHING = ("light_tree_sample", "light_tree_pdf")


@dataclass
class Symbol:
    size: int
    frame: int | None  # bytes reserved by the first `sub $N,%rsp`, None if none


def _symbols(obj: Path) -> dict[str, Symbol]:
    nm = subprocess.run(["nm", "-S", "-C", "--defined-only", str(obj)], capture_output=True,
                        text=True, check=True).stdout
    sizes: dict[str, int] = {}
    for line in nm.splitlines():
        parts = line.split(None, 3)
        if len(parts) == 4 and parts[2] in "tTwW":
            # Clones (.constprop, .isra) are the functions the compiler kept: key by the name.
            name = re.sub(r" \[clone [^]]*\]", "", parts[3])
            sizes[name] = sizes.get(name, 0) + int(parts[1], 16)
    frames = _frames(obj)
    return {name: Symbol(size, frames.get(name)) for name, size in sizes.items()}


def _frames(obj: Path) -> dict[str, int]:
    """The stack frame of each function: its first `sub $N,%rsp` (within its first 40 lines)."""
    out = subprocess.run(["objdump", "-d", "-C", "--no-show-raw-insn", str(obj)],
                         capture_output=True, text=True, check=True).stdout
    frames: dict[str, int] = {}
    current, lines = None, 0
    for line in out.splitlines():
        head = re.match(r"^[0-9a-f]+ <(.*)>:$", line)
        if head:
            current = re.sub(r" \[clone [^]]*\]", "", head.group(1))
            lines = 0
            continue
        if current is None or current in frames:
            continue
        lines += 1
        sub = re.search(r"sub\s+\$0x([0-9a-f]+),%rsp", line)
        if sub:
            frames[current] = int(sub.group(1), 16)
        elif lines > 40:
            current = None
    return frames


def _split(name: str) -> tuple[str, list[str], str]:
    """'ccl::f<a, b>(args)' -> ('ccl::f', ['a', 'b'], '(args)')."""
    m = re.match(r"^([^<(]*?)<([^>]*)>(.*)$", name)
    if not m:
        return name, [], ""
    return m.group(1), [a.strip() for a in m.group(2).split(",")], m.group(3)


def _default_counterpart(name: str, patched: dict[str, Symbol]) -> str | None:
    """The patched symbol of the unpatched `name`'s `extended = false` instantiation: the same
    template arguments with `false` appended (and the same parameters, plus defaulted ones)."""
    base, targs, _ = _split(name)
    for candidate in patched:
        cbase, cargs, _ = _split(candidate)
        if cbase == base and cargs == targs + ["false"]:
            return candidate
    return None


def main(argv: list[str]) -> int:
    ap = argparse.ArgumentParser(prog="check_default_code.py", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build", type=Path, default=Path(__file__).resolve().parents[1] / "build")
    ap.add_argument("--objects", type=Path, nargs=2, metavar=("UNPATCHED", "PATCHED"),
                    help="two kernel objects to compare instead of --build's")
    args = ap.parse_args(argv)
    if args.objects:
        objects = dict(zip(("unpatched", "patched"), args.objects))
    else:
        objects = {kind: args.build / kind / KERNEL_OBJECT for kind in ("unpatched", "patched")}
    for kind, obj in objects.items():
        if not obj.is_file():
            print(f"check_default_code: no {kind} kernel object {obj}; run `make build` "
                  f"(a WITH_CYCLES_NATIVE_ONLY build)", file=sys.stderr)
            return 1
    unpatched, patched = (_symbols(objects[k]) for k in ("unpatched", "patched"))

    failures: list[str] = []
    tree_functions = sorted(n for n in unpatched if TREE_FUNCTION.search(n))
    if len(tree_functions) < 5:
        print(f"check_default_code: only {len(tree_functions)} light tree symbols in "
              f"{objects['unpatched']}: is it a Cycles CPU kernel?", file=sys.stderr)
        return 1
    print(f"{'function (unpatched name)':64s} {'size':>6s} {'frame':>6s}   {'patched':>6s} "
          f"{'frame':>6s}")
    seen: set[str] = set()
    for name in tree_functions:
        u = unpatched[name]
        counterpart = _default_counterpart(name, patched) or (name if name in patched else None)
        short = name.split("(")[0].split(" ", 1)[-1]
        if counterpart is None:
            failures.append(f"{short}: no default instantiation in the patched kernel")
            print(f"{short:64s} {u.size:6d} {str(u.frame):>6s}   {'-':>6s} {'-':>6s}")
            continue
        seen.add(counterpart)
        p = patched[counterpart]
        allowed = DISPATCH_BYTES if _split(short)[0] in {f"ccl::{f}" for f in DISPATCHING} else 0
        ok = p.frame == u.frame and 0 <= p.size - u.size <= allowed
        print(f"{short:64s} {u.size:6d} {str(u.frame):>6s}   {p.size:6d} {str(p.frame):>6s}"
              f"{'' if ok else '   <- differs'}")
        if not ok:
            failures.append(f"{short}: unpatched {u.size} bytes, frame {u.frame}; patched "
                            f"{p.size} bytes, frame {p.frame} (allowed size growth {allowed})")

    print("\nPatched light tree symbols with no unpatched twin (extended instantiations, the "
          "switch's out-of-line entry points, functions the unpatched compiler inlined):")
    for name in sorted(n for n in patched if TREE_FUNCTION.search(n) and n not in seen):
        print(f"  {patched[name].size:6d} {str(patched[name].frame):>6s}  {name.split('(')[0]}")

    print("\nOther kernel functions whose size differs (inlining decisions move with the "
          "callees' sizes; not checked):")
    for name in sorted(n for n in unpatched if not TREE_FUNCTION.search(n)):
        if name in patched and patched[name].size != unpatched[name].size:
            print(f"  {unpatched[name].size:6d} -> {patched[name].size:6d}  frame "
                  f"{unpatched[name].frame} -> {patched[name].frame}  {name.split('(')[0]}")
    for name in sorted(n for n in unpatched if not TREE_FUNCTION.search(n) and n not in patched):
        print(f"  {unpatched[name].size:6d} -> inlined  {name.split('(')[0]}")

    if failures:
        print("\ndefault traversal: FAILED")
        for f in failures:
            print(f"  {f}")
        return 1
    print("\ndefault traversal: OK (every default instantiation has the unpatched stack frame and "
          f"size; light_tree_sample/light_tree_pdf up to {DISPATCH_BYTES} bytes more for the "
          "switch)")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
