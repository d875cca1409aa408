#pragma once
// The documented HDF5 layout (docs/hdf5_layout.md) as data: the doc's tables
// are the machine-readable list, so the doc and its test cannot drift.
//
// Doc syntax: a heading "### Block `name`" starts a reusable block whose paths
// are relative; any other "### `figNN_name`" heading starts a driver's section
// with absolute paths. Each table row "| `path` | kind | units | meaning |"
// is one item:
//   group, dataset        path of the object
//   attr                  GROUP@NAME (the root is "/@NAME")
//   stat                  GROUP@NAME: attributes NAME, NAME_err, NAME_n, NAME_block
//   block:NAME            the block's items under the group `path`
// For a dataset with a "units" attribute, the units cell must equal it.
#include <map>
#include <string>
#include <vector>

namespace cdrheo::report {

struct LayoutItem {
  std::string path;   // absolute after expansion; "GROUP@NAME" for attributes
  std::string kind;   // group, dataset, attr, stat
  std::string units;
  std::string where;  // doc file:line, for messages
};

struct Layout {
  std::map<std::string, std::vector<LayoutItem>> drivers;  // expanded items per driver
};

// Throws cdrheo::Error naming the line of a malformed row or unknown block.
Layout read_layout(const std::string& doc_path);

// Problems with one file against one driver's items; empty = all found.
std::vector<std::string> check_layout(const std::string& h5_path, const std::vector<LayoutItem>& items);

// Every group, dataset and attribute of a file as doc rows (for writing the
// doc); items covered by `documented` are left out when it is not empty.
std::vector<std::string> list_layout(const std::string& h5_path, const std::vector<LayoutItem>& documented = {});

}  // namespace cdrheo::report
