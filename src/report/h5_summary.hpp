#pragma once
// What the report shows of a figure's HDF5 file, found generically so that
// any driver's output is summarised without knowing its layout: provenance
// (the root attributes), every scalar with an error bar (attribute pairs
// X / X_err, standard errors, and X / X_sd or X_mean / X_sd, spreads), every
// group of 1-D datasets with error columns (sweeps, profiles), and the
// solver's trust flags and the groups of fit results.
#include <string>
#include <utility>
#include <vector>

namespace cdrheo::report {

struct ValueWithError {
  std::string group;  // HDF5 group, e.g. "/gd_low/steady"
  std::string name;   // quantity, e.g. "p_over_gd2"
  double value = 0, error = 0;
  bool spread = false;  // error is a standard deviation (X_sd), not a standard error (X_err)
};

struct ErrorTable {
  std::string group;
  std::vector<std::string> names;           // shown columns
  std::vector<std::vector<double>> values;  // values[column][row]
  std::vector<std::vector<double>> errors;  // errors[column] empty if the column has none
};

// Every attribute of a group whose name contains "fit" (fit parameters,
// chi2, ranges), as text.
struct FitGroup {
  std::string group;
  std::vector<std::pair<std::string, std::string>> attrs;
};

struct H5Summary {
  std::vector<std::pair<std::string, std::string>> root;  // root attributes as text, name order
  std::vector<ValueWithError> values;
  std::vector<ErrorTable> tables;
  std::vector<FitGroup> fits;
  std::vector<std::string> warnings;  // "trusted = 0" flags and their reasons
  // Sweep groups whose points combine replicas: the group and the replicas per point.
  std::vector<std::pair<std::string, long>> replicas;
};

// Throws cdrheo::Error if the file cannot be read. Tables longer than
// max_rows are left out (they are series, not key numbers).
H5Summary summarize_h5(const std::string& path, std::size_t max_rows = 60);

}  // namespace cdrheo::report
