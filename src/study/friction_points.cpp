#include "study/friction_points.hpp"

#include "base/format.hpp"

namespace cdrheo::app {

const FrictionPoints* find_friction(const std::vector<FrictionPoints>& list, double mu) {
  for (const auto& f : list)
    if (f.mu == mu) return &f;
  return nullptr;
}

FrictionPoints* find_friction(std::vector<FrictionPoints>& list, double mu) {
  for (auto& f : list)
    if (f.mu == mu) return &f;
  return nullptr;
}

std::string friction_list_text(const std::vector<FrictionPoints>& list) {
  std::string s;
  for (const auto& f : list) s += (s.empty() ? "mu = " : ", ") + fmt("%g", f.mu);
  return s.empty() ? "no friction" : s;
}

std::string point_counts_text(const std::vector<FrictionPoints>& list) {
  std::string s;
  for (const auto& f : list) s += (s.empty() ? "" : "+") + std::to_string(f.values.size());
  return s.empty() ? "0" : s;
}

}  // namespace cdrheo::app
