# Figure 1: snapshot of the sheared Lees-Edwards cell. Disks to scale (with
# circles, equal units on both axes), coloured by the fluctuating speed
# |v~ - <v~>|/sqrt(T); primitive cell [-L/2, L/2)^2 centred on x = y = 0
# (thick outline); the images just above (+offset) and below (-offset) drawn
# faded in bands of height `band`.
# Tables: grains.dat (x y r speed source; disks crossing a side edge appear
# twice, once one period away), images.dat (x y r speed side source),
# cell.dat (corners x y; L offset_folded band strain nu mu N edge_above
# edge_below mean_speed trusted, repeated on every row).
#
# gnuplot never draws a circle whose centre lies outside the plot range, so
# the disks crossing the visible frame would be cut with their other part
# missing. Overlaid layers with the same scale: layer 1 draws the disks on a
# range enlarged by r_max (so every centre is in range), layer 2 masks the
# enlargement in white, layer 3 draws frame, tics, outline and labels on the
# visible range. The screen geometry is computed here, so units are equal in
# x and y by construction.
# Called by the driver: gnuplot -e "datadir='...'; outstem='...'" plot.gp
fg = datadir.'/grains.dat'
fi = datadir.'/images.dat'
fc = datadir.'/cell.dat'
stats fc using 3 nooutput name 'C_L'
stats fc using 4 nooutput name 'C_OFF'
stats fc using 5 nooutput name 'C_B'
stats fc using 6 nooutput name 'C_S'
stats fc using 7 nooutput name 'C_NU'
stats fc using 8 nooutput name 'C_MU'
stats fc using 9 nooutput name 'C_N'
stats fc using 10 nooutput name 'C_EA'
stats fc using 11 nooutput name 'C_EB'
stats fc using 12 nooutput name 'C_V'
stats fc using 13 nooutput name 'C_T'
stats fg using 3 nooutput name 'G_R'
L = C_L_mean; h = L / 2; B = C_B_mean; m = 1.05 * G_R_max
ofs = (abs(C_OFF_mean / L) < 5e-4 ? 0.0 : C_OFF_mean / L)
untrusted = (C_T_min < 0.5 ? '  (solver at its limit: not trusted)' : '')

# Screen geometry (fractions of the canvas W x H pixels; the pdf has the same aspect).
# The frame takes a fraction aw of the width; the height follows from the
# aspect of the shown region (cell plus bands), so nothing is wasted.
W = 900.0
x0 = 0.10; y0 = 0.075          # lower-left corner of the visible frame
aw = 0.70; ah = 0.82           # fractions of the canvas the frame spans
u = aw * W / L                 # pixels per length unit
H = u * (L + 2 * B) / ah
x1 = x0 + u * L / W; y1 = y0 + u * (L + 2 * B) / H
ex = u * m / W; ey = u * m / H  # the enlargement of layer 1

do for [fmt in 'png pdf'] {
  if (fmt eq 'png') { set terminal pngcairo size W,H font 'Sans,12' } else { set terminal pdfcairo size 6, 6 * H / W font 'Sans,10' }
  set output outstem.'.'.fmt
  set multiplot
  # ---- layer 1: disks, enlarged range, no decorations
  set lmargin at screen x0 - ex; set rmargin at screen x1 + ex
  set bmargin at screen y0 - ey; set tmargin at screen y1 + ey
  set xrange [-h - m:h + m]
  set yrange [-h - B - m:h + B + m]
  unset border; unset xtics; unset ytics; unset title; unset xlabel; unset ylabel
  set key off
  set palette defined (0 '#440154', 1 '#3b528b', 2 '#21918c', 3 '#5ec962', 4 '#fde725')
  set cbrange [0:3]
  set cbtics 0.5 out nomirror
  set colorbox user origin screen x1 + 0.03, screen y0 size screen 0.03, screen y1 - y0
  set cblabel sprintf('fluctuating speed |ṽ − ⟨ṽ⟩| / √T   (mean %.3f)', C_V_mean)
  set style fill solid 1.0 border lc rgb '#202020'
  plot fi using 1:2:3:4 with circles lc palette fs transparent solid 0.3 noborder, \
       fg using 1:2:3:4 with circles lc palette lw 0.6
  # ---- layer 2: white masks over the enlargement (objects of a layer are
  # drawn over its own tics, so the masks get a layer of their own)
  unset colorbox
  set lmargin at screen x0; set rmargin at screen x1
  set bmargin at screen y0; set tmargin at screen y1
  set xrange [-h:h]
  set yrange [-h - B:h + B]
  set object 1 rect from screen x0 - ex - 0.01, screen y0 - ey - 0.01 to screen x0, screen y1 + ey + 0.01 \
      fc rgb '#ffffff' fs solid 1.0 noborder front
  set object 2 rect from screen x1, screen y0 - ey - 0.01 to screen x1 + ex + 0.01, screen y1 + ey + 0.01 \
      fc rgb '#ffffff' fs solid 1.0 noborder front
  set object 3 rect from screen x0, screen y0 - ey - 0.01 to screen x1, screen y0 \
      fc rgb '#ffffff' fs solid 1.0 noborder front
  set object 4 rect from screen x0, screen y1 to screen x1, screen y1 + ey + 0.01 \
      fc rgb '#ffffff' fs solid 1.0 noborder front
  plot fc using 1:2 with lines lw 4 lc rgb '#000000'
  unset object 1; unset object 2; unset object 3; unset object 4
  # ---- layer 3: frame, tics and annotations on the visible range
  set border 15 lw 1
  set xtics out nomirror; set ytics out nomirror
  set xlabel 'x'
  set ylabel 'y'
  set title sprintf("Simple shear, ν = %.2f, μ = %g, N = %d, strain %.2f (offset %.3f L)%s", \
                    C_NU_mean, C_MU_mean, int(C_N_mean), C_S_mean, ofs, untrusted)
  # Where the side edges of the image cells fall inside the bands.
  set arrow 1 from C_EA_mean, h to C_EA_mean, h + B nohead dt 2 lw 2 lc rgb '#555555' front
  set arrow 2 from C_EB_mean, -h to C_EB_mean, -h - B nohead dt 2 lw 2 lc rgb '#555555' front
  set style textbox opaque noborder fillcolor rgb '#ffffff'
  set label 1 'image above: x + offset, moving at +γ̇L' at graph 0.02, graph 0.965 front font ',10' boxed
  set label 2 'image below: x − offset, moving at −γ̇L' at graph 0.02, graph 0.035 front font ',10' boxed
  plot fc using 1:2 with lines lw 4 lc rgb '#000000'
  unset multiplot
  unset arrow; unset label
}
