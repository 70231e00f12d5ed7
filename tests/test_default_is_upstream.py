"""At its defaults the patched build is upstream 4.3.2: the same pixels, bit for bit, on 20 random
light rigs of 10 lights each (every light kind and shape, spreads, normalize, non-uniform scale,
textured emission, lights in a volume, four kinds of world); the unpatched instruction stream
for every default light tree function of the CPU kernel, and the unpatched layout of the
integrator state and the kernel data (`scripts/check_default_code.py`, with negative
controls)."""
from __future__ import annotations

import re
import subprocess
import sys

import pytest

import random_light_scenes
from conftest import BUILD, REPO, render
from light_tree_ab import compare

SEEDS = range(20)


def test_the_matrix_covers_every_kind(tmp_path):
    # tmp_path, not results/: a fresh clone has no results/ folder.
    kinds, worlds = set(), set()
    for seed in SEEDS:
        info = random_light_scenes.write(seed, tmp_path / "matrix-probe.xml")
        kinds.update(info["kinds"])
        worlds.add(info["world"])
    assert kinds == set(random_light_scenes.LIGHT_KINDS)
    assert worlds == set(random_light_scenes.WORLDS)
    assert len(SEEDS) * random_light_scenes.LIGHTS_PER_SCENE >= 200


@pytest.mark.parametrize("seed", SEEDS)
def test_default_renders_bit_identically(seed, tmp_path, patched, unpatched):
    xml = tmp_path / f"rig{seed}.xml"
    random_light_scenes.write(seed, xml)
    a = render(patched, xml, tmp_path / "patched.exr", samples=4, seed=seed)
    b = render(unpatched, xml, tmp_path / "unpatched.exr", samples=4, seed=seed)
    assert a.any(), f"rig {seed} renders black: the scene is broken"
    assert compare.bit_identical(a, b), (
        f"rig {seed}: max |patched - unpatched| = {abs(a - b).max()}, "
        f"{int((a != b).any(axis=2).sum())} pixels differ")


CHECK = REPO / "scripts" / "check_default_code.py"


def _check(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, str(CHECK), *args], capture_output=True, text=True,
                          timeout=600)


def test_default_build_is_upstream_code():
    """check_default_code.py: every default light tree function has the unpatched instruction
    stream (light_tree_sample and light_tree_pdf with the switch's instructions inserted), and
    IntegratorStateCPU, KernelIntegrator and KernelData the unpatched layout."""
    proc = _check("--build", str(BUILD))
    assert proc.returncode == 0, proc.stdout[-4000:] + proc.stderr[-2000:]
    assert "default build: OK" in proc.stdout
    for name in ("IntegratorStateCPU", "KernelIntegrator", "KernelData"):
        assert re.search(rf"ccl::{name} .* same layout", proc.stdout), proc.stdout[-3000:]


def test_the_layout_check_fails_on_the_oracle_build():
    """Negative control: the oracle build keeps its probabilities in the integrator state (512
    bytes more), so its IntegratorStateCPU must be reported."""
    proc = _check("--build", str(BUILD), "--patched", "oracle")
    assert proc.returncode == 1, proc.stdout[-3000:] + proc.stderr[-2000:]
    assert re.search(r"ccl::IntegratorStateCPU +50536 .* 51048 .* DIFFERS", proc.stdout), \
        proc.stdout[-3000:]
    assert "light_oracle" in proc.stdout and "default build: FAILED" in proc.stdout


# Stand-ins for kernel/light/tree.h: functions named as the light tree's, compiled as the
# unpatched build (one template parameter) and as the patched one (`extended` added, and the
# switch to the extended traversal's entry points in light_tree_sample and light_tree_pdf).
STAND_IN = """
#ifndef PATCHED
#  define TEMPLATE template<bool in_volume_segment>
#else
#  define TEMPLATE template<bool in_volume_segment, bool extended = false>
#endif
#ifndef SCALE
#  define SCALE 0.5f
#endif
namespace ccl {
#ifdef PATCHED
/* The switch to the extended traversal, as in the series: a flag read through a pointer the
 * function has (the kernel's `kernel_data.integrator.light_tree_extended`). */
__attribute__((noinline)) float light_tree_sample_extended(const float *x, int n);
__attribute__((noinline)) float light_tree_pdf_extended(const float *x, int n);
#  define SWITCH(entry) \
    if constexpr (!extended) { \
      if (x[-1] != 0.0f) { \
        return entry(x, n); \
      } \
    }
#else
#  define SWITCH(entry)
#endif
#ifdef SHIFT
/* Code before the others: every address moves. */
__attribute__((noinline)) float light_tree_unrelated(const float *x)
{
  return x[0] * x[1] + x[2] * 7.0f;
}
#endif
TEMPLATE __attribute__((noinline)) float light_tree_emitter_importance(const float *x, int n)
{
  float s = 0.0f;
  for (int i = 0; i < n; i++) {
    s += (x[i] > 1.0f) ? x[i] * SCALE : x[i] * 3.0f;
  }
  return s;
}
TEMPLATE __attribute__((noinline)) float light_tree_node_importance(const float *x, int n)
{
  return light_tree_emitter_importance<in_volume_segment>(x, n) * 2.0f + 1.25f;
}
TEMPLATE __attribute__((noinline)) float light_tree_pdf(const float *x, int n)
{
  SWITCH(light_tree_pdf_extended)
  return light_tree_node_importance<in_volume_segment>(x, n) / (1.0f + n);
}
TEMPLATE __attribute__((noinline)) float light_tree_to_local_space(const float *x, int n)
{
  switch (n) { /* A jump table. */
    case 0:
      return x[0] * 3.0f;
#ifndef SWAP
    case 1:
      return x[1] - x[2];
    case 2:
      return x[2] + 5.0f;
#else
    case 2:
      return x[1] - x[2];
    case 1:
      return x[2] + 5.0f;
#endif
    case 3:
      return x[3] * x[0];
    case 4:
      return x[4] / 7.0f;
    case 5:
      return -x[5];
    default:
      return 0.75f;
  }
}
TEMPLATE __attribute__((noinline)) float light_tree_sample(const float *x, int n)
{
  SWITCH(light_tree_sample_extended)
#ifdef EXTRA_CALL
  if (n > 100) {
    return light_tree_node_importance<in_volume_segment, true>(x, n);
  }
#endif
  float p = 0.0f;
  for (int i = 0; i < n; i++) {
    p += light_tree_pdf<in_volume_segment>(x + i, n - i);
  }
  return p > 4.0f ? p : light_tree_to_local_space<in_volume_segment>(x, n);
}
float entry(const float *x, int n)
{
  return light_tree_sample<true>(x, n) + light_tree_sample<false>(x, n);
}
}  // namespace ccl
"""


@pytest.mark.parametrize("flags, passes", [
    (["-DPATCHED"], True),                      # the same code, other names, the switch
    (["-DPATCHED", "-DSHIFT"], True),           # the same at other addresses
    (["-DPATCHED", "-DEXTRA_CALL"], False),     # an entry point calls an extended function
    (["-DPATCHED", "-DSCALE=0.25f"], False),    # one constant differs
    (["-DPATCHED", "-DSWAP"], False),           # two entries of a jump table swapped
    (["-DPATCHED", "-O1"], False),              # other instructions
])
def test_the_instruction_check_on_objects_that_differ(tmp_path, flags, passes):
    """Negative controls of the instruction comparison on two small objects (g++ -O2):
    addresses and template names are normalised away, and the entry points may hold the switch;
    an entry point that calls more, a changed constant, two cases of a jump table swapped or
    other code is reported."""
    source = tmp_path / "tree.cpp"
    source.write_text(STAND_IN)
    objects = []
    for name, extra in (("unpatched", []), ("patched", flags)):
        objects.append(tmp_path / f"{name}.o")
        subprocess.run(["g++", "-std=c++17", "-O2", *extra, "-c", str(source), "-o",
                        str(objects[-1])], check=True)
    proc = _check("--objects", *map(str, objects))
    assert proc.returncode == (0 if passes else 1), proc.stdout[-3000:] + proc.stderr[-2000:]
    assert ("default build: OK" if passes else "DIFFERS") in proc.stdout, proc.stdout[-3000:]
