# Figure 5: sigma/p, gd/sqrt(T), T/p versus strain (nu and mu from plot_values.gp).
# Called by the driver: gnuplot -e "datadir='...'; outstem='...'" plot.gp
load datadir.'/plot_values.gp'  # nu, mu: the values run
f = datadir.'/series.dat'
do for [fmt in 'png pdf'] {
  if (fmt eq 'png') { set terminal pngcairo size 900,1000 font 'Sans,12' } else { set terminal pdfcairo size 6in,6.6in font 'Sans,10' }
  set output outstem.'.'.fmt
  set multiplot layout 3,1 title sprintf('Simple shear, ν = %g, μ = %g: the three invariants', nu, mu)
  set xrange [0:*]
  set key off
  set yrange [0:*]
  set ylabel 'σ/p'
  plot f using 1:5 with lines lw 1 lc rgb '#1f4e9c'
  set ylabel 'γ̇/√T'
  plot f using 1:6 with lines lw 1 lc rgb '#1b7837'
  set ylabel 'T/p'
  set xlabel 'shear strain γ̇t'
  plot f using 1:7 with lines lw 1 lc rgb '#b2182b'
  unset multiplot
  unset xlabel
}
