# Figure 10: sigma/p versus gd/sqrt(T) in steady flow: simple shear
# (circles) and incline bulk (squares, steady angles only), per friction tag
# (mu0, mu0.2, ...: "mu" and the value as %g): shear_<tag>.dat and/or
# incline_<tag>.dat, whichever the study ran. mu = 0 open blue, the frictional
# ones filled, red, green, ... in order of mu. Error bars in both directions.
# Columns: shear_*.dat 4 trusted, 11/12 sigma/p, 13/14 gd/sqrt(T);
# incline_*.dat 5 steady, 9/10 sigma/p, 11/12 gd/sqrt(T).
# Called by the driver: gnuplot -e "datadir='...'; outstem='...'" plot.gp
tags = system("ls '".datadir."' | sed -n 's/^\\(shear\\|incline\\)_\\(mu.*\\)[.]dat$/\\2/p' | sort -t u -k2 -g -u")
n = words(tags)
mu(i) = word(tags, i)[3:*]
# Style slot: 1 for mu = 0, then 2, 3, ... for the frictional ones in order.
slot(i) = i + (word(tags, 1) eq 'mu0' ? 0 : 1)
colours = '#1f4e9c #b2182b #1b7837 #762a83 #e08214'
col(i) = word(colours, (slot(i) - 1) % words(colours) + 1)
# Per geometry g (1 shear, 2 incline): table, flag column (trusted, steady),
# x and y columns (errors in the next), symbols (mu = 0, frictional), size.
geo = 'shear incline'
array FLAG[2] = [4, 5]
array XC[2] = [13, 11]
array YC[2] = [11, 9]
array PT0[2] = [6, 4]
array PTF[2] = [7, 5]
array PS[2] = [1.3, 1.5]
table(i, g) = datadir.'/'.word(geo, g).'_'.word(tags, i).'.dat'
# The series: one per table present, friction by friction, shear first.
array SI[2*n]
array SG[2*n]
ns = 0
do for [i=1:n] {
  do for [g=1:2] {
    if (system("test -f '".table(i, g)."' && echo 1 || echo 0") eq '1') { ns = ns + 1; SI[ns] = i; SG[ns] = g }
  }
}
sel(k, c) = (column(FLAG[SG[k]]) > 0.5 ? column(c) : NaN)
do for [fmt in 'png pdf'] {
  if (fmt eq 'png') { set terminal pngcairo size 900,700 font 'Sans,12' } else { set terminal pdfcairo size 6in,4.7in font 'Sans,10' }
  set output outstem.'.'.fmt
  set title 'σ/p against γ̇/√T: simple shear (circles), incline bulk (squares)'
  set xlabel 'γ̇/√T'
  set ylabel 'σ/p'
  set xrange [0:*]
  set yrange [0:*]
  set key bottom right
  plot for [k=1:ns] table(SI[k], SG[k]) \
         using (sel(k, XC[SG[k]])):(sel(k, YC[SG[k]])):(column(XC[SG[k]] + 1)):(column(YC[SG[k]] + 1)) \
         with xyerrorbars pt (slot(SI[k]) == 1 ? PT0[SG[k]] : PTF[SG[k]]) ps PS[SG[k]] lc rgb col(SI[k]) \
         title word(geo, SG[k]).', μ = '.mu(SI[k])
}
