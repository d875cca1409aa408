# Figure 14: sigma/p versus gd/sqrt(T). Simple-shear circles with the STZ fit
# to them (lines), incline squares (bulk of steady flows: predictions, not
# fitted); second plot: the T/p energy-balance closure, predicted versus
# measured. Tables per friction tag <mu> (mu0, mu0.2, ...: "mu" and the value
# as %g): for each friction with a shear sweep stz_shear_<mu>.dat, curve_<mu>.dat,
# fit_<mu>.dat; stz_incline_<mu>.dat and incline_summary_<mu>.dat only if
# that friction also ran incline angles. mu = 0 open blue, the frictional
# ones filled, red, green, ... in order of mu.
# stz_incline_<mu>.dat: 1 theta, 4/5 sigma/p, 6/7 gd/sqrt(T), 8 residual.
# incline_summary_<mu>.dat: 3 RMS residual, 4 lowest steady angle, 5 highest
# stopped angle below it, 6/7 predicted repose angle, 8 its 95% upper limit,
# 9 1 if the shear fit is on the boundary (no yield stress, theta* = 0).
# stz_shear_<mu>.dat: 1 nu, 2/3 sigma/p, 4/5 gd/sqrt(T), 9/10 T/p (row by row),
# 11/12 T/p from the energy balance (ratio-of-means inputs, fitted alpha(nu)),
# 13/14 T/p from the full theory (STZ f), 16/17 <T>/<p>.
# fit_<mu>.dat: 2-7 A kappa zeta with errors, 8 chi2, 9 dof, 12/13 theta* [deg],
# 17/18 balance vs <T>/<p>, 19/20 theory vs <T>/<p>, 26/27 theory vs row-by-row
# T/p (geometric-mean ratio, RMS pull), 28 1 if on the boundary 1/zeta = 0
# (zeta = inf, no yield stress), 31 95% upper limit on 1/zeta, 34 on theta* [deg].
# curve_<mu>.dat: 1 sigma/p, 2 gd/sqrt(T).
# Called by the driver: gnuplot -e "datadir='...'; outstem='...'" plot.gp
tags = system("ls '".datadir."' | sed -n 's/^stz_shear_\\(mu.*\\)[.]dat$/\\1/p' | sort -t u -k2 -g")
n = words(tags)
mu(i) = word(tags, i)[3:*]
tab(kind, i) = datadir.'/'.kind.'_'.word(tags, i).'.dat'
present(file) = (system("test -f '".file."' && echo 1 || echo 0") eq '1')
# Style slot: 1 for mu = 0 (open symbols), then 2, 3, ... for the frictional
# ones in order (filled); pale: the row-by-row closure points.
slot(i) = i + (word(tags, 1) eq 'mu0' ? 0 : 1)
colours = '#1f4e9c #b2182b #1b7837 #762a83 #e08214'
pales = '#9999bb #cc9999 #99bb99 #bb99cc #eec499'
col(i) = word(colours, (slot(i) - 1) % words(colours) + 1)
pale(i) = word(pales, (slot(i) - 1) % words(pales) + 1)
ptcirc(i) = (slot(i) == 1 ? 6 : 7)
ptsq(i) = (slot(i) == 1 ? 4 : 5)
# Per friction i: P(i, c) column c of fit_<mu>.dat, Q(i, c) of
# incline_summary_<mu>.dat, HI[i] 1 if it has incline tables, L[i] and I[i]
# the key texts of its fit and its incline predictions.
# Only the columns used are read (a correlation with zeta is NaN on the
# boundary: stats would warn); a column without a finite value leaves
# T_mean undefined: NaN then.
array PA[34*n]; array QA[9*n]; array HI[n]; array L[n]; array I[n]
P(i, c) = PA[(i - 1)*34 + c]
Q(i, c) = QA[(i - 1)*9 + c]
used = '2 3 4 5 6 7 8 9 12 13 17 18 19 20 26 28 31 34'
fmtinc = 'incline, %s (predictions): RMS residual %.2g error bars; θ* %.1f° vs flow from %g° (stopped at %g°)'
fmtincb = 'incline, %s (predictions): RMS residual %.2g error bars; θ* = 0 (≤ %.1f°) vs flow from %g° (stopped at %g°)'
incline(i) = Q(i, 9) > 0.5 ? sprintf(fmtincb, 'μ = '.mu(i), Q(i, 3), Q(i, 8), Q(i, 4), Q(i, 5)) \
                           : sprintf(fmtinc, 'μ = '.mu(i), Q(i, 3), Q(i, 6), Q(i, 4), Q(i, 5))
# Inside the region: the three parameters; on the boundary 1/zeta = 0 the
# two fitted ones and the 95% limits on 1/zeta and theta*. Errors as
# "± err": the "value(err)" shorthand printed 2.43 ± 1.03 as "2.43(1)".
fmtfit = 'A = %.3g ± %.2g, κ = %.3g ± %.2g, ζ = %.3g ± %.2g, χ²/dof = %.1f/%d, θ* = %.1f ± %.1f°'
fmtfitb = 'A = %.3g ± %.2g, κ = %.3g ± %.2g, ζ = ∞ (1/ζ ≤ %.2g at 95%%), χ²/dof = %.1f/%d, θ* = 0 (≤ %.1f°)'
fitlabel(i) = P(i, 28) > 0.5 ? sprintf(fmtfitb, P(i, 2), P(i, 3), P(i, 4), P(i, 5), P(i, 31), P(i, 8), P(i, 9), P(i, 34)) \
                             : sprintf(fmtfit, P(i, 2), P(i, 3), P(i, 4), P(i, 5), P(i, 6), P(i, 7), P(i, 8), P(i, 9), P(i, 12), P(i, 13))
do for [i=1:n] {
  do for [k=1:words(used)] {
    c = int(word(used, k))
    stats tab('fit', i) using c nooutput name 'T'
    PA[(i - 1)*34 + c] = (exists('T_mean') ? T_mean : NaN)
  }
  L[i] = fitlabel(i)
  HI[i] = (present(tab('stz_incline', i)) && present(tab('incline_summary', i)))
  if (HI[i]) {
    do for [c=1:9] {
      stats tab('incline_summary', i) using c nooutput name 'T'
      QA[(i - 1)*9 + c] = (exists('T_mean') ? T_mean : NaN)
    }
    I[i] = incline(i)
  }
}
# The main plot, friction by friction: shear points, STZ curve, incline points
# if any. Each clause is a one-value iteration over the friction index i.
shear = 'tab("stz_shear", i) using 4:2:5:3 with xyerrorbars pt ptcirc(i) ps 1.4 lc rgb col(i) title "shear, μ = ".mu(i)'
curve = 'tab("curve", i) using 2:1 with lines lw 2 lc rgb col(i) title "STZ fit μ = ".mu(i).": ".L[i]'
incl = 'tab("stz_incline", i) using 6:4:7:5 with xyerrorbars pt ptsq(i) ps 1.5 lc rgb col(i) title I[i]'
mainplot = ''
do for [i=1:n] {
  one = sprintf('for [i=%d:%d] ', i, i)
  mainplot = mainplot.(i > 1 ? ', ' : '').one.shear.', '.one.curve.(HI[i] ? ', '.one.incl : '')
}
# The closure plot: per friction three series j of stz_shear_<mu>.dat,
# x column XC[j], y column YC[j] (errors in the next), the key showing fit_<mu>
# columns RC[j] and RC[j] + 1.
array XC[3] = [16, 16, 9]
array YC[3] = [11, 13, 13]
array RC[3] = [17, 19, 26]
array PS[3] = [1.3, 1.3, 1.0]
array CF[3] = ['μ = %s, balance alone vs ⟨T⟩/⟨p⟩: ratio %.3f, RMS pull %.2g', \
               'μ = %s, with STZ f(σ/p) vs ⟨T⟩/⟨p⟩: ratio %.3f, RMS pull %.2g', \
               'μ = %s, with STZ f(σ/p) vs row-by-row T/p: ratio %.3f']
do for [fmt in 'png pdf'] {
  if (fmt eq 'png') { set terminal pngcairo size 1000,700 font 'Sans,12' } else { set terminal pdfcairo size 6.5in,4.6in font 'Sans,10' }
  set output outstem.'.'.fmt
  set title 'σ/p versus γ̇/√T: STZ fit to simple shear (circles), incline flows predicted (squares)'
  set xlabel 'γ̇/√T'
  set ylabel 'σ/p'
  set key bottom right spacing 1.2 font ',10'
  set xrange [0:*]
  set yrange [0:*]
  eval 'plot '.mainplot
  unset xrange; unset yrange

  set output outstem.'_closure.'.fmt
  set title 'Steady energy balance: T/p = ⟨R⟩ (σ/p)(γ̇/√T)/α(ν), α(ν) = a e^{bν} fitted as in figure 13'
  set xlabel 'measured T/p'
  set ylabel 'predicted T/p'
  set logscale xy
  set key top left spacing 1.2 font ',10'
  plot for [i=1:n] for [j=1:3] tab('stz_shear', i) \
         using (column(XC[j])):(column(YC[j])):(column(XC[j] + 1)):(column(YC[j] + 1)) with xyerrorbars \
         pt (j == 1 ? ptcirc(i) : ptsq(i)) ps PS[j] lc rgb (j < 3 ? col(i) : pale(i)) \
         title sprintf(CF[j], mu(i), P(i, RC[j]), P(i, RC[j] + 1)), \
       x with lines dt 2 lc rgb '#555555' title 'predicted = measured'
  unset logscale
}
