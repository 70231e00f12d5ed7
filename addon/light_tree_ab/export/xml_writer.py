"""A small writer for Cycles 4.3 standalone XML (read by `intern/cycles/app/cycles_xml.cpp`).

It knows the reader's conventions so callers don't have to:
- `<transform matrix=…>` takes 16 floats that the reader transposes, i.e. the 4×4 matrix in
  column-major order; children (camera, meshes) get the accumulated transform.
- lights take `tfm`: the 3×4 row-major matrix (12 floats). The reader ignores `co`/`dir`; the
  light sits at column 3 and points along −column 2, with its u/v axes in columns 0 and 1.
- a light's shader is the state shader; the world's shader is named `default_background`.
- shader sockets are addressed as "node socket" with the socket's UI name (case-insensitive),
  so a connection can only name single-word sockets.
No Blender import: the same writer serves the add-on's exporter and the project's test scenes.
"""
from __future__ import annotations

import math
import os
import secrets
import xml.etree.ElementTree as ET
from typing import Iterable, Sequence

Matrix = Sequence[Sequence[float]]  # 4 rows of 4 (or 3 rows of 4) floats, row-major


def fmt(value: object) -> str:
    """Format a value the way the XML reader parses it (floats with full precision)."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        return repr(value)
    if isinstance(value, (list, tuple)):
        return " ".join(fmt(v) for v in value)
    return str(value)


def identity() -> list[list[float]]:
    return [[1.0 if i == j else 0.0 for j in range(4)] for i in range(4)]


def matmul(a: Matrix, b: Matrix) -> list[list[float]]:
    return [[sum(a[i][k] * b[k][j] for k in range(4)) for j in range(4)] for i in range(4)]


def translate(x: float, y: float, z: float) -> list[list[float]]:
    m = identity()
    m[0][3], m[1][3], m[2][3] = x, y, z
    return m


def scale(x: float, y: float, z: float) -> list[list[float]]:
    m = identity()
    m[0][0], m[1][1], m[2][2] = x, y, z
    return m


def _normalize(v: Sequence[float]) -> list[float]:
    n = math.sqrt(sum(c * c for c in v))
    if n == 0.0:
        raise ValueError(f"cannot normalize a zero vector {list(v)}")
    return [c / n for c in v]


def _cross(a: Sequence[float], b: Sequence[float]) -> list[float]:
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def frame(origin: Sequence[float], forward: Sequence[float], up: Sequence[float] = (0, 0, 1),
          forward_column_sign: float = 1.0) -> list[list[float]]:
    """A rigid 4×4 whose column 2 is `forward_column_sign · forward`, at `origin`.

    Cycles cameras look down +Z (sign +1); lights emit along −column 2 (sign −1)."""
    f = _normalize(forward)
    if abs(sum(a * b for a, b in zip(f, _normalize(up)))) > 0.999:
        up = (0.0, 1.0, 0.0) if abs(f[1]) < 0.9 else (1.0, 0.0, 0.0)
    z = [forward_column_sign * c for c in f]
    x = _normalize(_cross(up, z))
    y = _cross(z, x)
    m = identity()
    for r in range(3):
        m[r][0], m[r][1], m[r][2], m[r][3] = x[r], y[r], z[r], origin[r]
    return m


def camera_look_at(eye: Sequence[float], target: Sequence[float],
                   up: Sequence[float] = (0, 0, 1)) -> list[list[float]]:
    """Camera-to-world matrix in Cycles' convention (+Z forward, +Y up in the image)."""
    m = frame(eye, [t - e for t, e in zip(target, eye)], up, 1.0)
    # Cycles' image y runs opposite to the frame's y for a right-handed look-at: flip x so
    # that +Y is up on screen and the frame stays right-handed (x = y × z).
    for r in range(3):
        m[r][0] = -m[r][0]
    return m


def light_tfm(position: Sequence[float], direction: Sequence[float] = (0, 0, -1),
              size_u: float = 1.0, size_v: float = 1.0) -> list[list[float]]:
    """A light's 3×4 `tfm`: emits along `direction`; columns 0/1 scaled by size_u/size_v."""
    m = frame(position, direction, (0, 0, 1) if abs(direction[2]) < 0.999 else (0, 1, 0), -1.0)
    for r in range(3):
        m[r][0] *= size_u
        m[r][1] *= size_v
    return m[:3]


class CyclesXML:
    """Builds one Cycles XML document. Elements nest through `transform()` and `state()`."""

    def __init__(self) -> None:
        self.root = ET.Element("cycles")
        self._stack: list[ET.Element] = [self.root]

    # -- structure -------------------------------------------------------------------------
    def element(self, tag: str, **attrs: object) -> ET.Element:
        el = ET.SubElement(self._stack[-1], tag)
        for key, value in attrs.items():
            if value is not None:
                el.set(key, fmt(value))
        return el

    class _Scope:
        def __init__(self, doc: "CyclesXML", el: ET.Element) -> None:
            self.doc, self.el = doc, el

        def __enter__(self) -> ET.Element:
            self.doc._stack.append(self.el)
            return self.el

        def __exit__(self, *exc: object) -> None:
            self.doc._stack.pop()

    def transform(self, matrix: Matrix) -> "CyclesXML._Scope":
        """Children get `matrix` (4×4 row-major) applied; written column-major for the reader."""
        flat = [float(matrix[r][c]) for c in range(4) for r in range(4)]
        return self._Scope(self, self.element("transform", matrix=flat))

    def state(self, **attrs: object) -> "CyclesXML._Scope":
        return self._Scope(self, self.element("state", **attrs))

    # -- scene parts -----------------------------------------------------------------------
    def shader(self, name: str, nodes: Iterable[tuple[str, str, dict]],
               links: Iterable[tuple[str, str]], tag: str = "shader", **attrs: object) -> ET.Element:
        """A shader graph: nodes are (type, name, sockets); links are ("node out", "node in")."""
        el = self.element(tag, name=name if tag == "shader" else None, **attrs)
        for node_type, node_name, sockets in nodes:
            child = ET.SubElement(el, node_type)
            child.set("name", node_name)
            for key, value in sockets.items():
                child.set(key, fmt(value))
        for src, dst in links:
            link = ET.SubElement(el, "connect")
            link.set("from", src)
            link.set("to", dst)
        return el

    def background(self, nodes: Iterable[tuple[str, str, dict]],
                   links: Iterable[tuple[str, str]], **attrs: object) -> ET.Element:
        """The world shader (it becomes the scene's `default_background`)."""
        return self.shader("", nodes, links, tag="background", **attrs)

    def mesh(self, P: Sequence[Sequence[float]], faces: Sequence[Sequence[int]],
             **attrs: object) -> ET.Element:
        return self.element("mesh", P=[c for p in P for c in p], nverts=[len(f) for f in faces],
                            verts=[i for f in faces for i in f], **attrs)

    def light(self, light_type: str, tfm: Matrix, **attrs: object) -> ET.Element:
        rows = [float(tfm[r][c]) for r in range(3) for c in range(4)]
        # The socket is `light_type`; a `type` attribute would be ignored (a point light).
        return self.element("light", light_type=light_type, tfm=rows, **attrs)

    # -- output ----------------------------------------------------------------------------
    def tostring(self) -> str:
        ET.indent(self.root)
        return ET.tostring(self.root, encoding="unicode") + "\n"

    def write(self, path: str | os.PathLike) -> None:
        write_text_atomic(path, self.tostring())


def unique_name(base: str, used: set[str]) -> str:
    """`base`, or `base.2`, `base.3`, … : the first not in `used` (which it is added to)."""
    name, i = base, 1
    while name in used:
        i += 1
        name = f"{base}.{i}"
    used.add(name)
    return name


def write_text_atomic(path: str | os.PathLike, text: str) -> None:
    """Write to a temporary name in the same folder, then rename: never a half-written file."""
    write_bytes_atomic(path, text.encode())


def write_bytes_atomic(path: str | os.PathLike, data: bytes) -> None:
    """The same for bytes (pictures). The file gets the mode any file the user saves gets
    (0o666 less the umask; mkstemp would make it 0o600): the kernel applies the umask to the
    mode given to open(), which reads it without changing it for the other threads."""
    path = os.fspath(path)
    folder = os.path.dirname(os.path.abspath(path))
    while True:
        tmp = os.path.join(folder, f".tmp-{secrets.token_hex(8)}")
        try:
            fd = os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o666)
            break
        except FileExistsError:
            continue
    try:
        with os.fdopen(fd, "wb") as f:
            f.write(data)
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise
