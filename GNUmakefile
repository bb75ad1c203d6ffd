# Thin wrapper over CMake presets. `make demo` and `make test` install missing Debian
# packages first (scripts/install-deps), so a fresh Debian 12 machine needs nothing else.
JOBS ?= 2
BUILD := build
SENSEPATH := $(BUILD)/bin/sensepath

.PHONY: all build deps demo test property test-asan fuzz bench figures paper clean

all: build

deps:
	@scripts/install-deps --slurm

$(BUILD)/CMakeCache.txt:
	cmake --preset release

build: $(BUILD)/CMakeCache.txt
	cmake --build --preset release -j $(JOBS)

demo: deps build
	$(SENSEPATH) demo --svg demo.svg

test: deps build
	ctest --preset release -j $(JOBS) --label-exclude property

# The property tests of every planner at full size (tests/properties, label `property`).
property: deps build
	ctest --preset release --label-regex property

build-asan/CMakeCache.txt:
	cmake --preset asan

test-asan: deps build-asan/CMakeCache.txt
	cmake --build --preset asan -j $(JOBS)
	ctest --preset asan -j $(JOBS)

# Every reader's libFuzzer harness (tests/fuzz) for FUZZ_SECONDS each, with ASan and UBSan;
# fails on any crash, leak, sanitizer report or hang. Installs clang's libFuzzer first.
FUZZ_SECONDS ?= 60
fuzz:
	@scripts/install-deps --fuzz
	@test -f build-fuzz/CMakeCache.txt || cmake --preset fuzz
	cmake --build --preset fuzz -j $(JOBS) --target fuzz_harnesses
	scripts/run-fuzz build-fuzz $(FUZZ_SECONDS)

# Every thesis figure (experiments/plots/make-figures) into build/figures; QUICK=1: the reduced
# configs of experiments/configs/figures/quick into build/figures-quick, in under 3 minutes.
figures: deps build
	experiments/plots/make-figures $(if $(QUICK),--quick) --bin $(SENSEPATH) --jobs $(JOBS)

bench: deps build
	@experiments/bench/run-all $(BUILD)

clean:
	rm -rf $(BUILD) build-asan build-debug build-fuzz demo.svg paper/generated
	cd paper && latexmk -C paper.tex 2>/dev/null || true

# The paper (paper/paper.tex): the figure run, then its inputs (figures, captions, report tables,
# the thesis-vs-sensepath table) into paper/generated, then latexmk. QUICK=1 uses the reduced
# configs. TeX Live is installed only here, never for demo or test.
# DTSPN_DIR: a folder of Behdani and Smith's DTSPN instances with OptimalDTSPN's reference.csv,
# for the DTSPN table (`sensepath dtspn-bench`, DTSPN_PER_N instances per number of regions;
# QUICK=1: one each, 10 s per tour); unset, the paper says how to produce the table.
FIGDIR := $(BUILD)/figures$(if $(QUICK),-quick)
DTSPN_PER_N ?= $(if $(QUICK),1,3)
DTSPN_TIME_LIMIT ?= $(if $(QUICK),10,0)
DTSPN_ARGS := $(if $(DTSPN_DIR),--dtspn $(DTSPN_DIR) --dtspn-per-n $(DTSPN_PER_N) --dtspn-time-limit $(DTSPN_TIME_LIMIT))
paper: build
	@scripts/install-deps --paper
	experiments/plots/make-figures $(if $(QUICK),--quick) --bin $(SENSEPATH) --jobs $(JOBS) --out $(FIGDIR)
	paper/make-inputs --figures $(FIGDIR) --bin $(SENSEPATH) $(if $(QUICK),--quick) $(DTSPN_ARGS)
	paper/check-inputs --figures $(FIGDIR)
	cd paper && latexmk -pdf -interaction=nonstopmode -halt-on-error paper.tex
