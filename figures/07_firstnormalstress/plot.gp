# Figure 7: first normal stress difference versus packing fraction, one table
# sweep_<tag>.dat per friction drawn (tag mu0, mu0.2, ...: "mu" and the value
# as %g). Columns: 1 nu, 4 trusted, 17/18 N1.
# Each friction its symbol and colour (blue mu = 0, then red, green, ... for
# the frictional ones); open grey: solver at its limit. With more than one
# friction the key names the friction of every series.
# Called by the driver: gnuplot -e "datadir='...'; outstem='...'" plot.gp
tags = system("ls '".datadir."' | sed -n 's/^sweep_\\(mu.*\\)[.]dat$/\\1/p' | sort -t u -k2 -g")
n = words(tags)
f(j) = datadir.'/sweep_'.word(tags, j).'.dat'
mu(j) = word(tags, j)[3:*]
mus = ''
do for [j=1:n] { mus = mus.(j > 1 ? ', ' : '').mu(j) }
# Style slot: 1 for mu = 0, then 2, 3, ... for the frictional ones in order.
slot(j) = j + (word(tags, 1) eq 'mu0' ? 0 : 1)
colours = '#1f4e9c #b2182b #1b7837 #762a83 #e08214'
ptfill = '7 9 5 13 15'
ptopen = '6 8 4 12 14'
col(j) = word(colours, (slot(j) - 1) % words(colours) + 1)
pt(j) = int(word(ptfill, (slot(j) - 1) % words(ptfill) + 1))
pb(j) = int(word(ptopen, (slot(j) - 1) % words(ptopen) + 1))
ok(c) = (column(4) > 0.5 ? column(c) : NaN)
bad(c) = (column(4) > 0.5 ? NaN : column(c))
trmin = 1
do for [j=1:n] {
  stats f(j) using 4 nooutput name 'TR'
  trmin = (TR_min < trmin ? TR_min : trmin)
}
badtitle = (trmin < 0.5 ? 'solver at its limit (open)' : '')
do for [fmt in 'png pdf'] {
  if (fmt eq 'png') { set terminal pngcairo size 900,600 font 'Sans,12' } else { set terminal pdfcairo size 6in,4in font 'Sans,10' }
  set output outstem.'.'.fmt
  set title 'Simple shear, μ = '.mus.': first normal stress difference N_1 = (Σ_{xx} − Σ_{yy})/(2p)'
  set xlabel 'packing fraction ν'
  set ylabel 'N_1'
  set key top right
  set xzeroaxis lt 1 lc rgb '#888888'
  set arrow 1 from 0.75, graph 0 to 0.75, graph 1 nohead dt 3 lc rgb '#888888'
  plot for [j=1:n] f(j) using 1:(ok(17)):18 with yerrorbars pt pt(j) ps 1.2 lc rgb col(j) \
         title (n > 1 ? 'N_1, μ = '.mu(j) : 'N_1'), \
       for [j=1:n] f(j) using 1:(bad(17)):18 with yerrorbars pt pb(j) ps 1.2 lc rgb '#888888' \
         title (j == 1 ? badtitle : '')
}
