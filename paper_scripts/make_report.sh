#!/usr/bin/env bash
# `make report` (and the end of `make figures`): writes the reproduction
# report from out/ into out/report/index.html (self-contained: images in
# out/report/img/) and prints it to out/report/report.pdf with headless Chromium.
# Usage: paper_scripts/make_report.sh BUILD_DIR [OUTPUTS_DIR [REPORT_DIR]] [-- report options]
set -euo pipefail
build=${1:?build dir}; shift
top=$(cd "$(dirname "$0")/.." && pwd)
outputs=$top/out
report_dir=$top/out/report
if [ $# -gt 0 ] && [ "$1" != "--" ]; then outputs=$(realpath -m "$1"); shift; fi
if [ $# -gt 0 ] && [ "$1" != "--" ]; then report_dir=$(realpath -m "$1"); shift; fi
[ "${1:-}" != "--" ] || shift
# shellcheck source=headless_chromium.sh
. "$top/paper_scripts/headless_chromium.sh"
"$build/report" --outputs "$outputs" --out "$report_dir" --golden "$top/golden" \
  --catalog "$top/docs/figures.tsv" --bench "$top/bench/results" --figures "$top/figures" "$@"
headless_chromium --no-pdf-header-footer --print-to-pdf="$report_dir/report.pdf" \
  "file://$report_dir/index.html" >/dev/null
echo "report: $report_dir/report.pdf"
