"""Driving a real Blender window the way a user does: Xvfb, Blender with harness.py, the mouse
and keyboard through xdotool, the screen through ImageMagick's `import` (Blender's own
screenshot is black under Xvfb). Runs with the trixie root's Python (numpy from Debian).

Where to click comes from the harness's probe (the property under the mouse, row by row) and,
for an open dropdown, from the screenshot: the menu is the dark box under the button, its items
the rows of text in it, in the order of the enum's items.
"""
from __future__ import annotations

import itertools
import json
import os
import re
import subprocess
import time
from pathlib import Path
from typing import Callable, Iterable

import numpy as np

HERE = Path(__file__).resolve().parent
RESULTS = Path(os.environ.get("LTAB_RESULTS", "/tmp/results"))
PROBE_KEY = "ctrl+shift+alt+F5"   # harness.PROBE_KEY

# Blender 4.3's default theme, as the screenshots show it: a dropdown menu's background and the
# highlighted item (the current value), sampled at a column right of the items' text.
MENU_BACKGROUND_MAX = 34        # every channel at most this (the panel is 47)
TEXT_MIN = 140                  # a text pixel: some channel at least this


def _is_menu_background(px: np.ndarray) -> bool:
    return int(px.max()) <= MENU_BACKGROUND_MAX


def _is_menu(px: np.ndarray) -> bool:
    """Menu background, or the blue of its current item."""
    return _is_menu_background(px) or int(px[2]) > int(px[0]) + 50


class BlenderWindow:
    """One Blender on its own Xvfb display; `py()` runs harness commands, the rest is X input."""

    _displays = itertools.count(90)

    def __init__(self, blend: Path, work: Path, size: tuple[int, int] = (1920, 1200)) -> None:
        self.blend, self.work, (self.width, self.height) = blend, work, size
        self.ui_dir = work / "ui"
        self.display = f":{next(self._displays)}"
        self._commands = itertools.count(1)
        self.procs: list[subprocess.Popen] = []

    # -- life cycle -------------------------------------------------------------------------
    # Generous: Blender 5.2 under Xvfb's software GL takes ~30 s to its first event loop on a
    # loaded 2-core machine, and a round trip through the harness 2-3 s (4.3.2: the latter).
    def start(self, timeout: float = 180) -> "BlenderWindow":
        self.ui_dir.mkdir(parents=True, exist_ok=True)
        env = {**os.environ, "DISPLAY": self.display, "LTAB_UI_DIR": str(self.ui_dir)}
        self.procs.append(subprocess.Popen(
            ["Xvfb", self.display, "-screen", "0", f"{self.width}x{self.height}x24",
             "-nolisten", "tcp"], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL))
        self.env = env
        self._wait(lambda: subprocess.run(["xdotool", "getmouselocation"], env=env,
                                          capture_output=True).returncode == 0, 20, "Xvfb")
        self.log = self.work / "blender.log"
        self.procs.append(subprocess.Popen(
            ["blender", "-p", "0", "0", str(self.width), str(self.height), str(self.blend),
             "--python", str(HERE / "harness.py")],
            env=env, stdout=self.log.open("w"), stderr=subprocess.STDOUT))
        self._wait(lambda: "harness: ready" in self.log.read_text(), timeout, "Blender")
        self.py("out['ok'] = True", timeout=timeout)   # the window is up and the timer runs
        return self

    def stop(self) -> None:
        blender = self.procs[-1] if len(self.procs) > 1 else None
        if blender is not None and blender.poll() is None:
            try:
                self.py("bpy.ops.wm.quit_blender()", timeout=5, wait=False)
                blender.wait(15)
            except (RuntimeError, subprocess.TimeoutExpired):
                pass
        for proc in reversed(self.procs):
            if proc.poll() is None:
                proc.terminate()
                try:
                    proc.wait(10)
                except subprocess.TimeoutExpired:
                    proc.kill()

    def __enter__(self) -> "BlenderWindow":
        return self.start()

    def __exit__(self, *exc) -> None:
        self.stop()

    # -- the harness ------------------------------------------------------------------------
    def py(self, source: str, timeout: float = 60, wait: bool = True) -> dict:
        """Run `source` in Blender (main thread, from a timer); it fills the dict `out`."""
        path = self.ui_dir / f"cmd-{next(self._commands):04d}"
        path.with_suffix(".tmp").write_text(source)
        path.with_suffix(".tmp").rename(path.with_suffix(".py"))
        if not wait:
            return {}
        result = path.with_suffix(".json")
        self._wait(result.exists, timeout, f"Blender to run {source[:60]!r}")
        out = json.loads(result.read_text())
        if "error" in out:
            raise RuntimeError(f"in Blender: {out['error']}")
        return out

    def events(self) -> list[dict]:
        path = self.ui_dir / "events.jsonl"
        return [json.loads(l) for l in path.read_text().splitlines()] if path.exists() else []

    # -- X input and output -----------------------------------------------------------------
    def xdotool(self, *args: object) -> None:
        subprocess.run(["xdotool", *map(str, args)], env=self.env, check=True)

    def settle(self) -> None:
        """Return once Blender has handled the input sent so far, and the mouse moves it adds
        after that: two round trips through the harness's timer, which runs between batches
        of events."""
        self.py("out['ok'] = True")
        self.py("out['ok'] = True")

    def click(self, x: int, y: int, settle: float = 0.2) -> None:
        """Move, let Blender enter the button under the mouse, then click (a click on a
        loaded machine could otherwise land on the button the mouse left)."""
        self.xdotool("mousemove", x - 1, y)
        self.xdotool("mousemove", x, y)
        self.settle()
        self.xdotool("click", 1)
        time.sleep(settle)

    def key(self, name: str, x: int | None = None, y: int | None = None) -> None:
        """Press a key with the mouse at (x, y): X without a window manager sends the keyboard
        to the window under the pointer."""
        if x is not None:
            self.xdotool("mousemove", x, y, "sleep", 0.15)
        self.xdotool("key", self._keycode(name) if re.fullmatch(r"F\d+", name) else name)

    def _keycode(self, name: str) -> str:
        """A function key as its X keycode: sid's xdotool types the keysym F12 with Alt held
        (Blender 5.2 then renders the sequencer scene instead); a number is a keycode to
        xdotool, sent without modifiers. From the server's own keymap (xkbcomp)."""
        if not hasattr(self, "_keycodes"):
            xkb = subprocess.run(["xkbcomp", "-xkb", self.env["DISPLAY"], "-"], env=self.env,
                                 check=True, capture_output=True, text=True).stdout
            self._keycodes = dict(re.findall(r"<(FK\d+)>\s*=\s*(\d+);", xkb))
        return self._keycodes[f"FK{int(name[1:]):02d}"]

    def grab(self) -> np.ndarray:
        """The screen as H×W×3 uint8 (a binary PPM from `import`)."""
        data = subprocess.run(["import", "-window", "root", "-depth", "8", "ppm:-"],
                              env=self.env, check=True, capture_output=True).stdout
        fields, offset = [], 0
        while len(fields) < 4:   # P6 width height maxval, whitespace-separated
            end = offset
            while data[end:end + 1].isspace():
                end += 1
            start = end
            while not data[end:end + 1].isspace():
                end += 1
            fields.append(data[start:end])
            offset = end
        w, h = int(fields[1]), int(fields[2])
        assert fields[0] == b"P6" and fields[3] == b"255", fields
        return np.frombuffer(data, np.uint8, w * h * 3, offset + 1).reshape(h, w, 3)

    def screenshot(self, name: str) -> Path:
        RESULTS.mkdir(parents=True, exist_ok=True)
        path = RESULTS / f"{name}.png"
        subprocess.run(["import", "-window", "root", str(path)], env=self.env, check=True)
        return path

    # -- preparing the window (not under test) ---------------------------------------------
    def show_render_properties(self, addon: str, maximize: bool = True) -> None:
        """The Render tab with Cycles' Lights panel open (it is closed by default; a panel type
        registered anew opens as its bl_options say), in the layout's Properties editor or
        in the largest area made a Properties editor and maximized. EXR output, for reading
        the Render Result back."""
        self.py(f"""
import importlib
ui = importlib.import_module("{addon}.ui")
ui.unregister()
cls = bpy.types.CYCLES_RENDER_PT_sampling_lights
bpy.utils.unregister_class(cls)
cls.bl_options = set(cls.bl_options) - {{"DEFAULT_CLOSED"}}
bpy.utils.register_class(cls)
ui.register()
scene = bpy.context.scene
scene.render.image_settings.file_format = "OPEN_EXR"
scene.render.image_settings.color_depth = "32"
window = bpy.context.window_manager.windows[0]
for area in window.screen.areas:
    if area.type == "PROPERTIES":
        area.spaces.active.context = "RENDER"
if {maximize}:
    max(window.screen.areas, key=lambda a: a.width * a.height).type = "PROPERTIES"
""")
        self.redraw()
        if maximize:   # a new Properties editor has its tabs once it has drawn
            self.py("""
window = bpy.context.window_manager.windows[0]
area = max(window.screen.areas, key=lambda a: a.width * a.height)
area.spaces.active.context = "RENDER"
with bpy.context.temp_override(window=window, area=area):
    bpy.ops.screen.screen_full_area()
""")
            self.redraw()

    def redraw(self) -> None:
        """Draw the window now and wait until it has been (Blender 5.2 under software GL
        compiles its shaders at first use: a panel can take seconds to appear)."""
        self.py("""
with bpy.context.temp_override(window=bpy.context.window_manager.windows[0]):
    bpy.ops.wm.redraw_timer(type='DRAW_WIN_SWAP', iterations=1)
""", timeout=120)
        time.sleep(0.5)

    # -- finding things ---------------------------------------------------------------------
    def rows(self, x: int, y_range: Iterable[int] | None = None) -> dict[str, tuple[int, int]]:
        """Hover down the column x, probing every 10 pixels (rows are 17 or more high):
        property or operator → the rows (top, bottom) where the probe found it, in screen
        pixels."""
        found: dict[str, tuple[int, int]] = {}
        for y in y_range or range(0, self.height, 10):
            record = self.probe(x, y)
            name = record["prop"] or record["op"]
            if name:
                top, bottom = found.get(name, (y, y))
                found[name] = (min(top, y), max(bottom, y))
        return found

    def probe(self, x: int, y: int) -> dict:
        """What the harness's probe key reports with the mouse at (x, y). Blender leaves the
        old button on the mouse move and enters the new one on a mouse move it adds after
        handling the events it has (and X merges queued moves): the first probe may still see
        the old button, the second, sent once the first was handled, sees the new one."""
        path = self.ui_dir / "probe.jsonl"

        def count() -> int:
            return len(path.read_text().splitlines()) if path.exists() else 0

        n = count()
        self.xdotool("mousemove", x, y, "key", PROBE_KEY)
        self._wait(lambda: count() > n, 60, "the probe", poll=0.005)
        self.xdotool("key", PROBE_KEY)
        self._wait(lambda: count() > n + 1, 60, "the probe", poll=0.005)
        record = json.loads(path.read_text().splitlines()[n + 1])
        assert self.height - 1 - record["y"] == y, (record, y)   # Blender's y runs upwards
        return record

    def open_menu_items(self, row: tuple[int, int], x: int, count: int,
                        shot: str | None = None, timeout: float = 10) -> list[int]:
        """Click the dropdown in `row` at x and return the y of each of its `count` items. The
        menu must open downwards (the panel leaves room below). A loaded machine draws the
        menu late: the screen is read until two reads agree."""
        self.click(x, (row[0] + row[1]) // 2)
        end = time.monotonic() + timeout
        previous: list[int] | None = None
        while True:
            try:
                lines = self._menu_lines(self.grab().astype(np.int32), row, count)
                if lines == previous:
                    break
                previous = lines
            except AssertionError:
                if time.monotonic() > end:
                    raise
            time.sleep(0.2)
        if shot:
            self.screenshot(shot)
        return lines

    def _menu_lines(self, image: np.ndarray, row: tuple[int, int], count: int) -> list[int]:
        """The y of each item of the dropdown menu open under `row`, from a screenshot."""
        column = int(self.width * 0.93)       # inside the menu, right of any item text
        # The menu's top padding is plain background; the open button above it is blue.
        top = next((y for y in range(row[1] + 1, row[1] + 24)
                    if _is_menu_background(image[y, column])), None)
        if top is None:
            raise AssertionError(f"no menu opened below the dropdown at y={row}")
        bottom = top
        while bottom + 1 < self.height and _is_menu(image[bottom + 1, column]):
            bottom += 1
        left = column
        while left > 0 and _is_menu_background(image[top + 1, left - 1]):
            left -= 1
        # Rows with text, grouped into lines; an accelerator's underline sits a pixel or two
        # under its letters, items are about a text height apart.
        has_text = (image[top:bottom + 1, left + 2:column].max(axis=2) >= TEXT_MIN).any(axis=1)
        groups: list[list[int]] = []
        for y in (top + int(i) for i in np.flatnonzero(has_text)):
            if groups and y - groups[-1][-1] <= 4:
                groups[-1].append(y)
            else:
                groups.append([y])
        if len(groups) != count:
            raise AssertionError(f"the menu at y {top}..{bottom} shows {len(groups)} lines of "
                                 f"text (rows {[(g[0], g[-1]) for g in groups]}), the enum "
                                 f"has {count} items")
        return [(g[0] + g[-1]) // 2 for g in groups]

    def pick(self, row: tuple[int, int], x: int, items: list[str], value: str,
             shot: str | None = None) -> None:
        """Pick `value` from the dropdown in `row` with the mouse: open it, click the item."""
        lines = self.open_menu_items(row, x, len(items), shot)
        self.click(x, lines[items.index(value)])

    # -- waiting ----------------------------------------------------------------------------
    @staticmethod
    def _wait(predicate: Callable[[], bool], timeout: float, what: str,
              poll: float = 0.05) -> None:
        end = time.monotonic() + timeout
        while time.monotonic() < end:
            try:
                if predicate():
                    return
            except (OSError, ValueError):
                pass
            time.sleep(poll)
        raise RuntimeError(f"timed out after {timeout:.0f} s waiting for {what}")

    def wait_for(self, predicate: Callable[[], bool], timeout: float, what: str) -> None:
        self._wait(predicate, timeout, what)
