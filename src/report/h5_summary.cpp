#include "report/h5_summary.hpp"

#include <algorithm>
#include <cctype>
#include <map>
#include <set>

#include "io/h5file.hpp"
#include "report/html.hpp"

namespace cdrheo::report {
namespace {

using io::H5Reader;

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() > tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

std::string base_of(const std::string& s, const std::string& tail) { return s.substr(0, s.size() - tail.size()); }

std::string child_path(const std::string& group, const std::string& name) {
  return group == "/" ? "/" + name : group + "/" + name;
}

std::string attr_text(const H5Reader& h5, const std::string& obj, const std::string& name) {
  try {
    if (h5.attr_is_string(obj, name)) return h5.attr_string(obj, name);
    return number(h5.attr_double(obj, name));
  } catch (const std::exception&) {
    return "(not a scalar)";
  }
}

// Scalar numeric attributes of one object, by name; strings and arrays skipped.
std::map<std::string, double> numeric_attrs(const H5Reader& h5, const std::string& obj) {
  std::map<std::string, double> out;
  for (const auto& name : h5.attr_names(obj)) {
    try {
      if (!h5.attr_is_string(obj, name)) out[name] = h5.attr_double(obj, name);
    } catch (const std::exception&) {  // not a scalar number: not a key number either
    }
  }
  return out;
}

void collect_values(const H5Reader& h5, const std::string& group, H5Summary& s) {
  const auto attrs = numeric_attrs(h5, group);
  std::set<std::string> used;
  for (const auto& [name, v] : attrs) {
    if (ends_with(name, "_err") || ends_with(name, "_sd")) continue;
    if (auto e = attrs.find(name + "_err"); e != attrs.end()) {
      s.values.push_back({group, name, v, e->second, false});
    } else if (auto d = attrs.find(name + "_sd"); d != attrs.end()) {
      s.values.push_back({group, name, v, d->second, true});
    } else if (ends_with(name, "_mean")) {
      const std::string base = base_of(name, "_mean");
      if (auto b = attrs.find(base + "_sd"); b != attrs.end()) s.values.push_back({group, base, v, b->second, true});
    }
  }
  if (auto t = attrs.find("trusted"); t != attrs.end() && t->second == 0) {
    std::string why = "solver not trusted";
    if (h5.has_attr(group, "distrust_reason")) why += ": " + attr_text(h5, group, "distrust_reason");
    s.warnings.push_back(group + ": " + why);
  }
}

void collect_table(const H5Reader& h5, const std::string& group, const std::vector<std::string>& datasets,
                   std::size_t max_rows, H5Summary& s) {
  std::map<std::string, std::size_t> length;  // 1-D datasets only
  for (const auto& d : datasets) {
    const auto shape = h5.shape(child_path(group, d));
    if (shape.size() == 1) length[d] = shape[0];
  }
  // The table's row count: that of the first column with an error partner.
  std::size_t rows = 0;
  for (const auto& [name, n] : length)
    if (ends_with(name, "_err") && length.count(base_of(name, "_err")) && length.at(base_of(name, "_err")) == n) {
      rows = n;
      break;
    }
  if (rows == 0 || rows > max_rows) return;
  ErrorTable t;
  t.group = group;
  for (const auto& [name, n] : length) {
    if (n != rows) continue;
    if (ends_with(name, "_err") && length.count(base_of(name, "_err"))) continue;  // shown beside its value
    t.names.push_back(name);
    t.values.push_back(h5.read_doubles(child_path(group, name)));
    const std::string err = name + "_err";
    t.errors.push_back(length.count(err) && length.at(err) == rows ? h5.read_doubles(child_path(group, err))
                                                                   : std::vector<double>{});
    if (name == "trusted") {
      const auto& flags = t.values.back();
      const auto bad = std::count(flags.begin(), flags.end(), 0.0);
      if (bad > 0)
        s.warnings.push_back(group + ": " + std::to_string(bad) + " of " + std::to_string(rows) +
                             " points flagged trusted = 0 (drawn open in the figure)");
    }
  }
  s.tables.push_back(std::move(t));
}

bool is_fit_group(const std::string& group) {
  std::string leaf = group.substr(group.rfind('/') + 1);
  for (char& c : leaf) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return leaf.find("fit") != std::string::npos;
}

void walk(const H5Reader& h5, const std::string& group, std::size_t max_rows, H5Summary& s) {
  if (const std::size_t slash = group.rfind('/');
      group.substr(slash + 1) == "replicas" && h5.has_attr(group, "count"))
    s.replicas.emplace_back(slash == 0 ? "/" : group.substr(0, slash), static_cast<long>(h5.attr_double(group, "count")));
  collect_values(h5, group, s);
  if (is_fit_group(group)) {
    FitGroup f{group, {}};
    for (const auto& name : h5.attr_names(group)) f.attrs.emplace_back(name, attr_text(h5, group, name));
    s.fits.push_back(std::move(f));
  }
  std::vector<std::string> datasets;
  for (const auto& m : h5.members(group)) {
    if (m.kind == H5Reader::Kind::group) walk(h5, child_path(group, m.name), max_rows, s);
    if (m.kind == H5Reader::Kind::dataset) datasets.push_back(m.name);
  }
  if (!datasets.empty()) collect_table(h5, group, datasets, max_rows, s);
}

}  // namespace

H5Summary summarize_h5(const std::string& path, std::size_t max_rows) {
  H5Reader h5(path);
  H5Summary s;
  for (const auto& name : h5.attr_names("/")) s.root.emplace_back(name, attr_text(h5, "/", name));
  walk(h5, "/", max_rows, s);
  return s;
}

}  // namespace cdrheo::report
