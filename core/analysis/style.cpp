#include "core/analysis/style.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace ks {
namespace {

double map_correlation(double r, int c, const StyleOptions& o) {
  switch (o.mapping) {
    case SimilarityMapping::half_plus_one:
      return 0.5 * (r + 1.0);
    case SimilarityMapping::clip:
      return std::max(r, 0.0);
    case SimilarityMapping::minmax: {
      const double span = o.range.max[c] - o.range.min[c];
      return std::clamp((r - o.range.min[c]) / span, 0.0, 1.0);
    }
  }
  return r;
}

double correlation(const StyleVectors& a, int ra, const StyleVectors& b, int rb, int c) {
  return a.unit[c].row(ra).dot(b.unit[c].row(rb));
}

Status check_compatible(const StyleVectors& a, const StyleVectors& b) {
  for (int c = 0; c < kStyleComponentCount; ++c) {
    if (a.unit[c].cols() != b.unit[c].cols() || a.unit[c].rows() != a.rows() ||
        b.unit[c].rows() != b.rows()) {
      return Error{"style vectors of the two clips were built with different component layouts"};
    }
  }
  return Ok{};
}

Status check_pairs(const StyleVectors& a, const StyleVectors& b,
                   std::span<const WindowPair> pairs) {
  if (Status s = check_compatible(a, b); !s) return s;
  for (size_t p = 0; p < pairs.size(); ++p) {
    if (a.row_of_frame(pairs[p].frame_a) < 0 || b.row_of_frame(pairs[p].frame_b) < 0) {
      return Error{"window pair " + std::to_string(p) + " (" + std::to_string(pairs[p].frame_a) +
                   ", " + std::to_string(pairs[p].frame_b) +
                   ") is not a pair of valid LMA windows"};
    }
  }
  return Ok{};
}

}  // namespace

Result<StyleVectors> style_vectors(const LmaFeatures& f, const ZScoreStats& stats,
                                   const StyleOptions& o) {
  if (Status s = validate_style_options(o); !s) return s.error();
  if (f.values.size() != static_cast<size_t>(f.rows()) * kLmaFeatureCount) {
    return Error{"feature matrix size does not match its window count"};
  }
  StyleVectors v;
  v.anchors = f.anchors;
  const int rows = f.rows();
  for (int c = 0; c < kStyleComponentCount; ++c)
    v.unit[c].resize(rows, o.layout.begin[c + 1] - o.layout.begin[c]);
  std::array<double, kLmaFeatureCount> z;
  for (int r = 0; r < rows; ++r) {
    for (int k = 0; k < kLmaFeatureCount; ++k) {
      z[k] = scale_feature(f.at(r, k), k, stats);
      if (!std::isfinite(z[k])) {
        return Error{"window at frame " + std::to_string(f.anchors[r]) + ": " +
                     lma_feature_name(k) + " is not finite"};
      }
    }
    for (int c = 0; c < kStyleComponentCount; ++c) {
      const int b = o.layout.begin[c], n = o.layout.begin[c + 1] - b;
      auto row = v.unit[c].row(r);
      double mean = 0.0, scale = 0.0;
      for (int k = 0; k < n; ++k) mean += z[b + k], scale = std::max(scale, std::abs(z[b + k]));
      mean /= n;
      for (int k = 0; k < n; ++k) row[k] = z[b + k] - mean;
      const double norm = row.norm();
      // C-33: a constant vector (up to rounding) correlates with nothing; zeros make r = 0.
      if (norm <= 1e-12 * (1.0 + scale) * std::sqrt(static_cast<double>(n))) {
        row.setZero();
      } else {
        row /= norm;
      }
    }
  }
  return v;
}

Result<PairSimilarities> pair_correlations(const StyleVectors& a, const StyleVectors& b,
                                           std::span<const WindowPair> pairs) {
  if (Status s = check_pairs(a, b, pairs); !s) return s.error();
  PairSimilarities out;
  for (int c = 0; c < kStyleComponentCount; ++c) {
    out.s[c].resize(pairs.size());
    for (size_t p = 0; p < pairs.size(); ++p) {
      out.s[c][p] =
          correlation(a, a.row_of_frame(pairs[p].frame_a), b, b.row_of_frame(pairs[p].frame_b), c);
    }
  }
  return out;
}

void extend_correlation_range(CorrelationRange& range, const PairSimilarities& r) {
  for (int c = 0; c < kStyleComponentCount; ++c) {
    for (double v : r.s[c]) {
      range.min[c] = std::min(range.min[c], v);
      range.max[c] = std::max(range.max[c], v);
    }
  }
}

std::vector<double> gaussian_taps(double sigma) {
  const int t = static_cast<int>(std::ceil(3.0 * sigma));
  std::vector<double> g(2 * t + 1);
  double total = 0.0;
  for (int k = -t; k <= t; ++k) total += g[k + t] = std::exp(-0.5 * k * k / (sigma * sigma));
  for (double& v : g) v /= total;
  return g;
}

Result<PairSimilarities> pair_similarities(const StyleVectors& a, const StyleVectors& b,
                                           std::span<const WindowPair> pairs,
                                           const StyleOptions& o) {
  if (Status s = validate_style_options(o); !s) return s.error();
  if (Status s = check_pairs(a, b, pairs); !s) return s.error();
  const std::vector<double> g =
      o.smoothing == StyleSmoothing::none ? std::vector<double>{1.0} : gaussian_taps(o.sigma);
  const int t = static_cast<int>(g.size()) / 2;
  const int di = o.smoothing == StyleSmoothing::diagonal ? 1 : 0;
  PairSimilarities out;
  for (int c = 0; c < kStyleComponentCount; ++c) out.s[c].resize(pairs.size());
  for (size_t p = 0; p < pairs.size(); ++p) {
    const int ra = a.row_of_frame(pairs[p].frame_a), rb = b.row_of_frame(pairs[p].frame_b);
    std::array<double, kStyleComponentCount> sum{};
    double weight = 0.0;
    for (int k = -t; k <= t; ++k) {
      const int ia = ra + di * k, jb = rb + k;
      if (ia < 0 || ia >= a.rows() || jb < 0 || jb >= b.rows()) continue;
      weight += g[k + t];
      for (int c = 0; c < kStyleComponentCount; ++c)
        sum[c] += g[k + t] * map_correlation(correlation(a, ia, b, jb, c), c, o);
    }
    for (int c = 0; c < kStyleComponentCount; ++c) out.s[c][p] = sum[c] / weight;
  }
  return out;
}

Result<std::array<double, kStyleComponentCount>> window_similarity(
    const StyleVectors& a, int frame_a, const StyleVectors& b, int frame_b, const StyleOptions& o) {
  const WindowPair pair{frame_a, frame_b};
  Result<PairSimilarities> r = pair_similarities(a, b, std::span<const WindowPair>(&pair, 1), o);
  if (!r) return r.error();
  std::array<double, kStyleComponentCount> s;
  for (int c = 0; c < kStyleComponentCount; ++c) s[c] = r->s[c][0];
  return s;
}

StyleMatrix smooth_similarity(const StyleMatrix& s, StyleSmoothing axis, double sigma) {
  if (axis == StyleSmoothing::none) return s;
  const std::vector<double> g = gaussian_taps(sigma);
  const int t = static_cast<int>(g.size()) / 2;
  const int di = axis == StyleSmoothing::diagonal ? 1 : 0;
  const int rows = static_cast<int>(s.rows()), cols = static_cast<int>(s.cols());
  StyleMatrix out(rows, cols);
  for (int i = 0; i < rows; ++i) {
    for (int j = 0; j < cols; ++j) {
      if (std::isnan(s(i, j))) {
        out(i, j) = s(i, j);
        continue;
      }
      double sum = 0.0, weight = 0.0;
      for (int k = -t; k <= t; ++k) {
        const int ii = i + di * k, jj = j + k;
        if (ii < 0 || ii >= rows || jj < 0 || jj >= cols || std::isnan(s(ii, jj))) continue;
        sum += g[k + t] * s(ii, jj);
        weight += g[k + t];
      }
      out(i, j) = sum / weight;
    }
  }
  return out;
}

Result<DenseStyleBlock> dense_similarity(const StyleVectors& a, const StyleVectors& b,
                                         const StyleOptions& o, const StyleBlockRange& range) {
  if (Status s = validate_style_options(o); !s) return s.error();
  if (Status s = check_compatible(a, b); !s) return s.error();
  if (a.rows() == 0 || b.rows() == 0)
    return Error{"a clip without valid LMA windows has no style block"};
  auto rows_of = [](const StyleVectors& v, int first, int last, int& lo, int& hi) {
    lo = first < 0 ? 0 : v.row_of_frame(first);
    hi = last < 0 ? v.rows() - 1 : v.row_of_frame(last);
    return lo >= 0 && hi >= 0 && lo <= hi;
  };
  int a0, a1, b0, b1;
  if (!rows_of(a, range.a_first, range.a_last, a0, a1) ||
      !rows_of(b, range.b_first, range.b_last, b0, b1)) {
    return Error{"style block range is empty or outside the clips' valid windows"};
  }
  // A halo of T taps on every side, clamped to the clips, so edge cells see the same taps as in
  // the whole block.
  const int t =
      o.smoothing == StyleSmoothing::none ? 0 : static_cast<int>(gaussian_taps(o.sigma).size()) / 2;
  const int ha = o.smoothing == StyleSmoothing::diagonal ? t : 0;
  const int ea0 = std::max(a0 - ha, 0), ea1 = std::min(a1 + ha, a.rows() - 1);
  const int eb0 = std::max(b0 - t, 0), eb1 = std::min(b1 + t, b.rows() - 1);
  DenseStyleBlock block;
  block.anchors_a.assign(a.anchors.begin() + a0, a.anchors.begin() + a1 + 1);
  block.anchors_b.assign(b.anchors.begin() + b0, b.anchors.begin() + b1 + 1);
  for (int c = 0; c < kStyleComponentCount; ++c) {
    const auto ua = a.unit[c].middleRows(ea0, ea1 - ea0 + 1);
    const auto ub = b.unit[c].middleRows(eb0, eb1 - eb0 + 1);
    StyleMatrix r(ua.rows(), ub.rows());
    r.noalias() = ua * ub.transpose();
    r = r.unaryExpr([&](double v) { return map_correlation(v, c, o); });
    block.s[c] = smooth_similarity(r, o.smoothing, o.sigma)
                     .block(a0 - ea0, b0 - eb0, a1 - a0 + 1, b1 - b0 + 1);
  }
  return block;
}

}  // namespace ks
