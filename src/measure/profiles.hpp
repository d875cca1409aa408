#pragma once
// Height profiles of a flow periodic in x (the incline), in horizontal slabs
// [y0 + s h, y0 + (s+1) h), s = 0 .. n-1 (docs/conventions.md).
//
// What a slab collects per sample, and why:
//  - packing fraction: the exact area of every disk inside the slab (circle
//    strip = difference of two circular-segment areas), fixed grains included
//    (they are material too);
//  - velocity and temperature, over the mobile grains whose centre is in
//    the slab (averages over grains, as in the shear code). The local mean is
//    a straight line fitted in the slab by least squares in (y - slab centre),
//    so the velocity gradient across one slab does not pass for temperature
//    (it would add (gd h)^2 / 12); T = var_x + var_y + (var_Rw)/2 of the
//    residuals: the shear code's <v^2> - <v>^2 + (1/2)(<R^2 w^2> - <R w>^2)
//    about the local mean;
//  - stress (compression positive, Irving-Kirkwood with the slab as the
//    averaging window): kinetic part sum m v~ (x) v~ over the grains whose
//    centre is in the slab, v~ the residual about the mass-weighted local
//    line; contact part l (x) P / dt of every contact, shared among the slabs
//    its branch vector crosses in proportion to the length inside each (a
//    horizontal branch vector goes whole to the slab holding it). With that
//    sharing the slab stress is exactly the slab average of the stress on
//    horizontal planes, whose yy and xy parts a steady flow fixes to the
//    weight above: Sigma_yy = g cos(theta) M(y), -Sigma_xy = g sin(theta) M(y)
//    (M the mass per unit length above). Assigning each contact to its
//    midpoint would smear the stress over a diameter and break this
//    identity near the base and the surface;
//  - the weight check: the plane identity treats grains as point masses at
//    their centres, so the comparable weight is the slab average of the mass
//    above a plane, sum_i m_i clamp((y_i - y_lo)/h, 0, 1) / Lx.
// Sums are plain doubles, kept per block by the caller (block averages).
#include <cstddef>
#include <vector>

#include "contact/contact_set.hpp"
#include "core/grains.hpp"

namespace cdrheo::measure {

// Area of the disk (centre height yc, radius r) below the line y.
double disk_area_below(double yc, double r, double y);
// Area of the disk between the lines y0 <= y1.
double disk_area_between(double yc, double r, double y0, double y1);

struct SlabGrid {
  double y0 = 0.0;  // bottom of slab 0
  double h = 1.4;   // slab height
  int n = 1;        // number of slabs
  double centre(int s) const { return y0 + (s + 0.5) * h; }
  // Slab holding y, or -1 / n outside.
  int slab_of(double y) const;
};

// Sums over samples for one slab. d = y - slab centre.
struct SlabSums {
  double area = 0;                   // disk area inside the slab
  // grain-count weighted, mobile grains with centre in the slab
  double c = 0, cd = 0, cdd = 0;     // sum 1, sum d, sum d^2
  double q[3] = {0, 0, 0};           // sum vx, vy, R w
  double qd[3] = {0, 0, 0};          // sum q d
  double qq[3] = {0, 0, 0};          // sum q^2
  // mass weighted
  double m = 0, md = 0, mdd = 0;
  double mv[2] = {0, 0};             // sum m vx, m vy
  double mvd[2] = {0, 0};            // sum m v d
  double mvv[3] = {0, 0, 0};         // sum m vx vx, m vx vy, m vy vy
  double con[4] = {0, 0, 0, 0};      // sum share * l (x) P / dt: xx, xy, yx, yy
  double weight = 0;                 // sum over mobile grains m clamp((y - y_lo)/h, 0, 1)
  SlabSums& operator+=(const SlabSums& o);
};

struct ProfileSums {
  SlabGrid grid;
  double Lx = 1;
  long samples = 0;
  std::vector<SlabSums> slab;
  ProfileSums() = default;
  ProfileSums(const SlabGrid& g, double Lx);
  ProfileSums& operator+=(const ProfileSums& o);  // same grid required
  void clear();
};

// Adds one sample: positions at the start of a step, the step's impulses
// (with their branch vectors from those positions) and the velocities the
// grains move with. Fixed grains (inv_m == 0) count for the area only.
void accumulate_profiles(ProfileSums& s, const Grains& g, const ContactSet& c, double dt, bool rotation);

struct Profiles {
  std::vector<double> y;        // slab centres
  std::vector<double> nu;       // packing fraction
  std::vector<double> count;    // mean number of mobile centres in the slab
  std::vector<double> ux;       // local mean velocity at the slab centre
  std::vector<double> T;        // granular temperature
  std::vector<double> gd;       // du_x/dy, centred differences (one-sided at the ends)
  std::vector<double> sxx, sxy, syx, syy;   // total stress components
  std::vector<double> sxx_kin, syy_kin, sxy_kin;  // kinetic parts
  std::vector<double> p, sigma, N1;         // (xx+yy)/2, -(xy+yx)/2, (xx-yy)/(2p)
  std::vector<double> M;        // slab-averaged mass above per unit length
};

// Profiles from the sums. Slabs with fewer than two grain samples give NaN
// velocity, temperature and ratios.
Profiles compute_profiles(const ProfileSums& s);

// Profiles of a run summed in equal blocks (consecutive time windows, in
// order): linear quantities (nu, u_x, contact stress, weight) from the sum
// of the blocks; the fluctuations (T and the kinetic stress) about the local
// mean line of each slab, that mean allowed to drift linearly in time over
// the run: within-block fluctuations about each block's own line, plus the
// scatter of the block means about their linear trend in time. A layer that
// still speeds up by a few % over the window (allowed: accel_tol) would
// otherwise pass its drift for temperature (+10% in the bulk of the quick
// preset when Q drifted by 20%), while fluctuations of the local mean that
// come and go - counted by the shear cell's T, which is about the imposed
// profile - stay in. Slabs of a block with fewer than two grain samples
// count for the kinetic stress with zero and are left out of T.
Profiles combine_blocks(const std::vector<ProfileSums>& blocks, const std::vector<Profiles>& block_profiles);

}  // namespace cdrheo::measure
