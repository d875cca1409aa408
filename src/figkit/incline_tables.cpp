#include "figkit/incline_tables.hpp"

#include <cmath>

#include "io/table.hpp"

namespace cdrheo::app {

void write_incline_profiles_table(const std::string& path, const InclineResult& r,
                                  const std::vector<std::string>& header_lines) {
  const auto& P = r.profiles.value;
  const auto& E = r.profiles.err;
  const auto& C = r.profiles.col;
  const double D = r.point.material.mean_diameter();
  std::vector<double> yD, in_bulk(P.y.size(), 0.0);
  for (double y : P.y) yD.push_back(y / D);
  for (int s : r.bulk_slabs) in_bulk[static_cast<std::size_t>(s)] = 1.0;
  io::write_table(path,
                  {"y_over_D", "nu", "nu_err", "ux", "ux_err", "T", "T_err", "gd", "gd_err", "gd_over_sqrtT",
                   "gd_over_sqrtT_err", "p", "p_err", "sigma", "sigma_err", "syy", "syy_err", "p_weight",
                   "sigma_weight", "sigma_over_p", "sigma_over_p_err", "T_over_p", "T_over_p_err", "N1", "N1_err",
                   "count", "in_bulk"},
                  {yD, P.nu, E.at("nu"), P.ux, E.at("ux"), P.T, E.at("T"), P.gd, E.at("gd"), C.at("gd_over_sqrtT"),
                   E.at("gd_over_sqrtT"), P.p, E.at("p"), P.sigma, E.at("sigma"), P.syy, E.at("syy"),
                   C.at("p_weight"), C.at("sigma_weight"), C.at("sigma_over_p"), E.at("sigma_over_p"),
                   C.at("T_over_p"), E.at("T_over_p"), P.N1, E.at("N1"), P.count, in_bulk},
                  header_lines);
}

void write_incline_series_table(const std::string& path, const InclineResult& r,
                                const std::vector<std::string>& header_lines) {
  const InclineSeries& S = r.series;
  const double tD = std::sqrt(r.point.material.mean_diameter() / r.point.incline.g);
  std::vector<double> t_over_tD;
  for (double t : S.t) t_over_tD.push_back(t / tD);
  io::write_table(path, {"t", "t_over_tD", "flow_rate", "ke", "sweeps_mean", "max_overlap", "averaging"},
                  {S.t, t_over_tD, S.flow_rate, S.ke, S.sweeps_mean, S.max_overlap, S.averaging}, header_lines);
}

}  // namespace cdrheo::app
