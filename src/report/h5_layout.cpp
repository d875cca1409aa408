#include "report/h5_layout.hpp"

#include <fstream>
#include <set>

#include "base/error.hpp"
#include "io/h5file.hpp"

namespace cdrheo::report {
namespace {

using io::H5Reader;

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t");
  if (a == std::string::npos) return "";
  const auto b = s.find_last_not_of(" \t");
  return s.substr(a, b - a + 1);
}

std::string unquote(const std::string& s) {
  std::string t = trim(s);
  if (t.size() >= 2 && t.front() == '`' && t.back() == '`') t = t.substr(1, t.size() - 2);
  return t;
}

// Cells of a Markdown table row; "\|" is a literal bar inside a cell.
std::vector<std::string> cells(const std::string& row) {
  std::vector<std::string> out;
  std::string cell;
  bool started = false;
  for (std::size_t k = 0; k < row.size(); ++k) {
    if (row[k] == '\\' && k + 1 < row.size() && row[k + 1] == '|') {
      cell += '|';
      ++k;
    } else if (row[k] == '|') {
      if (started) out.push_back(trim(cell));
      started = true;
      cell.clear();
    } else {
      cell += row[k];
    }
  }
  return out;
}

// prefix "" (a driver's own rows): rel is absolute already. Otherwise rel is
// relative to the group prefix: "params", "params@N" or "@N" (the group's own).
std::string join_path(const std::string& prefix, const std::string& rel) {
  if (prefix.empty()) return rel;
  if (rel.empty()) return prefix;
  if (rel[0] == '@') return prefix + rel;
  return (prefix == "/" ? "" : prefix) + "/" + rel;
}

struct Section {
  bool block = false;
  std::string name;
  std::vector<LayoutItem> rows;  // kind may be block:NAME
};

void expand(const std::map<std::string, Section>& blocks, const std::vector<LayoutItem>& rows, const std::string& prefix,
            std::vector<LayoutItem>& out, int depth) {
  if (depth > 8) throw Error("hdf5 layout: blocks nest too deeply (a block includes itself?)");
  for (const auto& r : rows) {
    const std::string path = join_path(prefix, r.path);
    if (r.kind.rfind("block:", 0) == 0) {
      const auto it = blocks.find(r.kind.substr(6));
      if (it == blocks.end()) throw Error(r.where + ": unknown block '" + r.kind.substr(6) + "'");
      if (path != "/") out.push_back({path, "group", "", r.where});  // the group the block lives in
      expand(blocks, it->second.rows, path, out, depth + 1);
    } else {
      out.push_back({path, r.kind, r.units, r.where});
    }
  }
}

std::pair<std::string, std::string> split_attr(const std::string& path) {
  const auto at = path.find('@');
  std::string group = path.substr(0, at);
  return {group.empty() ? "/" : group, path.substr(at + 1)};
}

std::string kind_name(H5Reader::Kind k) {
  return k == H5Reader::Kind::group ? "group" : k == H5Reader::Kind::dataset ? "dataset" : "other";
}

void walk(const H5Reader& h5, const std::string& path, bool is_group, std::vector<LayoutItem>& out) {
  if (path != "/") {
    std::string units;
    if (!is_group && h5.has_attr(path, "units") && h5.attr_is_string(path, "units")) units = h5.attr_string(path, "units");
    out.push_back({path, is_group ? "group" : "dataset", units, ""});
  }
  for (const auto& a : h5.attr_names(path))
    if (is_group || a != "units") out.push_back({path + "@" + a, "attr", "", ""});
  if (!is_group) return;
  for (const auto& m : h5.members(path))
    if (m.kind != H5Reader::Kind::other)
      walk(h5, (path == "/" ? "" : path) + "/" + m.name, m.kind == H5Reader::Kind::group, out);
}

}  // namespace

Layout read_layout(const std::string& doc_path) {
  std::ifstream in(doc_path);
  if (!in) throw Error("cannot read the HDF5 layout doc '" + doc_path + "'");
  std::map<std::string, Section> blocks;
  std::vector<Section> drivers;
  Section* current = nullptr;
  std::string line;
  for (int lineno = 1; std::getline(in, line); ++lineno) {
    const std::string where = doc_path + ":" + std::to_string(lineno);
    if (line.rfind("### ", 0) == 0) {
      const auto a = line.find('`'), b = line.find('`', a == std::string::npos ? 0 : a + 1);
      current = nullptr;
      if (a == std::string::npos || b == std::string::npos) continue;  // a heading without a section name
      Section s;
      s.name = line.substr(a + 1, b - a - 1);
      s.block = line.compare(4, 5, "Block") == 0;
      if (s.block) {
        if (blocks.count(s.name)) throw Error(where + ": block '" + s.name + "' defined twice");
        current = &(blocks[s.name] = s);
      } else {
        drivers.push_back(s);
        current = &drivers.back();
      }
      continue;
    }
    if (!current || line.rfind("| `", 0) != 0) continue;
    const auto c = cells(line);
    if (c.size() != 4) throw Error(where + ": expected 4 cells (path, kind, units, meaning), found " + std::to_string(c.size()));
    LayoutItem item{unquote(c[0]), c[1], unquote(c[2]), where};
    static const std::set<std::string> kinds = {"group", "dataset", "attr", "stat"};
    if (!kinds.count(item.kind) && item.kind.rfind("block:", 0) != 0)
      throw Error(where + ": unknown kind '" + item.kind + "'");
    if ((item.kind == "attr" || item.kind == "stat") != (item.path.find('@') != std::string::npos))
      throw Error(where + ": attributes are written GROUP@NAME, groups and datasets without '@'");
    if (!current->block && item.path[0] != '/') throw Error(where + ": driver paths are absolute");
    current->rows.push_back(item);
  }
  Layout layout;
  for (const auto& d : drivers) expand(blocks, d.rows, "", layout.drivers[d.name], 0);
  if (layout.drivers.empty()) throw Error(doc_path + " documents no driver");
  return layout;
}

std::vector<std::string> check_layout(const std::string& h5_path, const std::vector<LayoutItem>& items) {
  std::vector<std::string> problems;
  H5Reader h5(h5_path);
  for (const auto& it : items) {
    const std::string at = it.where + ": ";
    if (it.kind == "group" || it.kind == "dataset") {
      if (!h5.has(it.path)) {
        problems.push_back(at + it.kind + " " + it.path + " is missing");
        continue;
      }
      const std::string parent = it.path.substr(0, it.path.rfind('/'));
      const std::string leaf = it.path.substr(it.path.rfind('/') + 1);
      for (const auto& m : h5.members(parent.empty() ? "/" : parent))
        if (m.name == leaf && kind_name(m.kind) != it.kind)
          problems.push_back(at + it.path + " is a " + kind_name(m.kind) + ", documented as a " + it.kind);
      if (it.kind == "dataset" && h5.has_attr(it.path, "units")) {
        const std::string units = h5.attr_string(it.path, "units");
        if (units != it.units)
          problems.push_back(at + it.path + " has units '" + units + "', documented as '" + it.units + "'");
      }
    } else {
      const auto [group, name] = split_attr(it.path);
      std::vector<std::string> names = {name};
      if (it.kind == "stat") names = {name, name + "_err", name + "_n", name + "_block"};
      for (const auto& n : names)
        if (!h5.has(group) || !h5.has_attr(group, n)) problems.push_back(at + "attribute " + group + "@" + n + " is missing");
    }
  }
  return problems;
}

std::vector<std::string> list_layout(const std::string& h5_path, const std::vector<LayoutItem>& documented) {
  H5Reader h5(h5_path);
  std::vector<LayoutItem> all;
  walk(h5, "/", true, all);
  std::set<std::string> covered;
  for (const auto& d : documented) {
    covered.insert(d.path);
    if (d.kind == "stat")
      for (const char* tail : {"_err", "_n", "_block"}) covered.insert(d.path + tail);
  }
  auto bars = [](std::string s) {  // a literal '|' must not end the cell
    for (std::size_t k = 0; (k = s.find('|', k)) != std::string::npos; k += 2) s.insert(k, "\\");
    return s;
  };
  std::vector<std::string> out;
  for (const auto& it : all)
    if (!covered.count(it.path))
      out.push_back("| `" + it.path + "` | " + it.kind + " | " + (it.units.empty() ? "" : "`" + bars(it.units) + "`") + " |  |");
  return out;
}

}  // namespace cdrheo::report
