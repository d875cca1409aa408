#pragma once
// Random overlap-free packings at a target packing fraction, reached
// deterministically from the seed: random sequential insertion at a dilute
// packing fraction, then compression by growing the radii in small stages,
// each followed by Contact Dynamics projections (frictionless NLGS with
// dt = 1 and zero velocities) that remove the overlaps the growth created.
// A stage first tries cheap projections (loose, over-relaxed solves: each
// leaves a small overlap that the next one, relinearised, removes); only a
// stage they cannot relax is redone with tightly solved projections, which
// get further near jamming. A target neither can reach (about 0.84 for this
// polydispersity) is reported as an Error, never an endless loop.
#include <cstdint>

#include "core/grains.hpp"
#include "core/lees_edwards.hpp"
#include "core/material.hpp"

namespace cdrheo {

struct PackingOptions {
  double insert_fraction = 0.35;  // packing fraction of the random insertion
  double growth_step = 0.01;      // packing-fraction increment per stage (halved on failure)
  double min_growth_step = 1e-4;  // below this the packing is declared jammed
  int max_projections = 60;       // per stage and kind of projection
  double fast_tol = 1e-3;         // NLGS tolerance of the cheap projections ...
  double fast_relax = 1.5;        // ... and their over-relaxation
  double tight_tol = 1e-8;        // NLGS tolerance of the fallback projections (plain Gauss-Seidel)
  double overlap_tol = 1e-9;      // accepted overlap, in units of <D>
};

struct Packing {
  Grains grains;
  LeesEdwardsCell cell;
  int projections = 0;        // total projection iterations used
  long sweeps = 0;            // NLGS sweeps over all projections
  int tight_stages = 0;       // stages the cheap projections could not relax
};

Packing make_packing(std::size_t n, double nu, const Material& mat, std::uint64_t seed,
                     const PackingOptions& opt = {});

// Largest overlap (positive number, length units) over all pairs.
double max_overlap(const Grains& g, const LeesEdwardsCell& cell);

}  // namespace cdrheo
