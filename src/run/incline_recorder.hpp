#pragma once
// The bookkeeping of an incline run after the tilt: steps the scene, closes
// a series row every series_dt (flow rate, kinetic energy, solver
// statistics of the row's steps), feeds the rows to the plateau detector and
// keeps the run's totals for the result's diagnostics.
#include <cstdint>

#include "run/flow_verdict.hpp"
#include "run/incline_point.hpp"
#include "scene/incline.hpp"

namespace cdrheo::app {

class InclineRecorder {
 public:
  // Call at the tilt: times are counted from the scene's time now.
  InclineRecorder(Incline& sim, const InclinePoint& pt, InclineSeries& series);

  // One step; true when it closed a series row.
  bool advance();
  // Rows from now on are marked as inside the averaging window.
  void start_averaging() { averaging_ = true; }

  const PlateauDetector& detector() const { return det_; }
  double since_tilt() const { return sim_.time() - t0_; }
  // Largest grain speed seen at a row so far.
  double max_speed() const { return worst_step_ * pt_.incline.skin / pt_.incline.dt; }
  // The run's totals into r: steps after the tilt, capped fraction, largest
  // overlap and step, rebuild interval, mean sweeps, final configuration.
  void finish(InclineResult& r) const;

 private:
  Incline& sim_;
  const InclinePoint& pt_;
  InclineSeries& S_;
  PlateauDetector det_;
  double t0_, D_, ke_unit_;
  std::int64_t steps0_;  // the scene's step count at the tilt
  std::int64_t series_every_;
  bool averaging_ = false;
  // This row's steps, then the whole run's.
  long row_sweeps_ = 0, row_steps_ = 0, row_capped_ = 0, row_rebuilds_ = 0;
  int row_sweeps_max_ = 0;
  double row_overlap_ = 0;
  long all_sweeps_ = 0, all_capped_ = 0, all_rebuilds_ = 0;
  double worst_overlap_ = 0, worst_step_ = 0;
};

}  // namespace cdrheo::app
