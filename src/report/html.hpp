#pragma once
// The few HTML pieces the report page is made of. Text passed to these
// functions is escaped; callers never write raw markup from data.
#include <string>
#include <vector>

namespace cdrheo::report {

// &, <, >, " escaped: safe in element content and in double-quoted attributes.
std::string escape(const std::string& text);

// Relative URL of a path inside the report folder ("img/fig 1.png" -> "img/fig%201.png").
std::string url(const std::string& relative_path);

// <table> with a header row; cells are plain text (escaped here).
std::string table(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows,
                  const std::string& css_class = "");

// "1.234 ± 0.056": the error to two significant digits, the value to the same
// decimal place; plain %.6g when the error is zero or not finite.
std::string with_error(double value, double error);

// Shortest readable form of a number: %.6g.
std::string number(double value);

}  // namespace cdrheo::report
