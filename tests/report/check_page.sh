#!/usr/bin/env bash
# Checks a report folder in headless Chromium: the page loads, every <img>
# decodes (the page's own script marks each with data-loaded and counts them
# on <body>), and every local link (href/src) resolves to a file in the
# folder or to an id on the page.
# Usage: tests/report/check_page.sh REPORT_DIR [--expect-broken FILE]
#   --expect-broken FILE: pass only if exactly one image is broken and its
#   src ends in FILE (the self-test that removes an image on purpose).
set -euo pipefail
dir=$(realpath "${1:?report dir}"); shift
expect_broken=""
if [ "${1:-}" = "--expect-broken" ]; then expect_broken=${2:?file name}; fi
top=$(cd "$(dirname "$0")/../.." && pwd)
# shellcheck source=../../paper_scripts/headless_chromium.sh
. "$top/paper_scripts/headless_chromium.sh"
[ -f "$dir/index.html" ] || { echo "check_page: no $dir/index.html" >&2; exit 1; }

dom=$(mktemp); trap 'rm -f "$dom"' EXIT
start=$(date +%s%N)
headless_chromium --virtual-time-budget=10000 --dump-dom "file://$dir/index.html" > "$dom"
echo "check_page: chromium took $(( ($(date +%s%N) - start) / 1000000 )) ms"
fail=0
grep -q '<h1>cdrheo reproduction report</h1>' "$dom" || { echo "check_page: the page did not load (no title in the DOM)"; fail=1; }

images=$(grep -o 'data-images="[0-9]*"' "$dom" | head -1 | grep -o '[0-9]*' || true)
broken=$(grep -o 'data-images-broken="[0-9]*"' "$dom" | head -1 | grep -o '[0-9]*' || true)
if [ -z "$images" ] || [ -z "$broken" ]; then
  echo "check_page: the image check script did not run"; fail=1
else
  echo "check_page: $images images, $broken broken"
  [ "$images" -gt 0 ] || { echo "check_page: the page has no image"; fail=1; }
  mapfile -t bad < <(grep -o '<img [^>]*data-loaded="no"[^>]*>' "$dom" | grep -o 'src="[^"]*"' | sed 's/^src="//; s/"$//')
  for b in "${bad[@]}"; do echo "check_page: broken image: $b"; done
  if [ -n "$expect_broken" ]; then
    if [ "$broken" -ne 1 ] || [ "${#bad[@]}" -ne 1 ] || [[ "${bad[0]}" != *"$expect_broken" ]]; then
      echo "check_page: expected exactly one broken image, $expect_broken"; fail=1
    fi
  elif [ "$broken" -ne 0 ]; then
    fail=1
  fi
fi

# Local links: files must exist in the folder, #anchors must be ids on the page.
nlinks=0
while read -r link; do
  case "$link" in http://*|https://*|mailto:*|data:*|"") continue ;; esac
  nlinks=$((nlinks + 1))
  if [[ "$link" == \#* ]]; then
    grep -q "id=\"${link#\#}\"" "$dom" || { echo "check_page: broken anchor: $link"; fail=1; }
    continue
  fi
  path=${link%%[?#]*}
  path=$(printf '%b' "${path//%/\\x}")  # %20 -> space
  if [ ! -e "$dir/$path" ]; then
    if [ -n "$expect_broken" ] && [[ "$path" == *"$expect_broken" ]]; then continue; fi
    echo "check_page: broken link: $link"; fail=1
  fi
done < <(grep -o -E '(href|src)="[^"]*"' "$dom" | sed -E 's/^(href|src)="//; s/"$//' | sed 's/&amp;/\&/g')
echo "check_page: $nlinks local links checked"
[ "$fail" -eq 0 ] && echo "check_page: OK ($dir)"
exit "$fail"
