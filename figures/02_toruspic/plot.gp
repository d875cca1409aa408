# Figure 2: snapshot of the steady incline flow in the lab frame (the strip
# rotated by -theta, gravity straight down). Disks to scale (with circles,
# size ratio -1): flowing grains shaded by their velocity along the slope,
# fixed base grains filled black; the periodic edges of the strip dashed red.
# Tables: grains.dat (X Y r vx fixed x y source; disks crossing a periodic
# edge appear on both sides), strip.dat (the two edges; run facts repeated).
# Called by the driver: gnuplot -e "datadir='...'; outstem='...'" plot.gp
fg = datadir.'/grains.dat'
fe = datadir.'/strip.dat'
stats fe using 4 nooutput name 'S_TH'
stats fe using 5 nooutput name 'S_MU'
stats fe using 6 nooutput name 'S_H'
stats fe using 7 nooutput name 'S_N'
stats fe using 9 nooutput name 'S_V'
stats fe using 10 nooutput name 'S_T'
stats fg using 1 nooutput name 'G_X'
stats fg using 2 nooutput name 'G_Y'
m = 1.0
W = 900.0
H = W * (G_Y_max - G_Y_min + 2 * m) / (G_X_max - G_X_min + 2 * m) * 0.9 + 120
do for [fmt in 'png pdf'] {
  if (fmt eq 'png') { set terminal pngcairo size W,H font 'Sans,12' } else { set terminal pdfcairo size 6, 6 * H / W font 'Sans,10' }
  set output outstem.'.'.fmt
  set size ratio -1
  set xrange [G_X_min - m:G_X_max + m]
  set yrange [G_Y_min - m:G_Y_max + m]
  unset xtics; unset ytics; unset border
  set key off
  set title sprintf("Incline flow, θ = %g°, μ = %g, H = %g ⟨D⟩\n%d flowing grains on a fixed rough base (filled), t = %.0f after the tilt", \
                    S_TH_mean, S_MU_mean, S_H_mean, int(S_N_mean), S_T_mean) font ',11'
  set palette defined (0 '#f7fbff', 0.5 '#6baed6', 1 '#08306b')
  set cbrange [0:S_V_max]
  set cblabel 'velocity along the slope v_x'
  set lmargin at screen 0.02; set rmargin at screen 0.84
  set colorbox vertical user origin screen 0.87, screen 0.25 size screen 0.02, screen 0.5
  set style fill solid 1.0 border lc rgb '#303030'
  # Gravity arrow, top left.
  set arrow 1 from graph 0.05, graph 0.95 to graph 0.05, graph 0.82 head filled size screen 0.015,20 lw 2 lc rgb '#000000' front
  set label 1 'g' at graph 0.065, graph 0.885 front
  # (An undefined radius would draw the default circle: filter on x instead.)
  plot fg using (column(5) > 0.5 ? 1/0 : $1):2:3:4 with circles lc palette lw 0.5, \
       fg using (column(5) > 0.5 ? $1 : 1/0):2:3 with circles fc rgb '#000000' fs solid 1.0 border lc rgb '#000000', \
       fe using 1:2 every ::0::1 with lines dt 2 lw 2 lc rgb '#c00000', \
       fe using 1:2 every ::2::3 with lines dt 2 lw 2 lc rgb '#c00000'
  unset arrow 1; unset label 1
}
