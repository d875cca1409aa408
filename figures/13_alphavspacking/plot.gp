# Figure 13: steady alpha versus packing fraction, one table sweep_<tag>.dat
# per friction (tag mu0, mu0.2, ...: "mu" and the value as %g): mu = 0 open
# blue circles, the frictional ones red stars, green triangles, ... in order
# of mu; untrusted points grey. The exponential fit is a mu = 0 fit
# (fit_mu0.dat, written only when the study ran mu = 0; else not drawn).
# Columns of sweep_*.dat: 1 nu, 4 trusted, 19/20 alpha; of fit_mu0.dat:
# 1/2 a, 3/4 b, 5 chi2, 6 dof, 7 highest nu fitted.
# Called by the driver: gnuplot -e "datadir='...'; outstem='...'" plot.gp
tags = system("ls '".datadir."' | sed -n 's/^sweep_\\(mu.*\\)[.]dat$/\\1/p' | sort -t u -k2 -g")
n = words(tags)
f(i) = datadir.'/sweep_'.word(tags, i).'.dat'
mu(i) = word(tags, i)[3:*]
# Style slot: 1 for mu = 0, then 2, 3, ... for the frictional ones in order.
slot(i) = i + (word(tags, 1) eq 'mu0' ? 0 : 1)
colours = '#1f4e9c #b2182b #1b7837 #762a83 #e08214'
pts = '6 3 9 11 13'
pss = '1.3 1.5 1.3 1.3 1.3'
col(i) = word(colours, (slot(i) - 1) % words(colours) + 1)
pt(i) = int(word(pts, (slot(i) - 1) % words(pts) + 1))
ps(i) = real(word(pss, (slot(i) - 1) % words(pss) + 1))
fitf = datadir.'/fit_mu0.dat'
hasfit = (system("test -f '".fitf."' && echo 1 || echo 0") eq '1')
if (hasfit) {
  stats fitf using 1 nooutput name 'A'
  stats fitf using 2 nooutput name 'AE'
  stats fitf using 3 nooutput name 'B'
  stats fitf using 4 nooutput name 'BE'
  stats fitf using 5 nooutput name 'C'
  stats fitf using 6 nooutput name 'DOF'
  stats fitf using 7 nooutput name 'NM'
  a = A_mean; b = B_mean
  fittitle = sprintf('μ = 0 fit (ν ≤ %.3g): α = %.3g(±%.2g) exp[%.3g(±%.2g) ν], χ²/dof = %.0f/%d', NM_mean, a, AE_mean, b, BE_mean, C_mean, DOF_mean)
  title13 = 'Simple shear: α from the steady energy balance'
} else {
  # Placeholders only: the fit clauses of the plot iterate zero times.
  a = NaN; b = NaN; NM_mean = 0.7; fittitle = ''
  title13 = "Simple shear: α from the steady energy balance\nthe exponential α(ν) fit is a μ = 0 fit: not drawn, this study has no μ = 0"
}
ok(c) = (column(4) > 0.5 ? column(c) : NaN)
bad(c) = (column(4) > 0.5 ? NaN : column(c))
do for [fmt in 'png pdf'] {
  if (fmt eq 'png') { set terminal pngcairo size 900,650 font 'Sans,12' } else { set terminal pdfcairo size 6in,4.3in font 'Sans,10' }
  set output outstem.'.'.fmt
  set title title13
  set logscale y
  set xlabel 'packing fraction ν'
  set ylabel 'α'
  set key bottom right
  set samples 200
  plot for [i=1:n] f(i) using 1:(ok(19)):20 with yerrorbars pt pt(i) ps ps(i) lc rgb col(i) title 'μ = '.mu(i), \
       for [i=1:n] f(i) using 1:(bad(19)) with points pt pt(i) ps ps(i) lc rgb '#aaaaaa' notitle, \
       for [k=1:hasfit] [0.58:NM_mean] a*exp(b*x) with lines dt 2 lw 2 lc rgb '#1f4e9c' title fittitle, \
       for [k=1:hasfit] [NM_mean:0.84] a*exp(b*x) with lines dt 3 lw 1 lc rgb '#1f4e9c' notitle
}
