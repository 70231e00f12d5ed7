"""The cells of a scene: every line × ladder step × seed, rendered (the patched binary's own
"Render time"; stock bpy timed around its render call) and measured against the reference.
Each finished cell is one JSON file under OUT/cells/<scene>/, skipped on a rerun whose cell key
(scene file, binaries, reference) is the same: a run resumes where it stopped.
"""
from __future__ import annotations

import hashlib
import json
import tempfile
from pathlib import Path

from light_tree_ab import compare, runner
from light_tree_ab.baselines import TREE_OFF
from light_tree_ab.export.xml_writer import write_text_atomic

from . import BenchError, blend
from .lines import STOCK, TREE_OFF_LINE, file_stem, variant_label


def cell_key(xml_bytes: bytes, bin_hash: str, ref_key: str) -> str:
    return hashlib.sha256(xml_bytes + bin_hash.encode() + ref_key.encode()).hexdigest()[:16]


def cell_path(out: Path, scene: str, label: str, spp: int, seed: int) -> Path:
    return out / "cells" / scene / f"{file_stem(label)}-{spp}spp-seed{seed}.json"


def _finished(path: Path, key: str) -> dict | None:
    """The cell stored at `path` if it was made with the same key."""
    if not path.exists():
        return None
    try:
        cell = json.loads(path.read_text())
    except (OSError, ValueError):
        return None
    return cell if cell.get("key") == key else None


def measure(sc, labels: list[str], vs, ladder: list[int], seeds: int, binary: Path, ref,
            key: str, out: Path, bar) -> dict:
    """label -> {"relmse": [spp][seed], "time": [spp][seed]} for one scene."""
    data = {lab: {"relmse": [[None] * seeds for _ in ladder],
                  "time": [[None] * seeds for _ in ladder]} for lab in labels}
    for k, spp in enumerate(ladder):
        for seed in range(seeds):
            order = labels if seed % 2 == 0 else labels[::-1]  # alternate against drift
            for lab in order:
                path = cell_path(out, sc.name, lab, spp, seed)
                cell = _finished(path, key)
                if cell is None:
                    bar.set_postfix_str(f"{sc.name} {lab} {spp} spp seed {seed}")
                    cell = render_cell(sc, lab, vs, spp, seed, binary, ref, out)
                    cell["key"] = key
                    path.parent.mkdir(parents=True, exist_ok=True)
                    write_text_atomic(path, json.dumps(cell) + "\n")
                data[lab]["relmse"][k][seed] = cell["relmse"]
                data[lab]["time"][k][seed] = cell["time"]
                bar.update(1)
    return data


def render_cell(sc, lab: str, vs, spp: int, seed: int, binary: Path, ref, out: Path) -> dict:
    with tempfile.TemporaryDirectory(prefix=".bench-", dir=out) as tmp:
        exr = Path(tmp) / "cell.exr"
        if lab == STOCK:
            res = blend.run("stock", {"blend": str(sc.blend), "exr": str(exr),
                                      "width": sc.size[0], "height": sc.size[1],
                                      "samples": spp, "seed": seed + 1})
            t = res["time"]
        else:
            n, v = dict((variant_label(a, b), (a, b)) for a, b in vs).get(lab, (None, None))
            integrator = TREE_OFF.integrator if lab == TREE_OFF_LINE else {}
            res = runner.render(runner.RenderJob(sc.xml, exr, spp, seed + 1,
                                                 {n: v} if n else {}, binary=binary,
                                                 extra_integrator={**runner.UNCLAMPED,
                                                                   **integrator}))
            if res.render_time is None:
                raise BenchError(f"{binary} printed no 'Render time'; is it the patched build?")
            t = res.render_time
        img = compare.read_rgb(exr)
        if img.shape != ref.shape:
            raise BenchError(f"{sc.name} {lab}: image {img.shape[1]}x{img.shape[0]} does not "
                             f"match the reference {ref.shape[1]}x{ref.shape[0]}")
        return {"scene": sc.name, "variant": lab, "samples": spp, "seed": seed + 1,
                "relmse": compare.relmse(img, ref), "time": t}
