"""Exporters from scene descriptions to Cycles XML."""
