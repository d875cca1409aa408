# cdrheo: the two commands a user needs are `make figures` and `make test`;
# both install missing Debian packages first (as root) and build.
BUILD  ?= build
PRESET ?= quick
JOBS   ?= 2
CMAKE_FLAGS ?= -DCMAKE_BUILD_TYPE=Release

.PHONY: all deps build test test-unit figures golden bench bench-precision stress clean

all: build

deps:
	@paper_scripts/deps.sh

$(BUILD)/CMakeCache.txt:
	cmake -S . -B $(BUILD) $(CMAKE_FLAGS)

build: deps $(BUILD)/CMakeCache.txt
	cmake --build $(BUILD) -j $(JOBS)

# Whole suite: unit tests, golden comparisons of every figure's quick preset.
test: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

test-unit: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS) -L unit

# Every figure driver that exists; PRESET=paper for the paper's sizes.
figures: build
	JOBS=$(JOBS) paper_scripts/run_figures.sh $(BUILD) $(PRESET)

# Deliberate regeneration of golden/ from the quick presets (review the diff).
golden: build
	paper_scripts/regen_golden.sh $(BUILD) $(FIGS)

bench: build
	bench/run.sh $(BUILD)

# Work-precision grids (dt x tol) of shear and incline, tables and plots in bench/results/.
bench-precision: build
	bench/precision.sh $(BUILD)

# Numerical-stability table (bench/results/stress.txt); a fast subset runs in `make test`.
stress: build
	bench/stress.sh $(BUILD)

clean:
	rm -rf $(BUILD) out
