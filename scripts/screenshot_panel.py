"""The panel in a real Blender window, for a person to look at (`make screenshot`): run with the
trixie root's Python by scripts/screenshot.sh, after the extension zip was installed there. Opens
figure1.blend in Debian's Blender under Xvfb and writes the Properties ▸ Render tab with
Sampling ▸ Lights ▸ Light Tree A/B open, in the factory layout and maximized, to $LTAB_RESULTS
(default-layout.png, panel.png)."""
import shutil
import sys
import tempfile
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent / "test_blender"))

from xwindow import BlenderWindow  # noqa: E402

PROJECT = Path(__file__).resolve().parents[1]
ADDON = "bl_ext.user_default.light_tree_ab"

with tempfile.TemporaryDirectory() as tmp:
    blend = Path(shutil.copy(PROJECT / "blend_files" / "figure1.blend", tmp))
    with BlenderWindow(blend, Path(tmp)) as window:
        window.show_render_properties(ADDON, maximize=False)
        print("screenshot:", window.screenshot("default-layout"))
        window.show_render_properties(ADDON)
        print("screenshot:", window.screenshot("panel"))
