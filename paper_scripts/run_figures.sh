#!/usr/bin/env bash
# Runs every figure driver that exists with one preset into out/<figure>/,
# and lists the PNGs. First every cached sweep point of the preset in one
# pool over all cores (cache_points, costliest first), then the drivers two
# at a time (they read those points; the single runs are single-threaded).
# Usage: [OUT_ROOT=dir] [CACHE=dir] paper_scripts/run_figures.sh BUILD_DIR PRESET
# (OUT_ROOT: where the figure folders and the report go, default out/;
#  CACHE: the point cache folder, passed as --cache to cache_points and to
#  every driver that reads the cache, default theirs: out/cache)
set -euo pipefail
build=${1:?build dir}
preset=${2:-quick}
jobs=${JOBS:-2}
top=$(cd "$(dirname "$0")/.." && pwd)
build=$(cd "$build" && pwd)
cd "$top"  # the drivers' default cache folder, out/cache, is relative to here
out_root=$(realpath -m "${OUT_ROOT:-$top/out}")
cache=${CACHE:+$(realpath -m "$CACHE")}
cache_args=(); [ -z "$cache" ] || cache_args=(--cache "$cache")
mapfile -t drivers < <(find "$build" -maxdepth 1 -type f -executable -name 'fig[0-9][0-9]_*' | sort)
if [ ${#drivers[@]} -eq 0 ]; then echo "run_figures: no figure drivers in $build" >&2; exit 1; fi
# Cores are shared out among the drivers that run at once (spinning solver
# threads on an oversubscribed machine would slow everything down).
threads=$(( $(nproc) / jobs )); [ "$threads" -ge 1 ] || threads=1
start=$(date +%s)
status=0
"$build/cache_points" --preset "$preset" --threads "$(nproc)" "${cache_args[@]}" || status=$?
# A driver that fails leaves out/<name>/last_run_failed.txt with its error,
# so the report does not show the previous run's figure as if it were new.
printf '%s\n' "${drivers[@]}" | xargs -P "$jobs" -I{} bash -c '
  name=$(basename "$1"); dir="$3/$name"; mkdir -p "$dir"; err=$(mktemp)
  threads=(--threads "$4")  # a serial driver (one incline run) offers no --threads
  "$1" --help | grep -q -- "--threads" || threads=()
  cache=(); [ -z "$5" ] || cache=(--cache "$5")  # a driver that reads no point offers no --cache
  "$1" --help | grep -q -- "--cache" || cache=()
  if "$1" --preset "$2" --out "$dir" "${threads[@]}" "${cache[@]}" --quiet 2> "$err"; then
    cat "$err" >&2; rm -f "$err" "$dir/last_run_failed.txt"
  else
    cat "$err" >&2; grep -v "^\s*$" "$err" | tail -n 3 > "$dir/last_run_failed.txt"; rm -f "$err"
    echo "run_figures: $name failed" >&2; exit 1  # not 255: xargs would stop starting the others
  fi' _ {} "$preset" "$out_root" "$threads" "$cache" || status=$?
echo "figures ($preset preset) done in $(( $(date +%s) - start )) s:"
for d in "${drivers[@]}"; do n=$(basename "$d"); ls "$out_root/$n/$n.png" 2>/dev/null || echo "  missing: $n.png"; done
# The report shows what exists, also after a failure (missing figures: "not run").
"$top/paper_scripts/make_report.sh" "$build" "$out_root" "$out_root/report" || status=$?
exit "$status"
