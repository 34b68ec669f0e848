#include "core/graph/posture_scale.h"

#include <algorithm>
#include <cmath>

#include "core/base/quantile.h"

namespace ks {

const char* posture_normalisation_name(PostureNormalisation normalisation) {
  return normalisation == PostureNormalisation::robust ? "robust" : "paper";
}

Result<PostureNormalisation> parse_posture_normalisation(const std::string& name) {
  if (name == "paper") return PostureNormalisation::paper;
  if (name == "robust") return PostureNormalisation::robust;
  return Error{"unknown posture normalisation '" + name + "' (expected paper or robust)"};
}

double robust_posture_reference(std::span<const float> paper_posture) {
  std::vector<double> p;
  p.reserve(paper_posture.size());
  for (float v : paper_posture) {
    if (std::isfinite(v)) p.push_back(v);
  }
  if (p.empty()) return 1.0;
  return quantile(std::move(p), 1.0 - kRobustDistanceQuantile);
}

double normalised_posture(double paper_posture, PostureNormalisation normalisation,
                          double reference) {
  if (normalisation == PostureNormalisation::paper) return paper_posture;
  const double span = 1.0 - reference;
  // Every candidate is as close as the reference: only a perfect match counts as 1.
  if (!(span > 0.0)) return paper_posture >= 1.0 ? 1.0 : 0.0;
  return std::clamp(1.0 - (1.0 - paper_posture) / span, 0.0, 1.0);
}

double paper_posture_threshold(double threshold, PostureNormalisation normalisation,
                               double reference) {
  if (normalisation == PostureNormalisation::paper) return threshold;
  const double span = std::max(0.0, 1.0 - reference);
  return 1.0 - (1.0 - threshold) * span;
}

std::vector<int64_t> posture_histogram(std::span<const float> paper_posture,
                                       PostureNormalisation normalisation, double reference,
                                       double lo, int bins) {
  if (bins < 1 || !(lo < 1.0)) return {};
  std::vector<int64_t> counts(static_cast<size_t>(bins), 0);
  const double width = (1.0 - lo) / bins;
  for (float v : paper_posture) {
    const double p = normalised_posture(v, normalisation, reference);
    if (!(p >= lo)) continue;
    const int bin = std::min(bins - 1, static_cast<int>((p - lo) / width));
    ++counts[static_cast<size_t>(bin)];
  }
  return counts;
}

}  // namespace ks
