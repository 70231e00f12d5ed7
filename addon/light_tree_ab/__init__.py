"""Light Tree A/B: Blender add-on and tools for A/B rendering Cycles light tree variants."""
