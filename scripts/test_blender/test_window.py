"""The add-on in Debian's real Blender window (Xvfb), used with the mouse and keyboard through
xdotool: every value of every variant dropdown picked from its menu, F12 against stock Cycles'
F12, Esc during F12, and the Render A/B button with its progress and Esc. The harness only
prepares the window and reads state back; every step under test is an X event. The tests run
in file order on one Blender and share its state. Screenshots: $LTAB_RESULTS/window-*.png.
"""
from __future__ import annotations

import hashlib
import json
import os
import subprocess
import time
from pathlib import Path

import numpy as np
import pytest

from conftest import copy_blend
from xwindow import BlenderWindow

ADDON = "bl_ext.user_default.light_tree_ab"

def _items(window: BlenderWindow, owner: str, prop: str) -> list[str]:
    """A dropdown's items in its menu's order. Dynamic enums (the engine list, the add-on's
    variants) list them only in the error for a value they lack."""
    return window.py(f"""
import ast
try:
    setattr({owner}, {prop!r}, "__no_such_item__")
except TypeError as e:
    out["items"] = list(ast.literal_eval(str(e).split(" not found in ")[1]))
""")["items"]


def _values(window: BlenderWindow, socket: str) -> list[str]:
    return _items(window, "bpy.context.scene.light_tree_ab", socket)


def _engines(window: BlenderWindow) -> list[str]:
    return _items(window, "bpy.context.scene.render", "engine")


def _state(window: BlenderWindow) -> dict:
    return window.py(f"""
s = bpy.context.scene
out["engine"] = s.render.engine
import importlib
out.update({{n: getattr(s.light_tree_ab, n)
            for n in importlib.import_module("{ADDON}.variants").SOCKETS}})
job = bpy.context.window_manager.light_tree_ab_job
out["job"] = [job.running, job.fraction, job.text]
out["windows"] = len(bpy.context.window_manager.windows)
out["render_job"] = bpy.app.is_job_running("RENDER")
""")


def _settled(window: BlenderWindow, prop: str, expected: str, timeout: float = 5) -> str:
    """The property's value once Blender has handled the click (a loaded machine may take a
    moment), or what it holds after `timeout`."""
    try:
        window.wait_for(lambda: _state(window)[prop] == expected, timeout, prop)
    except RuntimeError:
        pass
    return _state(window)[prop]


def _sockets(window: BlenderWindow) -> list[str]:
    """The variant sockets of the installed add-on (one dropdown each)."""
    return window.py(f"""
import importlib
out["sockets"] = list(importlib.import_module("{ADDON}.variants").SOCKETS)
""")["sockets"]


def _neutral(window: BlenderWindow) -> tuple[int, int]:
    """Where the mouse waits while a key is pressed: the Properties editor's tab bar below its
    tabs, over no button (a tooltip would cover the screenshots)."""
    return 12, window.height - 80


def _cycles_processes() -> list[str]:
    """Command lines of running bundled Cycles processes."""
    found = []
    for pid in filter(str.isdigit, os.listdir("/proc")):
        try:
            cmd = Path(f"/proc/{pid}/cmdline").read_bytes().replace(b"\0", b" ").decode()
        except OSError:
            continue
        if "cycles_bundle/cycles " in cmd:
            found.append(cmd)
    return found


def _x_window(window: BlenderWindow, name: str) -> tuple[int, int, int, int] | None:
    """(x, y, width, height) of the X window titled `name`, if any."""
    proc = subprocess.run(["xdotool", "search", "--name", name], env=window.env,
                          capture_output=True, text=True)
    for wid in proc.stdout.split():
        geo = subprocess.run(["xdotool", "getwindowgeometry", "--shell", wid], env=window.env,
                             capture_output=True, text=True).stdout
        g = dict(line.split("=") for line in geo.split())
        return int(g["X"]), int(g["Y"]), int(g["WIDTH"]), int(g["HEIGHT"])
    return None


class Panel:
    """The Properties editor's rows, found again whenever the layout may have moved."""

    def __init__(self, window: BlenderWindow) -> None:
        self.window = window
        self.x = int(window.width * 0.7)     # inside the value column of every row
        self.rows: dict[str, tuple[int, int]] = {}

    def scan(self) -> dict[str, tuple[int, int]]:
        self.rows = self.window.rows(self.x)
        return self.rows

    def pick(self, prop: str, value: str, items: list[str], shot: str | None = None) -> None:
        self.window.pick(self.rows[prop], self.x, items, value, shot)


@pytest.fixture(scope="module")
def window(installed, no_project_build, tmp_path_factory):
    work = tmp_path_factory.mktemp("window")
    blend = copy_blend("figure1", work)
    with BlenderWindow(blend, work) as w:
        yield w
        log = w.log.read_text()
    (Path(os.environ.get("LTAB_RESULTS", "/tmp")) / "window-blender.log").write_text(log)


@pytest.fixture(scope="module")
def panel(window) -> Panel:
    window.show_render_properties(ADDON)
    p = Panel(window)
    p.scan()
    return p


def _f12(window: BlenderWindow, exr: Path | None, what: str, timeout: float = 300) -> None:
    """F12 with the mouse over the main window; wait for the render's end; save the Render
    Result as EXR; close the render window with Esc, as a user does."""
    done = len([e for e in window.events() if e["event"] in ("render_complete", "render_cancel")])
    window.key("F12", *_neutral(window))
    window.wait_for(lambda: len([e for e in window.events() if e["event"] in
                                 ("render_complete", "render_cancel")]) > done, timeout, what)
    assert window.events()[-1]["event"] == "render_complete", window.events()[-3:]
    time.sleep(0.5)
    if exr is not None:
        window.py(f"bpy.data.images['Render Result'].save_render({str(exr)!r})")
        assert exr.is_file()
    geometry = _x_window(window, "Blender Render")
    if geometry is not None:
        x, y, w, h = geometry
        window.screenshot(f"window-f12-{exr.stem if exr else 'render'}")
        window.key("Escape", x + w // 2, y + h // 2)
        window.wait_for(lambda: _state(window)["windows"] == 1, 10, "the render window to close")


def _read_exr(path: Path) -> np.ndarray:
    import OpenImageIO as oiio
    image = oiio.ImageInput.open(str(path))
    try:
        return image.read_image(oiio.FLOAT)[:, :, :3].astype(np.float64)
    finally:
        image.close()


def test_default_layout_shows_the_panel(window):
    """The panel in the factory layout's narrow Properties editor: its dropdowns are there
    without scrolling. (Whether a label is cut, which Blender shows with "…", the screenshot
    shows a person.)"""
    window.show_render_properties(ADDON, maximize=False)
    window.screenshot("window-default-layout")
    # The factory layout's Properties editor fills the lower right: probe its value column.
    props = window.rows(int(window.width * 0.93), range(window.height // 3, window.height, 10))
    assert set(_sockets(window)) <= set(props), sorted(props)


def test_every_dropdown_value_picked_with_the_mouse(window, panel):
    """Each item of each variant dropdown clicked in its open menu: afterwards the property
    holds that value (a number Blender's menu mangled would read back as '')."""
    engines = _engines(window)
    panel.pick("engine", "LIGHT_TREE_AB", engines, shot="window-menu-engine")
    window.wait_for(lambda: _state(window)["engine"] == "LIGHT_TREE_AB", 5, "the engine")
    panel.scan()
    picked = 0
    sockets = _sockets(window)
    assert len(sockets) >= 3
    for socket in sockets:
        items = _values(window, socket)
        default = _state(window)[socket]
        # Every value, the default last: the next tests start from the defaults.
        order = [v for v in items if v != default] + [default]
        for i, value in enumerate(order):
            panel.pick(socket, value, items, shot=f"window-menu-{socket}" if i == 0 else None)
            got = _settled(window, socket, value)
            window.xdotool("mousemove", *_neutral(window))
            if i == 0:
                window.screenshot(f"window-picked-{socket}-{value}")
            assert got == value, (f"picked {socket}={value} from the menu, the property reads "
                                  f"{got!r}; Blender's log: " +
                                  " | ".join(sorted({l for l in window.log.read_text().splitlines()
                                                     if "matches no enum" in l})))
            picked += 1
    assert picked == sum(len(_values(window, s)) for s in sockets) >= 7
    assert "matches no enum" not in window.log.read_text()


def test_f12_matches_stock_cycles_and_energy_changes_the_image(window, panel):
    work = window.work
    settings = window.py("""
s = bpy.context.scene
s.render.resolution_percentage = 40
s.cycles.samples = 32
out.update(seed=s.cycles.seed, clamp=[s.cycles.sample_clamp_direct, s.cycles.sample_clamp_indirect],
           adaptive=s.cycles.use_adaptive_sampling, denoise=s.cycles.use_denoising)
import importlib
scene_export = importlib.import_module("bl_ext.user_default.light_tree_ab.export.scene")
scene_export.export_depsgraph(bpy.context.evaluated_depsgraph_get(), "/tmp/f12-check.xml")
import xml.etree.ElementTree as ET
i = ET.parse("/tmp/f12-check.xml").getroot().find(".//integrator").attrib
out["exported_clamp"] = [float(i["sample_clamp_direct"]), float(i["sample_clamp_indirect"])]
""")
    # Equal settings on both sides: the exporter passes the scene's clamp (Blender's default
    # indirect clamp of 10 here) as Blender's own Cycles reads it; no denoiser, no adaptivity.
    assert settings["exported_clamp"] == settings["clamp"]
    assert not settings["adaptive"] and not settings["denoise"]

    # The layout is the one the previous test scanned (the render window is closed again).
    _f12(window, work / "f12_default.exr", "F12 (defaults)")
    energies = _values(window, "light_tree_energy")
    panel.pick("light_tree_energy", "unscaled", energies)
    assert _settled(window, "light_tree_energy", "unscaled") == "unscaled"
    _f12(window, work / "f12_unscaled.exr", "F12 (unscaled)")
    panel.pick("light_tree_energy", "scaled", energies)
    assert _settled(window, "light_tree_energy", "scaled") == "scaled"
    panel.pick("engine", "CYCLES", _engines(window))
    window.wait_for(lambda: _state(window)["engine"] == "CYCLES", 5, "the engine")
    _f12(window, work / "f12_stock.exr", "F12 (stock Cycles)")
    panel.pick("engine", "LIGHT_TREE_AB", _engines(window))
    window.wait_for(lambda: _state(window)["engine"] == "LIGHT_TREE_AB", 5, "the engine")
    panel.scan()

    ours, unscaled, stock = (_read_exr(work / f"f12_{n}.exr") for n in
                             ("default", "unscaled", "stock"))
    assert ours.shape == stock.shape == (96, 128, 3)
    difference = abs(ours.mean() - stock.mean()) / stock.mean()
    print(f"F12 mean: ours {ours.mean():.6f}, stock Cycles {stock.mean():.6f}, "
          f"relative difference {difference:.2e}; unscaled {unscaled.mean():.6f}")
    assert difference < 1e-3
    assert not np.array_equal(unscaled, ours), "light_tree_energy=unscaled did not reach F12"


def test_esc_cancels_f12(window, panel):
    window.py("bpy.context.scene.cycles.samples = 100000\n"
              "bpy.context.scene.render.resolution_percentage = 100")
    cancels = len([e for e in window.events() if e["event"] == "render_cancel"])
    window.key("F12", *_neutral(window))
    window.wait_for(lambda: _cycles_processes(), 60, "the bundled Cycles to start")
    time.sleep(2.0)
    geometry = _x_window(window, "Blender Render")
    assert geometry is not None, "F12 opened no render window"
    x, y, w, h = geometry
    window.screenshot("window-f12-running")
    window.key("Escape", x + w // 2, y + h // 2)
    window.wait_for(lambda: len([e for e in window.events() if e["event"] == "render_cancel"])
                    > cancels, 20, "render_cancel after Esc")
    window.wait_for(lambda: not _cycles_processes(), 10, "the Cycles process to end")
    window.wait_for(lambda: not _state(window)["render_job"], 10, "the render job to end")
    window.screenshot("window-f12-cancelled")
    window.py("bpy.context.scene.cycles.samples = 32\n"
              "bpy.context.scene.render.resolution_percentage = 40")
    if _state(window)["windows"] > 1:
        x, y, w, h = _x_window(window, "Blender Render")
        window.key("Escape", x + w // 2, y + h // 2)
    window.wait_for(lambda: _state(window)["windows"] == 1, 10, "the render window to close")


def _snapshot(folder: Path) -> dict[str, tuple[str, int]]:
    return {p.name: (hashlib.sha256(p.read_bytes()).hexdigest(), p.stat().st_mode & 0o777)
            for p in folder.iterdir()}


def _ab_settings(window: BlenderWindow, out: Path, samples: int, seeds: int,
                 percentage: int) -> None:
    window.py(f"""
s = bpy.context.scene
s.light_tree_ab.ab_samples = {samples}
s.light_tree_ab.ab_seeds = {seeds}
s.light_tree_ab.ab_reference_samples = 64
s.light_tree_ab.ab_output = {str(out) + "/"!r}
s.render.resolution_percentage = {percentage}
""")


def _close_extra_windows(window: BlenderWindow) -> None:
    window.py("""
wm = bpy.context.window_manager
for w in list(wm.windows)[1:]:
    with bpy.context.temp_override(window=w):
        bpy.ops.wm.window_close()
""")


def _side_by_side_fits(window: BlenderWindow) -> bool:
    return window.py("""
out["fits"] = False
for w in bpy.context.window_manager.windows:
    for a in w.screen.areas:
        image = a.spaces.active.image if a.type == "IMAGE_EDITOR" else None
        if image is not None and image.name == "side_by_side.png":
            r = next(r for r in a.regions if r.type == "WINDOW")
            x0, y0 = r.view2d.view_to_region(0.0, 0.0, clip=False)
            x1, y1 = r.view2d.view_to_region(1.0, 1.0, clip=False)
            out["fits"] = -1 <= x0 < x1 <= r.width + 1 and -1 <= y0 < y1 <= r.height + 1
""")["fits"]


def test_ab_button_runs_in_the_background_and_esc_keeps_earlier_results(window, panel):
    out = window.work / "ab"
    _ab_settings(window, out, samples=8, seeds=3, percentage=25)
    panel.scan()
    assert "light_tree_ab.render_ab" in panel.rows, panel.rows
    button = panel.rows["light_tree_ab.render_ab"]
    window.click(panel.x, (button[0] + button[1]) // 2)
    window.xdotool("mousemove", *_neutral(window))
    window.wait_for(lambda: _state(window)["job"][1] > 0, 120, "the A/B to make progress")
    # Blender answers while the A/B runs: the harness's timer runs on the main loop.
    start = time.monotonic()
    state = _state(window)
    answer = time.monotonic() - start
    window.screenshot("window-ab-progress")
    assert state["job"][0] and "seed" in state["job"][2], state
    assert answer < 2.0, f"Blender took {answer:.1f} s to answer during the A/B"
    window.wait_for(lambda: not _state(window)["job"][0], 600, "the A/B to finish")
    report = json.loads((out / "report.json").read_text())
    assert report["seeds"] == 3 and len(report["variants"]) >= 2
    shown = window.py("""
out["images"] = [a.spaces.active.image.name for w in bpy.context.window_manager.windows
                 for a in w.screen.areas
                 if a.type == "IMAGE_EDITOR" and a.spaces.active.image is not None]
""")["images"]
    assert "side_by_side.png" in shown, shown
    # The whole side-by-side inside its editor (4.3.2's first screenshots had it zoomed with its
    # left panels cut off): the image's corners (0, 0) and (1, 1) in UV, in region pixels.
    window.wait_for(lambda: _side_by_side_fits(window), 15, "the side-by-side to fit its editor")
    time.sleep(0.5)
    window.screenshot("window-ab-done")
    _close_extra_windows(window)
    before = _snapshot(out)
    umask = os.umask(0)
    os.umask(umask)
    assert {mode for _, mode in before.values()} == {0o666 & ~umask}, before

    # A longer second run, cancelled with Esc once some of its renders are done.
    _ab_settings(window, out, samples=64, seeds=8, percentage=50)
    window.click(panel.x, (button[0] + button[1]) // 2)
    window.xdotool("mousemove", *_neutral(window))
    window.wait_for(lambda: _state(window)["job"][1] > 0.05, 300, "the second A/B's renders")
    window.screenshot("window-ab-second-run")
    window.key("Escape", *_neutral(window))
    window.wait_for(lambda: not _state(window)["job"][0], 60, "the A/B to stop after Esc")
    window.wait_for(lambda: not _cycles_processes(), 10, "the Cycles process to end")
    time.sleep(0.5)
    window.screenshot("window-ab-cancelled")
    assert _snapshot(out) == before, "the cancelled run changed the earlier results"
    assert "Light Tree A/B: A/B cancelled; the output folder keeps the earlier results" in \
        window.log.read_text()


def test_f12_that_fails_keeps_blender_running(window, panel):
    """An exporter bug (the AttributeError 5.x gave the old exporter, injected): F12 ends with
    one line in Blender's report and the console, the window and the harness answer as before,
    and the next F12 (the exporter back) renders."""
    window.py(f"""
import importlib
bpy.context.scene.render.engine = "LIGHT_TREE_AB"
m = importlib.import_module("{ADDON}.export.scene")
bpy.app.driver_namespace["ltab_export"] = m.export_depsgraph
def broken(depsgraph, path):
    for inst in depsgraph.object_instances:
        raise AttributeError("'CyclesMaterialSettings' object has no attribute 'x'")
m.export_depsgraph = broken
""")
    line = ("Light Tree A/B: internal error AttributeError: 'CyclesMaterialSettings' object "
            "has no attribute 'x' (traceback in the console)")
    before = window.log.read_text().count(line)
    window.key("F12", *_neutral(window))
    # A failed render fires no render_complete: wait for the line and the render job's end.
    window.wait_for(lambda: window.log.read_text().count(line) > before, 60, "F12's error line")
    window.wait_for(lambda: not _state(window)["render_job"], 30, "the render job to end")
    time.sleep(1.0)
    window.screenshot("window-f12-failed")
    state = _state(window)   # Blender answers
    window.py(f"""
import importlib
importlib.import_module("{ADDON}.export.scene").export_depsgraph = \
    bpy.app.driver_namespace["ltab_export"]
""")
    if state["windows"] > 1:   # the render window with the error: not what is tested here
        _close_extra_windows(window)
        window.wait_for(lambda: _state(window)["windows"] == 1, 10, "the render window to close")
    _f12(window, None, "F12 after the failed one")


def test_the_panel_names_what_cycles_4_3_cannot_render(window, panel):
    """A world sky in Blender 5's multiple-scattering model (4.3 has the single-scattering
    one only): the panel lists it, naming the world and node, and F12 reports it too."""
    if window.py("out['v'] = list(bpy.app.version)")["v"] < [5, 0]:
        pytest.skip("Blender 4.x has nothing that 4.3 lacks to show")
    count = "out['n'] = len(bpy.context.window_manager.light_tree_ab_findings.lines)"
    before = window.py(count)["n"]   # figure1's own sky may be one (compat.BEHAVIOUR)
    window.py("""
s = bpy.context.scene
bpy.app.driver_namespace["ltab_world"] = s.world.name if s.world else ""
w = s.world = bpy.data.worlds.new("Dusk")
nodes = w.node_tree.nodes   # 5.x: a new world has its node tree
sky = nodes.new("ShaderNodeTexSky")
sky.name = "Dusk Sky"
sky.sky_type = "MULTIPLE_SCATTERING"
bg = next(n for n in nodes if n.bl_idname == "ShaderNodeBackground")
w.node_tree.links.new(sky.outputs[0], bg.inputs["Color"])
""")
    window.settle()
    time.sleep(0.5)
    lines = window.py("out['lines'] = [l.text for l in "
                      "bpy.context.window_manager.light_tree_ab_findings.lines]")["lines"]
    window.show_render_properties(ADDON)
    time.sleep(0.5)
    window.screenshot("window-panel-findings")
    assert any("node 'Dusk Sky'" in l and "MULTIPLE_SCATTERING" in l for l in lines), lines
    window.py("""
s = bpy.context.scene
old = bpy.app.driver_namespace["ltab_world"]
s.world = bpy.data.worlds[old] if old else None
""")
    window.settle()
    assert window.py(count)["n"] == before
    panel.scan()
