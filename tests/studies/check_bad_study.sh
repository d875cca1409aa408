#!/usr/bin/env bash
# A rejected study: the driver exits 1 with ONE line on stderr that matches
# the expected message (file, line, key), before any run, and leaves the
# cache folder untouched (not even created).
# Usage: tests/studies/check_bad_study.sh DRIVER STUDY_FILE ERE
set -uo pipefail
driver=${1:?driver} study=${2:?study file} expect=${3:?expected message}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
timeout 60 "$driver" --study "$study" --out "$work/out" --cache "$work/cache" --quiet --no-plot \
  > "$work/stdout" 2> "$work/stderr"
rc=$?
fail=0
[ "$rc" -eq 1 ] || { echo "check_bad_study: exit $rc, expected 1"; fail=1; }
lines=$(grep -c . "$work/stderr")
[ "$lines" -eq 1 ] || { echo "check_bad_study: $lines lines on stderr, expected one"; fail=1; }
grep -qE -- "$expect" "$work/stderr" || { echo "check_bad_study: stderr does not match /$expect/"; fail=1; }
[ ! -e "$work/cache" ] || { echo "check_bad_study: the cache folder was touched"; fail=1; }
if [ "$fail" -ne 0 ]; then echo "stderr:"; sed 's/^/  /' "$work/stderr"; exit 1; fi
echo "check_bad_study: refused with: $(cat "$work/stderr")"
