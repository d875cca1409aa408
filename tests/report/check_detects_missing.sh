#!/usr/bin/env bash
# Self-test of check_page.sh: in a copy of the report, delete one image file
# and require that the check names exactly that image as broken, so the
# report_chromium test cannot pass with a missing image.
# Usage: tests/report/check_detects_missing.sh REPORT_DIR
set -euo pipefail
src=$(realpath "${1:?report dir}")
here=$(cd "$(dirname "$0")" && pwd)
copy=$(mktemp -d); trap 'rm -rf "$copy"' EXIT
cp -r "$src/." "$copy/"
victim=$(cd "$copy" && find img -name '*.png' | sort | head -1)
[ -n "$victim" ] || { echo "check_detects_missing: the report has no image to remove" >&2; exit 1; }
rm "$copy/$victim"
echo "check_detects_missing: removed $victim"
"$here/check_page.sh" "$copy" --expect-broken "$victim"
