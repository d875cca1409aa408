#pragma once
// The HDF5 form of the pieces of a run's state that both checkpoints and
// stored points hold: grains, the shear series, configurations.
#include <string>
#include <vector>

#include "io/h5file.hpp"
#include "run/shear_point.hpp"

namespace cdrheo::app {

void write_grains(io::H5Writer& h5, const std::string& group, const Grains& g);
Grains read_grains(const io::H5Reader& h5, const std::string& group);
void write_series(io::H5Writer& h5, const std::string& group, const ShearSeries& s);
ShearSeries read_series(const io::H5Reader& h5, const std::string& group);
void write_snapshots(io::H5Writer& h5, const std::string& group, const std::vector<Snapshot>& snaps);
std::vector<Snapshot> read_snapshots(const io::H5Reader& h5, const std::string& group);

}  // namespace cdrheo::app
