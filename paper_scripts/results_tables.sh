#!/usr/bin/env bash
# Markdown tables of the steady state points of a finished `make figures`
# run, for README's "Results" section: every shear point (both frictions)
# and every incline angle, read from figure 10's tables (it holds all four
# sweeps). Values carry their block-averaging standard error, rounded to two
# significant digits. Copying numbers by hand is what this avoids.
# Usage: results_tables.sh [OUT_DIR]   (default out)
set -euo pipefail
out=${1:-out}
dir="$out/fig10_lemoney"
for f in shear_mu0 shear_mu0.4 incline_mu0 incline_mu0.4; do
  [ -f "$dir/$f.dat" ] || { echo "results_tables: $dir/$f.dat is missing (run make figures first)" >&2; exit 1; }
done

# Shared awk: columns by the header's names, value +- error formatting.
read -r -d '' lib <<'AWK' || true
function floor(x) { return x == int(x) || x > 0 ? int(x) : int(x) - 1 }
function pm(v, e,   d) {
  if (v == "nan" || v == "-nan") return "-"
  if (e == "nan" || e == "-nan" || e + 0 <= 0) return sprintf("%.4g", v)
  d = 1 - floor(log(e) / log(10))
  if (d < 0) d = 0
  return sprintf("%.*f ± %.*f", d, v, d, e)
}
function c(name) { if (!(name in col)) { print "results_tables: no column " name " in " FILENAME > "/dev/stderr"; exit 2 } return $(col[name]) }
/^# [a-zA-Z_]+ [a-zA-Z_]+ / && !header { for (i = 2; i <= NF; i++) col[$i] = i - 1; header = 1; next }
/^#/ { next }
AWK

echo "| μ | ν | p/γ̇² | σ/p | T/γ̇² | N1 | γ̇/√T | T/p | α | I | sweeps/step |"
echo "|---|---|---|---|---|---|---|---|---|---|---|"
for f in shear_mu0 shear_mu0.4; do
  awk "$lib"'
  { printf "| %g | %.3f%s | %s | %s | %s | %s | %s | %s | %s | %s | %.1f |\n", c("mu"), c("nu"), (c("trusted") == 1 ? "" : " (untrusted)"),
      pm(c("p_over_gd2"), c("p_over_gd2_err")), pm(c("sigma_over_p"), c("sigma_over_p_err")),
      pm(c("T_over_gd2"), c("T_over_gd2_err")), pm(c("N1"), c("N1_err")),
      pm(c("gd_over_sqrtT"), c("gd_over_sqrtT_err")), pm(c("T_over_p"), c("T_over_p_err")),
      pm(c("alpha"), c("alpha_err")), pm(c("inertial_number"), c("inertial_number_err")), c("sweeps") }' "$dir/$f.dat"
done | sort -t'|' -k2,2g -k3,3g

echo
echo "| μ | θ (°) | flow | ν (bulk) | σ/p | tan θ | γ̇/√T | T/p | steady after | sweeps/step |"
echo "|---|---|---|---|---|---|---|---|---|---|"
for f in incline_mu0 incline_mu0.4; do
  awk "$lib"'
  BEGIN { split("failed steady stopped creeping accelerating decelerating drifting", name, " ") }
  { s = name[c("status") + 2] (c("status") == 0 && c("trusted") != 1 ? " (untrusted)" : "")
    if (c("status") != 0) { printf "| %g | %g | %s | | | %.4f | | | | %.0f |\n", c("mu"), c("theta_deg"), s, c("tan_theta"), c("sweeps_mean"); next }
    printf "| %g | %g | %s | %s | %s | %.4f | %s | %s | %.0f | %.0f |\n", c("mu"), c("theta_deg"), s,
      pm(c("nu"), c("nu_err")), pm(c("sigma_over_p"), c("sigma_over_p_err")), c("tan_theta"),
      pm(c("gd_over_sqrtT"), c("gd_over_sqrtT_err")), pm(c("T_over_p"), c("T_over_p_err")), c("t_steady"), c("sweeps_mean") }' "$dir/$f.dat"
done
