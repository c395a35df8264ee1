# The suite's entry points. `make reproduce` and `make test` work on a fresh machine.
PYTHON ?= /usr/bin/python3
# The shared data (models, frames, gen_models.py): one variable points the suite at it.
SHARED_DIR ?= ../shared
MODELS_DIR ?= $(SHARED_DIR)/models
FRAMES_DIR ?= $(SHARED_DIR)/bench/frames
BUILD_DIR ?= build
JOBS ?= $(shell nproc)
ALL_MODELS := torusknot.obj,armadillo.obj,bunny.ply,bunny-closed.obj,golf.obj,teapot.obj,dragon.ply,car.stl

# QUICK=1: two frame sets, two models (one closed, one a polygon soup), 20 frames, into the
# build folder, so the committed results/ stay as the last full run left them.
ifeq ($(QUICK),1)
  RESULTS_DIR ?= $(BUILD_DIR)/quick-results
  PAPER_DIR ?= $(BUILD_DIR)/quick-paper
  SHOOT_SETS ?= shoot-1 shoot-3
  MODELS ?= golf.obj,teapot.obj
  DROP_MODELS ?= golf.obj
  DROP_ARGS ?= --drops 3
  SWEEP_MODELS ?= golf.obj,teapot.obj
  SWEEP_ARGS ?= --limit 5
  SWEEP_ABLATION_SET ?= $(word 2,$(SHOOT_SETS))
  SWEEP_ABLATION_MODELS ?= golf.obj
  SCALING_ARGS ?= --frames 3 --sizes 2
  FRAMES_LIMIT := 20
  SEED_SWEEP_SEEDS ?= 200-201
  SEED_SWEEP_BENCH ?= 1
  SEED_SWEEP_MIN_TIME ?= 0.1
  SEED_SWEEP_DIR ?= $(BUILD_DIR)/quick-seed-sweep
  # fcl on every frame of the quick set, as every other method (check_results.py --frames 20).
  FCL_EXTRA_FRAMES ?= 20
  MIN_TIME ?= 0.1
else
  RESULTS_DIR ?= results
  PAPER_DIR ?= paper
  # Every public shoot set (../shared/bench/scenario.md): shoot-2 is shoot-1's distribution
  # with another seed.
  SHOOT_SETS ?= shoot-1 shoot-2 shoot-3 shoot-4
  MODELS ?= $(ALL_MODELS)
  DROP_MODELS ?= torusknot.obj,bunny-closed.obj,bunny.ply
  DROP_ARGS ?=
  SWEEP_MODELS ?= torusknot.obj,bunny.ply,dragon.ply
  SWEEP_ARGS ?=
  SWEEP_ABLATION_SET ?= shoot-3
  SWEEP_ABLATION_MODELS ?= torusknot.obj,car.stl
  SCALING_ARGS ?=
  FRAMES_LIMIT :=
  MIN_TIME ?= 1
endif
# The frames of the single-set targets (bench, sweep, scaling, plots): the first shoot set.
SHOOT_FRAMES ?= $(FRAMES_DIR)/$(firstword $(SHOOT_SETS)).json
# The drop runs every method of the registry but these: FCL's public path, at 0.1 to 4 s a
# query, would take hours over thousands of steps (the shoot scenario shows how it fails).
DROP_SKIP_METHODS ?= fcl
# FCL's public path (0.1 to 4 s a query) runs only this many frames of the shoot sets after the first.
FCL_EXTRA_FRAMES ?= 10
# The methods of the tightest ratio target (0.5 x the FAST-like's), timed in one line of each
# model and frame set, ROUNDS rounds each in a random order, so that a slow spell of the
# machine falls on both (README.md, "Cells").
TIMED_TOGETHER ?= rssca-toc,fast
ROUNDS ?= 5
# How the cells run (README.md, "Cells"): serial, parallel (GNU parallel, PARALLEL_ARGS passed
# through), or slurm (writes a job-array script over cells.txt).
RUN_WITH ?= serial
PARALLEL_ARGS ?=
# RUN_WITH=parallel on one machine: timed cells at once, each pinned to a core of its own.
TIMED_JOBS ?= 1
# Untimed work at once (the FAST-like's decomposition, references, drop simulations; the
# sweep's references): serial, a number of cores; parallel, GNU parallel's -j per machine.
UNTIMED_JOBS ?= $(JOBS)
# The sweep's second frame set: the ablation of SWEEP_ABLATION_METHODS on SWEEP_ABLATION_MODELS
# (the RSS-CA issue: rssca-toc on shoot-3 for the torus knot and the car); empty: none.
SWEEP_ABLATION_METHODS ?= rssca-toc
# Scaling runs every method of the registry but these: FCL's public path (seconds a query at
# 1M triangles), and the FAST-like, whose virtual-face
# decomposition of the larger sizes takes longer than the whole run (README.md, "Run time").
SCALING_SKIP_METHODS ?= fcl,fast
# Where the FAST-like keeps its offline preprocessing (baselines/fast/README.md).
export FAST_CACHE_DIR ?= $(RESULTS_DIR)/cache/fast
# Each target that writes results records what produced them: results/provenance/TARGET.json.
PROVENANCE = mkdir -p $(RESULTS_DIR)/provenance && $(PYTHON) experiments/runners/machine_info.py \
  $(RESULTS_DIR)/provenance/$@.json --build-dir $(BUILD_DIR) --command "make $@$(if $(QUICK), QUICK=$(QUICK))" \
  --outputs $(RESULTS_DIR) --outputs $(PAPER_DIR)/numbers.tex --outputs $(PAPER_DIR)/paper.pdf
# A fresh run into folder $(1): its references, cell parts and the provenance records of
# earlier runs removed (each step writes its own again), then the machine and the command
# $(2) recorded in $(1)/machine.json ($(3): further paths the run writes).
START_RUN = rm -rf $(1)/reference $(1)/parts $(1)/provenance && mkdir -p $(1) && \
  $(PYTHON) experiments/runners/machine_info.py $(1)/machine.json --build-dir $(BUILD_DIR) --outputs $(1) $(3) \
  --command "$(2)"
# The cells and the goals of `make reproduce` on frames it does not have: folder $(1) holds
# the frame sets $(2) in frames/ and gets the run in results/ (START_RUN, recording the
# command $(3)); $(4): further variables of the sub-make. Two recipe lines, the second marked
# `+` as a recursive make (make sees no literal $(MAKE) through a call), so that `make -n`
# prints the first and runs the sub-make as it did. For seed-check and distribution-check.
define CHECK_CELLS
$(call START_RUN,$(1)/results,$(3))
+$(MAKE) --no-print-directory cells run-cells merge goals RESULTS_DIR=$(1)/results \
  FRAMES_DIR=$(1)/frames SHOOT_SETS="$(2)" $(4)
endef
# A step of `make reproduce`, with the time it took.
STEP = s=$$(date +%s); $(MAKE) --no-print-directory $(1) && echo "reproduce: make $(1) took $$(( $$(date +%s) - s )) s"

# Debian packages the suite builds and runs with; `make deps` installs the missing ones.
DEB_PACKAGES := cmake g++ make python3 libeigen3-dev libassimp-dev nlohmann-json3-dev libgtest-dev libbenchmark-dev libfcl-dev libqhull-dev parallel \
  python3-pandas python3-matplotlib python3-pytest latexmk texlive-latex-recommended texlive-fonts-recommended

.PHONY: deps build test reproduce cells run-cells merge finish goals bench check-results clean plots paper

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
	cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=Release -DCCD_PYTHON=$(PYTHON)

build: $(BUILD_DIR)/CMakeCache.txt
	cmake --build $(BUILD_DIR) -j $(JOBS)

# Unit tests, then the quick set through the same commands as the full run, checked; then
# the quick set's cells again through GNU parallel, whose answers must be the serial run's;
# then the seed sweep's quick form on the real tools (two seeds, two models, one cell timed).
QUICK_PARALLEL_DIR := $(BUILD_DIR)/quick-results-parallel
test: deps build
	cd $(BUILD_DIR) && ctest --output-on-failure -j $(JOBS)
	$(MAKE) --no-print-directory reproduce QUICK=1
	$(PYTHON) experiments/checks/check_results.py $(BUILD_DIR)/quick-results --frames 20
	rm -rf $(QUICK_PARALLEL_DIR)
	$(MAKE) --no-print-directory cells run-cells merge QUICK=1 RUN_WITH=parallel RESULTS_DIR=$(QUICK_PARALLEL_DIR)
	$(PYTHON) experiments/checks/check_same_answers.py $(BUILD_DIR)/quick-results $(QUICK_PARALLEL_DIR)
	$(PYTHON) -m pytest -q analysis/tests experiments/tests
	$(MAKE) --no-print-directory seed-sweep QUICK=1

# Every scenario from scratch: references, every cell, then the rest, into RESULTS_DIR.
# RUN_WITH=slurm stops after writing the job script: submit it, then `make finish`.
reproduce: deps build
	$(call START_RUN,$(RESULTS_DIR),make reproduce$(if $(QUICK), QUICK=$(QUICK))$(if $(filter-out serial,$(RUN_WITH)), RUN_WITH=$(RUN_WITH)),--outputs $(PAPER_DIR)/numbers.tex --outputs $(PAPER_DIR)/paper.pdf)
	@$(call STEP,cells)
	@$(call STEP,run-cells)
ifeq ($(RUN_WITH),slurm)
	@echo "reproduce: submit $(RESULTS_DIR)/slurm/submit.sh; when its jobs are done, make finish$(if $(QUICK), QUICK=$(QUICK))"
else
	$(MAKE) --no-print-directory finish
endif

# What follows the cells: the canonical CSVs, the goals, the other scenarios, the paper.
finish:
	@$(call STEP,merge)
	@$(call STEP,goals)
	@$(call STEP,stability)
	@$(call STEP,sweep)
	@$(call STEP,scaling)
	@$(call STEP,paper)

# The shoot and drop scenarios as independent commands (experiments/runners/plan_cells.py):
# RESULTS_DIR/untimed.txt (the FAST-like's decomposition, references, drop simulations),
# cells.txt (one timed (scenario, frame set, model, method) cell a line, TIMED_TOGETHER's in
# one line), cells.csv, methods.csv.
cells: build
	$(PYTHON) experiments/runners/plan_cells.py --results-dir $(RESULTS_DIR) --build-dir $(BUILD_DIR) \
	  --models-dir $(MODELS_DIR) --frames-dir $(FRAMES_DIR) --shoot-sets "$(SHOOT_SETS)" --models $(MODELS) \
	  --drop-models "$(DROP_MODELS)" --drop-skip-methods "$(DROP_SKIP_METHODS)" --drop-args "$(DROP_ARGS)" \
	  --fcl-extra-frames $(FCL_EXTRA_FRAMES) --min-time $(MIN_TIME) $(if $(FRAMES_LIMIT),--limit $(FRAMES_LIMIT)) \
	  --together "$(TIMED_TOGETHER)" --rounds $(ROUNDS)

# Runs what `make cells` planned: the untimed commands, then the timed cells (RUN_WITH).
run-cells:
	$(PROVENANCE)
	$(PYTHON) experiments/runners/run_cells.py $(RESULTS_DIR) --with $(RUN_WITH) --parallel-args "$(PARALLEL_ARGS)" \
	  --timed-jobs $(TIMED_JOBS) --untimed-jobs $(UNTIMED_JOBS)

# The cells' parts into shoot.csv, drop.csv, models.csv and the benchmark JSONs, in plan order.
merge:
	$(PYTHON) experiments/runners/merge_cells.py $(RESULTS_DIR)

# The RSS-CA issue's targets against the merged results: RESULTS_DIR/goals.md.
goals:
	$(PYTHON) experiments/checks/check_goals.py $(RESULTS_DIR)

# The cells and the goals on frames the suite was not developed on: each of SEED_SETS drawn
# again from its own distribution with SEED (experiments/runners/seed_frames.py, whose set
# names SET-seedSEED the sub-make's SHOOT_SETS repeat), the drops
# with SEED; into SEED_DIR, results/ untouched. As long as the cells of `make reproduce`.
# SEED_SETS: one public set of each distribution (shoot-2 would draw shoot-1's frames again).
SEED ?= 101
SEED_DIR ?= $(BUILD_DIR)/seed-$(SEED)
SEED_SETS ?= $(filter-out shoot-2,$(SHOOT_SETS))
.PHONY: seed-check
seed-check: deps build
	$(PYTHON) experiments/runners/seed_frames.py --gen-frames $(SHARED_DIR)/bench/gen_frames.py \
	  --frames-dir $(FRAMES_DIR) --sets "$(SEED_SETS)" --seed $(SEED) --out-dir $(SEED_DIR)/frames --python $(PYTHON)
	$(call CHECK_CELLS,$(SEED_DIR),$(foreach s,$(SEED_SETS),$(s)-seed$(SEED)),make seed-check \
	  SEED=$(SEED)$(if $(QUICK), QUICK=$(QUICK)),DROP_ARGS="$(DROP_ARGS) --seed $(SEED)")

# The no-spike target on many seeds, quickly (experiments/runners/seed_sweep.py): each of
# SEED_SETS drawn again with every seed of SEED_SWEEP_SEEDS, on every model, SEED_SWEEP_METHOD
# alone; the cells ranked by their worst frame's evaluations over the median frame's (counts:
# the same on any machine), then the SEED_SWEEP_BENCH cells of the largest ratios timed by
# ccd-bench --goals against references. Into SEED_SWEEP_DIR, results/ untouched. Thirty seeds
# of three sets on the eight models: 5 min 35 s on this machine. SEED_SWEEP_CHECK=1: every
# cell's answers checked against references as well (ccd-bench, untimed), most of the time.
SEED_SWEEP_CHECK ?=
SEED_SWEEP_REFERENCE_DIR ?= $(SEED_SWEEP_DIR)/reference
SEED_SWEEP_SEEDS ?= 200-229
SEED_SWEEP_METHOD ?= rssca-toc
SEED_SWEEP_BENCH ?= 10
SEED_SWEEP_MIN_TIME ?= 2
SEED_SWEEP_DIR ?= $(BUILD_DIR)/seed-sweep
.PHONY: seed-sweep
seed-sweep: deps build
	$(PYTHON) experiments/runners/seed_sweep.py --build-dir $(BUILD_DIR) --models-dir $(MODELS_DIR) \
	  --frames-dir $(FRAMES_DIR) --gen-frames $(SHARED_DIR)/bench/gen_frames.py --sets "$(SEED_SETS)" \
	  --seeds $(SEED_SWEEP_SEEDS) --models $(MODELS) --method $(SEED_SWEEP_METHOD) --bench $(SEED_SWEEP_BENCH) \
	  --min-time $(SEED_SWEEP_MIN_TIME) --out-dir $(SEED_SWEEP_DIR) --python $(PYTHON) $(if $(SEED_SWEEP_CHECK),--check) \
	  --reference-dir $(SEED_SWEEP_REFERENCE_DIR) \
	  --command "make seed-sweep SEED_SWEEP_SEEDS=$(SEED_SWEEP_SEEDS) SEED_SWEEP_METHOD=$(SEED_SWEEP_METHOD)$(if $(SEED_SWEEP_GIVEN), $(SEED_SWEEP_GIVEN))$(if $(QUICK), QUICK=$(QUICK))"
# The sweep's other variables given on the command line, recorded in its command.
SEED_SWEEP_GIVEN = $(strip $(foreach v,SEED_SWEEP_CHECK SEED_SWEEP_BENCH SEED_SWEEP_MIN_TIME SEED_SWEEP_DIR \
  SEED_SWEEP_REFERENCE_DIR,$(if $(filter command line,$(origin $(v))),$(v)=$($(v)))))

# The cells and the goals on frames from distributions the public sets do not cover
# (ccd/MEASUREMENTS.md, "Other distributions"), each drawn by gen_frames.py with SEED:
# shoot-3's wide paths with shoot-4's spin, a spin of six radians, short nearly head-on
# paths. Shoot cells only; into DIST_DIR, results/ untouched. About as long as the cells of
# `make reproduce`.
DISTRIBUTIONS := wide-spin spin-6 head-on
DISTRIBUTION_FLAGS_wide-spin := --distance 260 --jitter 90 --angle 3.0
DISTRIBUTION_FLAGS_spin-6 := --angle 6.0
DISTRIBUTION_FLAGS_head-on := --distance 80 --jitter 10
DIST_DIR ?= $(BUILD_DIR)/distributions-$(SEED)
.PHONY: distribution-check
distribution-check: deps build
	mkdir -p $(DIST_DIR)/frames
	$(foreach d,$(DISTRIBUTIONS),$(PYTHON) $(SHARED_DIR)/bench/gen_frames.py --seed $(SEED) \
	  $(DISTRIBUTION_FLAGS_$(d)) > $(DIST_DIR)/frames/$(d).json.partial && \
	  mv $(DIST_DIR)/frames/$(d).json.partial $(DIST_DIR)/frames/$(d).json &&) true
	$(call CHECK_CELLS,$(DIST_DIR),$(DISTRIBUTIONS),make distribution-check \
	  SEED=$(SEED)$(if $(QUICK), QUICK=$(QUICK)),DROP_MODELS=)

# The shoot-1 driver of the RSS-CA and baselines issues: every method on the torus knot
# and the golf ball, with the RSS-CA issue's targets against what it measured (BENCH_DIR).
# FCL's public path (seconds a query) in a process of its own, once through its frames;
# every other method in ROUNDS rounds in a random order, so that a slow spell of the machine
# falls on each alike (README.md, "Run time": the FAST-like timed after FCL in one process
# ran slower).
BENCH_DIR ?= $(BUILD_DIR)/bench
BENCH_ALONE ?= fcl
BENCH = $(BUILD_DIR)/bin/ccd-bench --models_dir=$(MODELS_DIR) --frames=$(SHOOT_FRAMES) \
  --models=torusknot.obj,golf.obj --reference_dir=$(BUILD_DIR)/bench-reference
bench: build
	mkdir -p $(BENCH_DIR)
	$(BENCH) --methods=$(BENCH_ALONE) --out=$(BENCH_DIR)/alone.csv --models_out=$(BENCH_DIR)/alone-models.csv
	$(BENCH) --skip_methods=$(BENCH_ALONE) --rounds=$(ROUNDS) --out=$(BENCH_DIR)/rounds.csv \
	  --models_out=$(BENCH_DIR)/rounds-models.csv
	$(PYTHON) experiments/checks/check_goals.py --rows $(BENCH_DIR)/alone.csv $(BENCH_DIR)/rounds.csv \
	  --models $(BENCH_DIR)/alone-models.csv $(BENCH_DIR)/rounds-models.csv

# The stability set (experiments/README.md, "Stability"): cases with known answers written
# by the suite, every method on each in a child process with a time limit. A few minutes.
.PHONY: stability
stability: build
	$(PROVENANCE)
	rm -rf $(RESULTS_DIR)/stability-cases
	$(BUILD_DIR)/bin/ccd-stability-gen --out $(RESULTS_DIR)/stability-cases --reference --quiet
	$(PYTHON) experiments/runners/run_stability.py --build-dir $(BUILD_DIR) --cases $(RESULTS_DIR)/stability-cases \
	  --out $(RESULTS_DIR)/stability.csv

# Speed against accuracy (experiments/runners/run_sweep.py): each method over its settings on
# SHOOT_FRAMES, and the ablation of SWEEP_ABLATION_METHODS on SWEEP_ABLATION_SET; the missing
# references first, UNTIMED_JOBS at once, then the timed runs one at a time.
.PHONY: sweep scaling
sweep: build
	$(PROVENANCE)
	$(PYTHON) experiments/runners/run_sweep.py --bench $(BUILD_DIR)/bin/ccd-bench --models-dir $(MODELS_DIR) \
	  --frames $(SHOOT_FRAMES) --out-dir $(RESULTS_DIR) --models $(SWEEP_MODELS) --jobs $(UNTIMED_JOBS) \
	  $(if $(SWEEP_ABLATION_SET),--ablation-frames $(FRAMES_DIR)/$(SWEEP_ABLATION_SET).json \
	    --ablation-models $(SWEEP_ABLATION_MODELS) --ablation-methods $(SWEEP_ABLATION_METHODS)) $(SWEEP_ARGS)

# How cost grows (experiments/runners/run_scaling.py): one family at growing sizes, up to 1M triangles.
# The generated models go into the build folder, not the repository.
scaling: build
	$(PROVENANCE)
	$(PYTHON) experiments/runners/run_scaling.py --bench $(BUILD_DIR)/bin/ccd-bench --models-dir $(MODELS_DIR) \
	  --gen-models $(SHARED_DIR)/bench/gen_models.py --shoot-frames $(SHOOT_FRAMES) \
	  --models-out $(BUILD_DIR)/scaling-models --out-dir $(RESULTS_DIR) --skip-methods "$(SCALING_SKIP_METHODS)" \
	  $(SCALING_ARGS)

# Tables, figures (results/tables, results/figures) and the paper's numbers from RESULTS_DIR.
# QUICK=1 writes the paper into build/quick-paper, so paper/ keeps the full run's numbers.
plots:
	$(PYTHON) -m analysis --results $(RESULTS_DIR) --numbers $(PAPER_DIR)/numbers.tex \
	  --models-dir $(MODELS_DIR) --shoot-frames $(SHOOT_FRAMES)

paper: plots
	$(if $(filter paper,$(PAPER_DIR)),,cp paper/paper.tex $(PAPER_DIR)/)
	cd $(PAPER_DIR) && latexmk -pdf -interaction=nonstopmode -halt-on-error paper.tex

check-results:
	$(PYTHON) experiments/checks/check_results.py $(RESULTS_DIR)

clean:
	rm -rf $(BUILD_DIR)

# A new run against another (analysis/compare.py): `make compare BASE=DIR [NEW=DIR]` writes
# NEW/compare.md and NEW/compare.csv; exit status 1 when an answer correct in BASE is not in NEW.
.PHONY: compare
NEW ?= $(RESULTS_DIR)
compare:
	$(if $(BASE),,$(error compare: BASE=DIR, the results folder to compare against, is required))
	$(PYTHON) -m analysis.compare $(BASE) $(NEW)
