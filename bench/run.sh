#!/usr/bin/env bash
# `make bench`: wall seconds per unit strain at N = 2500, nu = 0.8, for
# mu = 0 and mu = 0.4, at the default dt and tolerance. One line per case in
# bench/results/shear_bench.txt (the file is rewritten each time).
# Usage: bench/run.sh BUILD_DIR
set -euo pipefail
build=${1:?build dir}
top=$(cd "$(dirname "$0")/.." && pwd)
mkdir -p "$top/bench/results"
res="$top/bench/results/shear_bench.txt"
rm -f "$res"
grep -m1 'model name' /proc/cpuinfo | sed 's/^/# cpu: /' > "$res.cpu" || true
"$build/shear_bench" --preset paper --mu 0 --strain 3 --avg-from 1 --out "$top/bench/results"
"$build/shear_bench" --preset paper --mu 0.4 --strain 1.5 --avg-from 0.5 --out "$top/bench/results"
cat "$res.cpu" >> "$res"; rm -f "$res.cpu"
echo "bench: results in $res"
cat "$res"
