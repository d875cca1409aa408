# Figure 10: sigma/p versus gd/sqrt(T) in steady flow: simple shear
# (circles) and incline bulk (squares, steady angles only), mu = 0 (open)
# and the frictional mu (filled, 0.4 unless --mu-frictional changed it; read
# from the table names). Error bars in both directions.
# Columns: shear_*.dat 4 trusted, 11/12 sigma/p, 13/14 gd/sqrt(T);
# incline_*.dat 5 steady, 9/10 sigma/p, 11/12 gd/sqrt(T).
# Called by the driver: gnuplot -e "datadir='...'; outstem='...'" plot.gp
ft = system("ls '".datadir."' | sed -n 's/^shear_\\(mu.*\\)[.]dat$/\\1/p' | grep -v '^mu0$' | head -1")
mf = ft[3:*]
s0 = datadir.'/shear_mu0.dat'
s4 = datadir.'/shear_'.ft.'.dat'
i0 = datadir.'/incline_mu0.dat'
i4 = datadir.'/incline_'.ft.'.dat'
ok(c) = (column(4) > 0.5 ? column(c) : NaN)
st(c) = (column(5) > 0.5 ? column(c) : NaN)
do for [fmt in 'png pdf'] {
  if (fmt eq 'png') { set terminal pngcairo size 900,700 font 'Sans,12' } else { set terminal pdfcairo size 6in,4.7in font 'Sans,10' }
  set output outstem.'.'.fmt
  set title 'σ/p against γ̇/√T: simple shear (circles), incline bulk (squares)'
  set xlabel 'γ̇/√T'
  set ylabel 'σ/p'
  set xrange [0:*]
  set yrange [0:*]
  set key bottom right
  plot s0 using (ok(13)):(ok(11)):14:12 with xyerrorbars pt 6 ps 1.3 lc rgb '#1f4e9c' title 'shear, μ = 0', \
       i0 using (st(11)):(st(9)):12:10 with xyerrorbars pt 4 ps 1.5 lc rgb '#1f4e9c' title 'incline, μ = 0', \
       s4 using (ok(13)):(ok(11)):14:12 with xyerrorbars pt 7 ps 1.3 lc rgb '#b2182b' title 'shear, μ = '.mf, \
       i4 using (st(11)):(st(9)):12:10 with xyerrorbars pt 5 ps 1.5 lc rgb '#b2182b' title 'incline, μ = '.mf
}
