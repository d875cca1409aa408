#include "study/study.hpp"

#include <map>
#include <memory>
#include <mutex>

#include "base/error.hpp"

namespace cdrheo::app {

Study read_study(const std::string& file);  // study/study_file.cpp

const StudyFriction* Study::frictionless() const {
  for (const auto& f : frictions)
    if (f.mu == 0) return &f;
  return nullptr;
}

const StudyFriction* Study::frictional() const {
  for (const auto& f : frictions)
    if (f.mu > 0) return &f;
  return nullptr;
}

std::string studies_dir() { return CDRHEO_STUDY_DIR; }

const Study& load_study(const std::string& file) {
  static std::mutex m;
  static std::map<std::string, std::unique_ptr<Study>> read;
  std::lock_guard<std::mutex> lock(m);
  auto& s = read[file];
  if (!s) s = std::make_unique<Study>(read_study(file));
  return *s;
}

const Study& study_of(const CommonOptions& common) {
  return load_study(common.study.empty() ? studies_dir() + "/" + common.preset + ".toml" : common.study);
}

void on_study(Cli& cli, std::function<void(const Study&)> apply) {
  cli.on_preset([apply = std::move(apply)](CommonOptions& common) {
    const Study& s = study_of(common);
    common.seed = s.seed;  // the default: --seed, given, wins
    apply(s);
  });
}

}  // namespace cdrheo::app
