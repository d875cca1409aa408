# Figure 12 (stzfs): four D^2_min maps from one steady-state configuration.
# Disks to scale (with circles, size ratio -1) in the primitive cell
# [-L/2, L/2)^2 (outline); black: D^2 above the common reference value,
# white: below. Disks crossing the cell edge are drawn whole (the frame is
# enlarged by the largest radius), not repeated through the images.
# Tables: panel_<a..d>.dat (x y r black D2 cluster: the grains of the
# panel's earlier configuration), labels.gp (titles and the overlap line,
# written by the driver).
# Called by the driver: gnuplot -e "datadir='...'; outstem='...'" plot.gp
load datadir.'/labels.gp'
h = L / 2
m = 0.9   # > largest radius 0.875
untrusted = (trusted < 1 ? '   (solver at its limit: not trusted)' : '')

do for [fmt in 'png pdf'] {
  if (fmt eq 'png') { set terminal pngcairo size 1600,1700 font 'Sans,13' } else { set terminal pdfcairo size 10, 10.8 font 'Sans,9' }
  set output outstem.'.'.fmt
  set multiplot layout 2,2 margins 0.03, 0.99, 0.06, 0.90 spacing 0.02, 0.06 \
      title "Non-affine rearrangements: D²_{min} (Falk and Langer) over the strain interval of each panel\n".info_line."\n".overlap_line.untrusted font ',13'
  set size ratio -1
  set xrange [-h - m:h + m]
  set yrange [-h - m:h + m]
  unset xtics; unset ytics
  set border 0
  set key off
  set style fill solid 1.0 border lc rgb '#808080'
  set object 1 rect from -h, -h to h, h fs empty border lc rgb '#000000' lw 2 front
  do for [p in 'a b c d'] {
    eval 'set title title_'.p.' font ",12"'
    plot datadir.'/panel_'.p.'.dat' using 1:2:3:($4 > 0.5 ? 0x000000 : 0xffffff) with circles lc rgb variable lw 0.6
  }
  unset multiplot
  unset object 1
}
