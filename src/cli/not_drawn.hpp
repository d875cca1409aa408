#pragma once
// A figure the study's points cannot make (figure 9 without a mu = 0
// friction): no run starts; run_main prints "<prog>: not drawn: <why>" and
// exits with kExitNotDrawn, which the figure scripts and the report tell
// apart from a failure.
#include "base/error.hpp"

namespace cdrheo::app {

class NotDrawn : public Error {
 public:
  using Error::Error;
};
inline constexpr int kExitNotDrawn = 4;  // 3 is a run stopped on purpose (--stop-after)

}  // namespace cdrheo::app
