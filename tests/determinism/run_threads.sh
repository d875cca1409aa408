#!/usr/bin/env bash
# Driver-level determinism across thread counts: the same inputs run with
# --threads 1, 2 and 4 must give byte-identical HDF5 files and tables (the
# timing file aside). Covers a single run, where threads drive the striped
# parallel NLGS (frictionless and frictional), and a density sweep, where
# threads run the points in parallel and each point's cache file is written.
# Usage: run_threads.sh BUILD_DIR WORK_DIR
set -euo pipefail
build=${1:?build dir}
work=${2:?work dir}
rm -rf "$work"; mkdir -p "$work"
fails=0
check() {  # case name, driver, options...
  local name=$1 driver=$2; shift 2
  for t in 1 2 4; do
    local args=("${@//@CACHE@/$work/$name/t$t/cache}")  # a sweep's own cache per run
    "$build/$driver" "${args[@]}" --threads $t --out "$work/$name/t$t" --quiet --no-plot \
      2>"$work/$name.t$t.err" || { echo "determinism: $name --threads $t failed: $(tail -1 "$work/$name.t$t.err")"; fails=$((fails+1)); return; }
  done
  local files; files=$(cd "$work/$name/t1" && find . -type f \( -name '*.h5' -o -name '*.dat' \) | sort)
  [ -n "$files" ] || { echo "determinism: $name wrote no HDF5 or table"; fails=$((fails+1)); return; }
  for f in $files; do
    local h1; h1=$(sha256sum < "$work/$name/t1/$f" | cut -c1-16)
    for t in 2 4; do
      if ! cmp -s "$work/$name/t1/$f" "$work/$name/t$t/$f"; then
        echo "determinism: $name $f differs between --threads 1 and --threads $t"; fails=$((fails+1))
      fi
    done
    echo "$name $f sha256 $h1 (threads 1, 2, 4)"
  done
}
# Single runs: N = 900 is striped (the parallel solver is engaged).
check single_mu0 fig05_soverpandeoversqrtTvsshear --N 900 --strain 0.3 --avg-from 0.1
check single_mu0.4 fig05_soverpandeoversqrtTvsshear --N 900 --mu 0.4 --nu 0.78 --strain 0.2 --avg-from 0.1
# A sweep of both frictions, points run in parallel and cached.
check sweep fig13_alphavspacking --N 100 --strain 0.3 --avg-from 0.1 --replicas 2 --cache @CACHE@
# The comparison itself must be able to fail: another seed gives other bytes.
"$build/fig05_soverpandeoversqrtTvsshear" --N 900 --strain 0.3 --avg-from 0.1 --seed 2 --out "$work/seed2" --quiet --no-plot
if cmp -s "$work/seed2/fig05_soverpandeoversqrtTvsshear.h5" "$work/single_mu0/t1/fig05_soverpandeoversqrtTvsshear.h5"; then
  echo "determinism: seeds 1 and 2 gave identical files: the comparison is blind"; fails=$((fails+1))
fi
echo "determinism: $fails differences"
[ $fails -eq 0 ]
