#include "study/presets.hpp"

#include "cli/number_list.hpp"

namespace cdrheo::app {

namespace {

// The figure's frictions with a non-empty list (densities or angles).
std::vector<FrictionPoints> points_of(const Study& s, const std::string& figure,
                                      std::vector<double> StudyFriction::*values) {
  std::vector<FrictionPoints> out;
  for (const StudyFriction* f : s.frictions_for(figure))
    if (!(f->*values).empty()) out.push_back({f->mu, f->*values});
  return out;
}

}  // namespace

// ---- Simple shear ------------------------------------------------------------

void apply_shear_numerics(const Study& s, ShearParams& shear) {
  shear.dstrain = s.shear.dstrain;
  shear.tol = s.shear.tol;
  shear.relax = s.shear.relax;
  shear.anderson = s.shear.anderson;
  shear.anderson_period = s.shear.anderson_period;
  shear.max_sweeps = s.shear.max_sweeps;
  shear.skin = s.shear.skin;
}

void apply_shear_preset(const Study& s, ShearPoint& pt) {
  apply_shear_numerics(s, pt.shear);
  pt.material = s.material;
  pt.n = s.single.n;
  pt.nu = s.single.nu;
  pt.shear.mu = s.single.mu;
  pt.strain = s.single.strain;
  pt.avg_from = s.single.avg_from;
}

void apply_sweep_preset(const Study& s, SweepSettings& sw, const std::string& figure) {
  apply_shear_numerics(s, sw.base.shear);
  sw.base.material = s.material;
  sw.base.energy = false;  // the sweeps need stresses and T, not the energy ledger
  sw.base.n = s.density.n;
  sw.base.strain = s.density.strain;
  sw.base.avg_from = s.density.avg_from;
  sw.base.transient_relaxations = s.density.transient_relaxations;
  sw.base.window_relaxations = s.density.window_relaxations;
  sw.base.max_strain = s.density.max_strain;
  sw.base.sample_every = s.density.sample_every;
  sw.base.snapshots = s.density.snapshots;
  sw.frictions = points_of(s, figure, &StudyFriction::densities);
  sw.replicas = s.density.replicas;
}

// ---- Incline -----------------------------------------------------------------

void apply_incline_preset(const Study& s, InclinePoint& pt) {
  pt = s.incline;
  pt.material = s.material;
}

void apply_incline_sweep_preset(const Study& s, InclineSweepSettings& sw, const std::string& figure) {
  apply_incline_preset(s, sw.base);
  sw.base.t_avg = s.angle.t_avg;
  sw.base.t_max = s.angle.t_max;
  sw.frictions = points_of(s, figure, &StudyFriction::angles);
  sw.replicas = s.angle.replicas;
  // The defaults of --thetas-mu0, --thetas-mu and --mu-frictional.
  const FrictionPoints* f0 = find_friction(sw.frictions, 0.0);
  sw.thetas_mu0_text = f0 ? number_list_text(f0->values) : "";
  std::vector<const StudyFriction*> frictional;
  for (const StudyFriction* f : s.frictions_for(figure))
    if (f->mu > 0) frictional.push_back(f);
  sw.mu_frictional = frictional.size() == 1 ? frictional[0]->mu : 0.0;
  sw.thetas_mu_text = frictional.size() == 1 ? number_list_text(frictional[0]->angles) : "";
  sw.study_mu_frictional = sw.mu_frictional;
}

}  // namespace cdrheo::app
