#pragma once
// The benchmark and stress result files in bench/results/ are text tables:
// "# " comment lines, the last of which before the data names the columns,
// then whitespace-separated rows (a row may have one leading unnamed column,
// e.g. the case name of the stress table, or be a free-text message).
#include <string>
#include <vector>

namespace cdrheo::report {

struct TextTable {
  std::vector<std::string> comments;  // comment lines without "# ", column line excluded
  std::vector<std::string> columns;   // empty if no column line fits the rows
  std::vector<std::vector<std::string>> rows;  // cells; a message row is one cell
  bool leading_name = false;          // rows carry one unnamed first column
};

// Throws cdrheo::Error if the file cannot be read.
TextTable read_text_table(const std::string& path);

// HTML of the table (or of its lines in a <pre> if no column line fits).
std::string text_table_html(const TextTable& table);

}  // namespace cdrheo::report
