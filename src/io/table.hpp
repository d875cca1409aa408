#pragma once
// Plain whitespace-separated tables for gnuplot:
//
//   # <comment line>            (provenance etc., zero or more)
//   # name1 name2 ...           (column header: the last comment line)
//   v11 v21 ...                 (one row per line, "%.17g": doubles round-trip exactly)
#include <string>
#include <vector>

namespace cdrheo::io {

// Writes atomically (temporary "<path>.tmp-<pid>", then rename). Throws
// cdrheo::Error if the columns differ in length or count from the names, if
// a name is empty or contains whitespace, or if the file cannot be written.
void write_table(const std::string& path, const std::vector<std::string>& column_names,
                 const std::vector<std::vector<double>>& columns,
                 const std::vector<std::string>& header_comment_lines = {});

struct Table {
  std::vector<std::string> names;
  std::vector<std::vector<double>> columns;
  // The column called `name`; throws cdrheo::Error if there is none.
  const std::vector<double>& column(const std::string& name) const;
};

// Reads a table written by write_table (blank lines are skipped).
Table read_table(const std::string& path);

// The whitespace-separated words of a line.
std::vector<std::string> split_words(const std::string& line);

}  // namespace cdrheo::io
