#include "core/analysis/style_options.h"

#include <cmath>

#include "core/analysis/lma_features.h"

namespace ks {

Status validate_style_options(const StyleOptions& o) {
  const auto& b = o.layout.begin;
  if (b[0] != 0 || b[kStyleComponentCount] != kLmaFeatureCount)
    return Error{"component layout must start at phi1 and end at phi114"};
  for (int c = 0; c < kStyleComponentCount; ++c) {
    if (b[c + 1] <= b[c]) return Error{"component layout boundaries must be strictly increasing"};
  }
  if (!(o.sigma > 0.0) || o.sigma > 100.0)
    return Error{"style smoothing sigma must be in (0, 100] windows"};
  if (o.mapping == SimilarityMapping::minmax) {
    for (int c = 0; c < kStyleComponentCount; ++c) {
      if (!(o.range.max[c] > o.range.min[c]) || !std::isfinite(o.range.max[c]) ||
          !std::isfinite(o.range.min[c])) {
        return Error{
            "minmax similarity needs a fitted correlation range with max > min for every "
            "component"};
      }
    }
  }
  return Ok{};
}

double combined_similarity(const std::array<double, kStyleComponentCount>& s,
                           const StyleWeights& weights) {
  double sum = 0.0, total = 0.0;
  for (int c = 0; c < kStyleComponentCount; ++c) {
    if (weights.w[c] == 0.0) continue;
    sum += weights.w[c] * s[c];
    total += weights.w[c];
  }
  return total > 0.0 ? sum / total : 0.0;
}

}  // namespace ks
