#!/usr/bin/env bash
# A rejected study: the driver exits 1 with ONE line on stderr that matches
# the expected message (file, line, key), before any run, and leaves the
# cache folder untouched (not even created) and writes no output. With
# EXIT 4, a study the figure cannot be drawn from ("not drawn: ...").
# Usage: tests/studies/check_bad_study.sh DRIVER STUDY_FILE ERE [EXIT]
set -uo pipefail
driver=${1:?driver} study=${2:?study file} expect=${3:?expected message} want=${4:-1}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
timeout 60 "$driver" --study "$study" --out "$work/out" --cache "$work/cache" --quiet --no-plot \
  > "$work/stdout" 2> "$work/stderr"
rc=$?
fail=0
[ "$rc" -eq "$want" ] || { echo "check_bad_study: exit $rc, expected $want"; fail=1; }
lines=$(grep -c . "$work/stderr")
[ "$lines" -eq 1 ] || { echo "check_bad_study: $lines lines on stderr, expected one"; fail=1; }
grep -qE -- "$expect" "$work/stderr" || { echo "check_bad_study: stderr does not match /$expect/"; fail=1; }
[ ! -e "$work/cache" ] || { echo "check_bad_study: the cache folder was touched"; fail=1; }
[ -z "$(ls -A "$work/out" 2> /dev/null)" ] || { echo "check_bad_study: files were written"; fail=1; }
if [ "$fail" -ne 0 ]; then echo "stderr:"; sed 's/^/  /' "$work/stderr"; exit 1; fi
echo "check_bad_study: refused with: $(cat "$work/stderr")"
