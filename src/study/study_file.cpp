// Reading a study file (study/study.hpp): TOML through toml++, every key of
// study/study_keys.hpp checked for type and range, every other key refused
// with the nearest known one suggested; `extends = "quick"` (or a path
// relative to the file) starts from another study; the [[friction]] entries
// are checked for empty lists and duplicate points. Every message is one
// line: "<file>:<line>: <key>: <what>".
#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "base/error.hpp"
#include "base/format.hpp"
#include "study/study.hpp"
#include "study/study_keys.hpp"

namespace cdrheo::app {

namespace {

namespace fs = std::filesystem;

std::string where(const std::string& file, const toml::node& n) {
  return file + ":" + std::to_string(n.source().begin.line);
}

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

std::string nearest(const std::string& name, const std::vector<std::string>& known) {
  std::string best;
  std::size_t d = static_cast<std::size_t>(-1);
  for (const auto& k : known)
    if (const std::size_t e = edit_distance(name, k); e < d) {
      d = e;
      best = k;
    }
  return best;
}

std::string range_text(const KeyRange& r) {
  if (r.hi >= 1e299) return (r.lo_open ? "> " : ">= ") + fmt(r.lo);
  return std::string(r.lo_open ? "(" : "[") + fmt(r.lo) + ", " + fmt(r.hi) + (r.hi_open ? ")" : "]");
}

bool in_range(double v, const KeyRange& r) {
  return std::isfinite(v) && (r.lo_open ? v > r.lo : v >= r.lo) && (r.hi_open ? v < r.hi : v <= r.hi);
}

// Reads the keys of study_keys from one file's table into the study.
class Reader {
 public:
  Reader(const toml::table& t, const std::string& file, std::set<std::string>& set) : t_(t), file_(file), set_(set) {}

  void real(const char* sec, const char* name, double& v, const KeyRange& r, const char*) {
    const toml::node* n = find(sec, name);
    if (!n) return;
    if (!n->is_floating_point() && !n->is_integer()) fail(*n, sec, name, "must be a number");
    const double x = n->is_integer() ? static_cast<double>(n->as_integer()->get()) : n->as_floating_point()->get();
    if (!in_range(x, r)) fail(*n, sec, name, "must be " + range_text(r) + ", got " + fmt("%.17g", x));
    v = x;
  }
  template <class T>
  void count(const char* sec, const char* name, T& v, long lo, const char*) {
    const toml::node* n = find(sec, name);
    if (!n) return;
    if (!n->is_integer()) fail(*n, sec, name, "must be a whole number");
    const std::int64_t x = n->as_integer()->get();
    if (x < lo) fail(*n, sec, name, "must be >= " + std::to_string(lo) + ", got " + std::to_string(x));
    v = static_cast<T>(x);
  }
  void text(const char* sec, const char* name, std::string& v, const char*) {
    const toml::node* n = find(sec, name);
    if (!n) return;
    if (!n->is_string()) fail(*n, sec, name, "must be a string");
    v = n->as_string()->get();
  }

 private:
  const toml::node* find(const char* sec, const char* name) {
    const toml::node* n = *sec ? t_[sec][name].node() : t_[name].node();
    if (n) set_.insert(std::string(*sec ? sec : "") + (*sec ? "." : "") + name);
    return n;
  }
  [[noreturn]] void fail(const toml::node& n, const char* sec, const char* name, const std::string& what) {
    throw Error(where(file_, n) + ": " + (*sec ? std::string(sec) + "." : std::string()) + name + " " + what);
  }
  const toml::table& t_;
  const std::string& file_;
  std::set<std::string>& set_;
};

// Collects the known keys (to refuse others and to list the missing).
struct KnownKeys {
  std::vector<std::string> sections, all;
  std::vector<std::pair<std::string, std::string>> keys;  // section, name
  template <class T>
  void add(const char* sec, const char* name) {
    keys.emplace_back(sec, name);
    all.push_back(std::string(*sec ? sec : "") + (*sec ? "." : "") + name);
    if (*sec && std::find(sections.begin(), sections.end(), sec) == sections.end()) sections.push_back(sec);
  }
  void real(const char* s, const char* n, double&, const KeyRange&, const char*) { add<double>(s, n); }
  template <class T>
  void count(const char* s, const char* n, T&, long, const char*) { add<T>(s, n); }
  void text(const char* s, const char* n, std::string&, const char*) { add<std::string>(s, n); }
  std::vector<std::string> names_in(const std::string& sec) const {
    std::vector<std::string> out;
    for (const auto& [s, n] : keys)
      if (s == sec) out.push_back(n);
    return out;
  }
};

const KnownKeys& known_keys() {
  static const KnownKeys k = [] {
    KnownKeys kk;
    Study s;
    study_keys(kk, s);
    return kk;
  }();
  return k;
}

const std::vector<std::string> kFrictionKeys = {"mu", "densities", "angles", "inertial_numbers", "start_densities"};

void refuse_unknown(const toml::table& t, const std::string& file) {
  const KnownKeys& k = known_keys();
  std::vector<std::string> top = k.names_in("");
  top.insert(top.end(), k.sections.begin(), k.sections.end());
  top.push_back("extends");
  top.push_back("friction");
  top.push_back("figures");
  for (auto&& [key, node] : t) {
    const std::string name(key.str());
    if (std::find(top.begin(), top.end(), name) == top.end())
      throw Error(where(file, node) + ": unknown key '" + name + "' (did you mean '" + nearest(name, top) + "'?)");
    const bool is_section = std::find(k.sections.begin(), k.sections.end(), name) != k.sections.end();
    if (is_section && !node.is_table()) throw Error(where(file, node) + ": " + name + " must be a table ([" + name + "])");
    if (!is_section) continue;
    const auto inside = k.names_in(name);
    for (auto&& [key2, node2] : *node.as_table())
      if (std::find(inside.begin(), inside.end(), std::string(key2.str())) == inside.end())
        throw Error(where(file, node2) + ": unknown key '" + name + "." + std::string(key2.str()) +
                    "' (did you mean '" + name + "." + nearest(std::string(key2.str()), inside) + "'?)");
  }
}

// A list of numbers in range, none twice unless `repeats`.
std::vector<double> read_list(const toml::table& f, const char* name, const KeyRange& r, const std::string& file,
                              bool repeats = false) {
  std::vector<double> out;
  const toml::node* n = f[name].node();
  if (!n) return out;
  const toml::array* a = n->as_array();
  if (!a) throw Error(where(file, *n) + ": friction." + name + " must be a list of numbers");
  if (a->empty()) throw Error(where(file, *n) + ": friction." + name + " is empty (leave it out to run none)");
  std::vector<const toml::node*> at;
  for (const toml::node& e : *a) {
    if (!e.is_floating_point() && !e.is_integer())
      throw Error(where(file, e) + ": friction." + name + " must hold numbers only");
    const double x = e.is_integer() ? static_cast<double>(e.as_integer()->get()) : e.as_floating_point()->get();
    if (!in_range(x, r))
      throw Error(where(file, e) + ": friction." + name + " entry must be " + range_text(r) + ", got " + fmt("%.17g", x));
    for (std::size_t k = 0; k < out.size() && !repeats; ++k)
      if (out[k] == x)
        throw Error(where(file, e) + ": friction." + name + " holds " + fmt("%g", x) + " twice (also at line " +
                    std::to_string(at[k]->source().begin.line) + ")");
    out.push_back(x);
    at.push_back(&e);
  }
  return out;
}

std::vector<StudyFriction> read_frictions(const toml::node& n, const std::string& file) {
  const toml::array* a = n.as_array();
  if (!a || !a->is_array_of_tables()) throw Error(where(file, n) + ": friction must be [[friction]] tables");
  std::vector<StudyFriction> out;
  for (const toml::node& e : *a) {
    const toml::table& f = *e.as_table();
    for (auto&& [key, node] : f)
      if (std::find(kFrictionKeys.begin(), kFrictionKeys.end(), std::string(key.str())) == kFrictionKeys.end())
        throw Error(where(file, node) + ": unknown key 'friction." + std::string(key.str()) + "' (did you mean 'friction." +
                    nearest(std::string(key.str()), kFrictionKeys) + "'?)");
    StudyFriction s;
    s.line = static_cast<int>(e.source().begin.line);
    const toml::node* mu = f["mu"].node();
    if (!mu) throw Error(file + ":" + std::to_string(s.line) + ": friction.mu is missing");
    if (!mu->is_floating_point() && !mu->is_integer()) throw Error(where(file, *mu) + ": friction.mu must be a number");
    s.mu = mu->is_integer() ? static_cast<double>(mu->as_integer()->get()) : mu->as_floating_point()->get();
    if (!(s.mu >= 0) || !std::isfinite(s.mu)) throw Error(where(file, *mu) + ": friction.mu must be >= 0");
    s.densities = read_list(f, "densities", {0, 0.9, true, true}, file);
    s.angles = read_list(f, "angles", {0, 90, true, true}, file);
    s.inertial_numbers = read_list(f, "inertial_numbers", {0, 10, true, false}, file);
    s.start_densities = read_list(f, "start_densities", {0, 0.9, true, true}, file, true);
    if (s.densities.empty() && s.angles.empty() && s.inertial_numbers.empty())
      throw Error(file + ":" + std::to_string(s.line) + ": friction mu = " + fmt("%g", s.mu) +
                  " runs nothing: give densities, angles or inertial_numbers");
    for (const auto& o : out)
      if (o.mu == s.mu)
        throw Error(file + ":" + std::to_string(s.line) + ": friction mu = " + fmt("%g", s.mu) +
                    " is given twice (also at line " + std::to_string(o.line) + ")");
    out.push_back(std::move(s));
  }
  return out;
}

// [figures]: figure = [frictions it draws]; each friction checked against
// the [[friction]] entries once the whole study is read (check_whole).
std::vector<Study::FigureFrictions> read_figures(const toml::node& n, const std::string& file) {
  const toml::table* t = n.as_table();
  if (!t) throw Error(where(file, n) + ": figures must be a table ([figures])");
  std::vector<Study::FigureFrictions> out;
  const auto& known = kFiguresWithFrictions;
  for (auto&& [key, node] : *t) {
    const std::string name(key.str());
    if (std::find(known.begin(), known.end(), name) == known.end())
      throw Error(where(file, node) + ": unknown key 'figures." + name + "' (did you mean 'figures." +
                  nearest(name, known) + "'?)");
    Study::FigureFrictions f;
    f.figure = name;
    f.at = where(file, node);
    const toml::array* a = node.as_array();
    if (!a) throw Error(where(file, node) + ": figures." + name + " must be a list of friction coefficients");
    if (a->empty()) throw Error(where(file, node) + ": figures." + name + " is empty (leave it out to draw every friction)");
    for (const toml::node& e : *a) {
      if (!e.is_floating_point() && !e.is_integer())
        throw Error(where(file, e) + ": figures." + name + " must hold numbers only");
      f.mus.push_back(e.is_integer() ? static_cast<double>(e.as_integer()->get()) : e.as_floating_point()->get());
    }
    out.push_back(std::move(f));
  }
  return out;
}

std::string slurp(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw Error("cannot read the study file '" + file + "': " + (fs::exists(file) ? "not readable" : "no such file"));
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Reads `file` (and what it extends) into s; `set` collects the keys given.
void read_into(const std::string& file, Study& s, std::set<std::string>& set, int depth) {
  if (depth > 8) throw Error(file + ": studies extend each other more than 8 deep (a cycle?)");
  const std::string text = slurp(file);
  toml::table t;
  try {
    t = toml::parse(text, file);
  } catch (const toml::parse_error& e) {
    throw Error(file + ":" + std::to_string(e.source().begin.line) + ": " + std::string(e.description()));
  }
  refuse_unknown(t, file);
  if (const toml::node* base = t["extends"].node()) {
    if (!base->is_string()) throw Error(where(file, *base) + ": extends must be a study name or file");
    const std::string b = base->as_string()->get();
    const fs::path p = b.find('/') == std::string::npos && fs::path(b).extension().empty()
                           ? fs::path(studies_dir()) / (b + ".toml")
                           : fs::path(file).parent_path() / b;
    read_into(p.string(), s, set, depth + 1);
  }
  s.text += "# study file: " + file + "\n" + text + (text.empty() || text.back() == '\n' ? "" : "\n");
  Reader r(t, file, set);
  study_keys(r, s);
  if (const toml::node* f = t["friction"].node()) {
    s.frictions = read_frictions(*f, file);
    s.figure_frictions.clear();  // they named the frictions replaced here
    set.insert("friction");
  }
  if (const toml::node* f = t["figures"].node()) s.figure_frictions = read_figures(*f, file);
}

void check_whole(const Study& s, const std::set<std::string>& set) {
  std::vector<std::string> missing;
  for (const auto& k : known_keys().all)
    if (!set.count(k)) missing.push_back(k);
  if (!set.count("friction")) missing.push_back("[[friction]]");
  if (!missing.empty())
    throw Error(s.file + ": missing key '" + missing.front() + "'" +
                (missing.size() > 1 ? " (and " + std::to_string(missing.size() - 1) + " more)" : "") +
                " (or extend a study that sets it: extends = \"quick\")");
  if (!(s.single.avg_from < s.single.strain))
    throw Error(s.file + ": single_shear.avg_from must be below single_shear.strain");
  if (!(s.density.avg_from < s.density.strain))
    throw Error(s.file + ": density_sweep.avg_from must be below density_sweep.strain");
  if (!(s.pressure.avg_from < s.pressure.strain))
    throw Error(s.file + ": pressure_sweep.avg_from must be below pressure_sweep.strain");
  for (const StudyFriction& f : s.frictions) {
    std::size_t packed = 0;
    for (std::size_t k = 0; k < f.inertial_numbers.size(); ++k)
      packed += continues_previous(f.inertial_numbers, k, s.pressure.continue_below_I) ? 0 : 1;
    if (packed != f.start_densities.size())
      throw Error(s.file + ":" + std::to_string(f.line) + ": friction mu = " + fmt("%g", f.mu) + " has " +
                  std::to_string(f.inertial_numbers.size()) + " inertial_numbers and " +
                  std::to_string(f.start_densities.size()) + " start_densities: give one start per inertial number" +
                  (packed == f.inertial_numbers.size()
                       ? std::string()
                       : " that starts from a packing (" + std::to_string(packed) +
                             "; the others continue the point before them, below pressure_sweep.continue_below_I = " +
                             fmt("%g", s.pressure.continue_below_I) + ")"));
  }
  const bool relaxations = s.density.transient_relaxations > 0 || s.density.window_relaxations > 0;
  if (relaxations && !(s.density.max_strain >= s.density.strain))
    throw Error(s.file + ": density_sweep.max_strain (" + fmt("%g", s.density.max_strain) +
                ") must be at least density_sweep.strain (" + fmt("%g", s.density.strain) +
                ") when the window is set in relaxation strains");
  for (const auto& f : s.figure_frictions)
    for (double mu : f.mus)
      if (std::none_of(s.frictions.begin(), s.frictions.end(), [mu](const StudyFriction& e) { return e.mu == mu; }))
        throw Error(f.at + ": figures." + f.figure + " names mu = " + fmt("%g", mu) +
                    ", which no [[friction]] entry has");
  try {
    check_shear_params(s.shear);
  } catch (const Error& e) {
    throw Error(s.file + ": shear: " + e.what());
  }
  try {
    InclinePoint p = s.incline;
    check_incline_point(p);
    p.t_avg = s.angle.t_avg;
    p.t_max = s.angle.t_max;
    check_incline_point(p);
  } catch (const Error& e) {
    throw Error(s.file + ": incline: " + e.what());
  }
}

}  // namespace

Study read_study(const std::string& file) {
  Study s;
  s.file = file;
  std::set<std::string> set;
  read_into(file, s, set, 0);
  check_whole(s, set);
  std::uint64_t h = 1469598103934665603ULL;  // FNV-1a, as the cache's file names
  for (unsigned char c : s.text) {
    h ^= c;
    h *= 1099511628211ULL;
  }
  s.hash = h;
  return s;
}

}  // namespace cdrheo::app
