#include "io/table.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <system_error>

#include "base/error.hpp"

namespace cdrheo::io {

std::vector<std::string> split_words(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

namespace {

bool has_space(const std::string& s) {
  return s.find_first_of(" \t\r\n\v\f") != std::string::npos;
}

}  // namespace

void write_table(const std::string& path, const std::vector<std::string>& column_names,
                 const std::vector<std::vector<double>>& columns,
                 const std::vector<std::string>& header_comment_lines) {
  const std::string where = "table '" + path + "'";
  if (column_names.size() != columns.size())
    throw Error(where + ": " + std::to_string(column_names.size()) + " names for " +
                std::to_string(columns.size()) + " columns");
  for (std::size_t c = 0; c < columns.size(); ++c) {
    if (column_names[c].empty() || has_space(column_names[c]))
      throw Error(where + ": invalid column name '" + column_names[c] + "'");
    if (columns[c].size() != columns[0].size())
      throw Error(where + ": column '" + column_names[c] + "' has " +
                  std::to_string(columns[c].size()) + " rows, column '" + column_names[0] +
                  "' has " + std::to_string(columns[0].size()));
  }

  const std::string tmp = path + ".tmp-" + std::to_string(::getpid());
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(tmp.c_str(), "w"), std::fclose);
  if (!f) throw Error("cannot write " + where + ": " + std::strerror(errno));

  for (const std::string& line : header_comment_lines) {
    std::fputs("#", f.get());
    if (!line.empty()) std::fputs(" ", f.get());
    for (char ch : line) {  // keep embedded newlines inside the comment
      std::fputc(ch, f.get());
      if (ch == '\n') std::fputs("# ", f.get());
    }
    std::fputc('\n', f.get());
  }
  std::fputs("#", f.get());
  for (const std::string& name : column_names) std::fprintf(f.get(), " %s", name.c_str());
  std::fputc('\n', f.get());
  const std::size_t rows = columns.empty() ? 0 : columns[0].size();
  for (std::size_t r = 0; r < rows; ++r) {
    for (std::size_t c = 0; c < columns.size(); ++c)
      std::fprintf(f.get(), c ? " %.17g" : "%.17g", columns[c][r]);
    std::fputc('\n', f.get());
  }

  const bool written = !std::ferror(f.get());
  const bool ok = (std::fclose(f.release()) == 0) && written;
  std::error_code ec;
  if (ok) std::filesystem::rename(tmp, path, ec);
  if (!ok || ec) {
    std::remove(tmp.c_str());
    throw Error("cannot write " + where + ": " + (ok ? ec.message() : "write error"));
  }
}

const std::vector<double>& Table::column(const std::string& name) const {
  for (std::size_t c = 0; c < names.size(); ++c)
    if (names[c] == name) return columns[c];
  std::string have;
  for (const std::string& n : names) have += " " + n;
  throw Error("table has no column '" + name + "' (columns:" + have + ")");
}

Table read_table(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Error("cannot read table '" + path + "': " + std::strerror(errno));
  Table t;
  std::string header;  // the last comment line before the data is the header
  bool in_data = false;
  std::string line;
  for (std::size_t lineno = 1; std::getline(in, line); ++lineno) {
    const std::vector<std::string> words = split_words(line);
    if (words.empty()) continue;
    if (words[0][0] == '#') {
      if (!in_data) header = line.substr(line.find('#') + 1);
      continue;
    }
    if (!in_data) {
      in_data = true;
      t.names = split_words(header);
      t.columns.resize(t.names.size());
    }
    const std::string at = "table '" + path + "' line " + std::to_string(lineno);
    if (words.size() != t.names.size())
      throw Error(at + ": " + std::to_string(words.size()) + " values for " +
                  std::to_string(t.names.size()) + " columns");
    for (std::size_t c = 0; c < words.size(); ++c) {
      char* end = nullptr;
      const double v = std::strtod(words[c].c_str(), &end);
      if (*end != '\0') throw Error(at + ": '" + words[c] + "' is not a number");
      t.columns[c].push_back(v);
    }
  }
  if (!in_data) {  // header only, zero rows
    t.names = split_words(header);
    t.columns.resize(t.names.size());
  }
  return t;
}

}  // namespace cdrheo::io
