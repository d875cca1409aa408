#!/usr/bin/env bash
# A figure the study's points cannot make: the driver exits 4 with one line
# "<prog>: not drawn: <why>" on stderr, before any run (no cache folder, no
# output folder content).
# Usage: tests/studies/check_not_drawn.sh DRIVER STUDY_FILE
set -uo pipefail
driver=${1:?driver} study=${2:?study file}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
timeout 60 "$driver" --study "$study" --out "$work/out" --cache "$work/cache" --quiet --no-plot \
  > "$work/stdout" 2> "$work/stderr"
rc=$?
fail=0
[ "$rc" -eq 4 ] || { echo "check_not_drawn: exit $rc, expected 4"; fail=1; }
[ "$(grep -c . "$work/stderr")" -eq 1 ] || { echo "check_not_drawn: expected one line on stderr"; fail=1; }
grep -qE "^$(basename "$driver"): not drawn: .*mu = 0" "$work/stderr" || { echo "check_not_drawn: no 'not drawn' reason"; fail=1; }
[ ! -e "$work/cache" ] || { echo "check_not_drawn: the cache folder was touched"; fail=1; }
[ -z "$(ls -A "$work/out" 2> /dev/null)" ] || { echo "check_not_drawn: files were written"; fail=1; }
if [ "$fail" -ne 0 ]; then echo "stderr:"; sed 's/^/  /' "$work/stderr"; exit 1; fi
echo "check_not_drawn: $(cat "$work/stderr")"
