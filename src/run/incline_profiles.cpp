#include "run/incline_profiles.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "base/error.hpp"
#include "base/format.hpp"
#include "measure/block_average.hpp"
#include "measure/statistics.hpp"

namespace cdrheo::app {

namespace {

// Derived per-slab columns of one set of profiles.
std::map<std::string, std::vector<double>> derived(const measure::Profiles& P, double gx, double gy) {
  std::map<std::string, std::vector<double>> c;
  const std::size_t n = P.y.size();
  for (const char* k : {"gd_over_sqrtT", "T_over_p", "sigma_over_p", "sigma_over_syy", "p_weight", "sigma_weight",
                        "syy_over_weight", "sigma_over_weight", "p_over_weight"})
    c[k].resize(n);
  for (std::size_t s = 0; s < n; ++s) {
    const double pw = -gy * P.M[s], sw = gx * P.M[s];
    c["gd_over_sqrtT"][s] = P.gd[s] / std::sqrt(P.T[s]);
    c["T_over_p"][s] = P.T[s] / P.p[s];
    c["sigma_over_p"][s] = P.sigma[s] / P.p[s];
    c["sigma_over_syy"][s] = P.sigma[s] / P.syy[s];
    c["p_weight"][s] = pw;
    c["sigma_weight"][s] = sw;
    c["syy_over_weight"][s] = P.syy[s] / pw;
    c["sigma_over_weight"][s] = sw != 0 ? P.sigma[s] / sw : std::numeric_limits<double>::quiet_NaN();
    c["p_over_weight"][s] = P.p[s] / pw;
  }
  return c;
}

const std::vector<double>& column(const measure::Profiles& P, const std::map<std::string, std::vector<double>>& d,
                                  const std::string& name) {
  if (name == "nu") return P.nu;
  if (name == "ux") return P.ux;
  if (name == "T") return P.T;
  if (name == "gd") return P.gd;
  if (name == "p") return P.p;
  if (name == "sigma") return P.sigma;
  if (name == "syy") return P.syy;
  if (name == "sxx") return P.sxx;
  if (name == "N1") return P.N1;
  if (name == "M") return P.M;
  if (name == "count") return P.count;
  return d.at(name);
}

const std::vector<std::string> kErrColumns = {"nu", "ux", "T", "gd", "p", "sigma", "syy", "sxx", "N1",
                                              "gd_over_sqrtT", "T_over_p", "sigma_over_p", "sigma_over_syy",
                                              "syy_over_weight", "sigma_over_weight", "p_over_weight"};
// Bulk invariants: the slab values averaged over the bulk slabs, per block.
const std::vector<std::string> kBulkColumns = {"nu", "T_over_p", "sigma_over_p", "sigma_over_syy", "gd_over_sqrtT",
                                               "N1", "syy_over_weight", "sigma_over_weight", "p_over_weight"};

// Free surface: the height where the packing fraction falls to half of
// nu_ref, searched down from the top, linear between slab centres.
double surface_at(const measure::Profiles& P, double nu_ref) {
  const int n = static_cast<int>(P.y.size());
  for (int s = n - 1; s > 0; --s) {
    if (P.nu[s - 1] >= 0.5 * nu_ref && P.nu[s] < 0.5 * nu_ref) {
      const double f = (P.nu[s - 1] - 0.5 * nu_ref) / (P.nu[s - 1] - P.nu[s]);
      return P.y[s - 1] + f * (P.y[s] - P.y[s - 1]);
    }
    if (P.nu[s] >= 0.5 * nu_ref) return P.y[s];
  }
  return P.y.empty() ? 0.0 : P.y[0];
}

// Block-averaging error of every error column at every slab, from the
// blocks' own profiles (NaN where a block has no value).
std::map<std::string, std::vector<double>> slab_errors(const std::vector<measure::Profiles>& bp,
                                                       const std::vector<std::map<std::string, std::vector<double>>>& bd,
                                                       int slabs) {
  std::map<std::string, std::vector<double>> err;
  for (const auto& name : kErrColumns) {
    std::vector<double> e(static_cast<std::size_t>(slabs));
    for (int s = 0; s < slabs; ++s) {
      std::vector<double> x;
      for (std::size_t b = 0; b < bp.size(); ++b) x.push_back(column(bp[b], bd[b], name)[s]);
      const bool finite = std::all_of(x.begin(), x.end(), [](double v) { return std::isfinite(v); });
      e[s] = finite ? measure::block_average(x).error : std::numeric_limits<double>::quiet_NaN();
    }
    err[name] = e;
  }
  return err;
}

// Surface and bulk slabs, iterated on the bulk packing fraction (the surface
// is where nu falls to half of it).
void find_bulk(const measure::Profiles& P, const InclinePoint& pt, const std::string& where, InclineResult& r) {
  const double D = pt.material.mean_diameter();
  const int n = static_cast<int>(P.y.size());
  double nu_ref = pt.pile.nu_fill;
  for (int it = 0; it < 3; ++it) {
    r.y_surface = surface_at(P, nu_ref);
    r.bulk_lo = pt.bulk_margin_D * D;
    r.bulk_hi = r.y_surface - pt.bulk_margin_D * D;
    r.bulk_slabs.clear();
    for (int s = 0; s < n; ++s)
      if (P.y[s] >= r.bulk_lo && P.y[s] <= r.bulk_hi) r.bulk_slabs.push_back(s);
    if (r.bulk_slabs.size() < 2)
      throw Error(where + ": the flowing layer is " + fmt("%.3g", r.y_surface / D) +
                  " <D> thick, too thin for a bulk " + fmt("%g", pt.bulk_margin_D) +
                  " <D> away from both the base and the surface (raise H or lower the bulk margin)");
    std::vector<double> nus;
    for (int s : r.bulk_slabs) nus.push_back(P.nu[s]);
    nu_ref = measure::mean(nus);
  }
}

// T linear in the bulk: least-squares line and rms residual / mean.
void fit_bulk_temperature(const measure::Profiles& P, InclineResult& r) {
  double sy = 0, st = 0, syy = 0, syt = 0;
  const double nb = static_cast<double>(r.bulk_slabs.size());
  for (int s : r.bulk_slabs) {
    sy += P.y[s];
    st += P.T[s];
    syy += P.y[s] * P.y[s];
    syt += P.y[s] * P.T[s];
  }
  r.T_slope = (syt - sy * st / nb) / (syy - sy * sy / nb);
  r.T_intercept = (st - r.T_slope * sy) / nb;
  double rss = 0;
  for (int s : r.bulk_slabs) {
    const double e = P.T[s] - (r.T_intercept + r.T_slope * P.y[s]);
    rss += e * e;
  }
  r.T_fit_rms = std::sqrt(rss / nb) / (st / nb);
}

}  // namespace

void reduce_profiles(const std::vector<measure::ProfileSums>& blocks, double gx, double gy, const InclinePoint& pt,
                     const std::string& where, InclineResult& r) {
  // Profiles: per block, and combined (fluctuations about each block's own
  // local mean, see measure::combine_blocks).
  ProfileTable& T = r.profiles;
  std::vector<measure::Profiles> bp;
  std::vector<std::map<std::string, std::vector<double>>> bd;
  for (const auto& b : blocks) {
    bp.push_back(measure::compute_profiles(b));
    bd.push_back(derived(bp.back(), gx, gy));
  }
  T.value = measure::combine_blocks(blocks, bp);
  T.col = derived(T.value, gx, gy);
  const int slabs = static_cast<int>(T.value.y.size());
  T.err = slab_errors(bp, bd, slabs);
  find_bulk(T.value, pt, where, r);
  // Bulk values: the combined profile's values averaged over the bulk slabs
  // (ratios of whole-window means: a ratio of noisy block values such as
  // gd_b / sqrt(T_b) would be biased by the noise); the standard error from
  // block averaging of the same bulk average taken block by block.
  auto bulk_mean = [&](const std::vector<double>& c) {
    double s = 0;
    for (int k : r.bulk_slabs) s += c[k];
    return s / static_cast<double>(r.bulk_slabs.size());
  };
  for (const auto& name : kBulkColumns) {
    std::vector<double> x;
    for (std::size_t b = 0; b < bp.size(); ++b) x.push_back(bulk_mean(column(bp[b], bd[b], name)));
    measure::MeanError me = measure::block_average(x);
    me.mean = bulk_mean(column(T.value, T.col, name));
    r.bulk[name] = me;
    r.bulk_blocks[name] = std::move(x);
  }
  fit_bulk_temperature(T.value, r);
  double gd_max = 0;
  for (int s = 0; s < slabs; ++s)
    if (T.value.count[s] > 1 && std::isfinite(T.value.gd[s])) gd_max = std::max(gd_max, std::abs(T.value.gd[s]));
  r.max_shear_step = pt.incline.dt * gd_max;
}

}  // namespace cdrheo::app
