# Figure 4: p/gd^2 versus strain for two shear rates, same axes (collapse).
# Called by the driver: gnuplot -e "datadir='...'; outstem='...'" plot.gp
load datadir.'/plot_values.gp'  # nu, mu: the values run
low = datadir.'/low.dat'
high = datadir.'/high.dat'
stats low using 2 nooutput name 'L'
stats high using 2 nooutput name 'H'
ymax = (L_max > H_max ? L_max : H_max) * 1.05
do for [fmt in 'png pdf'] {
  if (fmt eq 'png') { set terminal pngcairo size 900,800 font 'Sans,12' } else { set terminal pdfcairo size 6in,5.3in font 'Sans,10' }
  set output outstem.'.'.fmt
  set multiplot layout 2,1 title sprintf('Simple shear, ν = %g, μ = %g: p/γ̇^2 collapses onto one curve', nu, mu)
  set xrange [0:*]
  set yrange [0:ymax]
  set ylabel 'p γ̇^{-2}'
  set key top right
  plot low using 1:2 with lines lw 1 lc rgb '#1f4e9c' title 'γ̇ = 10^{-2}'
  set xlabel 'shear strain γ̇t'
  plot high using 1:2 with lines lw 1 lc rgb '#b2182b' title 'γ̇ = 10^{2}'
  unset multiplot
  unset xlabel
}
