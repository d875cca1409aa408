#include "contact/natural_map_error.hpp"

#include <algorithm>
#include <cmath>

#include "base/error.hpp"

namespace cdrheo {

double natural_map_error(ContactVectors r, ContactVectors u, ContactVectors q, double mu) {
  const std::size_t nc = r.n.size();
  for (const auto* v : {&r.t, &u.n, &u.t, &q.n, &q.t})
    if (v->size() != nc) throw Error("natural_map_error: vectors of different lengths");
  double err = 0, nr = 0, nu = 0, nq = 0;
  for (std::size_t k = 0; k < nc; ++k) {
    const double rn = r.n[k], rt = r.t[k], un = u.n[k], ut = u.t[k];
    // z = r - (u + mu |u_t| e_n), then its projection on the cone |z_t| <= mu z_n.
    double zn = rn - un - mu * std::abs(ut), zt = rt - ut;
    const double azt = std::abs(zt);
    if (mu * azt <= -zn) {  // in the polar cone: projects to the apex
      zn = 0;
      zt = 0;
    } else if (azt > mu * zn) {  // outside the cone: onto its boundary
      zn = (mu * azt + zn) / (mu * mu + 1);
      zt = mu * zn * (zt > 0 ? 1 : (zt < 0 ? -1 : 0));
    }
    err += (rn - zn) * (rn - zn) + (rt - zt) * (rt - zt);
    nr += rn * rn + rt * rt;
    nu += un * un + ut * ut;
    nq += q.n[k] * q.n[k] + q.t[k] * q.t[k];
  }
  const double scale = std::max({std::sqrt(nr), std::sqrt(nu), std::sqrt(nq)});
  return scale > 0 ? std::sqrt(err) / scale : std::sqrt(err);
}

}  // namespace cdrheo
