#pragma once
// Random overlap-free packings at a target packing fraction, reached
// deterministically from the seed: random sequential insertion at a dilute
// packing fraction, then compression by growing the radii in small stages,
// each followed by Contact Dynamics projections (frictionless NLGS with
// dt = 1 and zero velocities) that remove the overlaps the growth created.
// A target the projections cannot reach (near jamming, about 0.84 for this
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
  int max_projections = 60;       // per stage
  double overlap_tol = 1e-9;      // accepted overlap, in units of <D>
};

struct Packing {
  Grains grains;
  LeesEdwardsCell cell;
  int projections = 0;  // total projection iterations used
};

Packing make_packing(std::size_t n, double nu, const Material& mat, std::uint64_t seed,
                     const PackingOptions& opt = {});

// Largest overlap (positive number, length units) over all pairs.
double max_overlap(const Grains& g, const LeesEdwardsCell& cell);

}  // namespace cdrheo
