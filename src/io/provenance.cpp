#include "io/provenance.hpp"

#include "cdrheo_version.hpp"

namespace cdrheo::io {

std::string code_version() { return build::code_version; }
std::string simulation_version() { return build::simulation_version; }

void write_provenance(H5Writer& h5, const Provenance& p) {
  h5.attr("/", "program", p.program);
  h5.attr("/", "code_version", std::string(build::code_version));
  h5.attr("/", "simulation_version", std::string(build::simulation_version));
  h5.attr("/", "compiler", std::string(build::compiler));
  h5.attr("/", "flags", std::string(build::flags));
  h5.attr("/", "preset", p.preset);
  h5.attr("/", "seed", static_cast<std::int64_t>(p.seed));
  if (!p.study_file.empty()) {
    h5.attr("/", "study_file", p.study_file);
    h5.attr("/", "study_text", p.study_text);
    h5.attr("/", "study_hash", p.study_hash);
    h5.attr("/", "overrides", p.overrides);
  }
  h5.attr("/", "generator", std::string("cdrheo: Contact Dynamics reproduction of Lois, Lemaitre, Carlson, PRE 72, 051303 (2005)"));
}

std::vector<std::string> provenance_lines(const Provenance& p) {
  return {"program: " + p.program, "code_version: " + std::string(build::code_version),
          "compiler: " + std::string(build::compiler) + "  flags: " + std::string(build::flags),
          "preset: " + p.preset + "  seed: " + std::to_string(p.seed)};
}

}  // namespace cdrheo::io
