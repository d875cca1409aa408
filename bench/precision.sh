#!/usr/bin/env bash
# `make bench-precision`: work-precision grids (time step x solver tolerance)
# of simple shear (3 cases) and of the incline (quick preset), tables
# bench/results/work_precision_*.txt and plots work_precision_*.{png,pdf}.
#
# Budget (about 30 min of CPU on the 2-core machine, two jobs side by side):
#  - main case nu = 0.80, mu = 0 at N = 2500 (the paper's size), the full grid
#    dt*gd 1e-4..1e-2 (7 steps) x tol 1e-2..1e-7 (6), strain 4 per cell, the
#    reference (1e-4, 1e-7) over strain 8;
#  - nu = 0.82, mu = 0 and nu = 0.78, mu = 0.4 at N = 900 on 6 x 5 grids,
#    strain 4 and 3 (the frictional solver needs about 6x the sweeps; its
#    reference stops at tol 1e-6, 1e-7 would cost as much as all other cells);
#  - incline, quick preset (12 deg, mu = 0, H = 20 <D>): 3 x 4 grid, every cell
#    a complete run (deposition, plateau, t_avg = 100).
# Every shear cell starts from the same steady configuration (a warm-up of
# strain 1.5 at the preset's dt and tol); rows are 0.01 strain for every dt.
# Usage: bench/precision.sh BUILD_DIR
set -euo pipefail
build=${1:?build dir}
top=$(cd "$(dirname "$0")/.." && pwd)
res="$top/bench/results"
mkdir -p "$res"
log="$res/work_precision_cpu.txt"
common=(--quiet --out "$res" --warmup 1.5 --avg-from 0.5)

# Runs one case under /usr/bin/time; its CPU seconds go to the log.
timed() {
  local name=$1; shift
  /usr/bin/time -o "$res/.time_$name" -f "%e %U %S" "$@"
  read -r wall user sys < "$res/.time_$name"
  rm -f "$res/.time_$name"
  echo "$name wall_s=$wall cpu_s=$(awk -v u="$user" -v s="$sys" 'BEGIN {print u + s}')" >> "$log"
}

start=$(date +%s)
echo "# work-precision: wall and CPU seconds per case ($(date -u +%FT%TZ), $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs), load average at start: $(cut -d' ' -f1-3 /proc/loadavg))" > "$log"
(
  timed main "$build/work_precision" "${common[@]}" --case nu0.80_mu0 --N 2500 --nu 0.80 --mu 0 --strain 4 --ref-strain 8 \
    --dstrains 1e-4,2e-4,5e-4,1e-3,2e-3,5e-3,1e-2 --tols 1e-2,1e-3,1e-4,1e-5,1e-6,1e-7
  timed incline "$build/incline_precision" --quiet --out "$res" --preset quick --dts 2e-3,4e-3,8e-3 --tols 1e-2,1e-3,1e-4,1e-6
) &
a=$!
(
  timed nu0.82 "$build/work_precision" "${common[@]}" --case nu0.82_mu0 --N 900 --nu 0.82 --mu 0 --strain 4 --ref-strain 8 \
    --dstrains 1e-4,5e-4,1e-3,2e-3,5e-3,1e-2 --tols 1e-2,1e-3,1e-4,1e-5,1e-7
  timed mu0.4 "$build/work_precision" "${common[@]}" --case nu0.78_mu0.4 --N 900 --nu 0.78 --mu 0.4 --strain 3 --ref-strain 6 \
    --dstrains 1e-4,5e-4,1e-3,2e-3,5e-3,1e-2 --tols 1e-2,1e-3,1e-4,1e-5,1e-6
) &
b=$!
wait $a
wait $b
echo "# total: wall_s=$(( $(date +%s) - start )) cpu_s=$(awk '/cpu_s=/ {sub("cpu_s=", "", $3); s += $3} END {print s}' "$log")" >> "$log"

plot() {  # table stem, kind, title
  gnuplot -e "table='$res/$1.txt'; outstem='$res/$1'; kind='$2'; title_text='$3'" "$top/bench/work_precision.gp" 2>&1 | { grep -v -e "Skipping data file" -e "no valid points" -e "y value undefined" -e "empty x range" || true; }
}
plot work_precision_nu0.80_mu0 shear 'Simple shear {/Symbol n} = 0.80, {/Symbol m} = 0, N = 2500: error against cost'
plot work_precision_nu0.82_mu0 shear 'Simple shear {/Symbol n} = 0.82, {/Symbol m} = 0, N = 900'
plot work_precision_nu0.78_mu0.4 shear 'Simple shear {/Symbol n} = 0.78, {/Symbol m} = 0.4, N = 900'
plot work_precision_incline incline 'Incline 12 deg, {/Symbol m} = 0, quick preset (H = 20 <D>)'
echo "bench-precision: results in $res/work_precision_*"
cat "$log"
grep -h '^# recommended' "$res"/work_precision_*.txt || true
