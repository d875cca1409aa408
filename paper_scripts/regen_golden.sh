#!/usr/bin/env bash
# Regenerates golden/<figure>.golden from the golden study
# (tests/golden/study.toml: the quick study with one run per incline point)
# of every driver (or of the drivers named). A deliberate act: review
# `git diff golden/` before committing. Never part of `make test`.
# Usage: paper_scripts/regen_golden.sh BUILD_DIR [figNN_name ...]
set -euo pipefail
build=${1:?build dir}; shift
top=$(cd "$(dirname "$0")/.." && pwd)
if [ $# -gt 0 ]; then names=("$@"); else
  mapfile -t names < <(find "$build" -maxdepth 1 -type f -executable -name 'fig[0-9][0-9]_*' -printf '%f\n' | sort)
fi
for n in "${names[@]}"; do
  out="$build/golden_regen/$n"
  rm -rf "$out"; mkdir -p "$out"
  "$build/$n" --study "$top/tests/golden/study.toml" --out "$out" --no-plot --quiet
  "$build/golden_compare" --promote "$out/golden_candidate.golden" "$top/golden/$n.golden"
  echo "golden: wrote golden/$n.golden"
done
