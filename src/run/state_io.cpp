#include "run/state_io.hpp"

#include "base/error.hpp"

namespace cdrheo::app {

void write_grains(io::H5Writer& h5, const std::string& group, const Grains& g) {
  h5.dataset(group + "/x", g.x, "length");
  h5.dataset(group + "/y", g.y, "length");
  h5.dataset(group + "/vx", g.vx, "length/time, peculiar");
  h5.dataset(group + "/vy", g.vy, "length/time, peculiar");
  h5.dataset(group + "/w", g.w, "1/time, about -gamma_dot/2");
  h5.dataset(group + "/r", g.r, "length");
  h5.dataset(group + "/id", std::vector<std::int64_t>(g.id.begin(), g.id.end()));
}

Grains read_grains(const io::H5Reader& h5, const std::string& group) {
  Grains g;
  g.resize(h5.read_doubles(group + "/r").size());
  g.x = h5.read_doubles(group + "/x");
  g.y = h5.read_doubles(group + "/y");
  g.vx = h5.read_doubles(group + "/vx");
  g.vy = h5.read_doubles(group + "/vy");
  g.w = h5.read_doubles(group + "/w");
  g.r = h5.read_doubles(group + "/r");
  const auto id = h5.read_ints(group + "/id");
  const std::size_t n = g.r.size();
  if (g.x.size() != n || g.y.size() != n || g.vx.size() != n || g.vy.size() != n || g.w.size() != n || id.size() != n)
    throw Error("'" + h5.path() + "': grain arrays under " + group + " differ in length");
  for (std::size_t k = 0; k < n; ++k) g.id[k] = static_cast<std::uint32_t>(id[k]);
  set_mass_and_inertia(g);
  return g;
}

void write_series(io::H5Writer& h5, const std::string& group, const ShearSeries& s) {
  const auto names = s.names();
  const auto cols = s.columns();
  for (std::size_t k = 0; k < names.size(); ++k) h5.dataset(group + "/" + names[k], *cols[k]);
}

ShearSeries read_series(const io::H5Reader& h5, const std::string& group) {
  ShearSeries s;
  const auto names = s.names();
  auto cols = s.columns();
  for (std::size_t k = 0; k < names.size(); ++k) *cols[k] = h5.read_doubles(group + "/" + names[k]);
  return s;
}

void write_snapshots(io::H5Writer& h5, const std::string& group, const std::vector<Snapshot>& snaps) {
  h5.attr(group, "count", static_cast<std::int64_t>(snaps.size()));
  for (std::size_t k = 0; k < snaps.size(); ++k) {
    const std::string g = group + "/" + std::to_string(k);
    h5.attr(g, "strain", snaps[k].strain);
    h5.attr(g, "L", snaps[k].cell.L());
    h5.attr(g, "offset", snaps[k].cell.offset());
    write_grains(h5, g, snaps[k].grains);
  }
}

std::vector<Snapshot> read_snapshots(const io::H5Reader& h5, const std::string& group) {
  std::vector<Snapshot> out;
  const auto count = h5.attr_int(group, "count");
  for (std::int64_t k = 0; k < count; ++k) {
    const std::string g = group + "/" + std::to_string(k);
    Snapshot sn;
    sn.strain = h5.attr_double(g, "strain");
    sn.cell = LeesEdwardsCell(h5.attr_double(g, "L"));
    sn.cell.set_offset(h5.attr_double(g, "offset"));
    sn.grains = read_grains(h5, g);
    out.push_back(std::move(sn));
  }
  return out;
}

void finish_read_grains(Grains& g, const std::string& file, const std::string& group) {
  const std::size_t n = g.r.size();
  if (g.x.size() != n || g.y.size() != n || g.vx.size() != n || g.vy.size() != n || g.w.size() != n ||
      g.id.size() != n)
    throw Error("'" + file + "': grain arrays under " + group + " differ in length");
  for (auto* v : {&g.m, &g.inv_m, &g.inv_I}) v->assign(n, 0.0);
  set_mass_and_inertia(g);
}

}  // namespace cdrheo::app
