#pragma once
// What the work-precision benchmarks (work_precision, incline_precision)
// share: the grid of time step x solver tolerance with its reference cell,
// the deviations of a cell's averages from the reference's, the Pareto front
// of cost against error, and the results table, written in blocks of equal
// tolerance two blank lines apart (gnuplot's `index`). Benchmark code only.
#include <cstdarg>
#include <cstddef>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <ostream>
#include <string>
#include <vector>

#include "base/error.hpp"
#include "cli/number_list.hpp"
#include "measure/block_average.hpp"
#include "measure/work_precision.hpp"

namespace cdrheo::app {

// A run's averages by name (steady shear values, bulk incline values).
using Averages = std::map<std::string, measure::MeanError>;

// A compared quantity: its name among the averages and its name in a header.
struct Quantity {
  std::string key, label;
};

// Time steps ascending, tolerances descending (parse_grid); the reference
// cell is the smallest step with the tightest tolerance.
struct PrecisionGrid {
  std::vector<double> steps, tols;
  double step_ref = 0, tol_ref = 0;
  bool is_ref(double step, double tol) const { return step == step_ref && tol == tol_ref; }
};

inline PrecisionGrid precision_grid(const std::string& steps, const std::string& steps_option,
                                    const std::string& tols, const std::string& tols_option) {
  const StepTolGrid g = parse_grid(steps, steps_option, tols, tols_option);
  return {g.steps, g.tols, g.steps.front(), g.tols.back()};
}

// The cells run(step, tol) in table order: tolerance by tolerance (one block
// each), time steps ascending within a block.
template <class Run>
auto run_grid(const PrecisionGrid& g, Run&& run) {
  std::vector<decltype(run(0.0, 0.0))> cells;
  for (double tol : g.tols)
    for (double step : g.steps) cells.push_back(run(step, tol));
  return cells;
}

// The deviation of each quantity of `cell` from the reference's.
inline std::vector<measure::Deviation> deviations(const Averages& cell, const Averages& ref,
                                                  const std::vector<Quantity>& quantities) {
  std::vector<measure::Deviation> dev;
  for (const auto& q : quantities) dev.push_back(measure::deviation(cell.at(q.key), ref.at(q.key)));
  return dev;
}

// Which cells are on the Pareto front of cost_of(cell) against error_of(cell);
// an excluded cell (the reference, whose error is zero by construction, or a
// run that failed) never is.
template <class Cell, class Excluded, class Cost, class Err>
std::vector<bool> pareto_front_of(const std::vector<Cell>& cells, Excluded&& excluded, Cost&& cost_of, Err&& error_of) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> cost, err;
  for (const Cell& c : cells) {
    const bool skip = excluded(c);
    cost.push_back(skip ? nan : cost_of(c));
    err.push_back(skip ? nan : error_of(c));
  }
  return measure::pareto_front(cost, err);
}

// "label=mean(error)" of every quantity, space-separated (the reference in a header).
inline void write_values(std::ostream& f, const Averages& values, const std::vector<Quantity>& quantities) {
  for (std::size_t q = 0; q < quantities.size(); ++q) {
    const measure::MeanError& me = values.at(quantities[q].key);
    f << (q ? " " : "") << quantities[q].label << "=" << me.mean << "(" << me.error << ")";
  }
}

// One row of a table, printf-formatted piece by piece.
struct Row {
  char text[1024];
  int n = 0;
  [[gnu::format(printf, 2, 3)]] void add(const char* format, ...) {
    std::va_list args;
    va_start(args, format);
    n += std::vsnprintf(text + n, sizeof text - n, format, args);
    va_end(args);
  }
  // A quantity's columns: its mean and standard error, then its deviation
  // from the reference (rel, its standard error, z).
  void add_quantity(const measure::MeanError& me, const measure::Deviation& d) {
    add(" %.5g %.3g %.4g %.3g %.3g", me.mean, me.error, d.rel, d.rel_err, d.z);
  }
};

// row(i, cells[i]) for every cell, two blank lines before each new tolerance.
template <class Cell, class WriteRow>
void write_blocks(std::ostream& f, const std::vector<Cell>& cells, WriteRow&& row) {
  double last_tol = cells.front().tol;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    if (cells[i].tol != last_tol) f << "\n\n";
    last_tol = cells[i].tol;
    row(i, cells[i]);
  }
}

inline std::ofstream open_table(const std::string& path) {
  std::ofstream f(path);
  if (!f) throw Error("cannot write '" + path + "'");
  return f;
}

inline void check_written(const std::ofstream& f, const std::string& path) {
  if (!f) throw Error("failed writing '" + path + "'");
}

}  // namespace cdrheo::app
