#include "report/text_table.hpp"

#include <fstream>
#include <map>

#include "base/error.hpp"
#include "io/table.hpp"
#include "report/html.hpp"

namespace cdrheo::report {
namespace {

const auto& words = io::split_words;

}  // namespace

TextTable read_text_table(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Error("cannot read '" + path + "'");
  TextTable t;
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) lines.push_back(line);
  std::vector<std::vector<std::string>> data;
  std::string column_line;
  bool column_line_taken = false;
  for (const auto& line : lines) {
    if (line[0] == '#') {
      const std::size_t start = line.find_first_not_of("# ");
      const std::string text = start == std::string::npos ? "" : line.substr(start);
      if (data.empty()) {
        if (!column_line.empty()) t.comments.push_back(column_line);
        column_line = text;
      } else {
        t.comments.push_back(text);  // trailing notes (e.g. the CPU model)
      }
      continue;
    }
    data.push_back(words(line));
  }
  // The most common row width decides whether the column line fits.
  std::map<std::size_t, int> widths;
  for (const auto& r : data) ++widths[r.size()];
  std::size_t width = 0;
  int best = 0;
  for (const auto& [w, n] : widths)
    if (n > best) best = n, width = w;
  const auto names = words(column_line);
  if (!names.empty() && (names.size() == width || names.size() + 1 == width)) {
    t.columns = names;
    t.leading_name = names.size() + 1 == width;
    column_line_taken = true;
  }
  if (!column_line_taken && !column_line.empty()) t.comments.push_back(column_line);
  for (const auto& line : lines) {
    if (line[0] == '#') continue;
    auto r = words(line);
    if (!t.columns.empty() && r.size() != width) {  // a message row: name, then the text
      const std::size_t first_end = line.find_first_of(" \t");
      const std::string name = line.substr(0, first_end);
      const std::size_t rest = line.find_first_not_of(" \t", first_end == std::string::npos ? line.size() : first_end);
      r = {name, rest == std::string::npos ? "" : line.substr(rest)};
    }
    t.rows.push_back(std::move(r));
  }
  return t;
}

std::string text_table_html(const TextTable& t) {
  std::string s;
  for (const auto& c : t.comments) s += "<p class=\"note\">" + escape(c) + "</p>\n";
  if (t.columns.empty()) {
    s += "<pre>";
    for (const auto& r : t.rows) {
      for (std::size_t i = 0; i < r.size(); ++i) s += (i ? " " : "") + escape(r[i]);
      s += "\n";
    }
    return s + "</pre>\n";
  }
  const std::size_t ncols = t.columns.size() + (t.leading_name ? 1 : 0);
  s += "<div class=\"scroll\"><table class=\"data\"><thead><tr>";
  if (t.leading_name) s += "<th>case</th>";
  for (const auto& c : t.columns) s += "<th>" + escape(c) + "</th>";
  s += "</tr></thead><tbody>\n";
  for (const auto& r : t.rows) {
    s += "<tr>";
    if (r.size() == ncols) {
      for (const auto& cell : r) s += "<td>" + escape(cell) + "</td>";
    } else {
      s += "<td>" + escape(r.empty() ? "" : r[0]) + "</td><td class=\"message\" colspan=\"" +
           std::to_string(ncols - 1) + "\">" + escape(r.size() > 1 ? r[1] : "") + "</td>";
    }
    s += "</tr>\n";
  }
  return s + "</tbody></table></div>\n";
}

}  // namespace cdrheo::report
