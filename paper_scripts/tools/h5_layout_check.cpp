// h5_layout_check: checks the figure outputs against docs/hdf5_layout.md.
// Every documented group, dataset and attribute must be in the output of its
// driver, <outputs>/<driver>/<driver>.h5; exit 1 listing what is missing.
// Items in a file that the doc does not mention are counted (not an error).
// --list FILE prints a file's items in the doc's table syntax (with --doc and
// --driver: only the undocumented ones), to write or extend the doc.
#include <cstdio>
#include <filesystem>
#include <string>

#include "cli/cli.hpp"
#include "base/error.hpp"
#include "report/h5_layout.hpp"

int main(int argc, char** argv) {
  return cdrheo::app::run_main("h5_layout_check", argc, argv, [](cdrheo::app::Cli& cli) {
    cli.app().description("Checks that every item of docs/hdf5_layout.md is in the drivers' HDF5 outputs.");
    std::string doc = "docs/hdf5_layout.md", outputs = "out", list, driver;
    bool quiet = false;
    cli.add_string("--doc", doc, "the layout doc (its tables are the list)");
    cli.add_string("--outputs", outputs, "folder holding <driver>/<driver>.h5");
    cli.add_string("--list", list, "print the items of this HDF5 file in the doc's syntax instead");
    cli.add_string("--driver", driver, "with --list: leave out the items documented for this driver");
    cli.add_flag("--quiet", quiet, "print problems only");
    cli.parse();
    namespace fs = std::filesystem;
    if (!list.empty()) {
      std::vector<cdrheo::report::LayoutItem> documented;
      if (!driver.empty()) documented = cdrheo::report::read_layout(doc).drivers[driver];
      for (const auto& row : cdrheo::report::list_layout(list, documented)) std::printf("%s\n", row.c_str());
      return 0;
    }
    const auto layout = cdrheo::report::read_layout(doc);
    std::size_t problems = 0, items = 0;
    for (const auto& [name, rows] : layout.drivers) {
      const fs::path file = fs::path(outputs) / name / (name + ".h5");
      if (!fs::exists(file)) {
        std::printf("%s: no output %s (run the driver or its golden test first)\n", name.c_str(), file.c_str());
        ++problems;
        continue;
      }
      const auto found = cdrheo::report::check_layout(file.string(), rows);
      for (const auto& p : found) std::printf("%s: %s\n", name.c_str(), p.c_str());
      problems += found.size();
      items += rows.size();
      if (!quiet)
        std::printf("%s: %zu documented items checked, %zu problems; %zu items in the file not documented\n", name.c_str(),
                    rows.size(), found.size(), cdrheo::report::list_layout(file.string(), rows).size());
    }
    for (const auto& e : fs::directory_iterator(outputs))
      if (e.is_directory() && fs::exists(e.path() / (e.path().filename().string() + ".h5")) &&
          !layout.drivers.count(e.path().filename().string()) && !quiet)
        std::printf("%s: not documented in %s\n", e.path().filename().c_str(), doc.c_str());
    std::printf("h5_layout_check: %zu drivers, %zu items, %zu problems\n", layout.drivers.size(), items, problems);
    return problems == 0 ? 0 : 1;
  });
}
