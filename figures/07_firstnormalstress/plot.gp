# Figure 7: first normal stress difference versus packing fraction (mu = 0).
# Columns of sweep_mu0.dat: 1 nu, 4 trusted, 17/18 N1.
# Called by the driver: gnuplot -e "datadir='...'; outstem='...'" plot.gp
f = datadir.'/sweep_mu0.dat'
ok(c) = (column(4) > 0.5 ? column(c) : NaN)
bad(c) = (column(4) > 0.5 ? NaN : column(c))
stats f using 4 nooutput name 'TR'
badtitle = (TR_min < 0.5 ? 'solver at its limit (open)' : '')
do for [fmt in 'png pdf'] {
  if (fmt eq 'png') { set terminal pngcairo size 900,600 font 'Sans,12' } else { set terminal pdfcairo size 6in,4in font 'Sans,10' }
  set output outstem.'.'.fmt
  set title 'Simple shear, μ = 0: first normal stress difference N_1 = (Σ_{xx} − Σ_{yy})/(2p)'
  set xlabel 'packing fraction ν'
  set ylabel 'N_1'
  set key top right
  set xzeroaxis lt 1 lc rgb '#888888'
  set arrow 1 from 0.75, graph 0 to 0.75, graph 1 nohead dt 3 lc rgb '#888888'
  plot f using 1:(ok(17)):18 with yerrorbars pt 7 ps 1.2 lc rgb '#1f4e9c' title 'N_1', \
       f using 1:(bad(17)):18 with yerrorbars pt 6 ps 1.2 lc rgb '#888888' title badtitle
}
