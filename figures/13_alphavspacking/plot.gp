# Figure 13: steady alpha versus packing fraction, mu = 0 (circles) and
# mu = 0.4 (stars), with the exponential fit for mu = 0 (fit_mu0.dat).
# Columns of sweep_*.dat: 1 nu, 4 trusted, 19/20 alpha.
# Called by the driver: gnuplot -e "datadir='...'; outstem='...'" plot.gp
f0 = datadir.'/sweep_mu0.dat'
f4 = datadir.'/sweep_mu0.4.dat'
stats datadir.'/fit_mu0.dat' using 1 nooutput name 'A'
stats datadir.'/fit_mu0.dat' using 2 nooutput name 'AE'
stats datadir.'/fit_mu0.dat' using 3 nooutput name 'B'
stats datadir.'/fit_mu0.dat' using 4 nooutput name 'BE'
stats datadir.'/fit_mu0.dat' using 5 nooutput name 'C'
stats datadir.'/fit_mu0.dat' using 6 nooutput name 'DOF'
stats datadir.'/fit_mu0.dat' using 7 nooutput name 'NM'
a = A_mean; b = B_mean
ok(c) = (column(4) > 0.5 ? column(c) : NaN)
bad(c) = (column(4) > 0.5 ? NaN : column(c))
do for [fmt in 'png pdf'] {
  if (fmt eq 'png') { set terminal pngcairo size 900,650 font 'Sans,12' } else { set terminal pdfcairo size 6in,4.3in font 'Sans,10' }
  set output outstem.'.'.fmt
  set title 'Simple shear: α from the steady energy balance'
  set logscale y
  set xlabel 'packing fraction ν'
  set ylabel 'α'
  set key bottom right
  set samples 200
  plot f0 using 1:(ok(19)):20 with yerrorbars pt 6 ps 1.3 lc rgb '#1f4e9c' title 'μ = 0', \
       f4 using 1:(ok(19)):20 with yerrorbars pt 3 ps 1.5 lc rgb '#b2182b' title 'μ = 0.4', \
       f0 using 1:(bad(19)) with points pt 6 ps 1.3 lc rgb '#aaaaaa' notitle, \
       f4 using 1:(bad(19)) with points pt 3 ps 1.5 lc rgb '#aaaaaa' notitle, \
       [0.58:NM_mean] a*exp(b*x) with lines dt 2 lw 2 lc rgb '#1f4e9c' \
         title sprintf('μ = 0 fit (ν ≤ %.3g): α = %.3g(±%.2g) exp[%.3g(±%.2g) ν], χ²/dof = %.0f/%d', NM_mean, a, AE_mean, b, BE_mean, C_mean, DOF_mean), \
       [NM_mean:0.84] a*exp(b*x) with lines dt 3 lw 1 lc rgb '#1f4e9c' notitle
}
