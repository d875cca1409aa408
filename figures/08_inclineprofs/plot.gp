# Figure 8: nu, T and gamma_dot/sqrt(T) versus height (mean diameters) in a
# steady incline flow (mu = 0, 12 degrees). The bulk (shaded) is where the
# paper reads nu uniform, T linear, gd/sqrt(T) constant: dashed lines are the
# bulk means (nu, gd/sqrt(T)) and the least-squares line of T.
# Second output, outstem_checks: u_x(y); stresses from the stress tensor
# against the weight of the grains above; sigma/p against tan(theta); flow
# rate since the tilt with the plateau time and the averaging window.
# Tables: profiles.dat (one row per slab), bulk.dat (two rows: the ends of
# the bulk), series.dat (time series since the tilt).
# Called by the driver: gnuplot -e "datadir='...'; outstem='...'" plot.gp
fp = datadir.'/profiles.dat'
fb = datadir.'/bulk.dat'
fs = datadir.'/series.dat'
stats fb using 1 nooutput name 'B_Y'
stats fb using 13 nooutput name 'B_S'
stats fb using 14 nooutput name 'B_TH'
stats fb using 15 nooutput name 'B_MU'
stats fb using 16 nooutput name 'B_H'
stats fb using 17 nooutput name 'B_N'
stats fb using 12 nooutput name 'B_TAN'
stats fb using 18 nooutput name 'B_TS'
stats fb using 19 nooutput name 'B_TA'
stats fb using 3 nooutput name 'B_NU'
stats fb using 5 nooutput name 'B_G'
ylo = B_Y_min; yhi = B_Y_max; ysurf = B_S_mean
xmax = ceil(ysurf + 1.5)
# Slabs with at least half a grain centre on average (drops the empty ones above the surface).
ok(c) = (column(26) > 0.5 ? c : 1/0)

do for [fmt in 'png pdf'] {
  if (fmt eq 'png') { set terminal pngcairo size 800,1000 font 'Sans,12' } else { set terminal pdfcairo size 5.5in,6.8in font 'Sans,10' }
  set output outstem.'.'.fmt
  set multiplot layout 3,1 title sprintf("Incline flow, θ = %g°, μ = %g, H = %g ⟨D⟩ (%d grains): steady profiles", B_TH_mean, B_MU_mean, B_H_mean, int(B_N_mean))
  set xrange [0:xmax]
  set key top right box opaque
  set object 1 rect from ylo, graph 0 to yhi, graph 1 fc rgb '#e8e8e8' fs solid 1.0 noborder behind
  set grid back lc rgb '#d0d0d0'
  set lmargin 12
  set ylabel 'ν'
  set yrange [0.6:0.9]
  plot fp using 1:(ok($2)):(ok($3)) with yerrorbars pt 7 ps 0.6 lc rgb '#1f4e9c' title 'ν(y)', \
       fb using 1:3 with lines dt 2 lw 2 lc rgb '#000000' title sprintf('bulk ν = %.4f', B_NU_mean)
  set ylabel 'T'
  set yrange [0:*]
  plot fp using 1:(ok($6)):(ok($7)) with yerrorbars pt 7 ps 0.6 lc rgb '#b2182b' title 'T(y)', \
       fb using 1:2 with lines dt 2 lw 2 lc rgb '#000000' title 'linear fit in the bulk'
  set ylabel 'γ̇/√T'
  set xlabel 'height y / ⟨D⟩'
  set yrange [0:*]
  plot fp using 1:(ok($10)):(ok($11)) with yerrorbars pt 7 ps 0.6 lc rgb '#1b7837' title 'γ̇/√T (y)', \
       fb using 1:5 with lines dt 2 lw 2 lc rgb '#000000' title sprintf('bulk γ̇/√T = %.3f', B_G_mean)
  unset multiplot
  unset object 1
  unset xlabel
}

do for [fmt in 'png pdf'] {
  if (fmt eq 'png') { set terminal pngcairo size 1100,850 font 'Sans,11' } else { set terminal pdfcairo size 7.5in,5.8in font 'Sans,9' }
  set output outstem.'_checks.'.fmt
  set multiplot layout 2,2 title sprintf("Incline checks, θ = %g°, μ = %g: shaded = bulk", B_TH_mean, B_MU_mean)
  set xrange [0:xmax]
  set yrange [*:*]
  set object 1 rect from ylo, graph 0 to yhi, graph 1 fc rgb '#e8e8e8' fs solid 1.0 noborder behind
  set xlabel 'height y / ⟨D⟩'
  set key top left box opaque
  set ylabel 'u_x'
  plot fp using 1:(ok($4)):(ok($5)) with yerrorbars pt 7 ps 0.5 lc rgb '#1f4e9c' title 'u_x(y)'
  set ylabel 'stress'
  set key top right
  plot fp using 1:(ok($12)) with points pt 7 ps 0.6 lc rgb '#1f4e9c' title 'p (stress tensor)', \
       fp using 1:(ok($16)) with points pt 6 ps 0.9 lc rgb '#6a3d9a' title 'Σ_{yy}', \
       fp using 1:(ok($18)) with lines lw 2 lc rgb '#000000' title 'g cos θ × mass above', \
       fp using 1:(ok($14)) with points pt 5 ps 0.6 lc rgb '#b2182b' title 'σ = −Σ_{xy}', \
       fp using 1:(ok($19)) with lines lw 2 dt 2 lc rgb '#000000' title 'g sin θ × mass above'
  set ylabel 'σ/p'
  set yrange [0:0.5]
  plot fp using 1:(ok($20)):(ok($21)) with yerrorbars pt 7 ps 0.6 lc rgb '#b2182b' title 'σ/p', \
       B_TAN_mean with lines dt 2 lw 2 lc rgb '#000000' title sprintf('tan θ = %.4f', B_TAN_mean)
  unset object 1
  set xlabel 'time since the tilt'
  set ylabel 'flow rate Q'
  set xrange [0:*]
  set yrange [0:*]
  set key bottom right
  set object 2 rect from B_TS_mean, graph 0 to B_TS_mean + B_TA_mean, graph 1 fc rgb '#e8e8e8' fs solid 1.0 noborder behind
  set arrow 1 from B_TS_mean, graph 0 to B_TS_mean, graph 1 nohead dt 2 lw 2 lc rgb '#000000'
  plot fs using 1:3 with lines lw 1 lc rgb '#1f4e9c' title sprintf('Q(t); plateau found at t = %.0f, then averaged', B_TS_mean)
  unset object 2
  unset arrow 1
  unset multiplot
}
