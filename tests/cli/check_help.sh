#!/usr/bin/env bash
# --help of every executable in BUILD_DIR (except unit_tests): exit 0, and
# every option line shows its default ("[...]"). Figure drivers and any tool
# that takes --preset must also list the common options --preset --out
# --seed --threads --quiet; the others (report, layout check, golden_compare)
# need no preset or seed. The tools that write no output folder
# (cache_points: only the point cache; calibration: its --table) list all
# of them but --out, which they must not offer (it would be ignored); the single-run incline programs
# (figures 2 and 8, incline_precision) run serially: all of them but --threads, which they must not offer.
# Usage: tests/cli/check_help.sh BUILD_DIR
set -uo pipefail
build=${1:?build dir}
common=(--preset --out --seed --threads --quiet)
cache_only=" cache_points calibration "
serial=" fig02_toruspic fig08_inclineprofs incline_precision "
fail=0 n=0
while read -r exe; do
  name=$(basename "$exe")
  [ "$name" = unit_tests ] && continue
  n=$((n + 1))
  if ! help=$(timeout 20 "$exe" --help 2>&1); then
    echo "check_help: $name --help failed"; fail=1; continue
  fi
  if [[ "$name" == fig[0-9][0-9]_* ]] || grep -q -- '--preset' <<<"$help"; then
    for opt in "${common[@]}"; do
      listed=0
      grep -q -E -- "(^|[ ,])$opt( |,|=|$)" <<<"$help" && listed=1
      if [ "$opt" = --out ] && [[ "$cache_only" == *" $name "* ]]; then
        [ "$listed" -eq 0 ] || { echo "check_help: $name writes no output folder but offers --out"; fail=1; }
      elif [ "$opt" = --threads ] && [[ "$serial" == *" $name "* ]]; then
        [ "$listed" -eq 0 ] || { echo "check_help: $name runs serially but offers --threads"; fail=1; }
      elif [ "$listed" -eq 0 ]; then
        echo "check_help: $name --help lacks $opt"; fail=1
      fi
    done
  fi
  # Option entries ("  --name TYPE  text [default] (units)", a long text
  # continues on indented lines) other than --help.
  while read -r line; do
    [[ "$line" == *"["*"]"* ]] || { echo "check_help: $name: no default shown: $line"; fail=1; }
  done < <(awk '/^ +(-[a-zA-Z],)?--[a-z]/ { if (e != "") print e; e = $0; next }
                /^  +[^ -]/ && e != "" { e = e " " $0; next }
                { if (e != "") print e; e = "" }
                END { if (e != "") print e }' <<<"$help" | grep -v -E -- '--help')
done < <(find "$build" -maxdepth 1 -type f -executable | sort)
[ "$n" -gt 0 ] || { echo "check_help: no executables in $build"; exit 1; }
[ "$fail" -eq 0 ] && echo "check_help: $n executables, all --help complete"
exit "$fail"
