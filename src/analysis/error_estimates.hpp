#pragma once
// Candidate estimates of the standard error of the mean of one steady,
// time-correlated series (a run's window of p, T, ..., or an incline's bulk
// values block by block), compared against replicas by the calibration
// (analysis/calibration.hpp, `make calibration`):
//   blocking   Flyvbjerg-Petersen blocking, first plateau within its own
//              uncertainty (measure::block_average, what incline runs store);
//   batches8   batch means: the window cut into 8 batches, the error of
//              their mean from their scatter (measure::batch_means, what
//              shear runs store; 7 degrees of freedom, unbiased once a
//              batch is much longer than the correlation time);
//   autocorr   the integrated autocorrelation time tau with Sokal's
//              automatic window (the smallest W >= 5 tau(W)),
//              error^2 = variance * 2 tau / n.
#include <string>
#include <vector>

namespace cdrheo::app {

enum class ErrorMethod { blocking, batches8, autocorr };

const std::vector<ErrorMethod>& error_methods();
std::string to_string(ErrorMethod m);

// The estimate for x (at least 16 samples; NaN below that).
double error_estimate(ErrorMethod m, const std::vector<double>& x);

// Integrated autocorrelation time of x in samples (1/2 for white noise),
// Sokal's window with c = 5; NaN for fewer than 16 samples or a constant series.
double integrated_autocorrelation_time(const std::vector<double>& x);

}  // namespace cdrheo::app
