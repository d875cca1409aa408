# cdrheo: the two commands a user needs are `make figures` and `make test`;
# both install missing Debian packages first (as root) and build.
BUILD  ?= build
PRESET ?= quick
STUDY  ?=
JOBS   ?= 2
CMAKE_FLAGS ?= -DCMAKE_BUILD_TYPE=Release

.PHONY: all deps build test test-unit figures report golden bench bench-peers bench-precision stress incline-height pressure-consistency pressure-precision calibration cluster-test clean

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

# Every figure driver that exists; PRESET=paper for the paper's sizes, STUDY=file for a study
# of your own (docs/studies.md), CACHE=dir for another point cache (a cluster's shared one,
# docs/running.md). Ends with the report.
figures: deps $(BUILD)/CMakeCache.txt
	cmake --build $(BUILD) -j $(JOBS) --target figure_programs
	JOBS=$(JOBS) paper_scripts/run_figures.sh $(BUILD) $(if $(STUDY),$(STUDY),$(PRESET))

# out/report/index.html and report.pdf from whatever out/ holds now.
report: build
	paper_scripts/make_report.sh $(BUILD)

# Deliberate regeneration of golden/ from the quick presets (review the diff).
golden: build
	paper_scripts/regen_golden.sh $(BUILD) $(FIGS)

bench: build
	bench/run.sh $(BUILD)

# cdrheo against Siconos fc2d NSGS and LAMMPS soft disks, one run (not in `make test`);
# installs the two peers' Debian packages here only. PEERS: the folder of peer set-ups (bench/peers).
PEERS ?= bench/peers
bench-peers: build
	@paper_scripts/deps.sh lammps libsiconos-numerics-dev
	bench/peers.sh $(BUILD) $(PEERS)

# Work-precision grids (dt x tol) of shear and incline, tables and plots in bench/results/.
bench-precision: build
	bench/precision.sh $(BUILD)

# Numerical-stability table (bench/results/stress.txt); a fast subset runs in `make test`.
stress: build
	bench/stress.sh $(BUILD)

# Incline bulk at H = 25 and 50 <D> (12 deg, mu = 0): bench/results/incline_height.txt.
incline-height: build
	$(BUILD)/incline_height --theta 12 --mu 0 --heights 25,50 --threads $(JOBS) --table bench/results/incline_height.txt

# Pressure-controlled shear against fixed volume in replica errors (12 replicas of four
# points, two feedback constants; docs/pressure_shear.md): bench/results/pressure_consistency.txt.
pressure-consistency: build
	$(BUILD)/pressure_consistency --replicas 12 --threads $(JOBS) --table bench/results/pressure_consistency.txt

# Work against precision of the pressure-controlled sweeps at their smallest trusted I
# (half the strain step, a tighter solve, twice the grains; about 2.5 h of CPU, not in
# `make test`): bench/results/pressure_precision.txt (docs/pressure_shear.md).
pressure-precision: build
	bench/pressure_precision.sh $(BUILD)

# Error bars against replicas (not in `make test`): every replica of a calibration study
# (studies/calibration/, CALIBRATION: its file name, e.g. quick, quick_long, quick_pressure, paper), run or read
# from the cache, and the ratios of their scatter to the reported errors:
# bench/results/calibration_<CALIBRATION>.txt (docs/errors.md).
CALIBRATION ?= quick
calibration: build
	$(BUILD)/calibration --study studies/calibration/$(CALIBRATION).toml --threads $(JOBS) \
	  --table bench/results/calibration_$(CALIBRATION).txt

# The cluster path for real (not in `make test`): a one-node Slurm of this machine (installs
# slurm-wlm and munge, as root), the quick points as one array job into a shared cache, the
# drivers on it against a local run (compare_outputs.sh). Scratch: $(BUILD)/cluster-test.
cluster-test: deps $(BUILD)/CMakeCache.txt
	cmake --build $(BUILD) -j $(JOBS) --target figure_programs
	JOBS=$(JOBS) STUDY=$(if $(STUDY),$(STUDY),$(PRESET)) paper_scripts/cluster_test.sh $(BUILD)

clean:
	rm -rf $(BUILD) out
