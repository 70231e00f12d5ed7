#!/usr/bin/env python3
"""Check that the patched build at its defaults runs the unpatched light tree code on the
unpatched data layout, as far as a comparison of the two CPU kernel objects can tell.

1. Instructions. The series specialises the traversal at compile time: every light tree
   function has a template parameter `extended`, and `light_tree_sample()` / `light_tree_pdf()`
   switch to the `extended` instantiation only where the scene needs it (`kernel/light/tree.h`).
   For every light tree function the unpatched CPU kernel object has out of line, this compares
   its instruction stream (`objdump -d -r`) with that of the patched kernel's `extended = false`
   instantiation, instruction by instruction, after normalising what differs between two objects
   without changing what runs: branch targets become the instruction they jump to, the field a
   relocation fills in becomes the symbol it names (the patched default instantiations' names
   mapped to the unpatched ones), a constant of a `.rodata.cstN` section becomes its bytes, a
   jump table becomes the instructions its entries reach, GCC's clone numbers are dropped, and
   so are the no-ops that align branch targets. Every function must be the same, except
   `light_tree_sample` and `light_tree_pdf`, which hold the switch: GCC allocates registers and
   schedules them differently around it, so for them the check is that the patched function
   references (calls, and loads through relocations) what the unpatched one does and one entry
   point of the extended traversal besides, and it prints how many of their instructions are
   not in the unpatched stream. Default instantiations that only the patched kernel has out of
   line (the unpatched one inlines them) are listed, not compared.
2. Layout. `IntegratorStateCPU`, `KernelIntegrator`, `KernelData`, `KernelGlobalsCPU`,
   `KernelLight`, `KernelLightTreeNode` and `KernelLightTreeEmitter` of both builds, from the
   DWARF of a small file that includes the kernel headers, compiled with the flags of each
   build's kernel object and `-g -O0` (`gdb ptype /o`): the same size, every unpatched member
   (nested structs expanded, arrays of structs by their first element) at the same offset with
   the same type and size, and members the patched build adds only where the unpatched one has
   padding (a `pad` member, a hole, the tail); `KernelGlobalsCPU` may have members appended.

Not checked: the GPU kernels, the host code, and kernel functions outside the light tree.
It prints the comparison, then the other kernel functions whose size differs (inlining
decisions outside the tree move with their callees' sizes), and exits 1 after
"default build: FAILED" where a check fails.

    python scripts/check_default_code.py [--build build] [--patched patched]
    python scripts/check_default_code.py --objects UNPATCHED.o PATCHED.o

--patched names the build folder compared with build/unpatched (e.g. `oracle`, whose state and
settings differ: a negative control). --objects compares the instructions of two given kernel
objects instead (no layout check), e.g. blender/cycles main's
`src/kernel/device/cpu/CMakeFiles/cycles_kernel_cpu.dir/kernel_avx2.cpp.o` of a build at
upstream/BASE and one with the upstream pull requests (whose specialisation is
`has_spread_lights`).
"""
from __future__ import annotations

import argparse
import difflib
import re
import shlex
import shutil
import struct
import subprocess
import sys
import tempfile
from dataclasses import dataclass, field
from pathlib import Path

KERNEL_OBJECT = "intern/cycles/kernel/CMakeFiles/cycles_kernel.dir/device/cpu/kernel.cpp.o"
# Light tree functions of kernel/light/tree.h (the names objdump prints, demangled).
TREE_FUNCTION = re.compile(r"(?:^|\s)ccl::(light_tree_\w+|get_left_probability)<")
# The two functions that hold the switch to the extended traversal.
DISPATCHING = ("ccl::light_tree_sample", "ccl::light_tree_pdf")
# The structs whose layout the default build must keep: the integrator state and the kernel's
# data, and the device data of the lights and the tree the default traversal reads. The CPU
# kernel globals may have members appended (the extended traversal's arrays), after all of
# upstream's.
LAYOUT_TYPES = ("ccl::IntegratorStateCPU", "ccl::KernelIntegrator", "ccl::KernelData",
                "ccl::KernelGlobalsCPU", "ccl::KernelLight", "ccl::KernelLightTreeNode",
                "ccl::KernelLightTreeEmitter")
APPENDABLE = ("ccl::KernelGlobalsCPU",)
LAYOUT_PROBE = """\
#include "kernel/device/cpu/compat.h"
#include "kernel/device/cpu/globals.h"
#include "kernel/types.h"
#include "kernel/integrator/state.h"
CCL_NAMESPACE_BEGIN
/* Pointers to each type, so that the compiler writes their DWARF. */
KernelData *check_default_code_kernel_data;
IntegratorStateCPU *check_default_code_integrator_state;
KernelGlobalsCPU *check_default_code_kernel_globals;
KernelLight *check_default_code_light;
KernelLightTreeNode *check_default_code_node;
KernelLightTreeEmitter *check_default_code_emitter;
CCL_NAMESPACE_END
"""


# --- instructions ---------------------------------------------------------------------------

@dataclass
class Instruction:
    address: int
    text: str                       # mnemonic and operands, normalised but for branch targets
    # Addresses of intra-function branch targets: a branch's, or a jump table's entries.
    targets: list[int] = field(default_factory=list)
    relocs: list[tuple[int, str, str]] = field(default_factory=list)  # (offset, type, target)


@dataclass
class Function:
    name: str
    start: int
    section: str
    instructions: list[Instruction] = field(default_factory=list)
    size: int = 0


def _strip_clone(name: str) -> str:
    """'f(int) [clone .isra.0]' -> 'f(int) [clone .isra]': clone numbers depend on how many
    clones the object has, not on their code."""
    return re.sub(r"(\[clone [^]]*?)\.\d+\]", r"\1]", name)


class Elf:
    """The sections and symbols of an ELF64 little-endian relocatable object, enough to read the
    constants its code loads and the jump tables it indexes."""

    def __init__(self, path: Path):
        self.path = path
        self._data_relocations = None
        self.data = data = path.read_bytes()
        if data[:4] != b"\x7fELF" or data[4] != 2 or data[5] != 1:
            raise ValueError(f"{path}: not an ELF64 little-endian object")
        shoff, = struct.unpack_from("<Q", data, 0x28)
        shentsize, shnum, shstrndx = struct.unpack_from("<HHH", data, 0x3A)
        # (name, type, flags, addr, offset, size, link, info, addralign, entsize)
        self.headers = [struct.unpack_from("<IIQQQQIIQQ", data, shoff + i * shentsize)
                        for i in range(shnum)]
        self.names = [self._string(self.headers[shstrndx][4], h[0]) for h in self.headers]
        self.symbols: dict[str, list[tuple[int, int]]] = {}  # name -> [(section, value)]
        for h in self.headers:
            if h[1] != 2:  # SHT_SYMTAB
                continue
            strings = self.headers[h[6]][4]
            for k in range(h[5] // 24):
                name, _, _, shndx, value, _ = struct.unpack_from("<IBBHQQ", data, h[4] + k * 24)
                if name:
                    self.symbols.setdefault(self._string(strings, name), []).append((shndx, value))

    def data_relocations(self) -> dict[str, dict[int, tuple[str, str]]]:
        """The relocations of the object's data sections: section -> offset -> (type, value)."""
        if self._data_relocations is None:
            out = subprocess.run(["objdump", "-r", str(self.path)], capture_output=True, text=True,
                                 check=True).stdout
            self._data_relocations: dict[str, dict[int, tuple[str, str]]] = {}
            current = None
            for line in out.splitlines():
                head = re.match(r"^RELOCATION RECORDS FOR \[(.*)\]:$", line)
                if head:
                    current = self._data_relocations.setdefault(head.group(1), {})
                    continue
                entry = re.match(r"^([0-9a-f]+) (R_X86_64_\w+)\s+(.*)$", line)
                if entry and current is not None:
                    current[int(entry.group(1), 16)] = (entry.group(2), entry.group(3).strip())
        return self._data_relocations

    def _string(self, table: int, offset: int) -> str:
        end = self.data.index(b"\0", table + offset)
        return self.data[table + offset:end].decode()

    def constant(self, base: str, offset: int) -> bytes | None:
        """The constant at `offset` from `base` (a section or a symbol in one) where that
        section holds constants of one size (`.rodata.cstN`: its entry size); else None."""
        places = [(i, 0) for i, n in enumerate(self.names) if n == base] or \
            self.symbols.get(base, [])
        if len(places) != 1 or not 0 < places[0][0] < len(self.headers):
            return None
        section, value = places[0]
        h = self.headers[section]
        size, start = h[9], value + offset
        if not self.names[section].startswith(".rodata.cst") or not size or \
                not 0 <= start <= h[5] - size:
            return None
        return self.data[h[4] + start:h[4] + start + size]


_SECTION = re.compile(r"^Disassembly of section (\S+):$")
_HEAD = re.compile(r"^([0-9a-f]+) <(.*)>:$")
_INSN = re.compile(r"^\s*([0-9a-f]+):\t(.*)$")
_RELOC = re.compile(r"^\s*([0-9a-f]+): (R_X86_64_\w+)\s+(.*)$")


def _functions(obj: Path) -> dict[str, Function]:
    """Every function of the object, keyed by its demangled name without clone numbers."""
    out = subprocess.run(["objdump", "-d", "-r", "-C", "--no-show-raw-insn", str(obj)],
                         capture_output=True, text=True, check=True).stdout
    functions: dict[str, Function] = {}
    current: Function | None = None
    section = ""
    for line in out.splitlines():
        in_section = _SECTION.match(line)
        if in_section:
            section = in_section.group(1)
            continue
        head = _HEAD.match(line)
        if head:
            name = _strip_clone(head.group(2))
            current = Function(name, int(head.group(1), 16), section)
            if name in functions:  # the same name twice (e.g. two clones): keep both apart
                name = f"{name} #{sum(n.startswith(name) for n in functions)}"
            functions[name] = current
            continue
        if current is None:
            continue
        reloc = _RELOC.match(line)
        if reloc and current.instructions:
            current.instructions[-1].relocs.append(
                (int(reloc.group(1), 16), reloc.group(2), reloc.group(3).strip()))
            continue
        insn = _INSN.match(line)
        if insn:
            current.instructions.append(Instruction(int(insn.group(1), 16),
                                                    insn.group(2).strip()))
    for f in functions.values():
        if f.instructions:
            # The size up to the last instruction's address (its own length is unknown here).
            f.size = f.instructions[-1].address - f.start
    return functions


_NOP = re.compile(r"^(?:data16 |cs )*(?:nop\w*|xchg %ax,%ax)\b")


def _normalise(f: Function, elf: Elf, rename) -> list[Instruction]:
    """The instructions of `f` with addresses, relocations and names normalised (see the module
    docstring), without the no-ops that align branch targets (their length depends on the
    addresses before them); branches within `f` keep their target address in `target`, a
    target on a no-op moved to the instruction after it."""
    result = []
    for k, insn in enumerate(f.instructions):
        if _NOP.match(insn.text):
            continue
        text = re.sub(r"\s+#.*$", "", insn.text)  # objdump's comments: addresses
        text = re.sub(r"\s+", " ", text)
        end = f.instructions[k + 1].address if k + 1 < len(f.instructions) else None
        targets: list[int] = []
        if insn.relocs:
            names = []
            for offset, kind, sym in insn.relocs:
                m = re.match(r"^(.*?)([+-]0x[0-9a-f]+)?$", sym)
                base, addend = m.group(1), int(m.group(2) or "0", 16)
                value = None
                table: list[int] = []
                if kind == "R_X86_64_PC32" and end is not None:
                    # The CPU reads at S + A + (end of instruction - field offset).
                    value = elf.constant(base, addend + end - offset)
                    if value is None and base.startswith(".rodata"):
                        table = _jump_table(f, elf, base, addend + end - offset)
                if value is not None:
                    names.append(f"{kind} const:{value.hex()}")
                elif table:
                    # A jump table: its entries are compared as branch targets.
                    names.append(f"{kind} jump table of {len(table)}")
                    targets += table
                else:
                    names.append(f"{kind} {rename(_strip_clone(base))}"
                                 f"{'' if kind.endswith('PLT32') else m.group(2) or ''}")
            # The field the relocation fills in holds 0 or a placeholder target: drop it.
            text = re.sub(r"\s[0-9a-f]+ <.*>$", "", text)
            text = re.sub(r"-?0x[0-9a-f]+(?=\(%rip\))", "", text)
            text = f"{text} [{'; '.join(names)}]"
        else:
            branch = re.match(r"^(.*?)([0-9a-f]+) <(.*?)(\+0x[0-9a-f]+)?>$", text)
            if branch:
                dest = _strip_clone(branch.group(3))
                address = int(branch.group(2), 16)
                if dest == f.name and f.start <= address <= f.start + f.size:
                    targets = [address]
                    text = branch.group(1) + "<.>"
                else:
                    text = f"{branch.group(1)}<{rename(dest)}{branch.group(4) or ''}>"
        result.append(Instruction(insn.address, text.strip(), targets))
    kept = [i.address for i in result]
    for i in result:
        i.targets = [t if t in kept else next((a for a in kept if a > t), -1) for t in i.targets]
    return result


def _jump_table(f: Function, elf: Elf, section: str, start: int) -> list[int]:
    """The targets of the jump table at `start` in `section` that `f` indexes: the entries
    `.long target - table`, each a relocation against f's section whose value, less the
    entry's distance from the table, is the target; read while they land in `f`."""
    relocs = elf.data_relocations().get(section, {})
    addresses = {i.address for i in f.instructions}
    targets = []
    while True:
        entry = relocs.get(start + 4 * len(targets))
        if entry is None or entry[0] != "R_X86_64_PC32":
            break
        m = re.match(r"^(\S+?)\+0x([0-9a-f]+)$", entry[1])
        if not m or m.group(1) != f.section:
            break
        target = int(m.group(2), 16) - 4 * len(targets)
        if target not in addresses:
            break
        targets.append(target)
    return targets


def compare_streams(u: list[Instruction], p: list[Instruction]) -> tuple[bool, str]:
    """Whether the patched stream `p` is the unpatched `u`: the same instructions in the same
    order, every branch going to the same instruction."""
    sm = difflib.SequenceMatcher(None, [i.text for i in u], [i.text for i in p], autojunk=False)
    mapping: dict[int, int] = {}
    for tag, i1, i2, j1, j2 in sm.get_opcodes():
        if tag == "equal":
            mapping.update({i1 + k: j1 + k for k in range(i2 - i1)})
            continue
        what = {"replace": "changed", "delete": "removed", "insert": "inserted"}[tag]
        first = u[i1].text if i1 < len(u) else p[j1].text
        return False, (f"{max(i2 - i1, j2 - j1)} instruction(s) {what} at unpatched "
                       f"instruction {i1} ({first})")
    u_index = {insn.address: k for k, insn in enumerate(u)}
    p_index = {insn.address: k for k, insn in enumerate(p)}
    for k, insn in enumerate(u):
        if not insn.targets:
            continue
        pk = mapping[k]
        if len(insn.targets) != len(p[pk].targets):
            return False, f"branch at unpatched instruction {k} ({insn.text}): other targets"
        for ut, pt in zip(insn.targets, p[pk].targets):
            if u_index.get(ut) is None or mapping.get(u_index[ut]) != p_index.get(pt):
                return False, (f"branch at unpatched instruction {k} ({insn.text}) goes "
                               f"elsewhere")
    return True, "same"


def _references(stream: list[Instruction]) -> set[str]:
    """What a stream calls, jumps to outside itself or loads through a relocation."""
    refs = set()
    for insn in stream:
        for ref in re.findall(r"\[([^]]*)\]$", insn.text):
            refs.update(r for r in ref.split("; ") if "jump table" not in r)
        branch = re.search(r"<([^.][^>]*|[^>]{2,}.*)>$", insn.text)
        if branch and not insn.targets:
            refs.add(branch.group(1))
    return refs


def compare_dispatching(u: list[Instruction], p: list[Instruction]) -> tuple[bool, str]:
    """For the two functions that hold the switch, whose patched code GCC allocates and
    schedules differently: whether the patched one references what the unpatched one does and,
    besides, only the extended traversal's entry points; and how many instructions differ."""
    u_refs, p_refs = _references(u), _references(p)
    missing = sorted(u_refs - p_refs)
    extra = sorted(r for r in p_refs - u_refs if not re.search(r"light_tree_\w+_extended\b", r))
    entry = [r for r in p_refs - u_refs if re.search(r"light_tree_\w+_extended\b", r)]
    sm = difflib.SequenceMatcher(None, [i.text for i in u], [i.text for i in p], autojunk=False)
    same = sum(b.size for b in sm.get_matching_blocks())
    how = (f"holds the switch: {len(p) - same} of {len(p)} instructions not in the unpatched "
           f"stream, calls {len(entry)} entry point(s) more")
    if missing or extra or len(entry) != 1:
        return False, (how + f"; references missing: {missing[:3]}, extra: {extra[:3]}")
    return True, how


def _split(name: str) -> tuple[str, list[str], str]:
    """'ccl::f<a, b>(args)' -> ('ccl::f', ['a', 'b'], '(args)')."""
    m = re.match(r"^([^<(]*?)<([^>]*)>(.*)$", name)
    if not m:
        return name, [], ""
    return m.group(1), [a.strip() for a in m.group(2).split(",")], m.group(3)


def _default_counterpart(name: str, patched: dict[str, Function]) -> str | None:
    """The patched function of the unpatched `name`'s `extended = false` instantiation: the
    same template arguments with `false` appended, and the same parameters and clone."""
    if name in patched:
        return name
    base, targs, rest = _split(name)
    for candidate in patched:
        cbase, cargs, crest = _split(candidate)
        if cbase == base and cargs == targs + ["false"] and crest == rest:
            return candidate
    return None


def check_instructions(unpatched_obj: Path, patched_obj: Path, failures: list[str]) -> None:
    unpatched, patched = _functions(unpatched_obj), _functions(patched_obj)
    u_elf, p_elf = Elf(unpatched_obj), Elf(patched_obj)
    tree = sorted(n for n in unpatched if TREE_FUNCTION.search(n))
    if len(tree) < 5:
        raise SystemExit(f"check_default_code: only {len(tree)} light tree functions in "
                         f"{unpatched_obj}: is it a Cycles CPU kernel?")
    # Names in the patched object's calls and branches: its default instantiations under the
    # unpatched names.
    counterparts = {}
    for name in unpatched:
        c = _default_counterpart(name, patched)
        if c is not None:
            counterparts[c] = name
    # The same for the names relocations print (demangled, without a clone's bracket).
    for c, name in list(counterparts.items()):
        counterparts.setdefault(re.sub(r" \[clone [^]]*\]$", "", c),
                                re.sub(r" \[clone [^]]*\]$", "", name))

    def rename(sym: str) -> str:
        return counterparts.get(sym, sym)

    print(f"{'light tree function (unpatched name)':64s} {'instructions':>12s} "
          f"{'patched':>8s}   result")
    seen = set()
    for name in tree:
        short = _strip_clone(name.split("(")[0]) + (" [cold]" if ".cold]" in name else "")
        u = unpatched[name]
        c = _default_counterpart(name, patched)
        if c is None:
            failures.append(f"{short}: no default instantiation in the patched kernel")
            print(f"{short:64s} {len(u.instructions):12d} {'-':>8s}   missing")
            continue
        seen.add(c)
        p = patched[c]
        us = _normalise(u, u_elf, lambda s: s)
        ps = _normalise(p, p_elf, rename)
        dispatching = _split(name)[0].split(" ")[-1] in DISPATCHING
        ok, how = (compare_dispatching if dispatching else compare_streams)(us, ps)
        print(f"{short:64s} {len(us):12d} {len(ps):8d}   {how if ok else 'DIFFERS: ' + how}")
        if not ok:
            failures.append(f"{short}: {how}")
    unseen = sorted(n for n in patched if TREE_FUNCTION.search(n) and n not in seen)
    default = [n for n in unseen if _split(n)[1][-1:] == ["false"] and "_extended<" not in n]
    print("\nDefault light tree functions out of line in the patched kernel only (the unpatched "
          "one inlines them; not compared):")
    for name in default:
        print(f"  {len(patched[name].instructions):6d} instructions  {name.split('(')[0]}")
    print("\nThe extended traversal's functions and entry points (no unpatched twin):")
    for name in unseen:
        if name not in default:
            print(f"  {len(patched[name].instructions):6d} instructions  {name.split('(')[0]}")
    print("\nOther kernel functions whose size differs (inlining decisions move with the "
          "callees' sizes; not checked):")
    for name in sorted(n for n in unpatched if not TREE_FUNCTION.search(n)):
        if name in patched and patched[name].size != unpatched[name].size:
            print(f"  {unpatched[name].size:6d} -> {patched[name].size:6d} bytes  "
                  f"{name.split('(')[0]}")
    for name in sorted(n for n in unpatched if not TREE_FUNCTION.search(n) and n not in patched):
        print(f"  {unpatched[name].size:6d} -> inlined  {name.split('(')[0]}")


# --- layout ---------------------------------------------------------------------------------

@dataclass(frozen=True)
class Member:
    path: str       # e.g. 'path.mis_origin_n.x'
    type: str
    offset: int
    size: int


# `/* offset | size */ declaration`; a union's members have no offset (the union's).
_MEMBER = re.compile(r"^/\*\s*(?:(\d+)(?::\s*\d+)?\s*\|)?\s*(\d+)\s*\*/\s*(.*)$")


def parse_ptype(text: str) -> tuple[int, list[Member]]:
    """The total size and the leaf members (absolute offsets) of `ptype /o` output."""
    members: list[Member] = []
    # Open aggregates: (offset, size, type, index of their first member in `members`).
    stack: list[tuple[int, int, str, int]] = []
    total = None
    for raw in text.splitlines():
        line = raw.strip()
        m = _MEMBER.match(line)
        if m:
            offset = int(m.group(1)) if m.group(1) is not None else stack[-1][0]
            size, decl = int(m.group(2)), m.group(3)
            if decl.endswith("{"):
                stack.append((offset, size, decl[:-1].strip(), len(members)))
            else:
                decl = decl.rstrip(";")
                name = re.split(r"\s+|\*", decl)[-1]
                members.append(Member(name, decl[:len(decl) - len(name)].strip(), offset, size))
            continue
        closing = re.match(r"^}\s*([\w\[\]]*);?$", line)
        if closing and stack:
            offset, size, kind, first = stack.pop()
            name = closing.group(1)
            if not stack:
                total = size if total is None else total
                continue
            # Prefix the members of this aggregate with its name; the aggregate itself is a
            # member too (an array of structs lists its first element's members).
            members[first:] = [Member(f"{name}.{x.path}" if name else x.path, x.type, x.offset,
                                      x.size) for x in members[first:]]
            if name:
                members.insert(first, Member(name, f"{AGGREGATE}{kind}", offset, size))
            continue
        size_line = re.match(r"^/\* total size \(bytes\):\s*(\d+) \*/$", line)
        if size_line and len(stack) == 1:
            total = int(size_line.group(1))
        head = re.match(r"^(?:/\* offset\s*\|\s*size \*/\s*)?type = (.*)\{$", line)
        if head:
            stack.append((0, 0, head.group(1).strip(), 0))
    if total is None:
        raise ValueError("no total size in ptype output")
    return total, members


# The type of a member that is a struct gdb printed in place (its members follow it).
AGGREGATE = "aggregate "


def _is_pad(member: Member) -> bool:
    return re.search(r"(^|\.)pad\w*(\[\d+\])?$", member.path) is not None


def compare_layout(u_total: int, u_members: list[Member], p_total: int,
                   p_members: list[Member], appendable: bool = False) -> list[str]:
    """What differs between the unpatched and the patched layout, beyond members the patched
    build puts where the unpatched one has padding (or, `appendable`, after its end)."""
    problems = []
    if u_total != p_total and not (appendable and p_total > u_total):
        problems.append(f"size {u_total} -> {p_total} bytes")
    patched = {m.path: m for m in p_members}
    used = []
    for m in u_members:
        if _is_pad(m):
            continue
        if not m.type.startswith(AGGREGATE):
            used.append((m.offset, m.offset + m.size))
        q = patched.get(m.path)
        if q is None:
            problems.append(f"{m.path} ({m.type}, offset {m.offset}) is missing")
        elif (q.offset, q.size, q.type) != (m.offset, m.size, m.type):
            problems.append(f"{m.path}: {m.type} at {m.offset} ({m.size} bytes) -> {q.type} at "
                            f"{q.offset} ({q.size} bytes)")
    unpatched_paths = {m.path for m in u_members}
    for q in p_members:
        if q.path in unpatched_paths or q.type.startswith(AGGREGATE):
            continue
        overlaps = [r for r in used if r[0] < q.offset + q.size and q.offset < r[1]]
        if overlaps or (q.offset + q.size > u_total and not (appendable and q.offset >= u_total)):
            problems.append(f"{q.path} ({q.type}, {q.size} bytes at {q.offset}) is added where "
                            f"the unpatched layout has no padding")
    return problems


def _probe_command(build: Path, source: Path, output: Path) -> list[str]:
    """The compile command of the build's kernel object, for `source` with -g -O0."""
    out = subprocess.run(["ninja", "-C", str(build), "-t", "commands", KERNEL_OBJECT],
                         capture_output=True, text=True, check=True).stdout.strip().splitlines()
    if not out:
        raise RuntimeError(f"ninja has no command for {KERNEL_OBJECT} in {build}")
    args = shlex.split(out[-1])
    if "ccache" in Path(args[0]).name:
        args = args[1:]
    cmd, skip = [], False
    for a in args:
        if skip:
            skip = False
            continue
        if a in ("-o", "-c", "-MF", "-MT", "-MQ"):
            skip = True
            continue
        if a in ("-MD", "-MMD") or a.startswith("-O") or a == "-g" or a.endswith("kernel.cpp"):
            continue
        cmd.append(a)
    return cmd + ["-g", "-O0", "-c", str(source), "-o", str(output)]


def _ptypes(obj: Path, types: set[str]) -> dict[str, str]:
    """gdb's `ptype /o` of each type, from the DWARF of `obj`."""
    cmd = ["gdb", "-batch", "-nx"]
    for t in sorted(types):
        cmd += ["-ex", f"echo @@@ {t}\\n", "-ex", f"ptype /o {t}"]
    out = subprocess.run(cmd + [str(obj)], capture_output=True, text=True, check=True).stdout
    result = {}
    for chunk in out.split("@@@ ")[1:]:
        name, _, body = chunk.partition("\n")
        result[name.strip()] = body
    return result


def _flatten(name: str, aggregates: dict[str, tuple[int, list[Member]]], offset: int = 0,
             prefix: str = "") -> list[Member]:
    """The scalar members of type `name`, those of its struct members (and of each element of an
    array of structs) expanded, at offsets from the outermost struct."""
    result = []
    for m in aggregates[name][1]:
        if m.type not in aggregates:
            result.append(Member(prefix + m.path, m.type, offset + m.offset, m.size))
            continue
        element = aggregates[m.type][0]
        base = re.sub(r"\[\d+\]$", "", m.path)
        count = m.size // element if element else 0
        for i in range(count):
            label = f"{base}[{i}]" if m.path != base else base
            result += _flatten(m.type, aggregates, offset + m.offset + i * element,
                               f"{prefix}{label}.")
    return result


def layouts(build: Path, tmp: Path) -> dict[str, tuple[int, list[Member]]]:
    """The size and the scalar members of each of LAYOUT_TYPES in `build`."""
    source = tmp / f"{build.name}_layout.cpp"
    source.write_text(LAYOUT_PROBE)
    obj = tmp / f"{build.name}_layout.o"
    cmd = _probe_command(build, source, obj)
    proc = subprocess.run(cmd, capture_output=True, text=True, cwd=build)
    if proc.returncode != 0:
        raise RuntimeError(f"compiling the layout probe with {build}'s flags failed:\n"
                           f"{proc.stderr[-3000:]}")
    # The types, then the types of their members, until every struct is known.
    aggregates: dict[str, tuple[int, list[Member]]] = {}
    known: set[str] = set()
    pending = set(LAYOUT_TYPES)
    while pending:
        known |= pending
        for name, text in _ptypes(obj, pending).items():
            if re.search(r"type = (struct|class|union) .*\{$", text, re.M):
                aggregates[name] = parse_ptype(text)
        pending = {m.type for name in aggregates for m in aggregates[name][1]
                   if not m.type.endswith("*") and m.type.startswith(("ccl::", "struct ccl::"))
                   } - known
    return {t: (aggregates[t][0], _flatten(t, aggregates)) for t in LAYOUT_TYPES}


def check_layout(unpatched: Path, patched: Path, failures: list[str]) -> None:
    for tool in ("gdb", "ninja"):
        if shutil.which(tool) is None:
            raise SystemExit(f"check_default_code: the layout check needs {tool} (apt install "
                             f"{tool if tool == 'gdb' else 'ninja-build'})")
    with tempfile.TemporaryDirectory() as tmp_name:
        tmp = Path(tmp_name)
        u, p = layouts(unpatched, tmp), layouts(patched, tmp)
    print(f"\n{'type':28s} {'bytes':>7s} {'members':>8s}   {'patched':>7s} {'members':>8s}   "
          "result")
    for t in LAYOUT_TYPES:
        (ut, um), (pt, pm) = u[t], p[t]
        problems = compare_layout(ut, um, pt, pm, t in APPENDABLE)
        result = "DIFFERS" if problems else "same layout" if pt == ut else \
            f"same layout, {pt - ut} bytes appended"
        print(f"{t:28s} {ut:7d} {len(um):8d}   {pt:7d} {len(pm):8d}   {result}")
        for problem in problems[:20]:
            print(f"    {problem}")
        if len(problems) > 20:
            print(f"    ... {len(problems) - 20} more")
        failures += [f"{t}: {x}" for x in problems]


def main(argv: list[str]) -> int:
    ap = argparse.ArgumentParser(prog="check_default_code.py", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build", type=Path, default=Path(__file__).resolve().parents[1] / "build")
    ap.add_argument("--patched", default="patched", metavar="NAME",
                    help="the build folder under --build to compare with `unpatched`")
    ap.add_argument("--objects", type=Path, nargs=2, metavar=("UNPATCHED", "PATCHED"),
                    help="two kernel objects whose instructions to compare instead of --build's")
    args = ap.parse_args(argv)
    builds = {"unpatched": args.build / "unpatched", "patched": args.build / args.patched}
    if args.objects:
        objects = dict(zip(("unpatched", "patched"), args.objects))
    else:
        objects = {kind: builds[kind] / KERNEL_OBJECT for kind in builds}
    for kind, obj in objects.items():
        if not obj.is_file():
            print(f"check_default_code: no {kind} kernel object {obj}; run `make build` "
                  f"(a WITH_CYCLES_NATIVE_ONLY build)", file=sys.stderr)
            return 1
    failures: list[str] = []
    check_instructions(objects["unpatched"], objects["patched"], failures)
    if not args.objects:
        check_layout(builds["unpatched"], builds["patched"], failures)
    if failures:
        print("\ndefault build: FAILED")
        for f in failures:
            print(f"  {f}")
        return 1
    print("\ndefault build: OK (every light tree function the unpatched kernel has out of line "
          "has the unpatched instruction stream, but light_tree_sample and light_tree_pdf, which "
          "hold the switch and reference what the unpatched ones do and one entry point more"
          + ("" if args.objects else
             "; IntegratorStateCPU, KernelIntegrator, KernelData, KernelLight, "
             "KernelLightTreeNode and KernelLightTreeEmitter have the unpatched layout, "
             "KernelGlobalsCPU with members appended")
          + ")")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
