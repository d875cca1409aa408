# Figure 14: sigma/p versus gd/sqrt(T). Simple-shear circles (open mu = 0,
# filled mu = 0.4) with the STZ fit to them (lines), incline squares (bulk of
# steady flows: predictions, not fitted); second plot: the T/p energy-balance
# closure, predicted versus measured.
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
# The frictional tag (mu0.4 unless --mu-frictional changed it).
ft = system("ls '".datadir."' | sed -n 's/^fit_\\(mu.*\\)[.]dat$/\\1/p' | grep -v '^mu0$' | head -1")
mf = ft[3:*]
s0 = datadir.'/stz_shear_mu0.dat'; s4 = datadir.'/stz_shear_'.ft.'.dat'
c0 = datadir.'/curve_mu0.dat'; c4 = datadir.'/curve_'.ft.'.dat'
i0 = datadir.'/stz_incline_mu0.dat'; i4 = datadir.'/stz_incline_'.ft.'.dat'
# Only the columns used are read (a correlation with zeta is NaN on the
# boundary: stats would warn); a column without a finite value leaves
# T_mean undefined: NaN then.
array P0[34]; array P4[34]; array Q0[9]; array Q4[9]
used = '2 3 4 5 6 7 8 9 12 13 17 18 19 20 26 28 31 34'
do for [k=1:words(used)] {
  i = int(word(used, k))
  stats datadir.'/fit_mu0.dat' using i nooutput name 'T'
  P0[i] = (exists('T_mean') ? T_mean : NaN)
  stats datadir.'/fit_'.ft.'.dat' using i nooutput name 'T'
  P4[i] = (exists('T_mean') ? T_mean : NaN)
}
do for [i=1:9] {
  stats datadir.'/incline_summary_mu0.dat' using i nooutput name 'T'
  Q0[i] = (exists('T_mean') ? T_mean : NaN)
  stats datadir.'/incline_summary_'.ft.'.dat' using i nooutput name 'T'
  Q4[i] = (exists('T_mean') ? T_mean : NaN)
}
fmtinc = 'incline, %s (predictions): RMS residual %.2g error bars; θ* %.1f° vs flow from %g° (stopped at %g°)'
fmtincb = 'incline, %s (predictions): RMS residual %.2g error bars; θ* = 0 (≤ %.1f°) vs flow from %g° (stopped at %g°)'
incline(mu, Q3, Q4_, Q5, Q6, Q8, Q9) = Q9 > 0.5 ? sprintf(fmtincb, mu, Q3, Q8, Q4_, Q5) : sprintf(fmtinc, mu, Q3, Q6, Q4_, Q5)
I0 = incline('μ = 0', Q0[3], Q0[4], Q0[5], Q0[6], Q0[8], Q0[9])
I4 = incline('μ = '.ft[3:], Q4[3], Q4[4], Q4[5], Q4[6], Q4[8], Q4[9])
# Inside the region: the three parameters; on the boundary 1/zeta = 0 the
# two fitted ones and the 95% limits on 1/zeta and theta*.
fmtfit = 'A = %.3g(%.2g), κ = %.3g(%.2g), ζ = %.3g(%.2g), χ²/dof = %.1f/%d, θ* = %.1f(%.1f)°'
fmtfitb = 'A = %.3g(%.2g), κ = %.3g(%.2g), ζ = ∞ (1/ζ ≤ %.2g at 95%%), χ²/dof = %.1f/%d, θ* = 0 (≤ %.1f°)'
L0 = P0[28] > 0.5 ? sprintf(fmtfitb, P0[2], P0[3], P0[4], P0[5], P0[31], P0[8], P0[9], P0[34]) \
                  : sprintf(fmtfit, P0[2], P0[3], P0[4], P0[5], P0[6], P0[7], P0[8], P0[9], P0[12], P0[13])
L4 = P4[28] > 0.5 ? sprintf(fmtfitb, P4[2], P4[3], P4[4], P4[5], P4[31], P4[8], P4[9], P4[34]) \
                  : sprintf(fmtfit, P4[2], P4[3], P4[4], P4[5], P4[6], P4[7], P4[8], P4[9], P4[12], P4[13])
blue = '#1f4e9c'; red = '#b2182b'
do for [fmt in 'png pdf'] {
  if (fmt eq 'png') { set terminal pngcairo size 1000,700 font 'Sans,12' } else { set terminal pdfcairo size 6.5in,4.6in font 'Sans,10' }
  set output outstem.'.'.fmt
  set title 'σ/p versus γ̇/√T: STZ fit to simple shear (circles), incline flows predicted (squares)'
  set xlabel 'γ̇/√T'
  set ylabel 'σ/p'
  set key bottom right spacing 1.2 font ',10'
  set xrange [0:*]
  set yrange [0:*]
  plot s0 using 4:2:5:3 with xyerrorbars pt 6 ps 1.4 lc rgb blue title 'shear, μ = 0', \
       c0 using 2:1 with lines lw 2 lc rgb blue title 'STZ fit μ = 0: '.L0, \
       i0 using 6:4:7:5 with xyerrorbars pt 4 ps 1.5 lc rgb blue title I0, \
       s4 using 4:2:5:3 with xyerrorbars pt 7 ps 1.4 lc rgb red title 'shear, μ = '.ft[3:], \
       c4 using 2:1 with lines lw 2 lc rgb red title 'STZ fit μ = '.ft[3:].': '.L4, \
       i4 using 6:4:7:5 with xyerrorbars pt 5 ps 1.5 lc rgb red title I4
  unset xrange; unset yrange

  set output outstem.'_closure.'.fmt
  set title 'Steady energy balance: T/p = ⟨R⟩ (σ/p)(γ̇/√T)/α(ν), α(ν) = a e^{bν} fitted as in figure 13'
  set xlabel 'measured T/p'
  set ylabel 'predicted T/p'
  set logscale xy
  set key top left spacing 1.2 font ',10'
  plot s0 using 16:11:17:12 with xyerrorbars pt 6 ps 1.3 lc rgb blue \
         title sprintf('μ = 0, balance alone vs ⟨T⟩/⟨p⟩: ratio %.3f, RMS pull %.2g', P0[17], P0[18]), \
       s0 using 16:13:17:14 with xyerrorbars pt 4 ps 1.3 lc rgb blue \
         title sprintf('μ = 0, with STZ f(σ/p) vs ⟨T⟩/⟨p⟩: ratio %.3f, RMS pull %.2g', P0[19], P0[20]), \
       s0 using 9:13:10:14 with xyerrorbars pt 4 ps 1.0 lc rgb '#9999bb' \
         title sprintf('μ = 0, with STZ f(σ/p) vs row-by-row T/p: ratio %.3f', P0[26]), \
       s4 using 16:11:17:12 with xyerrorbars pt 7 ps 1.3 lc rgb red \
         title sprintf('μ = %s, balance alone vs ⟨T⟩/⟨p⟩: ratio %.3f, RMS pull %.2g', mf, P4[17], P4[18]), \
       s4 using 16:13:17:14 with xyerrorbars pt 5 ps 1.3 lc rgb red \
         title sprintf('μ = %s, with STZ f(σ/p) vs ⟨T⟩/⟨p⟩: ratio %.3f, RMS pull %.2g', mf, P4[19], P4[20]), \
       s4 using 9:13:10:14 with xyerrorbars pt 5 ps 1.0 lc rgb '#cc9999' \
         title sprintf('μ = %s, with STZ f(σ/p) vs row-by-row T/p: ratio %.3f', mf, P4[26]), \
       x with lines dt 2 lc rgb '#555555' title 'predicted = measured'
  unset logscale
}
