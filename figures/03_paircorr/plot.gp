# Figure 3: pair correlation g(d), d = |r_ij| / (R_i + R_j), linear (top) and
# log (bottom) y, d from 0.9 to 5, with d = 1 (contact) and d = 3 marked.
# Tables: g.dat (d g g_err counts expected), features.dat (one row: nu mu N
# snapshots contact_peak contact_peak_d contact_peak_err max_dev_beyond3
# max_dev_beyond3_d max_err_beyond3 coarse_max_dev_beyond3 coarse_err_beyond3 bin).
# Called by the driver: gnuplot -e "datadir='...'; outstem='...'" plot.gp
fg = datadir.'/g.dat'
ff = datadir.'/features.dat'
stats ff using 1 nooutput name 'F_NU'
stats ff using 2 nooutput name 'F_MU'
stats ff using 3 nooutput name 'F_N'
stats ff using 4 nooutput name 'F_S'
stats ff using 5 nooutput name 'F_PK'
stats ff using 6 nooutput name 'F_PKD'
stats ff using 7 nooutput name 'F_PKE'
stats ff using 8 nooutput name 'F_DV'
stats ff using 9 nooutput name 'F_DVD'
stats ff using 10 nooutput name 'F_DVE'
stats ff using 11 nooutput name 'F_CDV'
stats ff using 12 nooutput name 'F_CDVE'
stats ff using 13 nooutput name 'F_BIN'
do for [fmt in 'png pdf'] {
  if (fmt eq 'png') { set terminal pngcairo size 900,950 font 'Sans,12' } else { set terminal pdfcairo size 6in,6.33in font 'Sans,10' }
  set output outstem.'.'.fmt
  set multiplot layout 2,1 title sprintf("Pair correlation, simple shear, ν = %.2f, μ = %g, N = %d, %d snapshots, bins %g", \
      F_NU_mean, F_MU_mean, int(F_N_mean), int(F_S_mean), F_BIN_mean)
  set xrange [0.9:5]
  set key off
  set tics out nomirror
  set lmargin at screen 0.11
  set rmargin at screen 0.96
  set style textbox opaque noborder fillcolor rgb '#ffffff'
  set arrow 1 from 1, graph 0 to 1, graph 1 nohead dt 2 lw 1.5 lc rgb '#b2182b'
  set arrow 2 from 3, graph 0 to 3, graph 1 nohead dt 2 lw 1.5 lc rgb '#1b7837'
  set label 1 'd = 1 (contact)' at 1.04, graph 0.92 tc rgb '#b2182b'
  set label 2 'd = 3' at 3.04, graph 0.92 tc rgb '#1b7837'
  set label 3 sprintf("contact peak g = %.2f ± %.2f (counting) at d = %.3f", F_PK_mean, F_PKE_mean, F_PKD_mean) \
      at graph 0.98, graph 0.80 right boxed front
  set label 4 sprintf("max |g − 1| for d > 3: %.3f at d = %.2f (bin error ≤ %.3f)", F_DV_mean, F_DVD_mean, F_DVE_mean) \
      at graph 0.98, graph 0.71 right boxed front
  set label 5 sprintf("in bins of 0.1: %.3f (error ≤ %.3f)", F_CDV_mean, F_CDVE_mean) at graph 0.98, graph 0.62 right boxed front
  set ylabel 'g(d)'
  unset xlabel
  set yrange [0:*]
  plot 1 with lines dt 3 lc rgb '#888888', \
       fg using 1:2 with lines lw 1.5 lc rgb '#1f4e9c'
  unset label 3; unset label 4; unset label 5
  set label 1 at 1.04, graph 0.08
  set label 2 at 3.04, graph 0.08
  set logscale y
  set format y '10^{%L}'
  set yrange [0.01:*]
  set xlabel 'd = |r_{ij}| / (R_i + R_j)'
  set ylabel 'g(d)  (log scale)'
  plot 1 with lines dt 3 lc rgb '#888888', \
       fg using 1:($2 > 0 ? $2 : NaN) with lines lw 1.5 lc rgb '#1f4e9c'
  unset multiplot
  unset logscale y
  set format y '% h'
  unset arrow
  unset label
}
