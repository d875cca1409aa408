#!/usr/bin/env bash
# The calibration tool end to end on a study of six tiny replicas: both
# tables are written, every quantity and error method has a pooled row and
# each ratio is a finite positive number; a second run reads the replicas
# back from the cache and writes the same bytes.
# Usage: tests/calibration/check_calibration.sh CALIBRATION_BINARY STUDY_FILE
set -uo pipefail
tool=${1:?calibration binary} study=${2:?study file}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
run() { "$tool" --study "$study" --cache "$work/cache" --table "$work/$1.txt" --quiet > /dev/null; }
run first || { echo "check_calibration: the tool failed"; exit 1; }
fail=0
for f in first.txt first_points.txt; do [ -s "$work/$f" ] || { echo "check_calibration: $f missing"; fail=1; }; done
rows=$(grep -vc '^#' "$work/first.txt")
[ "$rows" -eq 24 ] || { echo "check_calibration: $rows pooled rows, expected 8 quantities x 3 methods"; fail=1; }
bad=$(grep -v '^#' "$work/first.txt" | awk '!($4 > 0 && $4 < 1e6 && $6 > 0 && $6 < 1e6)')
[ -z "$bad" ] || { echo "check_calibration: rows without a positive ratio:"; echo "$bad"; fail=1; }
run second || { echo "check_calibration: the second run failed"; exit 1; }
cmp -s "$work/first.txt" "$work/second.txt" || { echo "check_calibration: a rerun from the cache differs"; fail=1; }
[ "$fail" -eq 0 ] && echo "check_calibration: $rows pooled rows, rerun identical"
exit "$fail"
