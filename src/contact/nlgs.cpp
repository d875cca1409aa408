#include "contact/nlgs.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <optional>

#include "contact/anderson.hpp"
#include "contact/contact_velocity.hpp"

namespace cdrheo {

void prepare_delassus(ContactSet& c, const Grains& g, bool friction) {
  for (std::size_t k = 0; k < c.size(); ++k) {
    const auto a = c.i[k], b = c.j[k];
    const double wn = g.inv_m[a] + g.inv_m[b];
    c.inv_wn[k] = wn > 0 ? 1.0 / wn : 0.0;
    if (friction) {
      const double wt = wn + g.r[a] * g.r[a] * g.inv_I[a] + g.r[b] * g.r[b] * g.inv_I[b];
      c.inv_wt[k] = wt > 0 ? 1.0 / wt : 0.0;
    }
  }
}

namespace {

// The impulse (pn, pt) of the contact a -> b with normal n on both grains:
// b receives +P, a receives -P, both spins -r pt / I. (The NLGS inner loop
// does the same on raw pointers.)
inline void apply_impulse(Grains& g, std::uint32_t a, std::uint32_t b, double nx, double ny, double pn, double pt,
                          bool friction) {
  double px = pn * nx, py = pn * ny;
  if (friction) {
    px -= pt * ny;  // t = (-ny, nx)
    py += pt * nx;
    g.w[a] -= g.r[a] * pt * g.inv_I[a];
    g.w[b] -= g.r[b] * pt * g.inv_I[b];
  }
  g.vx[a] -= px * g.inv_m[a];
  g.vy[a] -= py * g.inv_m[a];
  g.vx[b] += px * g.inv_m[b];
  g.vy[b] += py * g.inv_m[b];
}

// One Gauss-Seidel pass over contacts [begin, end) with the exact local
// solution; returns sum |dP| and sum |P| of the pass.
template <bool Friction>
struct Sweeper {
  const std::uint32_t *ci, *cj;
  const double *nxs, *nys, *bn, *bt, *iwn, *iwt;
  double *pn, *pt, *vx, *vy, *w;
  const double *r, *im, *iI;
  double mu, om;

  Sweeper(ContactSet& c, Grains& g, double mu_, double om_)
      : ci(c.i.data()), cj(c.j.data()), nxs(c.nx.data()), nys(c.ny.data()), bn(c.bias_n.data()),
        bt(c.bias_t.data()), iwn(c.inv_wn.data()), iwt(c.inv_wt.data()), pn(c.pn.data()), pt(c.pt.data()),
        vx(g.vx.data()), vy(g.vy.data()), w(g.w.data()), r(g.r.data()), im(g.inv_m.data()), iI(g.inv_I.data()),
        mu(mu_), om(om_) {}

  void pass(std::size_t begin, std::size_t end, double& sum_dp, double& sum_p) const {
    double sdp = 0.0, sp = 0.0;
    for (std::size_t k = begin; k < end; ++k) {
      const std::uint32_t a = ci[k], b = cj[k];
      const double nx = nxs[k], ny = nys[k];
      const RelativeVelocity u = relative_velocity(vx, vy, a, b, nx, ny);
      const double un = u.normal() + bn[k];
      const double pn_old = pn[k];
      const double pn_new = std::max(0.0, pn_old - om * un * iwn[k]);
      const double dpn = pn_new - pn_old;
      double dpx = dpn * nx, dpy = dpn * ny;
      if constexpr (Friction) {
        const double ut = u.tangential(w[a], r[a], w[b], r[b]) + bt[k];
        const double bound = mu * pn_new;
        const double pt_old = pt[k];
        const double pt_new = std::clamp(pt_old - om * ut * iwt[k], -bound, bound);
        const double dpt = pt_new - pt_old;
        pt[k] = pt_new;
        dpx -= dpt * ny;
        dpy += dpt * nx;
        w[a] -= r[a] * dpt * iI[a];
        w[b] -= r[b] * dpt * iI[b];
        sdp += std::abs(dpt);
        sp += std::abs(pt_new);
      }
      pn[k] = pn_new;
      vx[a] -= dpx * im[a];
      vy[a] -= dpy * im[a];
      vx[b] += dpx * im[b];
      vy[b] += dpy * im[b];
      sdp += std::abs(dpn);
      sp += pn_new;
    }
    sum_dp = sdp;
    sum_p = sp;
  }
};

// Sums of one class, on a cache line of its own so that threads writing
// neighbouring classes do not share a line; two slots (even and odd sweeps)
// so the next sweep can start while a slower thread still reads this one's.
// `done` is the last sweep the class has finished, for the classes that wait
// on it.
struct alignas(64) ClassState {
  double dp[2], p[2];
  std::atomic<int> done;
};

// Which classes of each phase a thread sweeps: a contiguous run of classes
// with about the same number of contacts per thread, so each thread keeps to
// its own band of stripes (its grains stay in its cache). Results do not
// depend on the split.
std::vector<std::size_t> split_phases(const std::vector<std::size_t>& bounds, const std::vector<std::size_t>& phases,
                                      unsigned nt) {
  std::vector<std::size_t> cut;  // cut[q * (nt + 1) + t]: first class of thread t in phase q
  for (std::size_t q = 0; q + 1 < phases.size(); ++q) {
    const std::size_t first = phases[q], last = phases[q + 1];
    const double total = static_cast<double>(bounds[last] - bounds[first]);
    std::size_t k = first;
    for (unsigned t = 0; t < nt; ++t) {
      // First class whose contacts start at or past t/nt of the phase's contacts.
      while (k < last && static_cast<double>(bounds[k] - bounds[first]) < total * t / nt) ++k;
      cut.push_back(k);
    }
    cut.push_back(last);
  }
  return cut;
}

// For every class, the classes of earlier phases of the same sweep that last
// touched one of its grains (CSR: wait[begin[k]..begin[k+1])). Waiting for
// them, and for nothing else, gives every class the grain state the serial
// sweep would give it: classes of one phase share no grain, and the sweep
// ends on a barrier.
void intra_sweep_waits(const ContactSet& c, std::size_t n_grains, const std::vector<std::size_t>& bounds,
                       const std::vector<std::size_t>& phases, std::vector<std::size_t>& begin,
                       std::vector<std::size_t>& wait) {
  std::vector<long> last(n_grains, -1);  // last class (in sweep order) touching the grain
  begin.assign(1, 0);
  wait.clear();
  for (std::size_t q = 0; q + 1 < phases.size(); ++q) {
    for (std::size_t k = phases[q]; k < phases[q + 1]; ++k) {
      for (std::size_t m = bounds[k]; m < bounds[k + 1]; ++m)
        for (const std::uint32_t gi : {c.i[m], c.j[m]}) {
          const long o = last[gi];
          if (o >= 0 && static_cast<std::size_t>(o) < phases[q] &&
              std::find(wait.begin() + static_cast<long>(begin.back()), wait.end(), static_cast<std::size_t>(o)) ==
                  wait.end())
            wait.push_back(static_cast<std::size_t>(o));
        }
      begin.push_back(wait.size());
    }
    for (std::size_t k = phases[q]; k < phases[q + 1]; ++k)
      for (std::size_t m = bounds[k]; m < bounds[k + 1]; ++m) last[c.i[m]] = last[c.j[m]] = static_cast<long>(k);
  }
}

// Anderson mixing of the impulses between sweeps (SolverParams::anderson):
// one sweep is the map G, the impulses (P_n, then P_t) its argument. The
// mixed impulses are projected back onto the Coulomb cone and the grains'
// velocities moved by the change, so the next sweep starts from a
// consistent state. A sweep whose residual grew after a mix restarts the
// history. Serial (thread 0, between barriers): the same bits on any
// number of threads.
class ImpulseMixing {
 public:
  ImpulseMixing(const SolverParams& p, const ContactSet& c, SolverWorkspace& ws)
      : ws_(ws), mu_(p.mu), period_(p.anderson_period) {
    if (ws_.mixer.depth() != p.anderson) ws_.mixer = AndersonMixer(p.anderson);
    ws_.mixer.clear();
    gather(c, ws_.x_prev);
  }
  void restart() { ws_.mixer.clear(); }

  void after_sweep(ContactSet& c, Grains& g, int sweep, double residual) {
    if (mixed_last_ && residual > last_residual_) ws_.mixer.clear();
    last_residual_ = residual;
    mixed_last_ = sweep % period_ == 0;
    if (!mixed_last_) return;
    auto &x = ws_.x, &x_prev = ws_.x_prev, &f = ws_.f;
    gather(c, x);
    f.resize(x.size());
    for (std::size_t k = 0; k < x.size(); ++k) f[k] = x[k] - x_prev[k];
    std::swap(x, x_prev);  // x_prev: this sweep's impulses, mixed in place below
    ws_.mixer.push(x_prev, f, true);
    move_to(c, g);
  }

 private:
  void gather(const ContactSet& c, std::vector<double>& x) const {
    const std::size_t n = c.size();
    x.resize(mu_ > 0 ? 2 * n : n);
    std::copy(c.pn.begin(), c.pn.end(), x.begin());
    if (mu_ > 0) std::copy(c.pt.begin(), c.pt.end(), x.begin() + static_cast<std::ptrdiff_t>(n));
  }

  // Projects the mixed impulses x_prev onto the cone and applies their
  // change to the contacts and the velocities.
  void move_to(ContactSet& c, Grains& g) {
    const std::size_t n = c.size();
    auto& x = ws_.x_prev;
    const bool friction = mu_ > 0;
    for (std::size_t k = 0; k < n; ++k) {
      const double pn = std::max(0.0, x[k]);
      x[k] = pn;
      const double dpn = pn - c.pn[k];
      c.pn[k] = pn;
      double dpt = 0.0;
      if (friction) {
        const double pt = std::clamp(x[n + k], -mu_ * pn, mu_ * pn);
        x[n + k] = pt;
        dpt = pt - c.pt[k];
        c.pt[k] = pt;
      }
      apply_impulse(g, c.i[k], c.j[k], c.nx[k], c.ny[k], dpn, dpt, friction);
    }
  }

  SolverWorkspace& ws_;
  double mu_;
  int period_;
  double last_residual_ = 0.0;
  bool mixed_last_ = false;
};

// Sweeps [first, last]; the classes of the schedule in their fixed order,
// those of one phase on several threads. Inside a sweep a class waits only
// for the classes it depends on; the sweep ends on one barrier, after which
// every thread reduces the per-class sums in class order, so all take the
// same stopping decision, whatever their number.
template <bool Friction>
SolveResult sweep_until_converged(ContactSet& c, Grains& g, const SolverParams& p, double om, int first_sweep,
                                  int last_sweep, WorkerPool* pool, ImpulseMixing* mixing) {
  const Sweeper<Friction> sw(c, g, p.mu, om);
  std::vector<std::size_t> bounds = c.class_begin, phases = c.phase_begin;
  if (bounds.empty()) {
    bounds = {0, c.size()};
    phases = {0, 1};
  }
  const std::size_t classes = bounds.size() - 1;
  std::vector<ClassState> cls(classes);
  for (auto& s : cls) s.done.store(first_sweep - 1, std::memory_order_relaxed);
  if (!pool || pool->size() < 2 || c.class_begin.empty()) pool = nullptr;
  const unsigned nt = pool ? pool->size() : 1;
  const std::vector<std::size_t> cut = split_phases(bounds, phases, nt);
  std::vector<std::size_t> wait_begin, wait;
  if (pool) intra_sweep_waits(c, g.size(), bounds, phases, wait_begin, wait);
  SolveResult res;
  res.converged = false;
  auto job = [&](unsigned tid) {
    for (int sweep = first_sweep; sweep <= last_sweep; ++sweep) {
      const int slot = sweep & 1;
      for (std::size_t q = 0; q + 1 < phases.size(); ++q)
        for (std::size_t k = cut[q * (nt + 1) + tid]; k < cut[q * (nt + 1) + tid + 1]; ++k) {
          if (pool) {
            for (std::size_t w = wait_begin[k]; w < wait_begin[k + 1]; ++w) WorkerPool::wait_until(cls[wait[w]].done, sweep);
          }
          sw.pass(bounds[k], bounds[k + 1], cls[k].dp[slot], cls[k].p[slot]);
          cls[k].done.store(sweep, std::memory_order_release);
        }
      if (pool) pool->barrier();
      double sum_dp = 0.0, sum_p = 0.0;
      for (std::size_t k = 0; k < classes; ++k) {
        sum_dp += cls[k].dp[slot];
        sum_p += cls[k].p[slot];
      }
      const bool done = sum_dp <= p.tol * sum_p;
      if (tid == 0) {
        res.sweeps = sweep;
        res.residual = sum_p > 0 ? sum_dp / sum_p : 0.0;
        res.converged = done;
      }
      if (done) break;
      if (mixing) {
        if (tid == 0) mixing->after_sweep(c, g, sweep, res.residual);
        if (pool) pool->barrier();
      }
    }
  };
  if (pool) pool->run(job);
  else job(0);
  return res;
}

template <bool Friction>
SolveResult solve(ContactSet& c, Grains& g, const SolverParams& p, WorkerPool* pool, SolverWorkspace* ws) {
  std::optional<SolverWorkspace> own;
  if (p.anderson > 0 && !ws) ws = &own.emplace();
  std::optional<ImpulseMixing> mix;
  if (p.anderson > 0) mix.emplace(p, c, *ws);
  ImpulseMixing* m = mix ? &*mix : nullptr;
  if (p.relax == 1.0) return sweep_until_converged<Friction>(c, g, p, 1.0, 1, p.max_sweeps, pool, m);
  // Over-relaxation speeds up the usual step but can cycle on a hard one
  // (seen with friction): after a quarter of the cap, finish with plain
  // Gauss-Seidel from where it got to. Deterministic either way.
  const int relaxed = std::max(1, p.max_sweeps / 4);
  SolveResult r = sweep_until_converged<Friction>(c, g, p, p.relax, 1, relaxed, pool, m);
  if (r.converged || relaxed >= p.max_sweeps) return r;
  if (m) m->restart();  // another map: the old differences do not describe it
  return sweep_until_converged<Friction>(c, g, p, 1.0, relaxed + 1, p.max_sweeps, pool, m);
}

}  // namespace

void apply_impulses(const ContactSet& c, Grains& g, bool friction) {
  for (std::size_t k = 0; k < c.size(); ++k)
    apply_impulse(g, c.i[k], c.j[k], c.nx[k], c.ny[k], c.pn[k], friction ? c.pt[k] : 0.0, friction);
}

SolveResult nlgs_solve(ContactSet& c, Grains& g, const SolverParams& p, WorkerPool* pool, SolverWorkspace* ws) {
  if (c.size() == 0) return {};
  return p.mu > 0 ? solve<true>(c, g, p, pool, ws) : solve<false>(c, g, p, pool, ws);
}

}  // namespace cdrheo
