#pragma once
// A study: everything a figure run depends on, read from a TOML file
// (studies/quick.toml, studies/paper.toml, a user's own): the material, the
// numerics, the sizes and windows of the single runs, the density sweeps
// and the incline runs, and per friction coefficient the densities and
// angles to run. The drivers take their points from it (study/presets.hpp
// applies it); a driver's own options override it and the override is
// recorded with the study's text in the output's provenance.
//
// Reading it (study/study_file.cpp) is strict: an unknown key (with the
// nearest known one suggested), a wrong type, a value out of range, an
// empty list, a duplicate point, a missing key or file is one line naming
// the file, the line and the key, before any run.
#include <cstdint>
#include <string>
#include <vector>

#include "cli/cli.hpp"
#include "core/material.hpp"
#include "run/incline_point.hpp"
#include "scene/simple_shear.hpp"

namespace cdrheo::app {

struct StudyFriction {
  double mu = 0;
  std::vector<double> densities;  // shear density sweep, packing fractions
  std::vector<double> angles;     // incline angle sweep, degrees
  // Pressure-controlled sweep (beyond the paper): the inertial numbers, and
  // the packing fraction of each run that starts from a packing (one per
  // inertial number but those that continue the point before them, see
  // continues_previous).
  std::vector<double> inertial_numbers, start_densities;
  int line = 0;                   // of its [[friction]] header, for messages
};

// Whether point k of a friction's inertial numbers I continues point k - 1
// (ShearPoint::start_from): below pressure_sweep.continue_below_I (0: none
// does), and not the first.
inline bool continues_previous(const std::vector<double>& I, std::size_t k, double continue_below_I) {
  return k > 0 && I[k] < continue_below_I;
}

struct Study {
  std::string name;   // "quick", "paper", or the user's
  std::string file;   // as given
  std::string text;   // every file read, in order (a study may extend another)
  std::uint64_t hash = 0;  // of text
  std::uint64_t seed = 1;
  Material material;
  ShearParams shear;  // numerics of every simple-shear run (dstrain, tol, relax, sweep cap, skin)
  struct SingleShear {  // figures 4, 5, 11
    std::size_t n = 0;
    double nu = 0, mu = 0, strain = 0, avg_from = 0;  // the figure sets its series' sampling
  } single;
  struct DensitySweep {  // figures 1, 3, 6, 7, 12, 13 and the shear side of 9, 10, 14
    std::size_t n = 0;
    double strain = 0, avg_from = 0;
    double transient_relaxations = 0, window_relaxations = 0, max_strain = 0;  // run/relaxation_window.hpp
    int sample_every = 0, snapshots = 0;
    int replicas = 1;  // runs of every point (store/replicas.hpp)
  } density;
  struct PressureSweep {  // figures 15-17 (beyond the paper): shear at a prescribed inertial number
    std::size_t n = 0;
    double strain = 0, avg_from = 0;  // window [avg_from, strain]
    double dstrain_per_I = 0;         // dt * gd = min(shear.dstrain, dstrain_per_I * I)
    int sample_every = 0;             // steps per series row at shear.dstrain, scaled with the step
    double pressure_strain = 0, pressure_strain_I = 0;  // the feedback's strain constant at I:
                                                        // max(pressure_strain, pressure_strain_I / I)
    double filter_strain = 0, hold_strain = 0;  // the feedback (scene/simple_shear.hpp)
    double filter_below_I = 0;  // below it the filter strain shrinks like I (filter_strain_at)
    double continue_below_I = 0;                // see continues_previous
    int replicas = 1;
  } pressure;
  InclinePoint incline;  // pile, numerics, protocol; theta and mu: the point of figures 2, 8
  struct AngleSweep {    // figures 9, 10, 14: the incline's protocol with these windows
    double t_avg = 0, t_max = 0;
    int replicas = 1;  // runs of every point (store/replicas.hpp)
  } angle;
  std::vector<StudyFriction> frictions;  // in the file's order
  // [figures]: which frictions a figure draws where not every entry's
  // (the paper's figures 6 and 7 are frictionless), e.g. fig06 = [0].
  struct FigureFrictions {
    std::string figure;  // "fig06"
    std::vector<double> mus;
    std::string at;  // "file:line", for messages
  };
  std::vector<FigureFrictions> figure_frictions;

  // The entries figure ("fig06"; "" or a program that is no figure: all)
  // draws, in the file's order.
  std::vector<const StudyFriction*> frictions_for(const std::string& figure) const;
};

// The figures whose frictions [figures] may choose.
extern const std::vector<std::string> kFiguresWithFrictions;

// "fig06" for the program "fig06_scaledlevspacking", "" for any other.
std::string figure_key(const std::string& program);

// The shipped studies' folder (studies/ of the source tree).
std::string studies_dir();

// The study the common options name: --study FILE, else
// studies/<preset>.toml. Read once per process and file; throws
// cdrheo::Error with the one-line reason for a bad file.
const Study& study_of(const CommonOptions& common);
const Study& load_study(const std::string& file);

// Registers apply(study) to run at parse() step 2, with the study the
// command line names (cli/cli.hpp: the explicit options then win).
void on_study(Cli& cli, std::function<void(const Study&)> apply);

}  // namespace cdrheo::app
