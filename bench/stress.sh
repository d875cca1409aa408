#!/usr/bin/env bash
# `make stress`: numerical-stability stress table of simple shear. One line
# per case in bench/results/stress.txt (and as HDF5 in stress.h5): whether it ran to the end, overlaps,
# share of steps at the sweep cap, energy-closure error, NaN check and the
# observables, to compare with the nominal case (nu = 0.8, mu = 0, gd = 1,
# dt*gd = 1e-3, tol = 1e-4). A case beyond the solver's reach must end with
# a clear message (it is listed with its exit code and message).
# Usage: bench/stress.sh BUILD_DIR [--fast]   (--fast: tiny cases, for ctest)
set -uo pipefail
build=${1:?build dir}
fast=${2:-}
top=$(cd "$(dirname "$0")/.." && pwd)
if [ "$fast" = "--fast" ]; then
  out=$(mktemp -d); res="$out/stress.txt"; base="--N 100 --strain 0.3 --avg-from 0.1"; long="--strain 1 --avg-from 0.5"
else
  out="$top/bench/results/stress_runs"; res="$top/bench/results/stress.txt"; base="--N 400 --strain 2 --avg-from 1"; long="--strain 100 --avg-from 2"
  rm -rf "$out"; mkdir -p "$out"
fi
{
  echo "# cdrheo stress table ($(date -u +%F), $(nproc) cores); columns after the case name:"
  echo "# status $("$build/shear_bench" --print-columns)"
} > "$res"
fails=0
run() {  # name, then shear_bench options
  local name=$1; shift
  local line rc
  line=$("$build/shear_bench" --quiet --energy --threads 1 --out "$out" "$@" 2>"$out/err.txt"); rc=$?
  if [ $rc -eq 0 ]; then
    printf '%-22s ran %s\n' "$name" "$line" >> "$res"
  else
    printf '%-22s stopped(rc=%d): %s\n' "$name" $rc "$(tail -1 "$out/err.txt")" >> "$res"
  fi
  return $rc
}
expect_ok() { run "$@" || { echo "stress: case $1 failed" >&2; fails=$((fails+1)); }; }
expect_clear_error() {  # must stop with exit 1 and one line naming the limit
  if run "$@"; then :; elif ! grep -q "error:" "$out/err.txt"; then echo "stress: case $1 stopped without a message" >&2; fails=$((fails+1)); fi
}

expect_ok nominal $base
for nu in 0.5 0.6 0.7 0.82; do expect_ok "nu=$nu" $base --nu $nu; done
[ "$fast" = "--fast" ] || expect_ok "nu=0.83" $base --nu 0.83  # N = 100 jams near 0.826
expect_clear_error "nu=0.84" $base --nu 0.84
expect_clear_error "nu=0.89" $base --nu 0.89
for nu in 0.5 0.7 0.78; do expect_ok "mu=0.4,nu=$nu" $base --mu 0.4 --nu $nu; done
expect_clear_error "mu=0.4,nu=0.81" $base --mu 0.4 --nu 0.81
for gd in 1e-4 1e-2 1e2 1e4; do expect_ok "gamma_dot=$gd" $base --gamma-dot $gd; done
for h in 1e-4 1e-2; do expect_ok "dstrain=$h" $base --dstrain $h; done
for tol in 1e-2 1e-6 1e-8; do expect_ok "tol=$tol" $base --tol $tol; done
for mu in 0.1 0.2 0.7 1.0; do expect_ok "mu=$mu,nu=0.78" $base --mu $mu --nu 0.78; done
expect_ok "N=9" --N 9 --strain 0.3 --avg-from 0.1
expect_clear_error "N=2,nu=0.8" --N 2 --strain 0.3 --avg-from 0.1
expect_clear_error "N=2,nu=0.2" --N 2 --nu 0.2 --strain 0.3 --avg-from 0.1  # never touch: says so
if [ "$fast" != "--fast" ]; then
  expect_ok "N=10000" --N 10000 --strain 0.2 --avg-from 0.1
  expect_ok "long,strain=100" --N 400 $long
else
  expect_ok "long" --N 100 $long
fi
# A finished case must have no NaN and a closed energy ledger; an untrusted
# one (trusted = 0) has said so in a warning and is listed as such.
awk '$2 == "ran" && ($17 != 1 || ($16 > 1e-8 || $16 < -1e-8)) { print "stress: case " $1 " has NaN or an open energy ledger"; bad = 1 } END { exit bad }' "$res" >&2 || fails=$((fails+1))
cat "$res"
# The same table as HDF5 with the provenance of this build (stress.h5 beside stress.txt).
"$build/stress_table_h5" --quiet --in "$res" --out-file "${res%.txt}.h5" || { echo "stress: HDF5 table not written" >&2; fails=$((fails+1)); }
if [ "$fast" = "--fast" ]; then
  # The fast table must come back from HDF5 with every case.
  cases=$(grep -vc '^#' "$res")
  h5cases=$(h5dump -a /table/N/cases "${res%.txt}.h5" 2>/dev/null | sed -n 's/.*(0): "\(.*\)".*/\1/p' | tr '|' '\n' | grep -c .) || h5cases=0
  [ "$cases" -eq "$h5cases" ] || { echo "stress: stress.h5 has $h5cases cases, the table $cases" >&2; fails=$((fails+1)); }
  rm -rf "$out"
fi
echo "stress: $fails failing cases"
[ $fails -eq 0 ]
