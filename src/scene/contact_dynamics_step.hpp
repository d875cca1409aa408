#pragma once
// The Contact Dynamics step of every scene, one skeleton (Box2D style: the
// stages by name, in their order):
//   1. update_contacts   Verlet list rebuilt when the scene asks for it
//                        (needs_rebuild, rebuild_contacts: the pair list and
//                        the solver's contact order), then contact_geometry:
//                        normals, gaps, biases
//   2. free_flight       the velocity change of the step without contacts
//   3. warm_start        last step's impulses of persisting contacts
//   4. solve             NLGS to the relative tolerance, sweeps counted
//   5. integrate         the positions move
// and around them the observer (scene/step_observer.hpp): `start` before the
// first stage, `solved` after the solve. A scene may also look at the step
// right before the warm start and right after the solve (before_warm_start,
// after_solve: the energy ledger of simple shear, the incline's active
// contacts); by default it does nothing there.
//
// A scene derives from ContactDynamicsStep<Scene, Report> (CRTP: the hooks are
// the scene's member functions, called directly, no virtual call), befriends
// it, and writes needs_rebuild, rebuild_contacts, contact_geometry,
// free_flight and integrate. Report is StepReport or a struct derived from it.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <utility>

#include "contact/contact_set.hpp"
#include "contact/nlgs.hpp"
#include "contact/verlet_list.hpp"
#include "core/grains.hpp"
#include "core/worker_pool.hpp"
#include "scene/step_observer.hpp"

namespace cdrheo {

// What every step reports; a scene's report adds its own fields.
struct StepReport {
  int sweeps = 0;
  bool converged = true;
  double residual = 0.0;     // sum|dP| / sum|P| of the last sweep
  double min_gap = 0.0;      // most negative gap at the start of the step
  std::size_t contacts = 0;  // pairs in the solver
  std::size_t active = 0;    // with P_n > 0, counted by the scene (before or after the solve: its header says)
  bool rebuilt = false;      // the Verlet list was rebuilt this step
};

// The parameters every scene gives the solver and the Verlet list; throws
// cdrheo::Error naming the first bad one.
void check_solver_params(double mu, double tol, int max_sweeps, double relax, double skin, int anderson,
                         int anderson_period);

template <class Scene, class Report = StepReport>
class ContactDynamicsStep {
 public:
  void step() {
    last_ = Report{};
    if (observer_.start) observer_.start(scene());
    update_contacts();
    scene().free_flight();
    scene().before_warm_start();
    apply_impulses(c_, g_, frictional());  // warm start
    solve();
    scene().after_solve();
    if (observer_.solved) observer_.solved(scene());
    scene().integrate();
    ++steps_;
  }

  // Called at the start of every step and after its solve (empty: none).
  void set_observer(StepObserver<Scene> obs) { observer_ = std::move(obs); }

  const Grains& grains() const { return g_; }
  Grains& grains_mut() { return g_; }
  const ContactSet& contacts() const { return c_; }
  const VerletList& verlet() const { return verlet_; }
  const Report& last() const { return last_; }
  bool frictional() const { return solver_.mu > 0; }
  std::int64_t steps() const { return steps_; }

 protected:
  // p: the scene's parameters, with the fields mu, tol, max_sweeps, relax,
  // anderson, anderson_period and skin (checked by the scene). threads > 1: the solver sweeps on a pool.
  template <class Params>
  ContactDynamicsStep(const Params& p, Grains grains, unsigned threads = 1)
      : g_(std::move(grains)), verlet_(p.skin) {
    solver_.tol = p.tol;
    solver_.max_sweeps = p.max_sweeps;
    solver_.mu = p.mu;
    solver_.relax = p.relax;
    solver_.anderson = p.anderson;
    solver_.anderson_period = p.anderson_period;
    if (threads > 1) pool_ = std::make_shared<WorkerPool>(threads);
  }

  // The hooks a scene may leave out.
  void before_warm_start() {}
  void after_solve() {}

  Grains g_;
  VerletList verlet_;
  ContactSet c_;
  SolverParams solver_;
  SolverWorkspace workspace_;
  std::int64_t steps_ = 0;
  Report last_;

 private:
  Scene& scene() { return static_cast<Scene&>(*this); }

  void update_contacts() {
    if (scene().needs_rebuild()) {
      scene().rebuild_contacts();
      last_.rebuilt = true;
    }
    scene().contact_geometry();
  }

  void solve() {
    const SolveResult r = nlgs_solve(c_, g_, solver_, pool_.get(), &workspace_);
    last_.sweeps = r.sweeps;
    last_.converged = r.converged;
    last_.residual = r.residual;
  }

  std::shared_ptr<WorkerPool> pool_;  // shared by copies of a scene
  StepObserver<Scene> observer_;
};

}  // namespace cdrheo
