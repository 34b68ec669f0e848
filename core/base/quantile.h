#pragma once
// Order statistics of a sample.

#include <vector>

namespace ks {

/// The q-quantile (q in [0, 1]) with linear interpolation between order statistics (0 for an
/// empty input).
double quantile(std::vector<double> values, double q);

}  // namespace ks
