#include "fc2d/fc2d_problem.hpp"

#include <fstream>
#include <sstream>

#include "base/error.hpp"

namespace cdrheo::io {

namespace {

// Reads whitespace-separated tokens and reports the line of a failure.
class Reader {
 public:
  explicit Reader(const std::string& path) : path_(path), in_(path) {
    if (!in_) throw Error("cannot open fc2d problem '" + path + "'");
  }
  std::istringstream& line(const char* what) {
    std::string s;
    if (!std::getline(in_, s)) fail(what, "end of file");
    ++lineno_;
    cur_.clear();
    cur_.str(s);
    return cur_;
  }
  void expect(const std::string& tag, const char* what) {
    std::string t;
    if (!(cur_ >> t) || t != tag) fail(what, "expected '" + tag + "'");
  }
  template <class... T>
  void read(const char* what, T&... v) {
    if (!((cur_ >> v) && ...)) fail(what, "bad number");
  }
  [[noreturn]] void fail(const char* what, const std::string& why) const {
    throw Error("fc2d problem '" + path_ + "' line " + std::to_string(lineno_) + ": " + why + " (" + what + ")");
  }

 private:
  std::string path_;
  std::ifstream in_;
  std::istringstream cur_;
  long lineno_ = 0;
};

std::size_t read_count(Reader& rd, const char* tag) {
  rd.line(tag);
  rd.expect(tag, tag);
  long n = -1;
  rd.read(tag, n);
  if (n < 0) rd.fail(tag, "negative count");
  return static_cast<std::size_t>(n);
}

}  // namespace

Fc2dProblem read_fc2d_problem(const std::string& path) {
  Reader rd(path);
  Fc2dProblem p;
  rd.line("header");
  rd.expect("fc2d_disks", "header");
  rd.expect("v1", "header");
  rd.line("box");
  rd.expect("box_width", "box");
  rd.read("box", p.box_width);
  rd.expect("gravity", "box");
  rd.read("box", p.gravity);
  rd.expect("dt", "box");
  rd.read("box", p.dt);
  p.bodies.resize(read_count(rd, "bodies"));
  for (std::size_t a = 0; a < p.bodies.size(); ++a) {
    auto& b = p.bodies[a];
    std::size_t id = 0;
    rd.line("body");
    rd.read("body", id, b.x, b.y, b.r, b.m, b.I, b.vx, b.vy, b.w);
    if (id != a) rd.fail("body", "bodies out of order");
    if (!(b.m > 0 && b.I > 0 && b.r > 0)) rd.fail("body", "mass, inertia and radius must be positive");
  }
  const int nb = static_cast<int>(p.bodies.size());
  p.contacts.resize(read_count(rd, "contacts"));
  for (std::size_t k = 0; k < p.contacts.size(); ++k) {
    auto& c = p.contacts[k];
    std::size_t id = 0;
    rd.line("contact");
    rd.read("contact", id, c.i, c.j, c.nx, c.ny, c.tx, c.ty, c.gap);
    if (id != k) rd.fail("contact", "contacts out of order");
    if (c.i < -1 || c.i >= nb || c.j < 0 || c.j >= nb || c.i == c.j) rd.fail("contact", "body index out of range");
  }
  const int nc = static_cast<int>(p.contacts.size());
  p.blocks.resize(read_count(rd, "Wblocks"));
  for (auto& b : p.blocks) {
    rd.line("W block");
    rd.read("W block", b.k, b.l, b.nn, b.nt, b.tn, b.tt);
    if (b.k < 0 || b.k >= nc || b.l < 0 || b.l >= nc) rd.fail("W block", "contact index out of range");
  }
  if (read_count(rd, "q") != p.contacts.size()) rd.fail("q", "q must have one row per contact");
  p.qn.resize(p.contacts.size());
  p.qt.resize(p.contacts.size());
  for (std::size_t k = 0; k < p.contacts.size(); ++k) {
    std::size_t id = 0;
    rd.line("q");
    rd.read("q", id, p.qn[k], p.qt[k]);
    if (id != k) rd.fail("q", "q out of order");
  }
  rd.line("end");
  rd.expect("end", "end");
  return p;
}

void fc2d_apply_w(const Fc2dProblem& p, const std::vector<double>& rn, const std::vector<double>& rt,
                  std::vector<double>& un, std::vector<double>& ut) {
  un = p.qn;
  ut = p.qt;
  for (const auto& b : p.blocks) {
    un[b.k] += b.nn * rn[b.l] + b.nt * rt[b.l];
    ut[b.k] += b.tn * rn[b.l] + b.tt * rt[b.l];
  }
}

}  // namespace cdrheo::io
