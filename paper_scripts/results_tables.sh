#!/usr/bin/env bash
# Markdown tables of the steady state points of a finished `make figures`
# run, for docs/results.md: every shear point and every incline angle of
# every friction of the study, read from figure 10's tables (it holds all
# the sweeps). Values carry their block-averaging standard error, rounded to two
# significant digits. Copying numbers by hand is what this avoids.
# Usage: results_tables.sh [OUT_DIR]   (default out)
set -euo pipefail
out=${1:-out}
dir="$out/fig10_lemoney"
# One table per friction tag (mu0, mu0.4, ...: the values run).
tags() { (cd "$dir" 2> /dev/null && ls "$1"_mu*.dat 2> /dev/null | sed "s/^$1_\(mu.*\)[.]dat$/\1/" | sort -t u -k2 -g); }
[ -n "$(tags shear)$(tags incline)" ] ||
  { echo "results_tables: $dir holds no shear_mu*.dat or incline_mu*.dat (run make figures first)" >&2; exit 1; }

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
for t in $(tags shear); do
  f=shear_$t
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
for t in $(tags incline); do
  f=incline_$t
  awk "$lib"'
  BEGIN { split("failed steady stopped creeping accelerating decelerating drifting", name, " ") }
  { s = name[c("status") + 2] (c("status") == 0 && c("trusted") != 1 ? " (untrusted)" : "")
    if (c("status") != 0) { printf "| %g | %g | %s | | | %.4f | | | | %.0f |\n", c("mu"), c("theta_deg"), s, c("tan_theta"), c("sweeps_mean"); next }
    printf "| %g | %g | %s | %s | %s | %.4f | %s | %s | %.0f | %.0f |\n", c("mu"), c("theta_deg"), s,
      pm(c("nu"), c("nu_err")), pm(c("sigma_over_p"), c("sigma_over_p_err")), c("tan_theta"),
      pm(c("gd_over_sqrtT"), c("gd_over_sqrtT_err")), pm(c("T_over_p"), c("T_over_p_err")), c("t_steady"), c("sweeps_mean") }' "$dir/$f.dat"
done

# Figure 13's fit of alpha(nu) for mu = 0 and figure 14's STZ fits, as the
# README's "STZ fit" section shows them.
f13="$out/fig13_alphavspacking/fit_mu0.dat"
if [ -f "$f13" ]; then
  echo
  awk "$lib"'{ printf "α(ν), μ = 0, ν ≤ %g: α = (%s) exp[(%s) ν], χ²/dof = %.0f/%d\n", c("max_nu"),
      pm(c("a"), c("a_err")), pm(c("b"), c("b_err")), c("chi2"), c("dof") }' "$f13"
fi
dir14="$out/fig14_money"
if [ -n "$(dir=$dir14 tags fit)" ]; then
  echo
  echo "| μ | A | κ | ζ (1/ζ) | χ²/dof | σ/p at γ̇/√T = 0.5 | θ* predicted | incline: stops / flows | incline RMS residual |"
  echo "|---|---|---|---|---|---|---|---|---|"
  for m in $(dir=$dir14 tags fit); do
    [ -f "$dir14/fit_$m.dat" ] && [ -f "$dir14/incline_summary_$m.dat" ] || continue
    # The summary's one row first (kept in s[]), then the fit's row; each
    # file has its own header, so the column map is reset per file.
    awk 'FNR == 1 { file++; header = 0; delete col }'"$lib"'
    file == 1 { for (k in col) s[k] = $(col[k]); next }
    { if (c("at_boundary") == 1) {
        z = sprintf("∞: on the boundary (free fit 1/ζ = %s; 1/ζ ≤ %.2g, ζ ≥ %.0f at 95%%)",
                    pm(c("inv_zeta_free"), c("inv_zeta_free_err")), c("inv_zeta_upper95"), c("zeta_lower95"))
        th = sprintf("0 (≤ %.1f° at 95%%)", c("theta_deg_upper95"))
      } else {
        z = sprintf("%s (%s, ≤ %.2g at 95%%)", pm(c("zeta"), c("zeta_err")),
                    pm(c("inv_zeta"), c("inv_zeta_err")), c("inv_zeta_upper95"))
        th = pm(c("theta_deg"), c("theta_deg_err")) "°"
      }
      printf "| %g | %s | %s | %s | %.1f/%d | %s | %s | %g° / %g° | %.1f error bars (%d points) |\n", c("mu"),
        pm(c("A"), c("A_err")), pm(c("kappa"), c("kappa_err")), z, c("chi2"), c("dof"),
        pm(c("s_at_reference"), c("s_at_reference_err")), th,
        s["highest_stopped_below_deg"], s["lowest_steady_deg"], s["rms_residual"], s["steady_points"] }' \
      "$dir14/incline_summary_$m.dat" "$dir14/fit_$m.dat"
  done
fi
