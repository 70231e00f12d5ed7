"""Light Tree A/B: Blender add-on and tools for A/B rendering Cycles light tree variants.

The non-Blender modules (runner, variants, locate, optional_imports, background_job, compare,
figures, ab, report, export.xml_writer) import without `bpy`; the Blender side (preferences,
properties, ui, engine, operators) is imported by register() only. Registering needs neither
numpy, OpenImageIO nor matplotlib: what uses them imports them when it runs and says in one
line what is missing (optional_imports.py). Loads as a 4.2+ extension (blender_manifest.toml,
the zip of `make extension` carrying the patched Cycles in cycles_bundle/) and as a legacy
add-on (bl_info).
"""

bl_info = {
    "name": "Cycles Light Tree A/B",
    "author": "Light Tree A/B project",
    "version": (0, 3, 0),
    "blender": (4, 2, 0),
    "location": "Properties > Render > Sampling > Lights > Light Tree A/B",
    "description": "Toggle the patched Cycles' light tree energy variants, render through it "
                   "and A/B compare them",
    "category": "Render",
}

# Registration order: the preferences and settings first (the panel draws them), the engine
# before the panel (the panel polls for it); unregistration in reverse.
_MODULES = ("preferences", "properties", "findings", "engine", "operators", "ui")


def _modules():
    import importlib
    return [importlib.import_module(f"{__name__}.{name}") for name in _MODULES]


def register() -> None:
    for module in _modules():
        module.register()


def unregister() -> None:
    for module in reversed(_modules()):
        module.unregister()
