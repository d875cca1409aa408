#pragma once
// The schemas (io/record.hpp) of the pieces of a run's state that both
// checkpoints and stored points hold: grains, the shear series,
// configurations. Each is walked by the writer and by the reader of every
// record that holds it.
#include <string>
#include <vector>

#include "io/record.hpp"
#include "run/shear_point.hpp"

namespace cdrheo::app {

// After a reader has walked grain_fields: the arrays must agree in length
// (else Error naming the file and the group); mass and inertia follow from r.
void finish_read_grains(Grains& g, const std::string& file, const std::string& group);

// Positions, velocities, radii and ids, one dataset each; mass and inertia
// are recomputed from the radii on read (set_mass_and_inertia).
template <class A, class G>
void grain_fields(A&& a, G& g) {
  a.field("x", g.x, "length");
  a.field("y", g.y, "length");
  a.field("vx", g.vx, "length/time, peculiar");
  a.field("vy", g.vy, "length/time, peculiar");
  a.field("w", g.w, "1/time, about -gamma_dot/2");
  a.field("r", g.r, "length");
  a.field("id", g.id);
  if constexpr (io::is_reader<A>) finish_read_grains(g, a.file(), a.root());
}

// One dataset per column, named by ShearSeries::names().
template <class A, class S>
void series_fields(A&& a, S& s) {
  const auto names = s.names();
  const auto cols = s.columns();
  for (std::size_t k = 0; k < names.size(); ++k) a.field(names[k], *cols[k]);
}

// A configuration: its strain, the cell (side and image offset), the grains.
template <class A, class S>
void snapshot_fields(A&& a, S& sn) {
  double L = sn.cell.L(), offset = sn.cell.offset();
  a.field("strain", sn.strain);
  a.field("L", L);
  a.field("offset", offset);
  grain_fields(a, sn.grains);
  if constexpr (io::is_reader<A>) {
    sn.cell = LeesEdwardsCell(L);
    sn.cell.set_offset(offset);
  }
}

// <group>@count configurations in <group>/0, <group>/1, ...
template <class A, class V>
void snapshot_list_fields(A&& a, const std::string& group, V& snaps) {
  a.list(group, snaps, [](auto&& s, auto& sn) { snapshot_fields(s, sn); });
}

}  // namespace cdrheo::app
