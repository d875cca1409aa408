#include "analysis/steady_series.hpp"

#include "measure/block_average.hpp"

namespace cdrheo::app {

const std::vector<std::string>& calibrated_shear_quantities() {
  static const std::vector<std::string> q = {"p_over_gd2", "sigma_over_gd2", "T_over_gd2", "sigma_over_p",
                                             "gd_over_sqrtT", "T_over_p", "N1", "alpha"};
  return q;
}

const std::vector<std::string>& calibrated_pressure_quantities() {
  static const std::vector<std::string> q = [] {
    std::vector<std::string> v = calibrated_shear_quantities();
    v.push_back("nu");
    return v;
  }();
  return q;
}

const std::vector<std::string>& calibrated_incline_quantities() {
  static const std::vector<std::string> q = {"nu", "sigma_over_p", "gd_over_sqrtT", "T_over_p"};
  return q;
}

std::map<std::string, std::vector<double>> shear_steady_series(const ShearPointResult& r) {
  const ShearPoint& pt = r.point;
  const ShearSeries& s = r.series;
  const ShearInvariants v = shear_invariants(pt, s);
  auto window = [&](const std::vector<double>& x) { return measure::slice_by(s.strain, x, r.window_from, r.window_to); };
  std::map<std::string, std::vector<double>> out = {
      {"p_over_gd2", window(v.p_gd2)},       {"sigma_over_gd2", window(v.s_gd2)},
      {"T_over_gd2", window(v.T_gd2)},       {"sigma_over_p", window(v.s_p)},
      {"gd_over_sqrtT", window(v.gd_sqrtT)}, {"T_over_p", window(v.T_p)},
      {"N1", window(s.n1)},                  {"alpha", window(r.alpha)}};
  if (pressure_controlled(pt.shear)) out["nu"] = window(s.nu);
  return out;
}

std::map<std::string, std::vector<double>> incline_bulk_series(const InclineResult& r) {
  std::map<std::string, std::vector<double>> out;
  for (const auto& q : calibrated_incline_quantities())
    if (const auto it = r.bulk_blocks.find(q); it != r.bulk_blocks.end()) out[q] = it->second;
  return out;
}

}  // namespace cdrheo::app
