// Tests for the Siconos-peer adapter: the fc2d problem reader, the NLGS driven
// on it (contact/fc2d_system) and Siconos' natural-map error.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "fc2d/fc2d_system.hpp"
#include "contact/natural_map_error.hpp"
#include "contact/nlgs.hpp"
#include "base/error.hpp"
#include "fc2d/fc2d_problem.hpp"

namespace fs = std::filesystem;
using namespace cdrheo;

namespace {

double err1(double rn, double rt, double un, double ut, double qn, double qt, double mu) {
  const std::vector<double> Rn{rn}, Rt{rt}, Un{un}, Ut{ut}, Qn{qn}, Qt{qt};
  return natural_map_error({Rn, Rt}, {Un, Ut}, {Qn, Qt}, mu);
}

TEST(NaturalMapError, ZeroAtSolutionsPositiveOffThem) {
  // resting contact: r_n > 0, u = 0
  EXPECT_EQ(err1(1, 0, 0, 0, -1, 0, 0.4), 0.0);
  // sliding at the cone's edge, r_t opposite to u_t
  EXPECT_NEAR(err1(1, -0.4, 0, 2, -1, 0, 0.4), 0.0, 1e-15);
  // open contact: r = 0, u_n > 0
  EXPECT_EQ(err1(0, 0, 0.5, 0.3, 0.5, 0.3, 0.4), 0.0);
  // r = 0 but approaching: |r - P(r - u)| = |u_n| = 1, over max(|r|,|u|,|q|) = 1
  EXPECT_DOUBLE_EQ(err1(0, 0, -1, 0, -1, 0, 0.4), 1.0);
  // friction pointing the wrong way
  EXPECT_GT(err1(1, 0.4, 0, 2, -1, 0, 0.4), 0.1);
}

// Two disks stacked on the floor, falling with v = -g dt: the exact solution
// stops both, r_n(floor) = (m0 + m1) g dt, r_n(between) = m1 g dt.
class Fc2dStack : public ::testing::Test {
 protected:
  void SetUp() override {
    path_ = (fs::temp_directory_path() / ("cdrheo-fc2d-" + std::to_string(::getpid()) + ".txt")).string();
    const double R0 = 0.6, R1 = 0.8, m0 = 4 * R0 * R0, m1 = 4 * R1 * R1, I0 = m0 * R0 * R0 / 2, I1 = m1 * R1 * R1 / 2;
    const double v = -9.81e-3;
    const double w00 = 1 / m0, t00 = 1 / m0 + R0 * R0 / I0;
    const double w11 = 1 / m0 + 1 / m1, t11 = w11 + R0 * R0 / I0 + R1 * R1 / I1;
    const double w01 = -1 / m0, t01 = -1 / m0 + R0 * R0 / I0;
    std::FILE* f = std::fopen(path_.c_str(), "w");
    ASSERT_NE(f, nullptr);
    std::fprintf(f, "fc2d_disks v1\nbox_width 28 gravity 9.81 dt 0.001\nbodies 2\n");
    std::fprintf(f, "0 5 %.17g %.17g %.17g %.17g 0 %.17g 0\n", R0, R0, m0, I0, v);
    std::fprintf(f, "1 5 %.17g %.17g %.17g %.17g 0 %.17g 0\n", 2 * R0 + R1, R1, m1, I1, v);
    std::fprintf(f, "contacts 2\n0 -1 0 0 1 -1 0 0\n1 0 1 0 1 -1 0 0\n");
    std::fprintf(f, "Wblocks 4\n0 0 %.17g 0 0 %.17g\n0 1 %.17g 0 0 %.17g\n1 0 %.17g 0 0 %.17g\n1 1 %.17g 0 0 %.17g\n",
                 w00, t00, w01, t01, w01, t01, w11, t11);
    std::fprintf(f, "q 2\n0 %.17g 0\n1 0 0\nend\n", v);
    std::fclose(f);
    m0_ = m0;
    m1_ = m1;
    v_ = v;
  }
  void TearDown() override { fs::remove(path_); }
  std::string path_;
  double m0_ = 0, m1_ = 0, v_ = 0;
};

TEST_F(Fc2dStack, NlgsReachesTheExactSolutionAndMatchesWrPlusQ) {
  const io::Fc2dProblem p = io::read_fc2d_problem(path_);
  ASSERT_EQ(p.bodies.size(), 2u);
  ASSERT_EQ(p.contacts.size(), 2u);
  for (double mu : {0.0, 0.4}) {
    Fc2dSystem s = make_fc2d_system(p, mu > 0);
    EXPECT_EQ(s.grains.size(), 3u);  // two disks and the wall
    SolverParams sp;
    sp.mu = mu;
    sp.tol = 1e-14;
    sp.max_sweeps = 10000;
    const SolveResult r = nlgs_solve(s.contacts, s.grains, sp);
    EXPECT_TRUE(r.converged);
    EXPECT_NEAR(s.contacts.pn[0], -(m0_ + m1_) * v_, 1e-12);
    EXPECT_NEAR(s.contacts.pn[1], -m1_ * v_, 1e-12);
    std::vector<double> un, ut, wun, wut;
    contact_velocities(s, un, ut);
    io::fc2d_apply_w(p, s.contacts.pn, s.contacts.pt, wun, wut);
    for (std::size_t k = 0; k < 2; ++k) {
      EXPECT_NEAR(un[k], wun[k], 1e-15);
      EXPECT_NEAR(ut[k], wut[k], 1e-15);
    }
    EXPECT_LT(natural_map_error({s.contacts.pn, s.contacts.pt}, {un, ut}, {p.qn, p.qt}, mu), 1e-12);
    // a cold restart gives the free velocities back: the error is then that of r = 0
    reset_fc2d_system(s, p);
    contact_velocities(s, un, ut);
    EXPECT_DOUBLE_EQ(un[0], v_);
    EXPECT_GT(natural_map_error({s.contacts.pn, s.contacts.pt}, {un, ut}, {p.qn, p.qt}, mu), 0.5);
  }
}

TEST(Fc2dProblem, RejectsMissingAndMalformedFiles) {
  EXPECT_THROW(io::read_fc2d_problem("/nonexistent/fc2d.txt"), Error);
  const std::string path =
      (fs::temp_directory_path() / ("cdrheo-fc2d-bad-" + std::to_string(::getpid()) + ".txt")).string();
  std::ofstream(path) << "fc2d_disks v1\nbox_width 28 gravity 9.81 dt 0.001\nbodies 1\n0 1 1 x\n";
  try {
    io::read_fc2d_problem(path);
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("line 4"), std::string::npos) << e.what();
  }
  fs::remove(path);
}

}  // namespace
