#pragma once
// Thin adapter that lets the NLGS solve an arbitrary 2D disk contact problem
// (io::Fc2dProblem, the Siconos peer's format) without any change to it.
// Disks become grains carrying their free velocities; every fixed wall is one
// extra grain with zero inverse mass, zero inverse inertia and zero radius (so
// no rotation term); contacts keep the problem's order and frames, with no
// bias. Then the contact velocity the NLGS sees, u = H v, equals the
// problem's u = W r + q at every moment (v = v_free + M^-1 H^T r).
#include <vector>

#include "contact/contact_set.hpp"
#include "core/grains.hpp"
#include "fc2d/fc2d_problem.hpp"

namespace cdrheo {

struct Fc2dSystem {
  Grains grains;        // bodies first (same indices), then one wall grain
  ContactSet contacts;  // same order as the problem; impulses zero
  bool friction = false;
};

// Throws cdrheo::Error if a contact frame is not (n, t = (-n_y, n_x)) with |n| = 1.
Fc2dSystem make_fc2d_system(const io::Fc2dProblem& p, bool friction);

// u_n, u_t of every contact from the grains' current velocities.
void contact_velocities(const Fc2dSystem& s, std::vector<double>& un, std::vector<double>& ut);

// Restores the free velocities and zero impulses (a cold start, as Siconos').
void reset_fc2d_system(Fc2dSystem& s, const io::Fc2dProblem& p);

}  // namespace cdrheo
