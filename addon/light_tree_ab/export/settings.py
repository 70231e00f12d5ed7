"""Render settings → Cycles XML integrator, film and background sockets, after
`sync_integrator()`, `sync_film()` (intern/cycles/blender/sync.cpp) and the end of
`sync_world()` (blender/shader.cpp), for a final (not viewport) render. No `bpy` import.
"""
from __future__ import annotations

import math
from typing import Any, Callable

from . import compat

_PATH_RAY = {"camera": 1 << 0, "transmission": 1 << 2, "diffuse": 1 << 3, "glossy": 1 << 4,
             "scatter": 1 << 7}   # PATH_RAY_* in kernel/types.h


def hash_uint2(kx: int, ky: int) -> int:
    """Cycles' hash_uint2() (Bob Jenkins' lookup3 final mix, util/hash.h)."""
    mask = 0xFFFFFFFF

    def rot(x: int, k: int) -> int:
        return ((x << k) | (x >> (32 - k))) & mask

    a = b = c = (0xDEADBEEF + (2 << 2) + 13) & mask
    a = (a + kx) & mask
    b = (b + ky) & mask
    c ^= b; c = (c - rot(b, 14)) & mask
    a ^= c; a = (a - rot(c, 11)) & mask
    b ^= a; b = (b - rot(a, 25)) & mask
    c ^= b; c = (c - rot(b, 16)) & mask
    a ^= c; a = (a - rot(c, 4)) & mask
    b ^= a; b = (b - rot(a, 14)) & mask
    c ^= b; c = (c - rot(b, 24)) & mask
    return c


def _to_int32(u: int) -> int:
    return u - (1 << 32) if u >= 1 << 31 else u


def integrator(scene: Any, warn: Callable[[str], None]) -> dict[str, Any]:
    c = scene.cycles
    compat.audit(c, f"scene '{scene.name}'", warn)
    attrs: dict[str, Any] = {
        "min_bounce": c.min_light_bounces, "max_bounce": c.max_bounces,
        "max_diffuse_bounce": c.diffuse_bounces, "max_glossy_bounce": c.glossy_bounces,
        "max_transmission_bounce": c.transmission_bounces,
        "max_volume_bounce": c.volume_bounces,
        "transparent_min_bounce": c.min_transparent_bounces,
        "transparent_max_bounce": c.transparent_max_bounces,
        "volume_max_steps": c.volume_max_steps, "volume_step_rate": c.volume_step_rate,
        "caustics_reflective": c.caustics_reflective,
        "caustics_refractive": c.caustics_refractive, "filter_glossy": c.blur_glossy,
        "sample_clamp_direct": c.sample_clamp_direct,
        "sample_clamp_indirect": c.sample_clamp_indirect,
        "use_light_tree": c.use_light_tree,
        "light_sampling_threshold": c.light_sampling_threshold,
        "use_adaptive_sampling": c.use_adaptive_sampling,
        "adaptive_threshold": c.adaptive_threshold,
        "adaptive_min_samples": c.adaptive_min_samples,
    }
    seed = c.seed
    if c.use_animated_seed:
        seed = _to_int32(hash_uint2(scene.frame_current, c.seed))
    attrs["seed"] = seed

    # Final renders: AUTOMATIC is pure blue noise; "advanced" patterns need the developer UI,
    # without which Blender falls back to blue noise too.
    pattern = {"TABULATED_SOBOL": "tabulated_sobol"}.get(c.sampling_pattern, "blue_noise_pure")
    attrs["sampling_pattern"] = pattern
    scrambling = c.scrambling_distance
    if c.auto_scrambling_distance:
        samples = c.samples or 4096
        if c.use_adaptive_sampling:
            samples = min(samples, c.adaptive_min_samples)
        scrambling *= 4.0 / math.sqrt(samples) if samples > 0 else math.inf
    if pattern != "tabulated_sobol":
        scrambling = 1.0
    attrs["scrambling_distance"] = scrambling
    attrs["ao_bounces"] = c.ao_bounces_render if c.use_fast_gi else 0
    world = scene.world
    if world is not None:
        factor = world.light_settings.ao_factor
        replace = c.fast_gi_method == "REPLACE"
        attrs["ao_factor"] = factor if c.use_fast_gi and replace else 0.0
        attrs["ao_additive_factor"] = factor if c.use_fast_gi and not replace else 0.0
        attrs["ao_distance"] = world.light_settings.distance
    else:
        attrs.update(ao_factor=0.0, ao_additive_factor=0.0, ao_distance=10.0)
    if c.use_guiding:
        warn("path guiding is not exported (the standalone is built without OpenPGL)")
    if c.use_denoising:
        warn("denoising is not exported (the standalone is built without OpenImageDenoise); "
             "the render is not denoised")
    return attrs


def film(scene: Any, view_layer: Any) -> dict[str, Any]:
    c = scene.cycles
    ftype = c.pixel_filter_type.lower()
    attrs: dict[str, Any] = {"exposure": c.film_exposure, "filter_type": ftype,
                             "filter_width": 1.0 if ftype == "box" else c.filter_width,
                             "use_approximate_shadow_catcher":
                                 not view_layer.cycles.use_pass_shadow_catcher}
    if scene.world is not None:
        mist = scene.world.mist_settings
        attrs.update(mist_start=mist.start, mist_depth=mist.depth,
                     mist_falloff={"QUADRATIC": 2.0, "LINEAR": 1.0,
                                   "INVERSE_QUADRATIC": 0.5}[mist.falloff])
    return attrs


def background(scene: Any, view_layer: Any) -> dict[str, Any]:
    """The Background node's own sockets: ray visibility, film transparency, use_shader."""
    world = scene.world
    attrs: dict[str, Any] = {}
    if world is not None:
        vis = world.cycles_visibility
        attrs["visibility"] = sum(bit for name, bit in _PATH_RAY.items() if getattr(vis, name))
    transparent = scene.render.film_transparent
    attrs["transparent"] = transparent
    attrs["transparent_glass"] = transparent and scene.cycles.film_transparent_glass
    attrs["transparent_roughness_threshold"] = (scene.cycles.film_transparent_roughness
                                                if transparent else 0.0)
    attrs["use_shader"] = view_layer.use_sky
    return attrs
