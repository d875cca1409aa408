# Figure 17 (beyond the paper): sigma/p against gd/sqrt(T), per friction tag
# (mu0, mu0.4, ...): fixed-volume simple-shear points stz_shear_<tag>.dat
# (circles) with the STZ fit to them alone curve_<tag>.dat (line, from the
# yield stress s* at gd/sqrt(T) = 0 when the fit has one), and the
# pressure-controlled points prediction_<tag>.dat (squares: predictions of
# that fit, not fitted). mu = 0 blue, the frictional ones red, green, ...
# Where the STZ fit has no minimum the driver writes edge_fit_<tag>.dat
# instead of fit_<tag>.dat, and the curve (dashed) is the family's edge
# kappa -> 0, gd/sqrt(T) = a s - b/s.
# Columns: stz_shear: 2/3 sigma/p, 4/5 gd/sqrt(T); curve: 1 sigma/p,
# 2 gd/sqrt(T); prediction: 3/4 sigma/p, 5/6 gd/sqrt(T), 7 residual; fit
# and edge_fit: read by name (s_star, the 95% interval of the repose angle
# theta* = atan(s*), at_boundary, s_star_upper95, chi2, dof). The legend
# gives s* and its interval, not 1/zeta's: 1/zeta -> 0 along the edge
# keeps a finite yield (docs/conventions.md).
# Called by the driver: gnuplot -e "datadir='...'; outstem='...'" plot.gp
tags = system("ls '".datadir."' | sed -n 's/^stz_shear_\\(mu.*\\)[.]dat$/\\1/p' | sort -t u -k2 -g")
n = words(tags)
mu(i) = word(tags, i)[3:*]
tab(kind, i) = datadir.'/'.kind.'_'.word(tags, i).'.dat'
has_file(file) = (system("test -f '".file."' && echo 1 || echo 0") eq '1')
slot(i) = i + (word(tags, 1) eq 'mu0' ? 0 : 1)
colours = '#1f4e9c #b2182b #1b7837 #762a83 #e08214'
col(i) = word(colours, (slot(i) - 1) % words(colours) + 1)
# A value of fit_<tag>.dat (edge_fit_<tag>.dat on the edge) by its column name (header "# mu ...").
on_edge(i) = has_file(tab('edge_fit', i))
fitval(i, name) = real(system("awk '/^# mu /{for(k=2;k<=NF;k++) if($k==\"".name."\") c=k-1} !/^#/&&NF{print $c; exit}' '".tab(on_edge(i) ? 'edge_fit' : 'fit', i)."'"))
edgetitle(i) = sprintf('μ = %s: STZ fit has no minimum; its edge κ → 0, γ̇/√T = a s − b/s, s* = %.3f, χ²/dof %.1f/%d', \
  mu(i), fitval(i, 's_star'), fitval(i, 'chi2'), fitval(i, 'dof'))
tand(x) = tan(x * pi / 180)
stztitle(i) = sprintf('μ = %s: STZ fit to fixed volume, yield s* = %.3f, 95%%: [%.3f, %.3f], χ²/dof %.1f/%d', \
  mu(i), fitval(i, 's_star'), (fitval(i, 'at_boundary') > 0.5 ? 0 : tand(fitval(i, 'theta_deg_lo95'))), \
  (fitval(i, 'at_boundary') > 0.5 ? fitval(i, 's_star_upper95') : tand(fitval(i, 'theta_deg_hi95'))), fitval(i, 'chi2'), fitval(i, 'dof'))
fittitle(i) = on_edge(i) ? edgetitle(i) : stztitle(i)
# The curve of friction i: solid for the STZ fit, dashed for the edge.
do for [i=1:n] { eval sprintf("set linetype %d lw 2 lc rgb '%s' dt %d", 20 + i, col(i), on_edge(i) ? 2 : 1) }
pred(i) = (has_file(tab('prediction', i)) ? tab('prediction', i) : '/dev/null')
do for [fmt in 'png pdf'] {
  if (fmt eq 'png') { set terminal pngcairo size 1000,700 font 'Sans,12' } else { set terminal pdfcairo size 6.5in,4.6in font 'Sans,9' }
  set output outstem.'.'.fmt
  set title "Beyond the paper: σ/p against γ̇/√T, fixed volume (circles, fitted) and pressure control (squares, predicted)"
  set xlabel 'γ̇/√T'
  set ylabel 'σ/p'
  set xrange [0:*]
  set key top left Left reverse
  plot for [i=1:n] tab('stz_shear', i) using 4:2:5:3 with xyerrorbars pt 6 ps 1.2 lc rgb col(i) title 'μ = '.mu(i).', fixed volume', \
       for [i=1:n] pred(i) using 5:3:6:4 with xyerrorbars pt 5 ps 1.1 lc rgb col(i) title 'μ = '.mu(i).', pressure control', \
       for [i=1:n] tab('curve', i) using 2:1 with lines lt 20 + i title fittitle(i)
}
