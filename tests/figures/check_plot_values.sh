#!/usr/bin/env bash
# The single-run shear figures (4, 5, 11) label their plot with the nu and
# mu run, not the paper's: a short run at nu = 0.7, mu = 0.3 writes them to
# plot_values.gp, which plot.gp loads for its title.
# Usage: tests/figures/check_plot_values.sh DRIVER
set -uo pipefail
driver=${1:?driver}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$driver" --N 60 --nu 0.7 --mu 0.3 --strain 0.05 --avg-from 0.01 --out "$work/out" --quiet --no-plot --threads 1 ||
  { echo "check_plot_values: the run failed"; exit 1; }
f="$work/out/plot_values.gp"
grep -qx 'nu = 0.69999999999999996' "$f" && grep -qx 'mu = 0.29999999999999999' "$f" ||
  { echo "check_plot_values: $f does not hold the values run:"; cat "$f" 2> /dev/null; exit 1; }
name=$(basename "$driver")
plot="$(dirname "$0")/../../figures/${name#fig}/plot.gp"
grep -q "load datadir.'/plot_values.gp'" "$plot" || { echo "check_plot_values: $plot does not load plot_values.gp"; exit 1; }
echo "check_plot_values: $(tr '\n' ' ' < "$f")"
