# The suite's entry points. `make reproduce` and `make test` work on a fresh machine.
PYTHON ?= /usr/bin/python3
MODELS_DIR ?= ../shared/models
FRAMES_DIR ?= ../shared/bench/frames
SHARED_DIR ?= ../shared
BUILD_DIR ?= build
JOBS ?= $(shell nproc)
SHOOT_FRAMES ?= $(FRAMES_DIR)/shoot-1.json
comma := ,
ALL_MODELS := torusknot.obj,armadillo.obj,bunny.ply,bunny-closed.obj,golf.obj,teapot.obj,dragon.ply,car.stl

# QUICK=1: two models (one closed, one a polygon soup), 20 frames, into the build folder,
# so the committed results/ stay as the last full run left them.
# The drop scenario runs without `fcl` (FCL's public path): at 0.1 to 1 s a query, its
# thousands of step queries would take hours, and the shoot scenario already shows how it fails.
ifeq ($(QUICK),1)
  RESULTS_DIR ?= $(BUILD_DIR)/quick-results
  PAPER_DIR ?= $(BUILD_DIR)/quick-paper
  MODELS ?= golf.obj,teapot.obj
  DROP_MODELS ?= golf.obj
  DROP_ARGS ?= --drops 3
  SWEEP_MODELS ?= golf.obj,teapot.obj
  SWEEP_ARGS ?= --limit 5
  SCALING_ARGS ?= --frames 3 --sizes 2
  BENCH_LIMIT := --limit=20
  MIN_TIME ?= 0.1
else
  RESULTS_DIR ?= results
  PAPER_DIR ?= paper
  MODELS ?= $(ALL_MODELS)
  DROP_MODELS ?= torusknot.obj,bunny.ply
  DROP_ARGS ?=
  SWEEP_MODELS ?= torusknot.obj,bunny.ply,dragon.ply
  SWEEP_ARGS ?=
  SCALING_ARGS ?=
  BENCH_LIMIT :=
  MIN_TIME ?= 1
endif
DROP_METHODS ?= rssca,fcl-oriented,fast
# Where the FAST-like keeps its offline preprocessing (baselines/fast/README.md).
export FAST_CACHE_DIR ?= $(RESULTS_DIR)/cache/fast
# Each target that writes results records what produced them: results/provenance/TARGET.json.
PROVENANCE = mkdir -p $(RESULTS_DIR)/provenance && $(PYTHON) experiments/machine_info.py \
  $(RESULTS_DIR)/provenance/$@.json --build-dir $(BUILD_DIR) --command "make $@$(if $(QUICK), QUICK=$(QUICK))"
BENCH := $(BUILD_DIR)/bin/ccd-bench --models_dir=$(MODELS_DIR) --reference_dir=$(RESULTS_DIR)/reference \
         --min_time=$(MIN_TIME) $(BENCH_LIMIT)

# Debian packages the suite builds and runs with; `make deps` installs the missing ones.
DEB_PACKAGES := cmake g++ make python3 libeigen3-dev libassimp-dev nlohmann-json3-dev libgtest-dev libbenchmark-dev libfcl-dev libqhull-dev \
  python3-pandas python3-matplotlib python3-pytest latexmk texlive-latex-recommended texlive-fonts-recommended

.PHONY: deps build test reproduce shoot drop bench check-results clean plots paper

deps:
	@missing=""; \
	for p in $(DEB_PACKAGES); do \
	  dpkg-query -W -f='$${Status}\n' $$p 2>/dev/null | grep -q '^install ok installed$$' || missing="$$missing $$p"; \
	done; \
	if [ -z "$$missing" ]; then echo "deps: all $(words $(DEB_PACKAGES)) packages present"; \
	else \
	  echo "deps: installing$$missing"; \
	  SUDO=$$( [ "$$(id -u)" = 0 ] || echo sudo ); \
	  $$SUDO apt-get update && DEBIAN_FRONTEND=noninteractive $$SUDO apt-get install -y --no-install-recommends $$missing; \
	fi

$(BUILD_DIR)/CMakeCache.txt:
	cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=Release

build: $(BUILD_DIR)/CMakeCache.txt
	cmake --build $(BUILD_DIR) -j $(JOBS)

# Unit tests, then the quick set through the same commands as the full run, checked.
test: deps build
	cd $(BUILD_DIR) && ctest --output-on-failure -j $(JOBS)
	$(MAKE) --no-print-directory reproduce QUICK=1
	$(PYTHON) experiments/check_results.py $(BUILD_DIR)/quick-results --frames 20
	$(PYTHON) -m pytest -q analysis/tests

# Every scenario from scratch: references, every method on every model, into RESULTS_DIR.
reproduce: deps build
	rm -rf $(RESULTS_DIR)/reference
	mkdir -p $(RESULTS_DIR)
	$(PYTHON) experiments/machine_info.py $(RESULTS_DIR)/machine.json --build-dir $(BUILD_DIR) \
	  --command "make reproduce$(if $(QUICK), QUICK=$(QUICK))"
	$(MAKE) --no-print-directory pieces
	$(MAKE) --no-print-directory shoot
	$(MAKE) --no-print-directory drop
	$(MAKE) --no-print-directory stability
	$(MAKE) --no-print-directory sweep
	$(MAKE) --no-print-directory scaling
	$(MAKE) --no-print-directory paper   # runs plots first

shoot: build
	$(PROVENANCE)
	$(BENCH) --scenario=shoot --frames=$(SHOOT_FRAMES) --models=$(MODELS) \
	  --out=$(RESULTS_DIR)/shoot.csv --models_out=$(RESULTS_DIR)/models.csv \
	  --benchmark_out=$(RESULTS_DIR)/shoot-benchmark.json --benchmark_out_format=json

# The FAST-like's offline preprocessing, from scratch: convex pieces and times per model.
# Exit status 3 only says some model is not a closed 2-manifold (a row says which and why).
.PHONY: pieces
pieces: build
	$(PROVENANCE)
	$(BUILD_DIR)/bin/fast-decompose --cache $(FAST_CACHE_DIR) --csv $(RESULTS_DIR)/fast-pieces.csv \
	  $(addprefix $(MODELS_DIR)/,$(subst $(comma), ,$(MODELS))) || [ $$? -eq 3 ]

# The drop scenario: the step queries of a simulation recorded once, then every method.
drop: build
	$(PROVENANCE)
	mkdir -p $(RESULTS_DIR)/frames
	for m in $(subst $(comma), ,$(DROP_MODELS)); do \
	  $(BUILD_DIR)/bin/ccd-drop --model $(MODELS_DIR)/$$m --out $(RESULTS_DIR)/frames/drop-$${m%.*}.json $(DROP_ARGS) \
	  || exit 1; \
	done
	$(BENCH) --scenario=drop --frames=$(RESULTS_DIR)/frames/drop-{model}.json --models=$(DROP_MODELS) \
	  --methods=$(DROP_METHODS) --out=$(RESULTS_DIR)/drop.csv \
	  --benchmark_out=$(RESULTS_DIR)/drop-benchmark.json --benchmark_out_format=json

# The shoot-1 driver of the RSS-CA and baselines issues: every method on the torus knot
# and the golf ball, with RSS-CA's goals against what it measured.
bench: build
	$(BUILD_DIR)/bin/ccd-bench --models_dir=$(MODELS_DIR) --frames=$(SHOOT_FRAMES) \
	  --models=torusknot.obj,golf.obj --reference_dir=$(BUILD_DIR)/bench-reference --goals

# The stability set (experiments/README.md, "Stability"): cases with known answers written
# by the suite, every method on each in a child process with a time limit. A few minutes.
.PHONY: stability
stability: build
	$(PROVENANCE)
	rm -rf $(RESULTS_DIR)/stability-cases
	$(BUILD_DIR)/bin/ccd-stability-gen --out $(RESULTS_DIR)/stability-cases --reference --quiet
	$(PYTHON) experiments/run_stability.py --build-dir $(BUILD_DIR) --cases $(RESULTS_DIR)/stability-cases \
	  --out $(RESULTS_DIR)/stability.csv

# Speed against accuracy (experiments/run_sweep.py): each method over its settings.
.PHONY: sweep scaling
sweep: build
	$(PROVENANCE)
	$(PYTHON) experiments/run_sweep.py --bench $(BUILD_DIR)/bin/ccd-bench --models-dir $(MODELS_DIR) \
	  --frames $(SHOOT_FRAMES) --out-dir $(RESULTS_DIR) --models $(SWEEP_MODELS) $(SWEEP_ARGS)

# How cost grows (experiments/run_scaling.py): one family at growing sizes, up to 1M triangles.
# The generated models go into the build folder, not the repository.
scaling: build
	$(PROVENANCE)
	$(PYTHON) experiments/run_scaling.py --bench $(BUILD_DIR)/bin/ccd-bench --models-dir $(MODELS_DIR) \
	  --gen-models $(SHARED_DIR)/bench/gen_models.py --shoot-frames $(SHOOT_FRAMES) \
	  --models-out $(BUILD_DIR)/scaling-models --out-dir $(RESULTS_DIR) $(SCALING_ARGS)

# Tables, figures (results/tables, results/figures) and the paper's numbers from RESULTS_DIR.
# QUICK=1 writes the paper into build/quick-paper, so paper/ keeps the full run's numbers.
plots:
	$(PYTHON) -m analysis --results $(RESULTS_DIR) --numbers $(PAPER_DIR)/numbers.tex \
	  --models-dir $(MODELS_DIR) --shoot-frames $(SHOOT_FRAMES)

paper: plots
	$(if $(filter paper,$(PAPER_DIR)),,cp paper/paper.tex $(PAPER_DIR)/)
	cd $(PAPER_DIR) && latexmk -pdf -interaction=nonstopmode -halt-on-error paper.tex

check-results:
	$(PYTHON) experiments/check_results.py $(RESULTS_DIR)

clean:
	rm -rf $(BUILD_DIR)

# A new run against another (analysis/compare.py): `make compare BASE=DIR [NEW=DIR]` writes
# NEW/compare.md and NEW/compare.csv; exit status 1 when an answer correct in BASE is not in NEW.
.PHONY: compare
NEW ?= $(RESULTS_DIR)
compare:
	$(if $(BASE),,$(error compare: BASE=DIR, the results folder to compare against, is required))
	$(PYTHON) -m analysis.compare $(BASE) $(NEW)
