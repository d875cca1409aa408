#!/usr/bin/env bash
# paper_scripts/compare_outputs.sh on two copies of golden-run outputs: the
# same results under another code version must compare identical, and a
# changed table value, a changed HDF5 file and a missing file must each be
# reported (non-zero exit, the file named), so the comparison cannot pass
# vacuously.
# Usage: tests/figures/check_compare_outputs.sh COMPARE_SCRIPT GOLDEN_OUT_DIR
set -uo pipefail
compare=${1:?compare script}
golden=${2:?golden outputs}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail=0
for f in fig05_soverpandeoversqrtTvsshear fig11_alphavsshear; do
  [ -d "$golden/$f" ] || { echo "check_compare_outputs: no golden output $golden/$f"; exit 1; }
  mkdir -p "$work/a" && cp -r "$golden/$f" "$work/a/"
done
reset_b() { rm -rf "$work/b"; cp -r "$work/a" "$work/b"; }
expect() {  # expect RC PATTERN WHAT
  local out rc
  out=$("$compare" "$work/a" "$work/b" 2>&1); rc=$?
  if [ "$rc" -ne "$1" ] || ! grep -qE -- "$2" <<< "$out"; then
    echo "check_compare_outputs: $3: exit $rc, expected $1 and /$2/:"; sed 's/^/  /' <<< "$out"; fail=1
  fi
}
reset_b
sed -i 's/^# code_version: .*/# code_version: another-build/' "$work"/b/*/*.dat "$work"/b/*/golden_candidate.golden
expect 0 '0 differ, 0 only in A, 0 only in B' "provenance only"
reset_b
sed -i '0,/^[0-9]/s/^\([0-9]\)/9\1/' "$work/b/fig05_soverpandeoversqrtTvsshear/series.dat"
expect 1 'differs: fig05_soverpandeoversqrtTvsshear/series.dat' "a changed table value"
reset_b
cp "$work/a/fig11_alphavsshear/fig11_alphavsshear.h5" "$work/b/fig05_soverpandeoversqrtTvsshear/fig05_soverpandeoversqrtTvsshear.h5"
expect 1 'differs: fig05_soverpandeoversqrtTvsshear/fig05_soverpandeoversqrtTvsshear.h5' "a changed HDF5 file"
reset_b
rm "$work/b/fig11_alphavsshear/golden_candidate.golden"
expect 1 'only in A: fig11_alphavsshear/golden_candidate.golden' "a missing file"
[ "$fail" -eq 0 ] && echo "check_compare_outputs: provenance ignored; changed table, changed HDF5 file, missing file reported"
exit "$fail"
