#include "figkit/pair_correlation_output.hpp"

#include <cstdint>
#include <vector>

#include "io/table.hpp"

namespace cdrheo::app {

void write_pair_correlation_tables(const FigureOutput& out, const ShearPointResult& r, const PointPairCorrelation& a) {
  const auto hdr = out.header_lines();
  const measure::PairCorrelation& pc = a.pooled;
  const auto& f = a.features;
  io::write_table(out.file("g.dat"), {"d", "g", "g_err", "counts", "expected"},
                  {pc.d(), pc.g(), pc.g_error(), pc.counts(), pc.expected()}, hdr);
  io::write_table(out.file("g_coarse.dat"), {"d", "g"}, {a.coarse_d, a.coarse_g}, hdr);
  io::write_table(out.file("features.dat"),
                  {"nu", "mu", "N", "snapshots", "contact_peak", "contact_peak_d", "contact_peak_err",
                   "max_dev_beyond3", "max_dev_beyond3_d", "max_err_beyond3", "coarse_max_dev_beyond3",
                   "coarse_err_beyond3", "bin"},
                  {{r.point.nu}, {r.point.shear.mu}, {static_cast<double>(r.point.n)}, {static_cast<double>(a.snapshots)},
                   {f.contact_peak}, {f.contact_peak_d}, {f.contact_peak_err}, {f.max_dev_beyond},
                   {f.max_dev_beyond_d}, {f.max_err_beyond}, {a.coarse.max_dev_beyond}, {a.coarse.max_err_beyond},
                   {pc.bin()}},
                  hdr);
}

void write_pair_correlation_h5(io::H5Writer& h5, const std::string& group, const ShearPointResult& r,
                               const PointPairCorrelation& a) {
  const measure::PairCorrelation& pc = a.pooled;
  const auto& f = a.features;
  const std::string& G = group;
  h5.dataset(G + "/d", pc.d(), "|r_ij| / (R_i + R_j), bin centres");
  h5.dataset(G + "/g", pc.g(), "dimensionless, 1 for an ideal gas of the same radii");
  h5.dataset(G + "/g_err", pc.g_error(), "counting (Poisson) error sqrt(count) / expected");
  h5.dataset(G + "/counts", pc.counts(), "pairs i<j per bin, summed over the snapshots");
  h5.dataset(G + "/expected", pc.expected(), "ideal-gas expectation pi((d+h)^2-d^2) S / A, summed over the snapshots");
  h5.attr(G, "normalisation",
          std::string("E_k = pi ((d_k+h)^2 - d_k^2) / A * sum_{i<j} (R_i+R_j)^2 per snapshot; g = counts / E"));
  h5.attr(G, "bin", pc.bin());
  h5.attr(G, "d_max", pc.d_max());
  h5.attr(G, "snapshots", static_cast<std::int64_t>(a.snapshots));
  h5.attr(G, "nu", r.point.nu);
  h5.attr(G, "mu", r.point.shear.mu);
  h5.attr(G, "N", static_cast<std::int64_t>(r.point.n));
  h5.attr(G, "contact_peak", f.contact_peak);
  h5.attr(G, "contact_peak_d", f.contact_peak_d);
  h5.attr(G, "contact_peak_err", f.contact_peak_err);
  h5.attr(G, "contact_peak_snapshot_sd", a.peak_sd);
  h5.attr(G, "max_dev_beyond3", f.max_dev_beyond);
  h5.attr(G, "max_dev_beyond3_d", f.max_dev_beyond_d);
  h5.attr(G, "max_err_beyond3", f.max_err_beyond);
  h5.attr(G, "snapshot_noise_over_poisson_beyond3", a.noise_ratio);
  const std::string C = G + "_coarse";
  h5.dataset(C + "/d", a.coarse_d, "bin centres, 10 bins pooled");
  h5.dataset(C + "/g", a.coarse_g, "dimensionless");
  h5.attr(C, "max_dev_beyond3", a.coarse.max_dev_beyond);
  h5.attr(C, "max_err_beyond3", a.coarse.max_err_beyond);
}

}  // namespace cdrheo::app
