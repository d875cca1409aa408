#!/usr/bin/env bash
# How large the code is, where it is large: the README's line count, the
# largest files and the longest functions (Universal Ctags finds their first
# and last lines; a lambda counts towards the function it is written in).
# --check holds the house rules and exits 1 on a breach: a figure driver
# (figures/*/main.cpp) of at most 150 lines; a function of at most 80 lines
# in src/, figures/, the tools (paper_scripts/tools/*.cpp) and the
# benchmarks (bench/*.cpp, bench/fc2d/, bench/peers/**/*.cpp and the
# benchmarks' headers), except the functions named, with the reason, in
# paper_scripts/size_exceptions.txt; the README at most 250 lines.
# Usage: paper_scripts/code_size.sh [--top N] [--check] [SOURCE_DIR]
set -uo pipefail
top_n=15 check=
while [ $# -gt 0 ]; do
  case "$1" in
    --top) top_n=${2:?--top N}; shift 2 ;;
    --check) check=1; shift ;;
    *) break ;;
  esac
done
cd "${1:-$(dirname "$0")/..}" || exit 2
command -v ctags > /dev/null && ctags --version 2> /dev/null | grep -q Universal ||
  { echo "code_size: needs Universal Ctags (Debian package universal-ctags)" >&2; exit 2; }
# (A pathspec's * spans folders: 'bench/*.cpp' holds bench/fc2d/ and bench/peers/ too.)
mapfile -t files < <(git ls-files 'src/*.cpp' 'src/*.hpp' 'figures/*.cpp' 'paper_scripts/tools/*.cpp' 'bench/*.cpp' \
                       'bench/*.hpp' 2> /dev/null || find src figures paper_scripts/tools bench -name '*.[ch]pp')
readme=$(wc -l < README.md)
echo "README.md: $readme lines"
echo "largest files (lines):"
wc -l "${files[@]}" | grep -v ' total$' | sort -rn | head -n "$top_n" | awk '{ printf "  %5d  %s\n", $1, $2 }'
# name<TAB>lines<TAB>file:line of every named function (lambdas count towards their function)
functions=$(ctags --output-format=json --fields=+ne --kinds-c++=f -o - "${files[@]}" 2> /dev/null |
  sed -n 's/.*"name": "\([^"]*\)", "path": "\([^"]*\)".*"line": \([0-9]*\),.*"end": \([0-9]*\).*/\1\t\2\t\3\t\4/p' |
  awk -F'\t' '$1 !~ /^__anon/ { printf "%s\t%d\t%s:%d\n", $1, $4 - $3 + 1, $2, $3 }' | sort -t$'\t' -k2,2nr)
echo "longest functions (lines):"
head -n "$top_n" <<< "$functions" | awk -F'\t' '{ printf "  %5d  %s  %s\n", $2, $1, $3 }'
[ -n "$check" ] || exit 0

fail=0
[ "$readme" -le 250 ] || { echo "code_size: README.md has $readme lines (at most 250)"; fail=1; }
for f in figures/*/main.cpp; do
  n=$(wc -l < "$f")
  [ "$n" -le 150 ] || { echo "code_size: driver $f has $n lines (at most 150)"; fail=1; }
done
exceptions=paper_scripts/size_exceptions.txt
while IFS=$'\t' read -r name lines where; do
  [ "$lines" -gt 80 ] || break
  case "${where%:*}" in  # the file; a case pattern's * spans folders too
    src/* | figures/* | paper_scripts/tools/*.cpp | bench/*.cpp | bench/*.hpp) ;;
    *) continue ;;
  esac
  if grep -q "^${where%%:*} ${name} " "$exceptions" 2> /dev/null; then continue; fi
  echo "code_size: $name ($where) has $lines lines (at most 80, or an entry in $exceptions)"
  fail=1
done <<< "$functions"
# An exception that no longer names a long function is stale.
while read -r file name _; do
  [[ -z "$file" || "$file" == \#* ]] && continue
  grep -qP "^\Q$name\E\t(8[1-9]|9[0-9]|[1-9][0-9]{2,})\t\Q$file\E:" <<< "$functions" ||
    { echo "code_size: stale exception in $exceptions: $file $name is not over 80 lines"; fail=1; }
done < <(cat "$exceptions" 2> /dev/null)
echo "code_size: $([ $fail = 0 ] && echo ok || echo FAILED)"
exit $fail
