#!/usr/bin/env bash
# Before/after benchmark of two builds on the same machine at the same time:
# shear_bench of each build, interleaved, for mu = 0 and 0.4 on 1 and 2
# threads (N = 2500, nu = 0.8, default dt and tolerance, fresh packing).
# Wall and CPU seconds per strain come from the bench line (the run loop
# only, packing excluded); on a shared machine trust the CPU column more.
# Usage: bench/compare.sh BASE_BUILD NEW_BUILD [OUT_FILE]
# (BASE_BUILD's shear_bench must print the cpu_s_per_strain column.)
set -euo pipefail
base=${1:?base build dir}; new=${2:?new build dir}
top=$(cd "$(dirname "$0")/.." && pwd)
res=${3:-$top/bench/results/speed_compare.txt}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
echo "# build mu threads wall_s_per_strain cpu_s_per_strain sweeps_per_step contacts cpu_ns_per_update load1" > "$res"
for mu in 0 0.4; do
  if [ "$mu" = 0 ]; then strain=1; from=0.5; else strain=0.5; from=0.25; fi
  for threads in 1 2; do
    for which in base new; do
      if [ "$which" = base ]; then b=$base; else b=$new; fi
      line=$("$b/shear_bench" --N 2500 --nu 0.8 --mu "$mu" --strain "$strain" --avg-from "$from" \
               --threads "$threads" --quiet --out "$tmp/$which")
      load=$(cut -d' ' -f1 /proc/loadavg)
      # bench columns: 9 wall/strain, 10 sweeps, 23 cpu/strain, 24 contacts, 25 ns/update
      echo "$line" | awk -v w="$which" -v l="$load" '{print w, $3, $8, $9, $23, $10, $24, $25, l}' >> "$res"
    done
  done
done
echo "compare: results in $res"
cat "$res"
