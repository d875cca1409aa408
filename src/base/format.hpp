#pragma once
// One number as text for messages: fmt("%.3g", x), or fmt(x) as "%g".
#include <cstdio>
#include <string>

namespace cdrheo {

inline std::string fmt(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

inline std::string fmt(double v) { return fmt("%g", v); }

}  // namespace cdrheo
