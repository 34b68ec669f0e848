#include "core/analysis/style.h"

#include <doctest/doctest.h>

#include <cmath>
#include <random>

using namespace ks;

namespace {

// A feature matrix with the given rows (each 114 values), anchors from 17.
LmaFeatures features(const std::vector<std::array<double, kLmaFeatureCount>>& rows) {
  LmaFeatures f;
  for (size_t r = 0; r < rows.size(); ++r) {
    f.anchors.push_back(17 + static_cast<int>(r));
    f.values.insert(f.values.end(), rows[r].begin(), rows[r].end());
  }
  return f;
}

// Frozen statistics that leave every value as it is (mean 0, std 1).
ZScoreStats identity_stats() {
  ZScoreStats st;
  st.mean.fill(0.0);
  st.stddev.fill(1.0);
  st.window_count = 1;
  return st;
}

std::array<double, kLmaFeatureCount> random_row(std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  std::array<double, kLmaFeatureCount> row;
  for (double& v : row) v = n(rng);
  return row;
}

StyleOptions unsmoothed() {
  StyleOptions o;
  o.smoothing = StyleSmoothing::none;
  return o;
}

}  // namespace

TEST_CASE("invalid libraries, layouts, options and pairs are rejected") {
  CHECK_FALSE(fit_zscore({}).ok());
  LmaFeatures empty;
  const LmaFeatures* lib_empty[] = {&empty};
  CHECK_FALSE(fit_zscore(lib_empty).ok());
  const LmaFeatures* lib_null[] = {nullptr};
  CHECK_FALSE(fit_zscore(lib_null).ok());
  std::mt19937 rng(1);
  LmaFeatures bad = features({random_row(rng)});
  bad.values[5] = NAN;
  const LmaFeatures* lib_bad[] = {&bad};
  CHECK_FALSE(fit_zscore(lib_bad).ok());
  LmaFeatures short_values = features({random_row(rng)});
  short_values.values.pop_back();
  CHECK_FALSE(style_vectors(short_values, identity_stats()).ok());

  const LmaFeatures f = features({random_row(rng), random_row(rng)});
  StyleOptions o;
  o.layout.begin = {0, 44, 44, 107, 114};
  CHECK_FALSE(style_vectors(f, identity_stats(), o).ok());
  o.layout.begin = {1, 44, 80, 107, 114};
  CHECK_FALSE(style_vectors(f, identity_stats(), o).ok());
  o.layout.begin = {0, 44, 80, 107, 113};
  CHECK_FALSE(style_vectors(f, identity_stats(), o).ok());
  o = {};
  o.sigma = 0.0;
  CHECK_FALSE(style_vectors(f, identity_stats(), o).ok());
  o = {};
  o.mapping = SimilarityMapping::minmax;  // no fitted range
  CHECK_FALSE(style_vectors(f, identity_stats(), o).ok());

  auto v = style_vectors(f, identity_stats());
  REQUIRE(v.ok());
  const WindowPair outside[] = {{17, 16}};
  CHECK_FALSE(pair_similarities(*v, *v, outside).ok());
  CHECK_FALSE(window_similarity(*v, 19, *v, 17).ok());
  StyleOptions other;
  other.layout.begin = {0, 48, 80, 107, 114};
  auto w = style_vectors(f, identity_stats(), other);
  REQUIRE(w.ok());
  CHECK_FALSE(dense_similarity(*v, *w).ok());
  CHECK_FALSE(window_similarity(*v, 17, *w, 17).ok());
}

TEST_CASE("z-scores pool every window of the library, a constant measurement scores 0") {
  std::array<double, kLmaFeatureCount> a{}, b{}, c{};
  a.fill(3.0);
  b.fill(3.0);
  c.fill(3.0);
  a[0] = 1.0;  // phi1 over the library: 1, 2, 6 -> mean 3, population variance 14/3
  b[0] = 2.0;
  c[0] = 6.0;
  const LmaFeatures one = features({a, b}), two = features({c});
  const LmaFeatures* lib[] = {&one, &two};
  auto st = fit_zscore(lib);
  REQUIRE(st.ok());
  CHECK(st->window_count == 3);
  CHECK(st->mean[0] == doctest::Approx(3.0));
  CHECK(st->stddev[0] == doctest::Approx(std::sqrt(14.0 / 3.0)));
  CHECK(st->stddev[1] == 0.0);
  CHECK(scale_feature(6.0, 0, *st) == doctest::Approx(3.0 / std::sqrt(14.0 / 3.0)));
  CHECK(scale_feature(7.0, 1, *st) == 0.0);  // sigma = 0 -> z = 0, even for a new value
  // log(1 + x) before z-scoring on the heavy-tailed entries only.
  CHECK(is_log_scaled(68));
  CHECK(is_log_scaled(109));
  CHECK_FALSE(is_log_scaled(67));
  CHECK_FALSE(is_log_scaled(100));
  a[68] = std::exp(1.0) - 1.0;
  b[68] = std::exp(3.0) - 1.0;
  const LmaFeatures logs = features({a, b});
  const LmaFeatures* lib_log[] = {&logs};
  auto sl = fit_zscore(lib_log, FeatureScaling::log_zscore);
  REQUIRE(sl.ok());
  CHECK(sl->mean[68] == doctest::Approx(2.0));
  CHECK(sl->stddev[68] == doctest::Approx(1.0));
  CHECK(scale_feature(b[68], 68, *sl) == doctest::Approx(1.0));
  ZScoreStats raw = *st;
  raw.scaling = FeatureScaling::raw;
  CHECK(scale_feature(6.0, 0, raw) == 6.0);
}

TEST_CASE("Pearson identities (LMA_SPEC 11.7)") {
  std::mt19937 rng(2);
  const auto x = random_row(rng);
  std::array<double, kLmaFeatureCount> up, down, flat;
  for (int k = 0; k < kLmaFeatureCount; ++k) {
    up[k] = 2.5 * x[k] + 4.0;
    down[k] = -0.5 * x[k] + 1.0;
    flat[k] = 7.0;
  }
  const LmaFeatures f = features({x, up, down, flat});
  auto v = style_vectors(f, identity_stats(), unsmoothed());
  REQUIRE(v.ok());
  auto same = window_similarity(*v, 17, *v, 17, unsmoothed());
  auto affine = window_similarity(*v, 17, *v, 18, unsmoothed());
  auto flipped = window_similarity(*v, 17, *v, 19, unsmoothed());
  auto constant = window_similarity(*v, 17, *v, 20, unsmoothed());
  REQUIRE(same.ok());
  REQUIRE(affine.ok());
  REQUIRE(flipped.ok());
  REQUIRE(constant.ok());
  for (int c = 0; c < kStyleComponentCount; ++c) {
    CHECK((*same)[c] == doctest::Approx(1.0));
    CHECK((*affine)[c] == doctest::Approx(1.0));
    CHECK((*flipped)[c] == doctest::Approx(0.0));
    CHECK((*constant)[c] == doctest::Approx(0.5));  // C-33: r = 0
  }
  CHECK(combined_similarity(*same, StyleWeights{}) == doctest::Approx(1.0));
  auto r = pair_correlations(*v, *v, std::vector<WindowPair>{{17, 19}, {18, 20}});
  REQUIRE(r.ok());
  CHECK(r->s[0][0] == doctest::Approx(-1.0));
  CHECK(r->s[3][1] == 0.0);
}

TEST_CASE("a hand-computed correlation and the three r -> s mappings") {
  // SPACE (7 entries): x = 1..7, y = 1,2,3,4,5,7,6: sum of products of deviations 27, both sums
  // of squares 28, so r = 27/28.
  std::array<double, kLmaFeatureCount> a{}, b{};
  for (int k = 0; k < 7; ++k) a[107 + k] = k + 1;
  const double y[7] = {1, 2, 3, 4, 5, 7, 6};
  for (int k = 0; k < 7; ++k) b[107 + k] = y[k];
  for (int k = 0; k < 107; ++k) a[k] = b[k] = k % 3;  // r = 1 elsewhere
  const LmaFeatures f = features({a, b});
  auto v = style_vectors(f, identity_stats(), unsmoothed());
  REQUIRE(v.ok());
  const double r = 27.0 / 28.0;
  StyleOptions o = unsmoothed();
  CHECK((*window_similarity(*v, 17, *v, 18, o))[3] == doctest::Approx((r + 1) / 2));
  o.mapping = SimilarityMapping::clip;
  CHECK((*window_similarity(*v, 17, *v, 18, o))[3] == doctest::Approx(r));
  o.mapping = SimilarityMapping::minmax;
  o.range.min = {0.0, 0.0, 0.0, 0.9};
  o.range.max = {1.0, 1.0, 1.0, 1.0};
  CHECK((*window_similarity(*v, 17, *v, 18, o))[3] == doctest::Approx((r - 0.9) / 0.1));
  // Fitting the range from computed pairs.
  auto rr = pair_correlations(*v, *v, std::vector<WindowPair>{{17, 18}, {17, 17}});
  REQUIRE(rr.ok());
  CorrelationRange range;
  extend_correlation_range(range, *rr);
  CHECK(range.min[3] == doctest::Approx(r));
  CHECK(range.max[3] == doctest::Approx(1.0));
}

TEST_CASE("weights and the 27-feature ablation (C-35)") {
  const std::array<double, kStyleComponentCount> s = {1.0, 0.5, 0.0, 0.2};
  CHECK(combined_similarity(s, StyleWeights{}) == doctest::Approx(1.7 / 4));
  StyleWeights w;
  w[StyleComponent::space] = 0.0;  // the ablation's weights (used_style_weights)
  CHECK(combined_similarity(s, w) == doctest::Approx(0.5));
  // An unused component does not count even when it is undefined: (1 + 0.5 + 0) / 3.
  const std::array<double, kStyleComponentCount> no_space = {1.0, 0.5, 0.0, std::nan("")};
  CHECK(combined_similarity(no_space, w) == doctest::Approx(0.5));
  w = {};
  w.w = {2.0, 0.0, 0.0, 2.0};
  CHECK(combined_similarity(s, w) == doctest::Approx(0.6));
  w.w = {0.0, 0.0, 0.0, 0.0};
  CHECK(combined_similarity(s, w) == 0.0);
}

TEST_CASE("smoothing impulse response along the diagonal (LMA_SPEC 11.8)") {
  StyleMatrix s = StyleMatrix::Zero(11, 13);
  s(5, 6) = 1.0;
  const StyleMatrix d = smooth_similarity(s, StyleSmoothing::diagonal, 1.0);
  const double g[4] = {0.399050, 0.242036, 0.054006, 0.004433};
  for (int k = -3; k <= 3; ++k)
    CHECK(d(5 + k, 6 + k) == doctest::Approx(g[std::abs(k)]).epsilon(1e-4));
  double off = 0.0;
  for (int i = 0; i < 11; ++i) {
    for (int j = 0; j < 13; ++j) {
      if (j - i != 1) off = std::max(off, std::abs(d(i, j)));
    }
  }
  CHECK(off == 0.0);
  // At the grid's edge the missing taps are dropped and the rest renormalised.
  StyleMatrix corner = StyleMatrix::Zero(6, 6);
  corner(0, 0) = 1.0;
  const StyleMatrix dc = smooth_similarity(corner, StyleSmoothing::diagonal, 1.0);
  CHECK(dc(0, 0) == doctest::Approx(g[0] / (g[0] + g[1] + g[2] + g[3])).epsilon(1e-4));
  CHECK(dc(1, 1) == doctest::Approx(g[1] / (g[0] + 2 * g[1] + g[2] + g[3])).epsilon(1e-4));
  // NaN cells are invalid taps: skipped, renormalised over, and left NaN.
  StyleMatrix holes = StyleMatrix::Constant(9, 9, 0.5);
  holes(4, 4) = NAN;
  holes(5, 5) = 1.0;
  const StyleMatrix dh = smooth_similarity(holes, StyleSmoothing::diagonal, 1.0);
  CHECK(std::isnan(dh(4, 4)));
  const double w5 =
      g[0] + g[1] + 2 * g[2] + 2 * g[3];  // taps at 3,5..8 around (5,5); (4,4) missing
  CHECK(dh(5, 5) ==
        doctest::Approx((g[0] * 1.0 + (g[1] + 2 * g[2] + 2 * g[3]) * 0.5) / w5).epsilon(1e-5));
  // Row smoothing spreads along j only; none leaves the matrix alone.
  const StyleMatrix r = smooth_similarity(s, StyleSmoothing::row, 1.0);
  CHECK(r(5, 7) == doctest::Approx(g[1]).epsilon(1e-4));
  CHECK(r(6, 7) == 0.0);
  CHECK(smooth_similarity(s, StyleSmoothing::none, 1.0) == s);
  const std::vector<double> taps = gaussian_taps(1.0);
  REQUIRE(taps.size() == 7);
  CHECK(taps[3] == doctest::Approx(0.399050).epsilon(1e-5));
}

TEST_CASE("dense block by matrix product equals the per-pair loop, smoothed or not") {
  std::mt19937 rng(3);
  std::vector<std::array<double, kLmaFeatureCount>> ra, rb;
  for (int i = 0; i < 12; ++i) ra.push_back(random_row(rng));
  for (int i = 0; i < 9; ++i) rb.push_back(random_row(rng));
  rb[4].fill(1.0);  // a constant window
  LmaFeatures fa = features(ra), fb = features(rb);
  for (int& a : fb.anchors) a += 100;  // clip B's windows start at frame 117
  const LmaFeatures* lib[] = {&fa, &fb};
  auto st = fit_zscore(lib);
  REQUIRE(st.ok());
  for (StyleSmoothing axis :
       {StyleSmoothing::none, StyleSmoothing::diagonal, StyleSmoothing::row}) {
    StyleOptions o;
    o.smoothing = axis;
    auto va = style_vectors(fa, *st, o), vb = style_vectors(fb, *st, o);
    REQUIRE(va.ok());
    REQUIRE(vb.ok());
    auto block = dense_similarity(*va, *vb, o);
    REQUIRE(block.ok());
    std::vector<WindowPair> pairs;
    for (int i = 0; i < 12; ++i) {
      for (int j = 0; j < 9; ++j) pairs.push_back({17 + i, 117 + j});
    }
    auto ps = pair_similarities(*va, *vb, pairs, o);
    REQUIRE(ps.ok());
    for (size_t p = 0; p < pairs.size(); ++p) {
      const int i = pairs[p].frame_a - 17, j = pairs[p].frame_b - 117;
      for (int c = 0; c < kStyleComponentCount; ++c) {
        CHECK(block->s[c](i, j) == doctest::Approx(ps->s[c][p]).epsilon(1e-12));
      }
    }
    // Brute force of one unsmoothed cell: Pearson of the z-scored sub-vectors written out.
    if (axis == StyleSmoothing::none) {
      for (int c = 0; c < kStyleComponentCount; ++c) {
        const int b0 = o.layout.begin[c], n = o.layout.begin[c + 1] - b0;
        double ma = 0, mb = 0;
        std::vector<double> za(n), zb(n);
        for (int k = 0; k < n; ++k) {
          za[k] = (fa.at(3, b0 + k) - st->mean[b0 + k]) / st->stddev[b0 + k];
          zb[k] = (fb.at(7, b0 + k) - st->mean[b0 + k]) / st->stddev[b0 + k];
          ma += za[k] / n;
          mb += zb[k] / n;
        }
        double sab = 0, saa = 0, sbb = 0;
        for (int k = 0; k < n; ++k) {
          sab += (za[k] - ma) * (zb[k] - mb);
          saa += (za[k] - ma) * (za[k] - ma);
          sbb += (zb[k] - mb) * (zb[k] - mb);
        }
        CHECK(block->s[c](3, 7) ==
              doctest::Approx((sab / std::sqrt(saa * sbb) + 1) / 2).epsilon(1e-12));
      }
    }
  }
}

TEST_CASE("an example clip is scored with the library's frozen statistics") {
  std::mt19937 rng(4);
  std::vector<std::array<double, kLmaFeatureCount>> rows;
  for (int i = 0; i < 10; ++i) rows.push_back(random_row(rng));
  const LmaFeatures library_clip = features(rows);
  const LmaFeatures* lib[] = {&library_clip};
  auto frozen = fit_zscore(lib);
  REQUIRE(frozen.ok());
  // The example repeats the library clip's windows 2..6 at frames 40..44.
  LmaFeatures example = features({rows.begin() + 2, rows.begin() + 7});
  for (int& a : example.anchors) a += 23;
  auto vl = style_vectors(library_clip, *frozen), ve = style_vectors(example, *frozen);
  REQUIRE(vl.ok());
  REQUIRE(ve.ok());
  // The same window gives S = 1, also after diagonal smoothing (every tap pairs equal windows).
  auto s = window_similarity(*ve, 42, *vl, 21);
  REQUIRE(s.ok());
  for (double v : *s) CHECK(v == doctest::Approx(1.0));
  // Statistics fitted on the example alone would give a different answer for other pairs.
  const LmaFeatures* ex_lib[] = {&example};
  auto own = fit_zscore(ex_lib);
  REQUIRE(own.ok());
  auto ve_own = style_vectors(example, *own), vl_own = style_vectors(library_clip, *own);
  auto a = window_similarity(*ve, 40, *vl, 25, unsmoothed());
  auto b = window_similarity(*ve_own, 40, *vl_own, 25, unsmoothed());
  REQUIRE(a.ok());
  REQUIRE(b.ok());
  CHECK(std::abs((*a)[0] - (*b)[0]) > 1e-6);
}

TEST_CASE("a rectangle of the dense block equals the same cells of the whole block") {
  std::mt19937 rng(5);
  std::vector<std::array<double, kLmaFeatureCount>> ra, rb;
  for (int i = 0; i < 20; ++i) ra.push_back(random_row(rng));
  for (int i = 0; i < 15; ++i) rb.push_back(random_row(rng));
  const LmaFeatures fa = features(ra), fb = features(rb);
  const LmaFeatures* lib[] = {&fa, &fb};
  auto st = fit_zscore(lib);
  REQUIRE(st.ok());
  auto va = style_vectors(fa, *st), vb = style_vectors(fb, *st);
  REQUIRE(va.ok());
  REQUIRE(vb.ok());
  for (StyleSmoothing axis :
       {StyleSmoothing::none, StyleSmoothing::diagonal, StyleSmoothing::row}) {
    StyleOptions o;
    o.smoothing = axis;
    auto whole = dense_similarity(*va, *vb, o);
    REQUIRE(whole.ok());
    CHECK(whole->s[0].rows() == 20);
    CHECK(whole->s[0].cols() == 15);
    for (StyleBlockRange r : {StyleBlockRange{17, 36, 17, 31}, StyleBlockRange{18, 20, 30, 31},
                              StyleBlockRange{25, 25, -1, 20}, StyleBlockRange{-1, 19, 22, -1}}) {
      auto part = dense_similarity(*va, *vb, o, r);
      REQUIRE(part.ok());
      const int i0 = part->anchors_a.front() - 17, j0 = part->anchors_b.front() - 17;
      for (int c = 0; c < kStyleComponentCount; ++c) {
        CHECK(part->s[c].rows() == static_cast<int>(part->anchors_a.size()));
        CHECK(part->s[c].cols() == static_cast<int>(part->anchors_b.size()));
        const double diff =
            (part->s[c] - whole->s[c].block(i0, j0, part->s[c].rows(), part->s[c].cols()))
                .cwiseAbs()
                .maxCoeff();
        CHECK(diff < 1e-12);
      }
    }
  }
  CHECK_FALSE(dense_similarity(*va, *vb, {}, StyleBlockRange{30, 20, -1, -1}).ok());
  CHECK_FALSE(dense_similarity(*va, *vb, {}, StyleBlockRange{17, 40, -1, -1}).ok());
  CHECK_FALSE(dense_similarity(*va, *vb, {}, StyleBlockRange{-1, -1, 10, -1}).ok());
}
