# Figure 6: steady Bagnold-scaled stresses and temperature, and sigma/p, versus
# packing fraction (mu = 0), log y. Columns of sweep_mu0.dat: 1 nu, 4 trusted,
# 5/6 p/gd2, 7/8 sigma/gd2, 9/10 T/gd2, 11/12 sigma/p.
# Called by the driver: gnuplot -e "datadir='...'; outstem='...'" plot.gp
f = datadir.'/sweep_mu0.dat'
ok(c) = (column(4) > 0.5 ? column(c) : NaN)
bad(c) = (column(4) > 0.5 ? NaN : column(c))
stats f using 4 nooutput name 'TR'
badtitle = (TR_min < 0.5 ? 'solver at its limit (open)' : '')
do for [fmt in 'png pdf'] {
  if (fmt eq 'png') { set terminal pngcairo size 900,700 font 'Sans,12' } else { set terminal pdfcairo size 6in,4.7in font 'Sans,10' }
  set output outstem.'.'.fmt
  set title 'Simple shear, μ = 0: steady state versus packing fraction'
  set logscale y
  set format y '10^{%L}'
  set xlabel 'packing fraction ν'
  set key top left
  set arrow 1 from 0.75, graph 0 to 0.75, graph 1 nohead dt 3 lc rgb '#888888'
  plot f using 1:(ok(5)):6  with yerrorbars pt 5 ps 1.1 lc rgb '#1f4e9c' title 'p γ̇^{-2}', \
       f using 1:(ok(7)):8  with yerrorbars pt 13 ps 1.3 lc rgb '#1b7837' title 'σ γ̇^{-2}', \
       f using 1:(ok(9)):10 with yerrorbars pt 7 ps 1.1 lc rgb '#b2182b' title 'T γ̇^{-2}', \
       f using 1:(ok(11)):12 with yerrorbars pt 3 ps 1.3 lc rgb '#000000' title 'σ/p', \
       f using 1:(bad(5)) with points pt 4 ps 1.1 lc rgb '#1f4e9c' title badtitle, \
       f using 1:(bad(7)) with points pt 12 ps 1.3 lc rgb '#1b7837' notitle, \
       f using 1:(bad(9)) with points pt 6 ps 1.1 lc rgb '#b2182b' notitle, \
       f using 1:(bad(11)) with points pt 3 ps 1.3 lc rgb '#888888' notitle
}
