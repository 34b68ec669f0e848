#include "core/analysis/style_residual.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

namespace ks {
namespace {

// Rows shorter than this are treated as vanished (a constant window, C-33).
constexpr double kVanishingNorm = 1e-12;

void normalise_rows(StyleMatrix& m) {
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    const double norm = m.row(r).norm();
    if (norm > kVanishingNorm) {
      m.row(r) /= norm;
    } else {
      m.row(r).setZero();
    }
  }
}

Result<double> mean_similarity(const StyleVectors& a, const StyleVectors& b,
                               const StyleWeights& weights, const StyleOptions& options) {
  Result<std::array<double, kStyleComponentCount>> s = window_similarity(a, 0, b, 0, options);
  if (!s) return s.error();
  return combined_similarity(*s, weights);
}

// The k clips most similar to `style`: clip `exclude`, the other clips of its take and clips
// without windows left out.
Result<std::vector<int32_t>> most_similar(std::span<const StyleVectors> means,
                                          std::span<const int32_t> takes, const StyleVectors& style,
                                          const StyleWeights& weights, const StyleOptions& options,
                                          int32_t exclude, int k) {
  const auto same_take = [&](size_t c) {
    return exclude >= 0 && c < takes.size() && static_cast<size_t>(exclude) < takes.size() &&
           takes[c] == takes[static_cast<size_t>(exclude)];
  };
  std::vector<int32_t> order;
  std::vector<double> s(means.size(), 0.0);
  for (size_t c = 0; c < means.size(); ++c) {
    if (static_cast<int32_t>(c) == exclude || same_take(c) || means[c].rows() == 0) continue;
    Result<double> v = mean_similarity(style, means[c], weights, options);
    if (!v) return Error{"style residual: clip " + std::to_string(c) + ": " + v.error().message};
    s[c] = *v;
    order.push_back(static_cast<int32_t>(c));
  }
  std::stable_sort(order.begin(), order.end(), [&](int32_t a, int32_t b) { return s[a] > s[b]; });
  if (order.size() > static_cast<size_t>(k)) order.resize(static_cast<size_t>(k));
  return order;
}

}  // namespace

Result<StyleVectors> clip_mean_style(const StyleVectors& clip) {
  if (clip.rows() == 0) return Error{"the clip has no window to take a mean style from"};
  StyleVectors out;
  out.anchors = {0};
  for (int c = 0; c < kStyleComponentCount; ++c) {
    out.unit[c] = clip.unit[c].colwise().mean();
    normalise_rows(out.unit[c]);
  }
  return out;
}

int residual_neighbour_count(size_t clip_count) {
  if (clip_count < 2) return 0;
  const int k = static_cast<int>(std::lround(std::sqrt(static_cast<double>(clip_count))));
  return std::clamp(k, 1, static_cast<int>(clip_count) - 1);
}

Result<StyleNeighbourhood> style_neighbourhood(std::span<const StyleVectors> library,
                                               const StyleWeights& weights,
                                               const StyleOptions& options, int k,
                                               std::span<const int32_t> takes) {
  const int n = static_cast<int>(library.size());
  if (k < 0) k = residual_neighbour_count(library.size());
  if (k > std::max(n - 1, 0)) {
    return Error{"style residual: " + std::to_string(k) + " neighbours asked of " +
                 std::to_string(n) + " clips"};
  }
  if (!takes.empty() && takes.size() != library.size()) {
    return Error{"style residual: " + std::to_string(takes.size()) + " takes for " +
                 std::to_string(n) + " clips"};
  }
  StyleNeighbourhood hood;
  hood.k = k;
  hood.takes.assign(takes.begin(), takes.end());
  for (const StyleVectors& v : library) {
    Result<StyleVectors> mean = clip_mean_style(v);
    hood.means.push_back(mean ? std::move(*mean) : StyleVectors{});
  }
  for (int32_t c = 0; c < n; ++c) {
    std::vector<int32_t> near;
    if (hood.means[static_cast<size_t>(c)].rows() > 0) {
      Result<std::vector<int32_t>> r = most_similar(
          hood.means, hood.takes, hood.means[static_cast<size_t>(c)], weights, options, c, k);
      if (!r) return r.error();
      near = std::move(*r);
    }
    hood.offsets.push_back(neighbour_offset(hood, near));
    hood.nearest.push_back(std::move(near));
  }
  return hood;
}

Result<std::vector<int32_t>> nearest_clips(const StyleNeighbourhood& hood,
                                           const StyleVectors& style, const StyleWeights& weights,
                                           const StyleOptions& options, int32_t exclude) {
  return most_similar(hood.means, hood.takes, style, weights, options, exclude, hood.k);
}

StyleVectors neighbour_offset(const StyleNeighbourhood& hood, std::span<const int32_t> clips) {
  StyleVectors out;
  out.anchors = {0};
  for (int c = 0; c < kStyleComponentCount; ++c) {
    Eigen::Index cols = 0;
    for (const StyleVectors& m : hood.means) cols = std::max(cols, m.unit[c].cols());
    out.unit[c].setZero(1, cols);
    for (int32_t k : clips) out.unit[c] += hood.means[static_cast<size_t>(k)].unit[c];
    if (!clips.empty()) out.unit[c] /= static_cast<double>(clips.size());
  }
  return out;
}

StyleVectors subtract_style(const StyleVectors& v, const StyleVectors& offset) {
  StyleVectors out;
  out.anchors = v.anchors;
  for (int c = 0; c < kStyleComponentCount; ++c) {
    out.unit[c] = v.unit[c];
    if (offset.unit[c].cols() == out.unit[c].cols()) out.unit[c].rowwise() -= offset.unit[c].row(0);
    normalise_rows(out.unit[c]);
  }
  return out;
}

std::vector<StyleVectors> residual_library(std::span<const StyleVectors> library,
                                           const StyleNeighbourhood& hood) {
  std::vector<StyleVectors> out;
  out.reserve(library.size());
  for (size_t c = 0; c < library.size(); ++c)
    out.push_back(subtract_style(library[c], hood.offsets[c]));
  return out;
}

}  // namespace ks
