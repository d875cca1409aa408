#!/usr/bin/env bash
# Compares two output trees (the out/ folders of two checkouts, say) file by
# file, provenance aside, and exits 0 only if they hold the same results:
#   *.h5    the h5dump text, without the attributes that name the build
#           (code_version, simulation_version, compiler, flags, the study's
#           file, text and hash and the overrides, and any in $STRIP_ATTRS)
#           and with the simulation version cut from cache_key;
#   tables  (*.dat, *.golden, *.txt, *.tsv) byte for byte, without the
#           provenance lines of their headers ("# code_version: ...", ...,
#           and a golden file's "# inputs: ..." summary, whose wording is
#           not a result: the inputs themselves are the study text, the
#           overrides and every point's cache key);
#   *.png   byte for byte;
#   left aside: PDFs, timing.txt, the report folder, lock and checkpoint files.
# Cache files are named by a hash that includes the simulation version, so
# the files of a folder named `cache` are paired by their cache_key instead.
# Usage: paper_scripts/compare_outputs.sh TREE_A TREE_B
#   STRIP_ATTRS="study_text study_hash"  more attribute names to leave out
set -uo pipefail
a=${1:?usage: compare_outputs.sh TREE_A TREE_B}
b=${2:?usage: compare_outputs.sh TREE_A TREE_B}
for d in "$a" "$b"; do [ -d "$d" ] || { echo "compare_outputs: '$d' is not a folder" >&2; exit 2; }; done
command -v h5dump > /dev/null || { echo "compare_outputs: h5dump not found (Debian package hdf5-tools)" >&2; exit 2; }
strip="code_version simulation_version compiler flags study_file study_text study_hash overrides ${STRIP_ATTRS:-}"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# h5dump of one file with the build's attributes removed (brace-matched blocks).
h5_text() {
  h5dump -w 0 -m %.17g "$1" 2> /dev/null | awk -v strip="$strip" '
    BEGIN { n = split(strip, s, " "); for (k = 1; k <= n; k++) drop["\"" s[k] "\""] = 1 }
    NR == 1 { print "HDF5 file {"; next }
    skip > 0 { skip += gsub(/\{/, "{"); skip -= gsub(/\}/, "}"); next }
    $1 == "ATTRIBUTE" && ($2 in drop) { skip = gsub(/\{/, "{") - gsub(/\}/, "}"); next }
    { gsub(/; simulation=[0-9a-f]+/, "; simulation=*"); print }'
}

# A table without its provenance header lines.
table_text() {
  grep -Ev '^#[[:space:]]*(code_version|simulation_version|compiler|program|inputs):' "$1"
}

# The key of a cache file, simulation version cut (its identity across trees).
cache_id() {
  h5dump -w 0 -a /cache_key "$1" 2> /dev/null | sed -n 's/.*(0): "\(.*\)"$/\1/p' | sed 's/; simulation=[0-9a-f]*//'
}

# Lists "<identity>\t<path>" of every compared file of a tree.
list_tree() {
  local top=$1
  (cd "$top" && find . -type f \( -name '*.h5' -o -name '*.dat' -o -name '*.golden' -o -name '*.txt' \
      -o -name '*.tsv' -o -name '*.png' \) ! -name timing.txt ! -path './report/*' | sort) |
  while read -r f; do
    f=${f#./}
    if [[ "$f" == *.h5 && ( "$f" == cache/* || "$f" == */cache/* ) ]]; then
      printf 'cache:%s\t%s\n' "$(cache_id "$top/$f")" "$f"
    else
      printf '%s\t%s\n' "$f" "$f"
    fi
  done | sort -t $'\t' -k1,1
}

list_tree "$a" > "$work/a.list"
list_tree "$b" > "$work/b.list"
cut -f1 "$work/a.list" > "$work/a.ids"
cut -f1 "$work/b.list" > "$work/b.ids"
only_a=$(comm -23 "$work/a.ids" "$work/b.ids" | wc -l)
only_b=$(comm -13 "$work/a.ids" "$work/b.ids" | wc -l)
comm -23 "$work/a.ids" "$work/b.ids" | sed 's/^/only in A: /'
comm -13 "$work/a.ids" "$work/b.ids" | sed 's/^/only in B: /'
same=0 differ=0
while IFS=$'\t' read -r id fa fb; do
  case "$fa" in
    *.h5)  h5_text "$a/$fa" > "$work/x"; h5_text "$b/$fb" > "$work/y" ;;
    *.png) cp "$a/$fa" "$work/x"; cp "$b/$fb" "$work/y" ;;
    *)     table_text "$a/$fa" > "$work/x"; table_text "$b/$fb" > "$work/y" ;;
  esac
  if cmp -s "$work/x" "$work/y"; then
    same=$((same + 1))
  else
    differ=$((differ + 1))
    if [ "$fa" = "$fb" ]; then echo "differs: $fa"; else echo "differs: $fa ~ $fb"; fi
    [[ "$fa" == *.png ]] || diff "$work/x" "$work/y" | head -n 6 | sed 's/^/    /'
  fi
done < <(join -t $'\t' "$work/a.list" "$work/b.list")
echo "compare_outputs: $same identical, $differ differ, $only_a only in A, $only_b only in B"
[ "$differ" -eq 0 ] && [ "$only_a" -eq 0 ] && [ "$only_b" -eq 0 ]
