# Figure 11: alpha from the energy balance versus strain (nu and mu from plot_values.gp):
# whole run on top with the steady mean, the early transient below.
# Called by the driver: gnuplot -e "datadir='...'; outstem='...'" plot.gp
load datadir.'/plot_values.gp'  # nu, mu: the values run
f = datadir.'/series.dat'
# Scale from the steady part: the first rows start from T = 0 where alpha diverges.
stats f using ($1 > 0.5 ? $9 : NaN) nooutput name 'A'
top = 3 * A_mean
do for [fmt in 'png pdf'] {
  if (fmt eq 'png') { set terminal pngcairo size 900,800 font 'Sans,12' } else { set terminal pdfcairo size 6in,5.3in font 'Sans,10' }
  set output outstem.'.'.fmt
  set multiplot layout 2,1 title sprintf('Simple shear, ν = %g, μ = %g: α from φ dT/dt = σγ̇ − α T^{3/2}/⟨R⟩', nu, mu)
  set ylabel 'α'
  set key top right
  set xrange [0:*]
  set yrange [0:top]
  plot f using 1:9 with lines lw 1 lc rgb '#1f4e9c' title 'α', \
       A_mean with lines dt 2 lw 2 lc rgb '#444444' title sprintf('mean after strain 0.5: %.3g', A_mean)
  set xrange [0:0.2]
  set xlabel 'shear strain γ̇t'
  plot f using 1:9 with linespoints pt 7 ps 0.5 lw 1 lc rgb '#b2182b' title 'early transient', \
       A_mean with lines dt 2 lw 2 lc rgb '#444444' notitle
  unset multiplot
  unset xlabel
}
