#pragma once
// The one exception type the library throws for bad input or an impossible
// request. Drivers catch it in app::run_main and print "<prog>: error: <what>".
#include <stdexcept>
#include <string>

namespace cdrheo {

class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace cdrheo
