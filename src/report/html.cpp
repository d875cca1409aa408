#include "report/html.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>

namespace cdrheo::report {

std::string escape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string url(const std::string& relative_path) {
  static const char* hex = "0123456789ABCDEF";
  std::string out;
  for (unsigned char c : relative_path) {
    const bool plain = std::isalnum(c) || c == '/' || c == '.' || c == '_' || c == '-';
    if (plain) {
      out += static_cast<char>(c);
    } else {
      out += '%';
      out += hex[c >> 4];
      out += hex[c & 15];
    }
  }
  return out;
}

std::string table(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows,
                  const std::string& css_class) {
  std::string s = css_class.empty() ? "<table>" : "<table class=\"" + escape(css_class) + "\">";
  s += "<thead><tr>";
  for (const auto& h : header) s += "<th>" + escape(h) + "</th>";
  s += "</tr></thead><tbody>\n";
  for (const auto& row : rows) {
    s += "<tr>";
    for (const auto& cell : row) s += "<td>" + escape(cell) + "</td>";
    s += "</tr>\n";
  }
  return s + "</tbody></table>\n";
}

std::string number(double value) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", value);
  return buf;
}

namespace {

// value ± error at a fixed decimal place (place < 0: decimals; >= 0: rounded to 10^place).
std::string at_place(double value, double error, int place) {
  char v[48], e[48];
  const int decimals = place < 0 ? -place : 0;
  const double unit = std::pow(10.0, place);
  std::snprintf(v, sizeof v, "%.*f", decimals, std::round(value / unit) * unit);
  std::snprintf(e, sizeof e, "%.*f", decimals, std::round(error / unit) * unit);
  return std::string(v) + " ± " + e;
}

}  // namespace

std::string with_error(double value, double error) {
  if (!std::isfinite(value) || !(std::isfinite(error) && error > 0)) return number(value);
  // Decimal place of the error's second significant digit.
  const int place = static_cast<int>(std::floor(std::log10(error))) - 1;
  const double biggest = std::max(std::fabs(value), error);
  const int magnitude = static_cast<int>(std::floor(std::log10(biggest)));
  if (magnitude >= -3 && magnitude <= 6) return at_place(value, error, place);
  // Very small or large: a common power of ten, "(1.23 ± 0.05)e-09".
  const double scale = std::pow(10.0, magnitude);
  char exp[16];
  std::snprintf(exp, sizeof exp, "e%+03d", magnitude);
  return "(" + at_place(value / scale, error / scale, place - magnitude) + ")" + exp;
}

}  // namespace cdrheo::report
