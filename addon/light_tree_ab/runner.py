"""Run the standalone Cycles binary on a Cycles XML scene under a variant assignment.

A variant render is a small wrapper XML that includes the scene and then sets the Integrator
sockets, so the scene file is shared by every variant and seed. The output is written under a
temporary name and renamed once complete: a failed or cancelled render never leaves a partial
EXR where a finished one was.
"""
from __future__ import annotations

import os
import re
import subprocess
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable, Optional

from . import variants
from .export.xml_writer import CyclesXML, write_text_atomic

REPO_ROOT = Path(__file__).resolve().parents[2]
BUILD_HINT = "make build"


class RenderError(RuntimeError):
    """A render that did not produce its image; the message is one line for the user."""


def default_binary(kind: str = "patched") -> Path:
    return Path(os.environ.get("LTAB_BUILD_DIR", REPO_ROOT / "build")) / kind / "bin" / "cycles"


def check_binary(binary: os.PathLike | str) -> Path:
    path = Path(binary)
    if not path.is_file() or not os.access(path, os.X_OK):
        raise RenderError(f"Cycles binary not found or not executable: {path} "
                          f"(build it with `{BUILD_HINT}` in {REPO_ROOT})")
    return path


@dataclass
class RenderJob:
    scene: Path                     # Cycles XML scene
    output: Path                    # EXR to write
    samples: int = 16
    seed: int = 0
    variant: dict[str, str] = field(default_factory=dict)  # Integrator socket -> value
    binary: Path = field(default_factory=default_binary)
    threads: int = 0                # 0: all cores
    extra_integrator: dict[str, str] = field(default_factory=dict)


# Integrator overrides for every render whose error is measured (references and variants):
# Cycles clamps indirect samples at 10 by default (Blender's default too), and a clamp is a bias
# that depends on the estimator — a variant that samples a bright light more often gets clamped
# less, so against a clamped reference of another variant it looks worse (docs/bench-exact.md,
# "The sample clamp").
UNCLAMPED = {"sample_clamp_direct": 0.0, "sample_clamp_indirect": 0.0}


@dataclass
class RenderResult:
    output: Path
    render_time: Optional[float]    # seconds, as printed by the patched binary; None if absent
    wall_time: float                # seconds, the whole process (scene load included)
    log: str
    # CPU seconds of the process, user + system, scene load included: the time of a binary
    # that prints no render time (upstream's, which lacks patch 0005).
    cpu_time: float = 0.0


_RENDER_TIME = re.compile(r"^Render time: ([0-9.eE+-]+) s$", re.M)
_PROGRESS = re.compile(r"Progress\s+([0-9.]+)")


def wrapper_xml(job: RenderJob, folder: Path) -> Path:
    """Write the wrapper that includes `job.scene` and applies seed and variant sockets."""
    integrator = {"seed": job.seed, **job.extra_integrator, **job.variant}
    for name, value in job.variant.items():
        variants.check(name, [value])
    doc = CyclesXML()
    doc.element("include", src=os.path.relpath(job.scene.resolve(), folder.resolve()))
    doc.element("integrator", **integrator)
    path = folder / "variant.xml"
    write_text_atomic(path, doc.tostring())
    return path


def render(job: RenderJob, progress: Optional[Callable[[float], None]] = None,
           cancel: Optional[Callable[[], bool]] = None) -> RenderResult:
    """Render `job`; raises RenderError with a one-line message on any failure."""
    binary = check_binary(job.binary)
    if not job.scene.is_file():
        raise RenderError(f"scene file not found: {job.scene}")
    out_dir = job.output.parent
    try:
        out_dir.mkdir(parents=True, exist_ok=True)
    except OSError as e:
        raise RenderError(f"cannot create output folder {out_dir}: {e.strerror}") from None
    if not os.access(out_dir, os.W_OK):
        raise RenderError(f"output folder is not writable: {out_dir}")

    with tempfile.TemporaryDirectory(prefix=".ltab-", dir=out_dir) as tmp:
        tmp_dir = Path(tmp)
        scene = wrapper_xml(job, tmp_dir)
        tmp_out = tmp_dir / ("render" + job.output.suffix)
        cmd = [str(binary), "--background", "--samples", str(job.samples),
               "--output", str(tmp_out), str(scene)]
        if job.threads:
            cmd[1:1] = ["--threads", str(job.threads)]
        # The standalone's --width/--height default to 1024x512 and override the XML camera.
        width, height = camera_resolution(job.scene)
        cmd[1:1] = ["--width", str(width), "--height", str(height)]
        start = time.perf_counter()
        proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                                bufsize=1)
        chunks: list[str] = []
        assert proc.stdout is not None
        buf = ""
        while True:
            ch = proc.stdout.read(1)
            if not ch:
                break
            chunks.append(ch)
            if ch in "\r\n":
                m = _PROGRESS.search(buf)
                if m and progress:
                    progress(float(m.group(1)) / 100.0)
                buf = ""
                if cancel and cancel():
                    proc.kill()
                    proc.wait()
                    raise RenderError("render cancelled")
            else:
                buf += ch
        # wait4: the exit status and the child's own CPU time (no other child's).
        _, status, usage = os.wait4(proc.pid, 0)
        rc = proc.returncode = os.waitstatus_to_exitcode(status)
        wall = time.perf_counter() - start
        log = "".join(chunks)
        if rc != 0:
            raise RenderError(f"{binary.name} exited with status {rc} on {job.scene.name}: "
                              f"{_last_error_line(log)}")
        if not tmp_out.is_file():
            raise RenderError(f"{binary.name} wrote no image for {job.scene.name}: "
                              f"{_last_error_line(log)}")
        m = _RENDER_TIME.search(log)
        os.replace(tmp_out, job.output)
    return RenderResult(job.output, float(m.group(1)) if m else None, wall, log,
                        usage.ru_utime + usage.ru_stime)


def camera_resolution(scene: Path) -> tuple[int, int]:
    """The width and height of the scene's (first) camera element."""
    import xml.etree.ElementTree as ET
    try:
        cam = ET.parse(scene).getroot().find(".//camera")
    except ET.ParseError as e:
        raise RenderError(f"scene file is not valid XML: {scene}: {e}") from None
    if cam is None or "width" not in cam.attrib or "height" not in cam.attrib:
        raise RenderError(f"scene has no <camera width=… height=…>: {scene}")
    return int(cam.get("width")), int(cam.get("height"))


def _last_error_line(log: str) -> str:
    lines = [l.strip() for l in re.split(r"[\r\n]+", log) if l.strip()]
    for line in reversed(lines):
        if "rror" in line or "nknown" in line or "ailed" in line:
            return line
    return lines[-1] if lines else "(no output)"


def allowed_values(socket: str, binary: os.PathLike | str | None = None) -> list[str]:
    """Ask the binary which values `socket` takes: it rejects an invalid one and lists them.
    Boolean sockets are not asked (the XML reader parses any word as a boolean)."""
    if socket in variants.SOCKETS and variants.SOCKETS[socket].kind == "bool":
        return list(variants.SOCKETS[socket].values)
    binary = check_binary(binary or default_binary())
    with tempfile.TemporaryDirectory(prefix="ltab-probe-") as tmp:
        doc = CyclesXML()
        doc.element("integrator", **{socket: "__probe__"})
        path = Path(tmp) / "probe.xml"
        doc.write(path)
        proc = subprocess.run([str(binary), "--background", "--samples", "1", str(path)],
                              capture_output=True, text=True, timeout=60)
    m = re.search(r"allowed: (.*)$", proc.stdout + proc.stderr, re.M)
    if proc.returncode == 0 or not m:
        raise RenderError(f"{binary} does not reject an invalid {socket}; is it the patched build?")
    return [v.strip() for v in m.group(1).split(",")]
