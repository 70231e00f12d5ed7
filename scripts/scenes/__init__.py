"""Scene fixtures of the tests and benchmarks (not the add-on's: it ships only what Blender
loads): `builtin_scenes`, the project's Cycles XML scenes by name, and `stress_scenes`, the
stress matrix. Both write through the add-on's XML writer, so `addon/` must be on `sys.path`
(the scripts and tests/conftest.py put it there), and `scripts/` for this package.
"""
