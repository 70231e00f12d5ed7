# Light Tree A/B. `make demo` runs the main job, `make test` runs every test; each sets up what
# it needs (Debian packages, base source, the three Cycles builds: unpatched, patched, oracle, the Python venv), idempotently.
PYTHON ?= python3
VENV := .venv
PY := $(VENV)/bin/python
BUILD_DIR ?= $(CURDIR)/build

.PHONY: all deps build venv test test-cpp test-py demo demo-xml scenes fidelity screenshot bench-overhead clean \
        bundle extension test-blender test-versions rna-table

all: build venv

deps:
	scripts/install_deps.sh

build:
	BUILD_DIR=$(BUILD_DIR) scripts/build.sh

# The patched binary with every library it needs outside glibc, $ORIGIN runpaths (runs on
# bookworm, trixie and newer), and the extension zip with it inside, built by Blender's own
# `extension build` in a Debian trixie root (scripts/blender_root.sh trixie, cached outside the repo).
BUNDLE_DIR := $(BUILD_DIR)/bundle/cycles_bundle
bundle: build
	scripts/bundle.sh $(BUILD_DIR)/patched/bin/cycles $(BUNDLE_DIR)

extension: bundle
	scripts/extension.sh $(BUNDLE_DIR) dist

# The real clients: Debian trixie's Blender 4.3.2 and sid's Blender 5.2.2 under Xvfb, the zip
# installed with Blender's own command, the panel driven with xdotool (screenshots in
# results/test-blender/<suite>/).
test-blender: extension
	scripts/test_blender.sh trixie
	scripts/test_blender.sh sid

# The exporter and fidelity tests on Blender 4.2.23, 4.5.18, 5.0.1 (Python 3.11 venvs in .venvs/)
# and 5.2.3 (Python 3.13, in the trixie root), each against its own Cycles
# (scripts/blender_versions/versions.txt); 4.3.0 runs in `make test`'s pytest.
test-versions: build venv bundle
	-$(PY) scripts/real_blends/fetch_blends.py
	LTAB_BUILD_DIR=$(BUILD_DIR) scripts/blender_versions/test_matrix.sh

# docs/blender-versions-table.md from the committed RNA dumps and export/compat.py's rules.
rna-table:
	$(PYTHON) scripts/blender_versions/rna_table.py

# Python 3.11 (bpy 4.3.0 is a cp311 wheel); the stamp re-installs when requirements change.
$(VENV)/.stamp: requirements.txt
	@$(PYTHON) -c 'import sys; sys.exit(sys.version_info[:2] != (3, 11))' || \
	  { echo "make: bpy 4.3.0 needs Python 3.11; set PYTHON=python3.11" >&2; exit 1; }
	@$(PYTHON) -c 'import ensurepip' 2>/dev/null || \
	  apt-get install -y -q --no-install-recommends python3-venv
	$(PYTHON) -m venv $(VENV)
	$(VENV)/bin/pip install -q --upgrade pip
	$(VENV)/bin/pip install -q -r requirements.txt
	touch $@

venv: $(VENV)/.stamp

# pytest (the series' GoogleTests, the exporter, the venv's bpy 4.3.0), the other Blender
# versions, then the real Blenders.
LTAB_CACHE ?= $(HOME)/.cache/light-tree-ab
test: build venv
	LTAB_BUILD_DIR=$(BUILD_DIR) LTAB_STOCK_CACHE=$(LTAB_CACHE)/fidelity-stock $(PY) -m pytest -q tests
	$(MAKE) test-versions
	$(MAKE) test-blender

# The A/B of the demo .blend (the Figure-1 mix plus what every variant acts on: narrow-spread
# area lights, a textured emitter, a cluster of point lights, a Nishita sky with its sun; see
# docs/demo.md) through the add-on's exporter (results/demo/).
demo: build venv
	LTAB_BUILD_DIR=$(BUILD_DIR) $(PY) scripts/ab_render.py blend_files/demo.blend \
	  --samples 16 --seeds 4 --reference-samples 512 --percentage 60 --out results/demo

# The earlier demo: the built-in Figure-1-like XML scene, one seed.
demo-xml: build venv
	LTAB_BUILD_DIR=$(BUILD_DIR) $(PY) scripts/demo.py --out results/demo-xml

# Re-make blend_files/ (committed) from scripts/make_scenes.py.
scenes: venv
	$(PY) scripts/make_scenes.py

# Exporter fidelity against stock Blender, every scene (the test's numbers, printed).
fidelity: build venv
	LTAB_BUILD_DIR=$(BUILD_DIR) $(PY) scripts/fidelity.py blend_files/*.blend \
	  --json results/fidelity/fidelity.json

# The panel in a real Blender window (Debian trixie's blender in the cached root, ~2 GB).
screenshot: extension
	scripts/screenshot.sh

bench-overhead: build venv
	LTAB_BUILD_DIR=$(BUILD_DIR) $(PY) scripts/bench_overhead.py

clean:
	rm -rf $(BUILD_DIR) results

# The convergence benchmark (scripts/bench.py): every scene × variant × samples ladder × seeds,
# results/bench/<UTC date>/ (resumable; BENCH_ARGS=--quick for a minute's run).
.PHONY: bench
bench: build venv
	LTAB_BUILD_DIR=$(BUILD_DIR) $(PY) scripts/bench.py $(BENCH_ARGS)
