# Figure 15 (beyond the paper): mu = sigma/p (left) and phi (right) against the
# inertial number, pressure-controlled shear, one table sweep_<tag>.dat per
# friction (tag mu0, mu0.4, ...): mu = 0 blue circles, the frictional ones red
# stars, green triangles, ... in order of mu; untrusted points grey. Fits, when
# the driver made them: fit_saturating_<tag>.dat (the saturating mu(I), solid)
# and fit_lines_<tag>.dat (mu_min + b I and phi_max - a I up to max_I, dashed),
# over the range of I of the points (the saturating law dotted beyond it).
# Columns of sweep_*.dat: 1 I, 5 trusted, 6/7 nu, 14/15 sigma_over_p; of
# fit_saturating: 1 mu_s, 3 mu_2, 5 I0, 7 chi2, 8 dof, 10 bounded; of fit_lines:
# 1 mu_min, 3 b, 5/6 chi2/dof, 7 phi_max, 9 a, 11/12 chi2/dof, 13 max_I.
# Called by the driver: gnuplot -e "datadir='...'; outstem='...'" plot.gp
tags = system("ls '".datadir."' | sed -n 's/^sweep_\\(mu.*\\)[.]dat$/\\1/p' | sort -t u -k2 -g")
n = words(tags)
f(i) = datadir.'/sweep_'.word(tags, i).'.dat'
mu(i) = word(tags, i)[3:*]
slot(i) = i + (word(tags, 1) eq 'mu0' ? 0 : 1)
colours = '#1f4e9c #b2182b #1b7837 #762a83 #e08214'
pts = '6 3 9 11 13'
col(i) = word(colours, (slot(i) - 1) % words(colours) + 1)
pt(i) = int(word(pts, (slot(i) - 1) % words(pts) + 1))
has_file(file) = (system("test -f '".file."' && echo 1 || echo 0") eq '1')
# Fit parameters per friction, in arrays (NaN where not fitted): read once
# here, so that drawing a curve forks no process per sample.
array SAT[n * 6]; array LIN[n * 9]; array LO[n]; array HI[n]
do for [i=1:n] {
  fs = datadir.'/fit_saturating_'.word(tags, i).'.dat'
  fl = datadir.'/fit_lines_'.word(tags, i).'.dat'
  if (has_file(fs)) {
    s = system("grep -v '^#' '".fs."' | awk 'NF{print $1, $3, $5, $7, $8, $10; exit}'")
  } else { s = 'NaN NaN NaN NaN 0 0' }
  if (has_file(fl)) {
    l = system("grep -v '^#' '".fl."' | awk 'NF{print $1, $3, $5, $6, $7, $9, $11, $12, $13; exit}'")
  } else { l = 'NaN NaN NaN 0 NaN NaN NaN 0 0' }
  do for [k=1:6] { SAT[(i - 1) * 6 + k] = real(word(s, k)) }
  do for [k=1:9] { LIN[(i - 1) * 9 + k] = real(word(l, k)) }
  # The range of I of the trusted points (the fitted ones), NaN without any.
  r = system("grep -v '^#' '".f(i)."' | awk 'NF && $5 > 0.5 {if (n++ == 0 || $1 < a) a = $1; if ($1 > b) b = $1} END {if (n) print a, b; else print \"NaN NaN\"}'")
  LO[i] = real(word(r, 1)); HI[i] = real(word(r, 2))
}
# Fits solid over the trusted points' range of I, dotted where they extrapolate.
inside(i, x) = (x >= LO[i] && x <= HI[i])
# The axis reaches below the smallest I drawn, trusted or not (down to 10^-2 at least).
xmin = 0.01
do for [i=1:n] { stats f(i) using 1 nooutput name 'R'; if (R_min < xmin) { xmin = R_min } }
S(i, k) = SAT[(i - 1) * 6 + k]
L(i, k) = LIN[(i - 1) * 9 + k]
musat(i, x) = S(i,1) + (S(i,2) - S(i,1)) / (1 + S(i,3) / x)
ok(c) = (column(5) > 0.5 ? column(c) : NaN)
bad(c) = (column(5) > 0.5 ? NaN : column(c))
do for [fmt in 'png pdf'] {
  if (fmt eq 'png') { set terminal pngcairo size 1300,560 font 'Sans,12' } else { set terminal pdfcairo size 9in,3.9in font 'Sans,9' }
  set output outstem.'.'.fmt
  set multiplot layout 1,2 title 'Beyond the paper: pressure-controlled simple shear, the constitutive laws μ(I) and φ(I)'
  set logscale x
  set xrange [(xmin < 0.01 ? xmin / 1.6 : 0.01):1]
  set format x '10^{%L}'
  set xlabel 'inertial number I = γ̇⟨D⟩(ρ_s/p)^{1/2}'
  set ylabel 'effective friction σ/p'
  set key top left Left reverse
  set samples 300
  set offsets 0, 0, graph 0.04, graph 0.04
  plot for [i=1:n] f(i) using 1:(ok(14)):15 with yerrorbars pt pt(i) ps 1.3 lc rgb col(i) title 'μ = '.mu(i), \
       for [i=1:n] f(i) using 1:(bad(14)) with points pt pt(i) ps 1.3 lc rgb '#aaaaaa' notitle, \
       for [i=1:n] (S(i,6) > 0.5 && !inside(i, x) ? musat(i, x) : NaN) with lines dt 3 lw 1 lc rgb col(i) notitle, \
       for [i=1:n] (S(i,6) > 0.5 && inside(i, x) ? musat(i, x) : NaN) with lines lw 2 lc rgb col(i) \
           title (S(i,6) > 0.5 ? sprintf('μ_s = %.3f, μ_2 = %.3f, I_0 = %.3g (χ²/dof %.1f/%d)', S(i,1), S(i,2), S(i,3), S(i,4), S(i,5)) : ''), \
       for [i=1:n] (x <= L(i,9) && inside(i, x) ? L(i,1) + L(i,2) * x : NaN) with lines dt 2 lw 1.5 lc rgb col(i) \
           title (L(i,9) > 0 ? sprintf('I ≤ %g: %.3f + %.2f I (χ²/dof %.1f/%d)', L(i,9), L(i,1), L(i,2), L(i,3), L(i,4)) : '')
  set ylabel 'packing fraction φ'
  set key bottom left Left reverse
  plot for [i=1:n] f(i) using 1:(ok(6)):7 with yerrorbars pt pt(i) ps 1.3 lc rgb col(i) title 'μ = '.mu(i), \
       for [i=1:n] f(i) using 1:(bad(6)) with points pt pt(i) ps 1.3 lc rgb '#aaaaaa' notitle, \
       for [i=1:n] (x <= L(i,9) && inside(i, x) ? L(i,5) - L(i,6) * x : NaN) with lines dt 2 lw 1.5 lc rgb col(i) \
           title (L(i,9) > 0 ? sprintf('I ≤ %g: %.4f − %.3f I (χ²/dof %.1f/%d)', L(i,9), L(i,5), L(i,6), L(i,7), L(i,8)) : '')
  unset multiplot
}
