#include "run/checkpoint.hpp"

#include "base/error.hpp"
#include "io/h5file.hpp"
#include "run/checkpoint_schema.hpp"

namespace cdrheo::app {

void save_checkpoint(const std::string& path, const ShearCheckpoint& c) {
  io::H5Writer h5(path);
  checkpoint_fields(io::H5Out(h5), c);
  h5.commit();
}

ShearCheckpoint load_checkpoint(const std::string& path) {
  const io::H5Reader h5(path);
  ShearCheckpoint c;
  checkpoint_fields(io::H5In(h5), c);
  const ShearState& s = c.sim;
  const std::size_t n = s.grains.size();
  if (s.ci.size() != s.cj.size() || s.pn.size() != s.ci.size() || s.pt.size() != s.ci.size() ||
      s.verlet.ux.size() != n || s.verlet.uy.size() != n)
    throw Error("'" + path + "' is a corrupt checkpoint (inconsistent array sizes)");
  if (!s.class_begin.empty() && (s.class_begin.back() != s.ci.size() || s.phase_begin.empty() ||
                                 s.phase_begin.back() + 1 != s.class_begin.size()))
    throw Error("'" + path + "' is a corrupt checkpoint (inconsistent solver schedule)");
  for (std::size_t k = 0; k < s.ci.size(); ++k)
    if (s.ci[k] >= n || s.cj[k] >= n) throw Error("'" + path + "' is a corrupt checkpoint (contact index out of range)");
  return c;
}

}  // namespace cdrheo::app
