#pragma once
// Statistics of a list of values: mean and sample standard deviation, the
// upper median, ranks and Spearman's rank correlation. Each is one fixed
// order of floating-point operations (documented), so a result does not
// depend on who computes it.
#include <vector>

namespace cdrheo::measure {

// Left-to-right sum from 0.0, divided by the number of values; NaN when empty.
double mean(const std::vector<double>& v);

// Sample standard deviation sqrt(sum (x - mean)^2 / (n - 1)), the squares
// summed left to right about mean(v); 0 for fewer than two values.
double sd(const std::vector<double>& v);

// The value of rank n/2 (0-based, rounded down) in increasing order: the
// median for an odd count, the upper of the two middle values for an even
// one. Throws cdrheo::Error when empty.
double upper_median(std::vector<double> v);

// Ranks 0 .. n-1 in increasing order of value; values that are equal share
// the mean of the ranks they span (3, 1, 3, 2 -> 2.5, 0, 2.5, 1).
std::vector<double> ranks(const std::vector<double>& v);

// Spearman's rank correlation: Pearson's correlation of ranks(a) and
// ranks(b), about their common mean (n - 1)/2. NaN when either list has no
// spread (fewer than two values, or all equal). Throws cdrheo::Error if the
// lists differ in length.
double spearman(const std::vector<double>& a, const std::vector<double>& b);

}  // namespace cdrheo::measure
