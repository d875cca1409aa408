#include "io/golden.hpp"

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <string_view>
#include <unordered_map>

#include "cdrheo_version.hpp"
#include "base/error.hpp"

namespace cdrheo::io {

namespace {

constexpr const char* kNamePrefix = "cdrheo golden file:";
constexpr const char* kColumns = "columns: key value rel_tol abs_tol justification...";

std::string trim(const std::string& s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string::npos) return "";
  return s.substr(first, s.find_last_not_of(" \t\r") - first + 1);
}

bool valid_key(const std::string& key) {
  return !key.empty() && std::all_of(key.begin(), key.end(), [](unsigned char c) {
    return std::isalnum(c) || std::string_view("_.:+-").find(static_cast<char>(c)) != std::string_view::npos;
  });
}

// Empty if the entry can be written and read back, else what is wrong with it.
std::string entry_problem(const GoldenEntry& e) {
  if (!valid_key(e.key)) return "invalid key '" + e.key + "' (allowed: [A-Za-z0-9_.:+-]+)";
  if (!std::isfinite(e.value)) return "value of '" + e.key + "' is not finite";
  if (!std::isfinite(e.rel_tol) || e.rel_tol < 0) return "rel_tol of '" + e.key + "' must be finite and >= 0";
  if (!std::isfinite(e.abs_tol) || e.abs_tol < 0) return "abs_tol of '" + e.key + "' must be finite and >= 0";
  if (trim(e.justification).empty()) return "missing justification for '" + e.key + "'";
  if (e.justification.find('\n') != std::string::npos) return "justification of '" + e.key + "' spans lines";
  return "";
}

// Whole-token parse: "1.2.3" or "abc" fail instead of reading a prefix.
bool parse_double(const std::string& token, double& out) {
  const char* end = token.data() + token.size();
  const auto r = std::from_chars(token.data(), end, out);
  return r.ec == std::errc() && r.ptr == end;
}

GoldenEntry parse_entry(const std::string& line, std::string& problem) {
  GoldenEntry e{};
  std::string tokens[4];
  std::size_t pos = 0;
  for (auto& t : tokens) {
    const auto start = line.find_first_not_of(" \t", pos);
    if (start == std::string::npos) break;
    pos = std::min(line.find_first_of(" \t", start), line.size());
    t = line.substr(start, pos - start);
  }
  e.key = tokens[0];
  e.justification = trim(line.substr(pos));
  const char* names[] = {"value", "rel_tol", "abs_tol"};
  double* fields[] = {&e.value, &e.rel_tol, &e.abs_tol};
  for (int i = 0; i < 3; ++i) {
    if (tokens[i + 1].empty()) {
      problem = "expected 'key value rel_tol abs_tol justification'";
      return e;
    }
    if (!parse_double(tokens[i + 1], *fields[i])) {
      problem = std::string("bad ") + names[i] + " '" + tokens[i + 1] + "'";
      return e;
    }
  }
  problem = entry_problem(e);
  return e;
}

std::string format(const char* fmt, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}

}  // namespace

GoldenFile read_golden(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Error("cannot open golden file '" + path + "'");
  GoldenFile file;
  std::set<std::string> keys;
  std::string line;
  for (int lineno = 1; std::getline(in, line); ++lineno) {
    auto fail = [&](const std::string& problem) {
      throw Error("golden file '" + path + "' line " + std::to_string(lineno) + ": " + problem);
    };
    const std::string text = trim(line);
    if (text.empty()) continue;
    if (text[0] == '#') {
      const std::string comment = trim(text.substr(1));
      if (comment.rfind(kNamePrefix, 0) == 0) {
        if (!file.name.empty()) fail("second '# " + std::string(kNamePrefix) + "' line");
        file.name = trim(comment.substr(std::string(kNamePrefix).size()));
        if (file.name.empty()) fail("empty golden file name");
      } else {
        file.header.push_back(comment);
      }
      continue;
    }
    std::string problem;
    GoldenEntry e = parse_entry(text, problem);
    if (!problem.empty()) fail(problem);
    if (!keys.insert(e.key).second) fail("duplicate key '" + e.key + "'");
    file.entries.push_back(std::move(e));
  }
  if (in.bad()) throw Error("error reading golden file '" + path + "'");
  if (file.name.empty())
    throw Error("golden file '" + path + "' has no '# " + kNamePrefix + " NAME' line");
  return file;
}

void write_golden(const std::string& path, const GoldenFile& file) {
  auto fail = [&](const std::string& problem) {
    throw Error("cannot write golden file '" + path + "': " + problem);
  };
  if (trim(file.name).empty() || file.name.find('\n') != std::string::npos) fail("bad name '" + file.name + "'");
  std::set<std::string> keys;
  std::size_t width = 0;
  for (const auto& e : file.entries) {
    if (const auto problem = entry_problem(e); !problem.empty()) fail(problem);
    if (!keys.insert(e.key).second) fail("duplicate key '" + e.key + "'");
    width = std::max(width, e.key.size());
  }

  std::string out = "# " + std::string(kNamePrefix) + " " + trim(file.name) + "\n";
  bool has_columns = false;
  for (const auto& h : file.header) {
    if (h.find('\n') != std::string::npos) fail("header line spans lines");
    has_columns = has_columns || h.rfind("columns:", 0) == 0;
    out += "# " + h + "\n";
  }
  if (!has_columns) out += std::string("# ") + kColumns + "\n";
  for (const auto& e : file.entries) {
    char buf[128];
    std::snprintf(buf, sizeof buf, "%-*s  %-24s  %-8s  %-8s  ", static_cast<int>(width), e.key.c_str(),
                  format("%.17g", e.value).c_str(), format("%.3g", e.rel_tol).c_str(),
                  format("%.3g", e.abs_tol).c_str());
    out += buf + trim(e.justification) + "\n";
  }

  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  {
    std::ofstream os(tmp, std::ios::binary | std::ios::trunc);
    os << out;
    os.close();
    if (!os) {
      std::filesystem::remove(tmp);
      fail("cannot write temporary file '" + tmp + "'");
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp);
    fail(ec.message());
  }
}

std::vector<std::string> golden_header(const std::string& inputs, const std::string& by) {
  char date[16];
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  std::strftime(date, sizeof date, "%Y-%m-%d", &utc);
  return {std::string("code_version: ") + build::code_version + "   generated: " + date + "   by: " + by,
          "inputs: " + inputs, kColumns};
}

std::vector<Mismatch> compare_golden(const GoldenFile& reference, const GoldenFile& candidate) {
  std::unordered_map<std::string, const GoldenEntry*> actual;
  for (const auto& e : candidate.entries) actual.emplace(e.key, &e);
  const double nan = std::numeric_limits<double>::quiet_NaN();

  std::vector<Mismatch> out;
  for (const auto& ref : reference.entries) {
    const double allowed = std::max(ref.rel_tol * std::fabs(ref.value), ref.abs_tol);
    const double scale = ref.value != 0.0 ? std::fabs(ref.value) : 1.0;  // absolute fall-back at 0
    const auto it = actual.find(ref.key);
    if (it == actual.end()) {
      out.push_back({ref.key, ref.value, nan, nan, allowed / scale, "missing"});
      continue;
    }
    const double a = it->second->value;
    const double diff = std::fabs(a - ref.value);
    // Decide in absolute terms (no rounding from the division); negated so NaN fails.
    const char* what = !std::isfinite(a) ? "not finite" : !(diff <= allowed) ? "out of tolerance" : nullptr;
    if (what) out.push_back({ref.key, ref.value, a, diff / scale, allowed / scale, what});
  }
  return out;
}

std::string format_mismatches(const std::vector<Mismatch>& mismatches) {
  std::string out;
  for (const auto& m : mismatches) {
    out += "  " + m.key + ": ";
    if (m.what == "missing") {
      out += "missing from candidate (expected " + format("%.17g", m.expected) + ")\n";
      continue;
    }
    const char* err_name = m.expected != 0.0 ? "relative error " : "absolute error ";
    out += m.what + ": expected " + format("%.17g", m.expected) + ", actual " + format("%.17g", m.actual) +
           ", " + err_name + format("%.3g", m.rel_err) + " > allowed " + format("%.3g", m.allowed) + "\n";
  }
  return out;
}

}  // namespace cdrheo::io
