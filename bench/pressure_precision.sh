#!/usr/bin/env bash
# `make pressure-precision`: work against precision of the pressure-controlled
# sweeps at their smallest trusted inertial numbers (the paper study's
# numerics: N = 1600, strain step 1e-2 I, tol 1e-3, window [4, 12]), each
# numerical choice changed alone: half the strain step, a 10x tighter solve,
# twice the grains, a feedback filter of a quarter of the strain
# (filter_below_I = 0.02: 0.125 at I = 0.005), and that filter at twice the
# grains. Also the first untrusted point of the paper study (mu = 0.4,
# I = 0.005, jammed at N = 1600: pressure_sweep_paper.txt) at twice the
# grains and with the short filter. Every cell is a whole point of the study, from its
# packing, one run, the same seed; a cell's differences from the base run
# are in units of the two runs' errors combined (z), which is noise-sized
# (|z| of order 1) if the change does not matter. Table:
# bench/results/pressure_precision.txt.
#
# Budget: about 5 h of CPU, two cells side by side (about 2.5 h of wall on
# the 2-core machine; the mu = 0 cells took 634-1775 s each). Cells are cached in out/cache_pressure_precision (a
# second run reads them and keeps the first run's CPU from its log).
# Usage: bench/pressure_precision.sh BUILD_DIR [BASE_STUDY]
# BASE_STUDY: the study every cell changes one thing of, a shipped name or a
# file's absolute path (default: paper).
set -euo pipefail
build=${1:?build dir}
base=${2:-paper}
top=$(cd "$(dirname "$0")/.." && pwd)
cache="$top/out/cache_pressure_precision"
work="$top/out/pressure_precision"
table="$top/bench/results/pressure_precision.txt"
mkdir -p "$cache" "$work"

# label mu I start_nu N dstrain_per_I tol filter_below_I (the base cell of each (mu, I) first)
cells='base 0 0.005 0.831 1600 1e-2 1e-3 0
half_step 0 0.005 0.831 1600 5e-3 1e-3 0
tight_tol 0 0.005 0.831 1600 1e-2 1e-4 0
double_N 0 0.005 0.831 3200 1e-2 1e-3 0
short_filter 0 0.005 0.831 1600 1e-2 1e-3 0.02
short_filter_double_N 0 0.005 0.831 3200 1e-2 1e-3 0.02
base 0.4 0.01 0.802 1600 1e-2 1e-3 0
half_step 0.4 0.01 0.802 1600 5e-3 1e-3 0
tight_tol 0.4 0.01 0.802 1600 1e-2 1e-4 0
double_N 0.4 0.01 0.802 3200 1e-2 1e-3 0
double_N 0.4 0.005 0.803 3200 1e-2 1e-3 0
short_filter 0.4 0.005 0.803 1600 1e-2 1e-3 0.02'

# One cell: its study file, the run (CPU seconds kept beside it) and the
# fig15 table of its one point.
run_cell() {
  local label=$1 mu=$2 I=$3 start=$4 N=$5 h=$6 tol=$7 fb=$8
  local name="${label}_mu${mu}_I${I}" dir="$work/${label}_mu${mu}_I${I}"
  mkdir -p "$dir"
  cat > "$dir/study.toml" <<EOF
extends = "$base"
name = "pressure_precision_$name"

[shear]
tol = $tol

[pressure_sweep]
N = $N
dstrain_per_I = $h
filter_below_I = $fb

[[friction]]
mu = $mu
inertial_numbers = [$I]
start_densities = [$start]
EOF
  # The run once, its CPU from its summary line ("1 computed ... N s CPU").
  if ! grep -q " 1 computed" "$dir/run.log" 2>/dev/null; then
    # The study's one controlled point (the paper study also holds figure 8's incline run).
    local index
    index=$("$build/cache_points" --study "$dir/study.toml" --list 2>&1 | sed -n 's/^# \([0-9]*\) shear I=.*/\1/p')
    "$build/cache_points" --study "$dir/study.toml" --index "$index" --cache "$cache" --threads 1 --quiet > "$dir/run.log" 2>&1
  fi
  sed -n 's/.* 1 computed.*wall, \([0-9.]*\) s CPU in the computed points.*/\1/p' "$dir/run.log" > "$dir/cpu_s"
  "$build/fig15_muofI" --study "$dir/study.toml" --cache "$cache" --out "$dir/fig15" --no-plot --quiet > "$dir/fig15.log" 2>&1 || true
  [ -s "$dir/fig15/sweep_mu${mu}.dat" ] || { echo "pressure_precision: $name wrote no table (see $dir/fig15.log)" >&2; exit 1; }
}
export -f run_cell
export build work cache base
# Longest first (steps x grains, N / (h I)), so that two cells end together.
echo "$cells" | awk '{print $5 / ($6 * $3), $0}' | sort -gr | cut -d' ' -f2- | xargs -P 2 -L 1 bash -c 'run_cell "$@"' _

# The table: one row per cell, with z against its (mu, I)'s base.
{
  echo "# Pressure-controlled shear, work against precision at the smallest trusted I (bench/pressure_precision.sh,"
  echo "# $(date -u +%F), $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs), two cells side by side)."
  echo "# One run per cell from its packing (seed 1, paper study otherwise); errors: one run's batch means;"
  echo "# z_q = (q - q_base) / sqrt(err^2 + err_base^2) against the base cell of the same mu and I."
  echo "# cpu_s: CPU seconds of the run (one thread); trusted: the study's solver and pressure rules."
  echo "# label mu I N dstrain tol trusted nu nu_err sigma_over_p err gd_over_sqrtT err T_over_p err I_measured err sweeps_per_step max_overlap_over_D cpu_s filter_below_I z_nu z_sigma_over_p z_gd_over_sqrtT z_T_over_p"
  echo "$cells" | while read -r label mu I start N h tol fb; do
    dir="$work/${label}_mu${mu}_I${I}"
    awk -v label="$label" -v h="$(awk -v h="$h" -v I="$I" 'BEGIN {printf "%.3g", h * I}')" -v tol="$tol" -v cpu="$(cat "$dir/cpu_s")" -v fb="$fb" \
      '!/^#/ && NF {printf "%s %g %g %d %s %s %d %.5f %.5f %.5f %.5f %.4f %.4f %.5f %.5f %.5f %.5f %.1f %.2g %s %s\n",
        label, $3 + 0, $1 + 0, $4, h, tol, $5, $6, $7, $14, $15, $16, $17, $18, $19, $24, $25, $26, $29, cpu, fb}' \
      "$dir/fig15/sweep_mu${mu}.dat"
  done | awk '{
      key = $2 " " $3
      if ($1 == "base") for (q = 0; q < 4; ++q) { bm[key, q] = $(8 + 2 * q); be[key, q] = $(9 + 2 * q) }
      line = $0
      for (q = 0; q < 4; ++q) {
        if ((key, q) in bm) line = line sprintf(" %+.2f", ($(8 + 2 * q) - bm[key, q]) / sqrt($(9 + 2 * q) ^ 2 + be[key, q] ^ 2))
        else line = line " nan"
      }
      print line
    }'
} > "$table"
cat "$table"
