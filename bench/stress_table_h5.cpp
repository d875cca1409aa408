// The stability stress table (bench/stress.sh writes it as text, one line
// per case) as HDF5, with the provenance of the build that ran it:
//   /case/<name>      attributes: status ("ran" or "stopped"), message (the
//                     one-line error of a stopped case), and one double
//                     attribute per column of a case that ran;
//   /table/<column>   one dataset per numeric column over all cases in the
//                     table's order (NaN where the case stopped), with the
//                     case names in attribute "cases", joined by '|'.
// Usage: stress_table_h5 --in bench/results/stress.txt --out-file bench/results/stress.h5
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "cli/cli.hpp"
#include "base/error.hpp"
#include "io/h5file.hpp"
#include "io/provenance.hpp"

using namespace cdrheo;

namespace {

struct StressCase {
  std::string name, status, message;
  std::vector<double> values;  // one per column, for a case that ran
};

struct StressTable {
  std::vector<std::string> columns;  // after "name status"
  std::vector<StressCase> cases;
};

StressTable read_stress_table(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Error("cannot open stress table '" + path + "'");
  StressTable t;
  std::string line;
  int lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    if (line.empty()) continue;
    std::istringstream ls(line);
    if (line[0] == '#') {
      std::string hash, first;
      ls >> hash >> first;
      if (first == "status") {  // the column line: "# status N nu mu ..."
        for (std::string c; ls >> c;) t.columns.push_back(c);
      }
      continue;
    }
    if (t.columns.empty()) throw Error(path + ":" + std::to_string(lineno) + ": case before the '# status ...' column line");
    StressCase c;
    ls >> c.name >> c.status;
    if (c.status == "ran") {
      for (std::string tok; ls >> tok;) {
        char* end = nullptr;
        const double v = std::strtod(tok.c_str(), &end);
        if (end == tok.c_str() || *end != '\0')
          throw Error(path + ":" + std::to_string(lineno) + ": '" + tok + "' is not a number");
        c.values.push_back(v);
      }
      if (c.values.size() != t.columns.size())
        throw Error(path + ":" + std::to_string(lineno) + ": " + std::to_string(c.values.size()) + " values for " +
                    std::to_string(t.columns.size()) + " columns");
    } else if (c.status.rfind("stopped", 0) == 0) {
      std::getline(ls, c.message);
      c.message.erase(0, c.message.find_first_not_of(' '));
      c.status = "stopped";
    } else {
      throw Error(path + ":" + std::to_string(lineno) + ": unknown status '" + c.status + "'");
    }
    t.cases.push_back(std::move(c));
  }
  if (t.cases.empty()) throw Error("stress table '" + path + "' has no cases");
  return t;
}

}  // namespace

int main(int argc, char** argv) {
  return app::run_main("stress_table_h5", argc, argv, [](app::Cli& cli) {
    std::string in_path, out_path;
    cli.common();  // --quiet and the other common options are accepted (and unused)
    cli.add_string("--in", in_path, "stress table written by bench/stress.sh");
    cli.add_string("--out-file", out_path, "HDF5 file to write");
    cli.parse();
    if (in_path.empty() || out_path.empty()) throw Error("--in and --out-file are both required");
    io::H5Writer h5(out_path);  // first, so an unwritable destination is named before any work
    const StressTable t = read_stress_table(in_path);
    io::Provenance prov;
    prov.program = "stress_table_h5 (bench/stress.sh)";
    prov.preset = "stress";
    prov.seed = 1;
    io::write_provenance(h5, prov);
    std::string names;
    std::vector<std::vector<double>> col(t.columns.size());
    for (const StressCase& c : t.cases) {
      const std::string g = "/case/" + c.name;
      h5.attr(g, "status", c.status);
      h5.attr(g, "message", c.message);
      for (std::size_t k = 0; k < t.columns.size(); ++k) {
        const double v = c.values.empty() ? std::numeric_limits<double>::quiet_NaN() : c.values[k];
        if (!c.values.empty()) h5.attr(g, t.columns[k], v);
        col[k].push_back(v);
      }
      names += (names.empty() ? "" : "|") + c.name;
    }
    for (std::size_t k = 0; k < t.columns.size(); ++k) {
      h5.dataset("/table/" + t.columns[k], col[k]);
      h5.dataset_attr("/table/" + t.columns[k], "cases", names);
    }
    h5.commit();
    return 0;
  });
}
