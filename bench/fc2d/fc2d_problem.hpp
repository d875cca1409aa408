#pragma once
// A 2D frictional contact problem in the plain-text format of the Siconos
// peer ("fc2d_disks v1", bench/peers/README.md): disks with their
// free velocities, contacts with their frames (i = -1: a fixed wall), the
// assembled 2x2 blocks of W = H M^-1 H^T and q = H v_free. mu is not stored.
#include <string>
#include <vector>

namespace cdrheo::io {

struct Fc2dBody {
  double x, y, r, m, I, vx, vy, w;  // free velocity (vx, vy, w)
};

struct Fc2dContact {
  int i, j;         // body indices; i = -1 for a fixed wall
  double nx, ny;    // unit normal from i to j
  double tx, ty;    // tangent (-ny, nx)
  double gap;
};

struct Fc2dBlock {
  int k, l;                // row contact k, column contact l
  double nn, nt, tn, tt;   // row-major 2x2 block
};

struct Fc2dProblem {
  double box_width = 0, gravity = 0, dt = 0;
  std::vector<Fc2dBody> bodies;
  std::vector<Fc2dContact> contacts;
  std::vector<Fc2dBlock> blocks;
  std::vector<double> qn, qt;  // per contact
};

// Throws cdrheo::Error naming the file and the first line it cannot parse.
Fc2dProblem read_fc2d_problem(const std::string& path);

// Contact velocities u = W r + q from the stored blocks (un, ut resized).
void fc2d_apply_w(const Fc2dProblem& p, const std::vector<double>& rn, const std::vector<double>& rt,
                  std::vector<double>& un, std::vector<double>& ut);

}  // namespace cdrheo::io
