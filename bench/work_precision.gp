# Work-precision plots: |relative error| against CPU seconds per unit strain
# (shear) or per unit time of flow (incline), one curve per solver tolerance
# (the table's blocks), the point type giving the time step; each panel's
# Pareto front circled and joined by a dashed black line. Error bars: one
# standard error of the difference (steady values). The reference cell
# (error 0 by definition) is left out.
# Called by bench/precision.sh:
#   gnuplot -e "table='...'; outstem='...'; kind='shear'; title_text='...'" bench/work_precision.gp
tols = system(sprintf("awk '!/^#/ && NF {print $2}' %s | uniq", table))
nb = words(tols)  # one block per tolerance
steps = system(sprintf("awk '!/^#/ && NF {print $1}' %s | sort -g -u", table))
ns = words(steps)
pt_of(h) = sum [i = 1:ns] (abs(word(steps, i) / h - 1) < 1e-6 ? i + (i > 2 ? 2 : 0) : 0)
if (kind eq 'shear') {
  xlab = 'CPU s per unit strain'
  np = 5
  array Y[5]; array E[5]; array P[5]; array T[5]
  Y[1] = 18; E[1] = 19; P[1] = 32; T[1] = 'steady <{/Symbol s}/p>'
  Y[2] = 12; E[2] = 13; P[2] = 31; T[2] = 'steady <p/{/Symbol g}^2>'
  Y[3] = 24; E[3] = 25; P[3] = 33; T[3] = 'steady <T/{/Symbol g}^2>'
  Y[4] = 28; E[4] = 29; P[4] = 34; T[4] = 'steady: largest of the three'
  Y[5] = 30; E[5] = 0;  P[5] = 35; T[5] = 'same start, first strain window: largest of the three'
  refcol = 36; steplab = 'dt*{/Symbol g}'
} else {
  xlab = 'CPU s per unit time of flow'
  np = 4
  array Y[4]; array E[4]; array P[4]; array T[4]
  Y[1] = 11; E[1] = 12; P[1] = 0;  T[1] = 'bulk {/Symbol s}/p'
  Y[2] = 16; E[2] = 17; P[2] = 0;  T[2] = 'bulk {/Symbol g}/T^{1/2}'
  Y[3] = 21; E[3] = 22; P[3] = 0;  T[3] = 'bulk {/Symbol n}'
  Y[4] = 24; E[4] = 25; P[4] = 26; T[4] = 'largest of the three'
  refcol = 27; steplab = 'dt'
}
errval(c) = column(refcol) == 1 ? 1/0 : abs(column(c))
set logscale xy
set grid
set format y '10^{%T}'
set xlabel xlab
set ylabel '|relative error|'
do for [fmt in 'png pdf'] {
  if (fmt eq 'png') { set terminal pngcairo size 1500,1050 font 'Sans,11' } else { set terminal pdfcairo size 10in,7in font 'Sans,8' }
  set output outstem.'.'.fmt
  set multiplot layout 2,3 title title_text font ',12'
  unset key
  do for [k = 1:np] {
    set title T[k]
    pareto = P[k] > 0 ? sprintf("< awk '!/^#/ && NF && $%d == 1' %s | sort -g -k4", P[k], table) : '/dev/null'
    bars = E[k] > 0 ? table : '/dev/null'
    plot for [b = 0:nb-1] bars index b using 4:(errval(Y[k])):(column(E[k])) with yerrorbars pt 7 ps 0 lc b+1 notitle, \
         for [b = 0:nb-1] table index b using 4:(errval(Y[k])):(pt_of($1)) \
           with linespoints pt variable lc b+1 title 'tol '.word(tols, b+1), \
         for [i = 1:ns] 1/0 with points pt i + (i > 2 ? 2 : 0) lc 'black' title steplab.' '.word(steps, i), \
         pareto using 4:(abs(column(Y[k]))) with linespoints dt 2 lw 2 pt 6 ps 2.5 lc 'black' title 'Pareto front'
  }
  # the legend, once, in a panel of its own
  set key center center font ',10' spacing 1.1 box
  unset border; unset tics; unset xlabel; unset ylabel; unset grid; unset title
  set xrange [0:1]; set yrange [0:1]; unset logscale
  plot for [b = 1:nb] 1/0 with linespoints lc b lw 1 pt 7 title 'tol '.word(tols, b), \
       for [i = 1:ns] 1/0 with points pt i + (i > 2 ? 2 : 0) lc 'black' title steplab.' '.word(steps, i), \
       1/0 with linespoints dt 2 lw 2 pt 6 ps 2.5 lc 'black' title 'Pareto front'
  set border; set tics; set grid; set logscale xy; set autoscale xy; set xlabel xlab; set ylabel '|relative error|'
  unset multiplot
}
