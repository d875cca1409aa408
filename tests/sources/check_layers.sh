#!/usr/bin/env bash
# The layer rule of src/layers.txt, checked on the sources (the build enforces
# the same rule through each layer's include view; this names every breach
# at once, also in headers no target compiles):
#   - every layer uses only layers declared above it, and a simulation layer
#     only simulation layers (the cache key hashes exactly those folders);
#   - every folder of src/ is a layer and every layer a folder;
#   - every #include "<layer>/..." in src/<L>/ names L itself or a layer L
#     uses, directly or through the layers it uses.
# Usage: tests/sources/check_layers.sh SOURCE_DIR
#        tests/sources/check_layers.sh --selftest SOURCE_DIR   (a planted
#        breach in a copy must be reported, so the check cannot pass vacuously)
set -uo pipefail
if [ "${1:-}" = "--selftest" ]; then
  top=${2:?source dir}
  work=$(mktemp -d)
  trap 'rm -rf "$work"' EXIT
  cp -r "$top/src" "$work/src"
  echo '#include "figkit/figure_output.hpp"' >> "$work/src/core/grains.hpp"
  out=$("$0" "$work" 2>&1)
  if [ $? -ne 0 ] && grep -q 'src/core/grains.hpp includes figkit/figure_output.hpp' <<< "$out"; then
    echo "layers selftest: the planted include of figkit in core was reported"
    exit 0
  fi
  echo "layers selftest: FAILED, the planted breach went unreported:"; echo "$out"
  exit 1
fi
top=${1:?source dir}
cd "$top" || exit 2
declare -A kind reach
order=()
fail=0
while read -r layer k deps; do
  [[ -z "$layer" || "$layer" == \#* ]] && continue
  [[ "$k" == simulation || "$k" == analysis ]] || { echo "layers: $layer has kind '$k' (simulation or analysis)"; fail=1; }
  r=""
  for d in $deps; do
    if [ -z "${kind[$d]:-}" ]; then echo "layers: $layer uses $d, not a layer declared above it"; fail=1; continue; fi
    if [ "$k" = simulation ] && [ "${kind[$d]}" != simulation ]; then
      echo "layers: simulation layer $layer uses the analysis layer $d (the cache key would miss it)"; fail=1
    fi
    r="$r $d ${reach[$d]}"
  done
  kind[$layer]=$k
  reach[$layer]=" $(tr ' ' '\n' <<< "$r" | sort -u | tr '\n' ' ') "
  order+=("$layer")
  [ -d "src/$layer" ] || { echo "layers: $layer has no folder src/$layer"; fail=1; }
done < src/layers.txt
for d in src/*/; do
  d=${d%/}; d=${d#src/}
  [ -n "${kind[$d]:-}" ] || { echo "layers: src/$d is not a layer of src/layers.txt"; fail=1; }
done
nfiles=0 nincludes=0
for layer in "${order[@]}"; do
  while read -r f; do
    nfiles=$((nfiles + 1))
    while read -r inc; do
      nincludes=$((nincludes + 1))
      first=${inc%%/*}
      if [ "$first" = "$inc" ]; then  # no folder: only the generated version header, in io
        [ "$inc" = cdrheo_version.hpp ] && [ "$layer" = io ] && continue
        echo "layers: $f includes \"$inc\", which is in no layer"; fail=1; continue
      fi
      [ "$first" = "$layer" ] && continue
      [[ "${reach[$layer]}" == *" $first "* ]] && continue
      echo "layers: $f includes $inc: $layer may use only$(tr -s ' ' <<< "${reach[$layer]}")"
      fail=1
    done < <(sed -n 's/^[[:space:]]*#[[:space:]]*include[[:space:]]*"\([^"]*\)".*/\1/p' "$f")
  done < <(find "src/$layer" -name '*.cpp' -o -name '*.hpp' | sort)
done
echo "layers: ${#order[@]} layers, $nfiles sources, $nincludes project includes, $([ $fail = 0 ] && echo ok || echo FAILED)"
exit $fail
