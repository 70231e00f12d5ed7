#!/usr/bin/env python3
"""The table of what Cycles 4.3.2 cannot render of a newer (or older) Blender's scene, generated
from the versions' own RNA (`rna_dump.py`'s dumps in scripts/blender_versions/rna/) and the
exporter's rules for each difference (`compat.RULES` in addon/light_tree_ab/export/compat.py).

    python scripts/blender_versions/rna_table.py [--check] [--out docs/blender-versions-table.md]

Every difference between 4.3's RNA and a supported version's (a setting, a node, a node's input,
output or property, an enum item, a default) must match a rule that says whether the exporter
translates it exactly, approximates it (a warning naming the object, material or node and what
changes), refuses the scene, or why it has no effect on a final render. A difference without a
rule is an error (exit 1, naming it): a new Blender version cannot slip in unread. `--check`
writes nothing and fails where the committed table differs from the generated one.
"""
from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "addon"))

from light_tree_ab.export import compat  # noqa: E402

RNA = REPO / "scripts" / "blender_versions" / "rna"
OUT = REPO / "docs" / "blender-versions-table.md"
BASE = "4.3.0"   # the bpy of the engine's version (Cycles 4.3.2's Blender)


def _version_key(v: str) -> tuple:
    return tuple(int(x) for x in v.split("."))


def load_dumps(folder: Path = RNA) -> dict[str, dict]:
    dumps = {p.stem: json.loads(p.read_text()) for p in folder.glob("*.json")}
    if BASE not in dumps:
        raise SystemExit(f"rna_table: no {folder / (BASE + '.json')} (make it with rna_dump.py)")
    return dict(sorted(dumps.items(), key=lambda kv: _version_key(kv[0])))


def _props(a: dict, b: dict, prefix: str) -> dict[str, str]:
    """Differences of two {name: description} maps: key → what changed."""
    out = {}
    for name in sorted(set(a) | set(b)):
        key = f"{prefix}.{name}"
        if name not in a:
            out[key] = "added"
        elif name not in b:
            out[key] = "removed"
        else:
            pa, pb = a[name], b[name]
            for item in sorted(set(pb.get("items", [])) - set(pa.get("items", []))):
                out[f"{key}={item}"] = "item added"
            for item in sorted(set(pa.get("items", [])) - set(pb.get("items", []))):
                out[f"{key}={item}"] = "item removed"
            for field in ("type", "name", "struct"):
                if pa.get(field) != pb.get(field):
                    out[f"{key} ({field})"] = f"{field} {pa.get(field)} → {pb.get(field)}"
            if pa.get("default") != pb.get("default"):
                out[f"{key} (default)"] = f"default {pa.get('default')} → {pb.get('default')}"
    return out


def differences(base: dict, other: dict) -> dict[str, str]:
    """Every difference of `other`'s RNA from `base`'s: key → what changed."""
    out: dict[str, str] = {}
    for struct in sorted(set(base["structs"]) | set(other["structs"])):
        out.update(_props(base["structs"].get(struct, {}), other["structs"].get(struct, {}),
                          struct))
    na, nb = base["shader_nodes"], other["shader_nodes"]
    for node in sorted(set(na) | set(nb)):
        if node not in na or node not in nb:
            out[node] = "node added" if node not in na else "node removed"
            continue
        for kind in ("inputs", "outputs", "properties"):
            out.update(_props(na[node][kind], nb[node][kind], f"{node}.{kind}"))
    return out


def build_table(dumps: dict[str, dict]) -> tuple[list[dict], list[str]]:
    """(rows: one per difference, with the versions that have it; keys without a rule)."""
    rows: dict[str, dict] = {}
    for version, dump in dumps.items():
        if version == BASE:
            continue
        older = _version_key(version) < _version_key(BASE)
        for key, change in differences(dumps[BASE], dump).items():
            row = rows.setdefault(key, {"key": key, "changes": {}, "rule": compat.rule_for(key)})
            if older:   # an older version: what it has that 4.3 dropped, or lacks
                change = {"added": "only here", "removed": "not yet", "item added": "only here",
                          "item removed": "not yet", "node added": "only here",
                          "node removed": "not yet"}.get(change, change)
            row["changes"][version] = change
    missing = sorted(k for k, r in rows.items() if r["rule"] is None)
    return [rows[k] for k in sorted(rows)], missing


_HANDLING = {"exact": "translated exactly", "approximate": "approximated, with a warning",
             "refuse": "refused (one line, exit 1)", "no effect": "no effect on the render"}


def render(rows: list[dict], dumps: dict[str, dict]) -> str:
    versions = [v for v in dumps if v != BASE]
    counts = {h: sum(r["rule"].handling == h for r in rows) for h in _HANDLING}
    lines = [
        "# What Cycles 4.3.2 renders of a scene from another Blender version",
        "",
        "GENERATED by `python scripts/blender_versions/rna_table.py` from the RNA of each "
        "version's `bpy` (dumps in `scripts/blender_versions/rna/`, made by `rna_dump.py`) and "
        "the exporter's rules (`addon/light_tree_ab/export/compat.py`); do not edit. "
        "`tests/test_versions.py` fails when this page is not what the script prints.",
        "",
        f"The add-on renders every scene with Cycles 4.3.2 and the series. Each row is one "
        f"difference between Blender {BASE}'s RNA and that of a supported version ("
        + ", ".join(versions) + "), among the settings the exporter walks (scene, render, "
        "Cycles, view layer, world, material, light, object, camera, mesh and image settings) "
        "and every shader node: a setting, node, socket or enum item that was added or "
        "removed, or a changed default, name or type. A cell gives the version's change "
        "(empty: that version is like 4.3).",
        "",
        "How the exporter handles each: " + "; ".join(
            f"**{h}** ({_HANDLING[h]}): {counts[h]}" for h in _HANDLING) + ". "
        "An approximation's warning names the object, material or node and what changes; it "
        "appears in the panel, on F12 (Blender's report) and in the A/B report. A refusal is "
        "one line: exit status 1 headless, an error in the panel and on F12.",
        "",
        "| difference | " + " | ".join(versions) + " | handling | what the exporter does |",
        "|---" * (len(versions) + 3) + "|",
    ]
    for r in rows:
        cells = [r["changes"].get(v, "") for v in versions]
        rule = r["rule"]
        lines.append(f"| `{r['key']}` | " + " | ".join(c.replace("|", "\\|") for c in cells)
                     + f" | {rule.handling} | {rule.note} |")
    lines += ["", "## Changes of behaviour that the RNA does not show", "",
              "The same setting rendered differently by a version's own Cycles than by Cycles "
              "4.3 (found by the fidelity tests, `compat.BEHAVIOUR`):", "",
              "| setting | versions | handling | what the exporter does |", "|---|---|---|---|"]
    for rule in compat.BEHAVIOUR:
        lines.append(f"| `{rule.key}` | {rule.since[0]}.{rule.since[1]} and later | "
                     f"{rule.handling} | {rule.note} |")
    return "\n".join(lines) + "\n"


def main(argv: list[str]) -> int:
    ap = argparse.ArgumentParser(prog="rna_table.py", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--check", action="store_true",
                    help="write nothing; exit 1 where the committed table is out of date")
    ap.add_argument("--out", type=Path, default=OUT)
    ap.add_argument("--rna", type=Path, default=RNA, help="the folder of the dumps")
    args = ap.parse_args(argv)
    dumps = load_dumps(args.rna)
    rows, missing = build_table(dumps)
    if missing:
        print(f"rna_table: {len(missing)} difference(s) without a rule in compat.RULES: "
              + ", ".join(missing), file=sys.stderr)
        return 1
    text = render(rows, dumps)
    if args.check:
        if not args.out.is_file() or args.out.read_text() != text:
            print(f"rna_table: {args.out} is out of date; run "
                  f"python scripts/blender_versions/rna_table.py", file=sys.stderr)
            return 1
        return 0
    tmp = args.out.with_suffix(".tmp")
    tmp.write_text(text)
    tmp.replace(args.out)
    print(f"rna_table: {len(rows)} differences → {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
