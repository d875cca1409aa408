# Figure 9: bulk sigma/p (top), gd/sqrt(T) (middle), T/p (bottom) versus
# packing fraction, mu = 0: simple shear (circles, trusted points; untrusted
# ones grey) and the bulk of steady incline flows (squares, with their nu
# error). The key gives each incline point's distance from the shear curve
# in combined error bars (keys.gp, from the driver; '*': extrapolated).
# Columns: shear_mu0.dat 1 nu, 4 trusted, 11/12 sigma/p, 13/14 gd/sqrt(T),
# 15/16 T/p; incline_mu0.dat 1 theta, 5 steady, 7/8 nu, 9/10 sigma/p,
# 11/12 gd/sqrt(T), 13/14 T/p.
# Called by the driver: gnuplot -e "datadir='...'; outstem='...'" plot.gp
fs = datadir.'/shear_mu0.dat'
fi = datadir.'/incline_mu0.dat'
load datadir.'/keys.gp'
ok(c) = (column(4) > 0.5 ? column(c) : NaN)
bad(c) = (column(4) > 0.5 ? NaN : column(c))
st(c) = (column(5) > 0.5 ? column(c) : NaN)
do for [fmt in 'png pdf'] {
  if (fmt eq 'png') { set terminal pngcairo size 900,1200 font 'Sans,12' } else { set terminal pdfcairo size 6in,8in font 'Sans,10' }
  set output outstem.'.'.fmt
  set multiplot layout 3,1 title "μ = 0: simple shear (circles) and incline bulk (squares)\nz = (incline − shear) / combined error at the incline ν; * = shear curve extrapolated"
  set xrange [0.58:0.86]
  set key top right font ',10'
  set xlabel ''
  set ylabel 'σ/p'
  plot fs using 1:(ok(11)):12 with yerrorbars pt 6 ps 1.3 lc rgb '#1f4e9c' title 'simple shear', \
       fs using 1:(bad(11)) with points pt 6 ps 1.3 lc rgb '#aaaaaa' title 'shear, not trusted', \
       fi using (st(7)):(st(9)):8:10 with xyerrorbars pt 4 ps 1.5 lc rgb '#b2182b' title 'incline, z: '.key_sigma_over_p
  set ylabel 'γ̇/√T'
  plot fs using 1:(ok(13)):14 with yerrorbars pt 6 ps 1.3 lc rgb '#1f4e9c' title 'simple shear', \
       fs using 1:(bad(13)) with points pt 6 ps 1.3 lc rgb '#aaaaaa' notitle, \
       fi using (st(7)):(st(11)):8:12 with xyerrorbars pt 4 ps 1.5 lc rgb '#b2182b' title 'incline, z: '.key_gd_over_sqrtT
  set xlabel 'packing fraction ν'
  set ylabel 'T/p'
  set logscale y
  set key bottom left
  plot fs using 1:(ok(15)):16 with yerrorbars pt 6 ps 1.3 lc rgb '#1f4e9c' title 'simple shear', \
       fs using 1:(bad(15)) with points pt 6 ps 1.3 lc rgb '#aaaaaa' notitle, \
       fi using (st(7)):(st(13)):8:14 with xyerrorbars pt 4 ps 1.5 lc rgb '#b2182b' title 'incline, z: '.key_T_over_p
  unset logscale y
  unset multiplot
}
