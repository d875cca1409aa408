#!/usr/bin/env bash
# make figures' runner (paper_scripts/run_figures.sh) with stand-in drivers:
# a failing driver must not stop the others, must leave last_run_failed.txt
# with its error beside its earlier outputs (untouched), the run must exit
# non-zero, the report must say the last run failed; a later successful run
# removes the marker. Usage: tests/figures/check_run_figures.sh BUILD_DIR
set -uo pipefail
real_build=$(cd "${1:?build dir}" && pwd)
top=$(cd "$(dirname "$0")/../.." && pwd)
t=$(mktemp -d); trap 'rm -rf "$t"' EXIT
b=$t/build; mkdir -p "$b"
ln -s "$real_build/report" "$b/report"
printf '#!/bin/sh\nexit 0\n' > "$b/cache_points"
# A stand-in driver: writes timing.txt into --out, or fails when FAIL names it.
cat > "$t/driver" <<'DRV'
#!/usr/bin/env bash
name=$(basename "$0"); out=
while [ $# -gt 0 ]; do [ "$1" = --out ] && out=$2; shift; done
if [ "${FAIL:-}" = "$name" ]; then echo "$name: error: stand-in failure" >&2; exit 1; fi
mkdir -p "$out"; printf 'program %s\npreset quick\nwall_seconds 0.1\n' "$name" > "$out/timing.txt"
DRV
for n in fig01_first fig02_broken fig03_last; do cp "$t/driver" "$b/$n"; done
chmod +x "$b"/*
mkdir -p "$t/out/fig02_broken"; echo "earlier run" > "$t/out/fig02_broken/timing.txt"
fail=0
check() { if eval "$2"; then echo "ok: $1"; else echo "FAILED: $1"; fail=1; fi; }
FAIL=fig02_broken OUT_ROOT=$t/out bash "$top/paper_scripts/run_figures.sh" "$b" quick > "$t/log1" 2>&1
rc=$?
check "a failed driver makes the run fail (rc $rc)" '[ $rc -ne 0 ]'
check "the drivers after it still ran" '[ -f "$t/out/fig03_last/timing.txt" ]'
check "the marker holds the error" 'grep -q "stand-in failure" "$t/out/fig02_broken/last_run_failed.txt"'
check "the earlier output is untouched" 'grep -q "earlier run" "$t/out/fig02_broken/timing.txt"'
check "the report says so" 'grep -q "last run failed" "$t/out/report/index.html"'
OUT_ROOT=$t/out bash "$top/paper_scripts/run_figures.sh" "$b" quick > "$t/log2" 2>&1
rc=$?
check "a clean run succeeds (rc $rc)" '[ $rc -eq 0 ]'
check "and removes the marker" '[ ! -e "$t/out/fig02_broken/last_run_failed.txt" ]'
[ $fail = 0 ] || { echo "--- first run:"; cat "$t/log1"; echo "--- second run:"; cat "$t/log2"; }
exit $fail
