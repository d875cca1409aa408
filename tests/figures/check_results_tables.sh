#!/usr/bin/env bash
# results_tables.sh on the golden runs' outputs: one shear row per sweep
# point, one incline row per angle, every steady row with its error bars, no
# missing column; figure 13's alpha fit and figure 14's STZ fits, one row
# per friction; and a one-line error for a folder without figure 10.
# Usage: check_results_tables.sh SCRIPT OUTPUTS_DIR
set -euo pipefail
script=$1 outputs=$2
d="$outputs/fig10_lemoney"
tables=$(bash "$script" "$outputs")
rows() { grep -vc '^#' "$@" | awk -F: '{ s += $NF } END { print s }'; }
want_shear=$(rows "$d/shear_mu0.dat" "$d/shear_mu0.4.dat")
want_incline=$(rows "$d/incline_mu0.dat" "$d/incline_mu0.4.dat")
got_shear=$(grep -cE '^\| (0|0\.4) \| 0\.[0-9]{3}( \(untrusted\))? \|' <<<"$tables" || true)
got_incline=$(grep -cE '^\| (0|0\.4) \| [0-9]+ \| [a-z ()]+ \|' <<<"$tables" || true)
fail=0
[ "$got_shear" = "$want_shear" ] || { echo "shear rows: $got_shear, sweep points: $want_shear"; fail=1; }
[ "$got_incline" = "$want_incline" ] || { echo "incline rows: $got_incline, angles: $want_incline"; fail=1; }
# A steady incline row and every shear row carry 6 or more values with errors.
if grep -E '^\| (0|0\.4) \| 0\.[0-9]{3}( \(untrusted\))? \|' <<<"$tables" | grep -vqE '(± [^|]*\|.*){6}'; then
  echo "a shear row lacks error bars"; fail=1
fi
steady=$(grep -cE '\| steady \|' <<<"$tables" || true)
[ "$steady" -gt 0 ] || { echo "no steady incline row"; fail=1; }
if grep -E '\| steady \|' <<<"$tables" | grep -vqE '(± [^|]*\|.*){4}'; then
  echo "a steady incline row lacks error bars"; fail=1
fi
# Figure 13's alpha fit and one STZ row per friction of figure 14, with errors.
if [ -f "$outputs/fig13_alphavspacking/fit_mu0.dat" ]; then
  grep -qE '^α\(ν\), μ = 0, ν ≤ [0-9.]+: α = \([0-9.e-]+ ± [0-9.e-]+\) exp\[\([0-9.]+ ± [0-9.]+\) ν\], χ²/dof = [0-9]+/[0-9]+$' <<<"$tables" ||
    { echo "no alpha fit line"; fail=1; }
fi
# (a glob, not ls | wc: under pipefail ls would end the script without figure 14)
fits=$(compgen -G "$outputs/fig14_money/fit_mu*.dat" || true)
want_stz=$(grep -c . <<<"$fits" || true)
got_stz=$(grep -cE '^\| (0|0\.4) \| [0-9.]+ ± [0-9.]+ \| [0-9.]+ ± [0-9.]+ \| .* \| [0-9.]+/[0-9]+ \| [0-9.]+ ± [0-9.]+ \| [^|]*°[^|]* \| [0-9]+° / [0-9]+° \| [0-9.]+ error bars \([0-9]+ points\) \|$' <<<"$tables" || true)
[ "$got_stz" = "$want_stz" ] || { echo "STZ rows: $got_stz, fits: $want_stz"; fail=1; }
empty=$(mktemp -d)
if msg=$(bash "$script" "$empty" 2>&1); then echo "no error for a folder without figure 10"; fail=1; fi
grep -q 'fig10_lemoney holds no shear_mu\*.dat or incline_mu\*.dat' <<<"$msg" || { echo "unexpected message: $msg"; fail=1; }
rmdir "$empty"
[ $fail = 0 ] && echo "results_tables: $got_shear shear rows, $got_incline incline rows ($steady steady), $got_stz STZ rows: ok"
exit $fail
