#pragma once
// Candidate contacts: all pairs whose gap is below a skin, found with an
// image-aware cell list and kept until grains have moved far enough that a
// new pair could have come within contact (the Verlet criterion below).
#include <cstdint>
#include <vector>

#include "core/grains.hpp"
#include "core/lees_edwards.hpp"

namespace cdrheo {

class VerletList {
 public:
  // skin: the largest gap kept in the list (length units).
  explicit VerletList(double skin = 0.1) : skin_(skin) {}

  double skin() const { return skin_; }
  // Pairs (i < j), sorted by i then j, as 64-bit keys i << 32 | j.
  const std::vector<std::uint64_t>& pairs() const { return pairs_; }
  long builds() const { return builds_; }

  // Rebuilds the list from the current positions.
  void build(const Grains& g, const LeesEdwardsCell& cell);

  // Records the motion of one step: peculiar displacements dt*v~ and the
  // strain increment (the affine motion moves a pair apart by at most
  // strain * |dy| <= strain * cutoff).
  void note_step(const Grains& g, double dt, double strain_increment);
  bool needs_rebuild() const;

  // Everything that decides the next rebuild, for checkpoints.
  struct State {
    double cutoff = 0;
    std::vector<std::uint64_t> pairs;
    std::vector<double> ux, uy;
    double max_disp2 = 0, strain_since_build = 0;
    long builds = 0;
  };
  State state() const { return {cutoff_, pairs_, ux_, uy_, max_disp2_, strain_since_build_, builds_}; }
  void restore(State s) {
    cutoff_ = s.cutoff;
    pairs_ = std::move(s.pairs);
    ux_ = std::move(s.ux);
    uy_ = std::move(s.uy);
    max_disp2_ = s.max_disp2;
    strain_since_build_ = s.strain_since_build;
    builds_ = s.builds;
  }

 private:
  double skin_;
  double cutoff_ = 0.0;  // largest centre distance of a listed pair: 2 r_max + skin
  std::vector<std::uint64_t> pairs_;
  std::vector<double> ux_, uy_;  // peculiar displacement since the last build
  double max_disp2_ = 0.0;
  double strain_since_build_ = 0.0;
  long builds_ = 0;
};

}  // namespace cdrheo
