#!/usr/bin/env bash
# The cached sweep points are keyed by a hash of the simulation sources: all
# of src/ except the analysis-only prefixes in paper_scripts/analysis_sources.txt.
# That is safe only if no simulation source can call analysis code, so: no
# simulation source may #include an analysis-only header, and every listed
# prefix must still name a file (a renamed file would silently join the key).
# Usage: tests/sources/check_analysis_sources.sh SOURCE_DIR
set -uo pipefail
top=${1:?source dir}
cd "$top" || exit 2
mapfile -t prefixes < <(grep -v '^#' paper_scripts/analysis_sources.txt | grep -v '^\s*$')
is_analysis() { local p; for p in "${prefixes[@]}"; do [[ "$1" == "$p"* ]] && return 0; done; return 1; }
fail=0 nsim=0 nan=0
for p in "${prefixes[@]}"; do
  compgen -G "${p}*" > /dev/null || { echo "analysis_sources: prefix '$p' matches no file"; fail=1; }
done
while read -r f; do
  if is_analysis "$f"; then nan=$((nan + 1)); continue; fi
  nsim=$((nsim + 1))
  while read -r inc; do
    if is_analysis "src/$inc"; then echo "analysis_sources: simulation source $f includes analysis-only $inc"; fail=1; fi
  done < <(sed -n 's/^[[:space:]]*#[[:space:]]*include[[:space:]]*"\([^"]*\)".*/\1/p' "$f")
done < <(find src -name '*.cpp' -o -name '*.hpp' | sort)
echo "analysis_sources: $nsim simulation sources, $nan analysis-only, $([ $fail = 0 ] && echo ok || echo FAILED)"
exit $fail
