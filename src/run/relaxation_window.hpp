#pragma once
// The steady window of a shear point measured in its own relaxation time.
//
// The slowest fluctuation of a sheared cell at fixed volume is that of its
// whole kinetic energy: heating by the shear work against loss in inelastic
// contacts. Its time scale, as a strain, is s_E = rho <T> / <sigma> with rho
// = 4 nu / pi the mass per area (T = <|v~|^2>, so s_E is twice the strain over
// which the shear work supplies the fluctuation kinetic energy). T, p and
// sigma all follow this mode (p and sigma through T) while sigma/p and T/p
// do not, and its correlation decays over 1.4-3 s_E (docs/errors.md). s_E is
// about 0.6 at nu = 0.6 and 0.05 near jamming, so a window fixed in strain is
// too short for the dilute points and needlessly long for the dense ones:
// the start (the approach to the plateau from the packing at rest) and the
// length of the window are set in units of s_E instead.
#include <string>

#include "run/shear_point.hpp"
#include "run/shear_series.hpp"

namespace cdrheo::app {

// s_E over the series rows with strain in [lo, hi] (cdrheo::Error if none, or
// if the mean shear stress is not positive).
double energy_relaxation_strain(const ShearSeries& s, double nu, double lo, double hi);

struct ShearWindow {
  double from = 0, to = 0;  // the steady window [from, to], strain
  bool short_of_target = false;  // max_strain reached before the window held its relaxation strains
  bool operator==(const ShearWindow&) const = default;
};

// Whether pt sets its window in relaxation strains (either count > 0).
bool relaxation_window_on(const ShearPoint& pt);

// The run length and window pt asks for, for the inputs line of figures:
// "strain=4 window=[1,4]", or with relaxation strains
// "strain=4..100 window=[max(1,20 s_E), +100 s_E]".
std::string window_text(const ShearPoint& pt);

// The window pt asks for once the run has reached now.to, from the rows in
// `now`: start no earlier than pt.transient_relaxations s_E (nor than the
// current start: the start only moves forward), end no earlier than
// pt.window_relaxations s_E after it; a longer run goes at least 25% beyond
// now.to (fewer, larger extensions), ends on a whole series row, and never
// past pt.max_strain, where the start is pulled back to the run's second
// half if needed (never before now.from) and the window marked short.
// Returns now when the window is long enough.
ShearWindow next_window(const ShearPoint& pt, const ShearSeries& s, const ShearWindow& now);

}  // namespace cdrheo::app
