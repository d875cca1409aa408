# Figure 6: steady Bagnold-scaled stresses and temperature, and sigma/p, versus
# packing fraction, log y, one table sweep_<tag>.dat per friction drawn (tag
# mu0, mu0.2, ...: "mu" and the value as %g). Columns: 1 nu, 4 trusted,
# 5/6 p/gd2, 7/8 sigma/gd2, 9/10 T/gd2, 11/12 sigma/p.
# Colour says the quantity; the symbols of the first friction are one per
# quantity, further frictions get one symbol each (triangles, ...) and then
# the key names the friction of every series. Open: solver at its limit.
# Called by the driver: gnuplot -e "datadir='...'; outstem='...'" plot.gp
tags = system("ls '".datadir."' | sed -n 's/^sweep_\\(mu.*\\)[.]dat$/\\1/p' | sort -t u -k2 -g")
n = words(tags)
f(j) = datadir.'/sweep_'.word(tags, j).'.dat'
mus = ''
do for [j=1:n] { mus = mus.(j > 1 ? ', ' : '').word(tags, j)[3:*] }
ok(c) = (column(4) > 0.5 ? column(c) : NaN)
bad(c) = (column(4) > 0.5 ? NaN : column(c))
trmin = 1
do for [j=1:n] {
  stats f(j) using 4 nooutput name 'TR'
  trmin = (TR_min < trmin ? TR_min : trmin)
}
badtitle = (trmin < 0.5 ? 'solver at its limit (open)' : '')
# Per quantity: column of the value (error in the next), size, colours, name.
array YC[4] = [5, 7, 9, 11]
array PS[4] = [1.1, 1.3, 1.1, 1.3]
array LC[4] = ['#1f4e9c', '#1b7837', '#b2182b', '#000000']
array LCB[4] = ['#1f4e9c', '#1b7837', '#b2182b', '#888888']
array NAME[4] = ['p γ̇^{-2}', 'σ γ̇^{-2}', 'T γ̇^{-2}', 'σ/p']
# Symbols (filled, open): first friction per quantity, then per friction.
array PT1[4] = [5, 13, 7, 3]
array PB1[4] = [4, 12, 6, 3]
ptn = '9 11 15'
pbn = '8 10 14'
pt(j, q) = (j == 1 ? PT1[q] : int(word(ptn, (j - 2) % words(ptn) + 1)))
pb(j, q) = (j == 1 ? PB1[q] : int(word(pbn, (j - 2) % words(pbn) + 1)))
name(j, q) = (n > 1 ? NAME[q].', μ = '.word(tags, j)[3:*] : NAME[q])
do for [fmt in 'png pdf'] {
  if (fmt eq 'png') { set terminal pngcairo size 900,700 font 'Sans,12' } else { set terminal pdfcairo size 6in,4.7in font 'Sans,10' }
  set output outstem.'.'.fmt
  set title 'Simple shear, μ = '.mus.': steady state versus packing fraction'
  set logscale y
  set format y '10^{%L}'
  set xlabel 'packing fraction ν'
  set key top left
  set arrow 1 from 0.75, graph 0 to 0.75, graph 1 nohead dt 3 lc rgb '#888888'
  plot for [j=1:n] for [q=1:4] f(j) using 1:(ok(YC[q])):(column(YC[q] + 1)) with yerrorbars \
         pt pt(j, q) ps PS[q] lc rgb LC[q] title name(j, q), \
       for [j=1:n] for [q=1:4] f(j) using 1:(bad(YC[q])) with points \
         pt pb(j, q) ps PS[q] lc rgb LCB[q] title (j == 1 && q == 1 ? badtitle : '')
}
