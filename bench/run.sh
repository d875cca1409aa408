#!/usr/bin/env bash
# `make bench`: wall seconds per unit strain at N = 2500, nu = 0.8, for
# mu = 0 and mu = 0.4, at the default dt and tolerance, on 1 and 2 threads,
# against plain Gauss-Seidel; the cost per contact update at N = 2500, 10^4
# (1 and 2 threads) and 10^5 (sizes/shear_bench.txt); the packing
# generator's time at N = 2500, 10^4 and 10^5; the NLGS sweep alone in
# simple shear and the incline at the quick and the paper pile sizes
# (kernel_bench.txt); and the solver's work-precision table. One line per case in bench/results/shear_bench.txt
# (the file is rewritten each time).
# Usage: bench/run.sh BUILD_DIR
set -euo pipefail
build=${1:?build dir}
top=$(cd "$(dirname "$0")/.." && pwd)
mkdir -p "$top/bench/results"
res="$top/bench/results/shear_bench.txt"
rm -f "$res"
grep -m1 'model name' /proc/cpuinfo | sed 's/^/# cpu: /' > "$res.cpu" || true
for threads in 1 2; do
  "$build/shear_bench" --preset paper --mu 0 --strain 3 --avg-from 1 --threads $threads --out "$top/bench/results"
  "$build/shear_bench" --preset paper --mu 0.4 --strain 2 --avg-from 1 --threads $threads --out "$top/bench/results"
done
# The per-contact cost at any N, and what two solver threads buy there:
# N = 2500, 10^4 (1 and 2 threads) and 10^5, over short strains (the steps
# are measured, not the steady values), one after another so that the
# ratios come from one run (bench/results/sizes/shear_bench.txt).
sizes="$top/bench/results/sizes"
mkdir -p "$sizes"; rm -f "$sizes/shear_bench.txt"
size_case() { "$build/shear_bench" --preset paper --N "$1" --mu "$2" --strain "$3" --avg-from "$4" --threads "$5" --out "$sizes"; }
size_case 2500 0 1 0.5 1
size_case 2500 0.4 0.5 0.25 1
for threads in 1 2; do
  size_case 10000 0 0.6 0.3 $threads
  size_case 10000 0.4 0.3 0.15 $threads
done
size_case 100000 0 0.1 0.05 1
size_case 100000 0.4 0.04 0.02 1
# Plain Gauss-Seidel, single thread: the baseline the defaults are measured against.
"$build/shear_bench" --preset paper --mu 0 --strain 3 --avg-from 1 --threads 1 --relax 1 --out "$top/bench/results"
"$build/shear_bench" --preset paper --mu 0.4 --strain 2 --avg-from 1 --threads 1 --relax 1 --out "$top/bench/results"
# The packing generator alone (the set-up of every shear point).
"$build/packing_bench" --Ns 2500,10000,100000 --nu 0.8 > "$top/bench/results/packing_bench.txt"
# The sweep alone in both scenes: quick sizes, then the paper's pile (H = 50 <D>) beside a cell with as many contacts.
{
  "$build/kernel_bench"
  "$build/kernel_bench" --H 50 --N 1000 --theta-mu0 20 --theta-mu 24 --reps 3
} > "$top/bench/results/kernel_bench.txt"
# Solver work-precision on real steps (tolerance x over-relaxation).
"$build/nlgs_bench" --nu 0.8 --mu 0 --states 10 > "$top/bench/results/nlgs_relax_mu0.txt"
"$build/nlgs_bench" --nu 0.78 --mu 0.4 --states 6 > "$top/bench/results/nlgs_relax_mu0.4.txt"
# Anderson mixing (depth 3, every 4 sweeps) against none, N = 2500: an easy, a dense and a frictional case.
for c in "0.8 0" "0.83 0" "0.8 0.4"; do
  set -- $c
  "$build/nlgs_bench" --N 2500 --nu "$1" --mu "$2" --states 6 --relaxes 1.5 --anderson 3 \
    > "$top/bench/results/nlgs_anderson_nu$(printf %.2f "$1")_mu$2.txt"
done
cat "$res.cpu" >> "$res"; rm -f "$res.cpu"
echo "bench: results in $res"
cat "$res"
