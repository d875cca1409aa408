#pragma once
// Non-affine displacement D^2_min per grain (Falk & Langer 1998; paper
// Section V.B.2; docs/conventions.md), and the mirror x -> -x that turns a
// positive shear of a configuration into a negative shear of the original
// (the engine only shears with gamma_dot > 0).
//
// For a reference grain 0 and its neighbours n (centre distance below
// `cutoff` in the EARLIER configuration), d_n = r_n - r_0 is taken in each
// configuration with that configuration's LeesEdwardsCell::separation (each
// has its own image offset). The local affine map J (2x2, = 1 + gamma_dot_ij
// dt in the paper's notation) minimises
//     D^2 = sum_n |d_n(t) - J d_n(t - dt)|^2
// (least squares, Eigen); the minimum is D^2_min. The sum is the paper's
// (and Falk & Langer's) definition; D^2 / n_neighbours is returned beside it.
//
// Grains are matched between the two configurations by Grains::id, so a
// reordering of the later configuration does not matter.
#include <cstddef>
#include <vector>

#include "core/grains.hpp"
#include "core/lees_edwards.hpp"

namespace cdrheo::measure {

struct D2minResult {
  // Per grain, in the index order of the EARLIER configuration.
  std::vector<double> d2;             // sum_n |d_n(t) - J d_n(t-dt)|^2 (length^2); NaN if the fit is degenerate
  std::vector<double> d2_per_neighbour;  // d2 / neighbours
  std::vector<int> neighbours;        // grains within the cutoff at t - dt (the reference excluded)
  std::vector<double> jxx, jxy, jyx, jyy;  // the best local affine map J
};

// Throws cdrheo::Error if the configurations differ in size or ids, if an id
// is duplicated, or if the cutoff is not below L/2 (minimum image).
// A grain with fewer than 2 neighbours, or with neighbours on one line
// (rank-deficient fit), gets D^2 = NaN.
D2minResult d2min(const Grains& earlier, const LeesEdwardsCell& cell_earlier, const Grains& later,
                  const LeesEdwardsCell& cell_later, double cutoff);

// The mirror image x -> -x of a sheared configuration: positions
// x -> -x (wrapped back into [-L/2, L/2)), peculiar velocities v~_x -> -v~_x,
// angular velocities w~ -> -w~, image offset -> -offset (mod L). Shearing
// the mirror by +gamma is the mirror of shearing the original by -gamma;
// D^2_min is invariant under the reflection, so the maps of the two runs
// correspond grain by grain (by id). Applying it twice gives back the
// configuration up to round-off of the offset (L - (L - offset)).
void mirror_x(Grains& g, LeesEdwardsCell& cell);

}  // namespace cdrheo::measure
