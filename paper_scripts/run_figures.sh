#!/usr/bin/env bash
# Runs every figure driver that exists with one study into out/<figure>/,
# and lists the PNGs. First every cached sweep point of the study in one
# pool over all cores (cache_points, costliest first), then the drivers two
# at a time (they read those points; the single runs are single-threaded).
# A figure the study's points cannot make (exit 4, "not drawn: ...") leaves
# its reason in out/<figure>/not_drawn.txt for the report; not a failure.
# Usage: [OUT_ROOT=dir] [CACHE=dir] paper_scripts/run_figures.sh BUILD_DIR STUDY
#   STUDY: quick or paper (studies/<name>.toml), or a study file
# (OUT_ROOT: where the figure folders and the report go, default out/;
#  CACHE: the point cache folder, passed as --cache to cache_points and to
#  every driver that reads the cache, default theirs: out/cache)
set -euo pipefail
build=${1:?build dir}
study=${2:-quick}
if [ -f "$study" ]; then study_args=(--study "$(realpath "$study")")
elif [[ "$study" == */* || "$study" == *.toml ]]; then echo "run_figures: no study file '$study'" >&2; exit 1
else study_args=(--preset "$study"); fi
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
"$build/cache_points" "${study_args[@]}" --threads "$(nproc)" "${cache_args[@]}" || status=$?
# A driver that fails leaves out/<name>/last_run_failed.txt with its error,
# so the report does not show the previous run's figure as if it were new.
printf '%s\n' "${drivers[@]}" | xargs -P "$jobs" -I{} bash -c '
  name=$(basename "$1"); dir="$4/$name"; mkdir -p "$dir"; err=$(mktemp)
  threads=(--threads "$5")  # a serial driver (one incline run) offers no --threads
  "$1" --help | grep -q -- "--threads" || threads=()
  cache=(); [ -z "$6" ] || cache=(--cache "$6")  # a driver that reads no point offers no --cache
  "$1" --help | grep -q -- "--cache" || cache=()
  rc=0; "$1" "$2" "$3" --out "$dir" "${threads[@]}" "${cache[@]}" --quiet 2> "$err" || rc=$?
  cat "$err" >&2
  rm -f "$dir/last_run_failed.txt"
  if [ "$rc" -eq 0 ]; then  # a not_drawn.txt of its own (a part it cannot draw) is in its file list
    grep -qx not_drawn.txt "$dir/.cdrheo_files" 2> /dev/null || rm -f "$dir/not_drawn.txt"
  elif [ "$rc" -eq 4 ]; then  # the study cannot make this figure: say why, drop the earlier outputs
    [ ! -f "$dir/.cdrheo_files" ] || (cd "$dir" && xargs -d "\n" rm -f < .cdrheo_files && rm -f .cdrheo_files)
    rm -f "$dir/$name".png "$dir/$name".pdf "$dir/$name"_*.png "$dir/$name"_*.pdf
    sed -n "s/^$name: not drawn: //p" "$err" > "$dir/not_drawn.txt"
  else
    grep -v "^\s*$" "$err" | tail -n 3 > "$dir/last_run_failed.txt"; rm -f "$err"
    echo "run_figures: $name failed" >&2; exit 1  # not 255: xargs would stop starting the others
  fi
  rm -f "$err"' _ {} "${study_args[@]}" "$out_root" "$threads" "$cache" || status=$?
echo "figures (study $study) done in $(( $(date +%s) - start )) s:"
for d in "${drivers[@]}"; do
  n=$(basename "$d")
  if [ -f "$out_root/$n/$n.png" ]; then ls "$out_root/$n/$n.png"
  elif [ -s "$out_root/$n/not_drawn.txt" ]; then echo "  not drawn: $n: $(head -n 1 "$out_root/$n/not_drawn.txt")"
  else echo "  missing: $n.png"; fi
done
# The report shows what exists, also after a failure (missing figures: "not run").
"$top/paper_scripts/make_report.sh" "$build" "$out_root" "$out_root/report" || status=$?
exit "$status"
