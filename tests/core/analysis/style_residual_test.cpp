// The movement-normalised style on hand-made style vectors: two movements and two qualities in
// orthonormal directions of a 4-value centred space, so every S and residual is known exactly.

#include "core/analysis/style_residual.h"

#include <doctest/doctest.h>

#include <cmath>
#include <vector>

using namespace ks;

namespace {

// Centred, orthonormal directions of R⁴: walk, run and a quality (happy +, sad −).
const Eigen::RowVector4d kWalk = Eigen::RowVector4d(1, -1, 0, 0) / std::sqrt(2.0);
const Eigen::RowVector4d kRun = Eigen::RowVector4d(1, 1, -2, 0) / std::sqrt(6.0);
const Eigen::RowVector4d kHappy = Eigen::RowVector4d(1, 1, 1, -3) / std::sqrt(12.0);

// A clip whose windows (anchors 17, 18, …) are `rows`, the same in every component.
StyleVectors clip_of(const std::vector<Eigen::RowVector4d>& rows) {
  StyleVectors v;
  for (size_t r = 0; r < rows.size(); ++r) v.anchors.push_back(17 + static_cast<int>(r));
  for (int c = 0; c < kStyleComponentCount; ++c) {
    v.unit[c].resize(static_cast<Eigen::Index>(rows.size()), 4);
    for (size_t r = 0; r < rows.size(); ++r) v.unit[c].row(static_cast<Eigen::Index>(r)) = rows[r];
  }
  return v;
}

StyleVectors one_window(const Eigen::RowVector4d& row) {
  return clip_of({row.normalized()});
}

// S of two one-window style vectors: (1 + r) / 2 in every component, so (1 + r) / 2 in all.
double similarity(const StyleVectors& a, const StyleVectors& b) {
  Result<std::array<double, kStyleComponentCount>> s =
      window_similarity(a, a.anchors[0], b, b.anchors[0]);
  REQUIRE(s.ok());
  return combined_similarity(*s, StyleWeights{});
}

}  // namespace

TEST_CASE("style residual: K is the rounded square root of the clip count, below the count") {
  CHECK(residual_neighbour_count(0) == 0);
  CHECK(residual_neighbour_count(1) == 0);
  CHECK(residual_neighbour_count(2) == 1);  // √2 = 1.41
  CHECK(residual_neighbour_count(3) == 2);  // √3 = 1.73
  CHECK(residual_neighbour_count(4) == 2);
  CHECK(residual_neighbour_count(170) == 13);   // 13.04
  CHECK(residual_neighbour_count(1000) == 32);  // 31.6
}

TEST_CASE("style residual: a clip mean is the renormalised mean of its windows") {
  // Windows walk and run: mean (walk + run) / 2, renormalised to (walk + run) / √2.
  Result<StyleVectors> m = clip_mean_style(clip_of({kWalk, kRun}));
  REQUIRE(m.ok());
  CHECK(m->anchors == std::vector<int>{0});
  for (int c = 0; c < kStyleComponentCount; ++c) {
    CHECK((m->unit[c].row(0) - (kWalk + kRun) / std::sqrt(2.0)).norm() < 1e-12);
  }
  CHECK_FALSE(clip_mean_style(StyleVectors{}).ok());
}

TEST_CASE("style residual: subtracting the neighbours keeps the quality and drops the movement") {
  // walk happy, walk sad, run happy, run sad: movement + 0.3 × quality. Raw S puts each clip
  // nearest its own movement: S(walk happy, walk sad) = (1 + 0.91/1.09) / 2, against
  // (1 + 0.09/1.09) / 2 for run happy.
  const std::vector<StyleVectors> library = {
      one_window(kWalk + 0.3 * kHappy), one_window(kWalk - 0.3 * kHappy),
      one_window(kRun + 0.3 * kHappy), one_window(kRun - 0.3 * kHappy)};
  CHECK(similarity(library[0], library[1]) == doctest::Approx((1.0 + 0.91 / 1.09) / 2.0));
  CHECK(similarity(library[0], library[2]) == doctest::Approx((1.0 + 0.09 / 1.09) / 2.0));

  Result<StyleNeighbourhood> hood = style_neighbourhood(library, StyleWeights{}, {}, 1);
  REQUIRE(hood.ok());
  CHECK(hood->k == 1);
  CHECK(hood->nearest == std::vector<std::vector<int32_t>>{{1}, {0}, {3}, {2}});
  // Walk happy minus walk sad is 0.6 × happy / √1.09: the residual is the quality alone.
  const std::vector<StyleVectors> residual = residual_library(library, *hood);
  for (int c = 0; c < kStyleComponentCount; ++c) {
    CHECK((hood->offsets[0].unit[c].row(0) - (kWalk - 0.3 * kHappy) / std::sqrt(1.09)).norm() <
          1e-12);
    CHECK((residual[0].unit[c].row(0) - kHappy).norm() < 1e-12);
    CHECK((residual[3].unit[c].row(0) + kHappy).norm() < 1e-12);
  }
  // So S now pairs the two happy clips (1) and parts the two walks (0).
  CHECK(similarity(residual[0], residual[2]) == doctest::Approx(1.0));
  CHECK(similarity(residual[0], residual[1]) == doctest::Approx(0.0));

  // With the rule's K = 2, walk happy's second neighbour is a tie of run happy and run sad at
  // r = 0.09/1.09: the lower index, run happy, and the offset is the mean of the two means.
  hood = style_neighbourhood(library, StyleWeights{});
  REQUIRE(hood.ok());
  CHECK(hood->k == 2);
  CHECK(hood->nearest[0] == std::vector<int32_t>{1, 2});
  const Eigen::RowVector4d offset =
      ((kWalk - 0.3 * kHappy) + (kRun + 0.3 * kHappy)) / (2.0 * std::sqrt(1.09));
  CHECK((hood->offsets[0].unit[0].row(0) - offset).norm() < 1e-12);
}

TEST_CASE("style residual: a style outside the library takes the offset of its nearest clips") {
  const std::vector<StyleVectors> library = {
      one_window(kWalk + 0.3 * kHappy), one_window(kWalk - 0.3 * kHappy),
      one_window(kRun + 0.3 * kHappy), one_window(kRun - 0.3 * kHappy)};
  Result<StyleNeighbourhood> hood = style_neighbourhood(library, StyleWeights{}, {}, 1);
  REQUIRE(hood.ok());
  // An example walking sadder than walk sad: walk − 0.5 × happy is nearest walk sad (clip 1), or
  // walk happy with clip 1 left out.
  Result<StyleVectors> example = clip_mean_style(one_window(kWalk - 0.5 * kHappy));
  REQUIRE(example.ok());
  Result<std::vector<int32_t>> near = nearest_clips(*hood, *example, StyleWeights{}, {}, -1);
  REQUIRE(near.ok());
  CHECK(*near == std::vector<int32_t>{1});
  near = nearest_clips(*hood, *example, StyleWeights{}, {}, 1);
  REQUIRE(near.ok());
  CHECK(*near == std::vector<int32_t>{0});
  // Against walk sad's mean: (walk − 0.5 happy)/√1.25 − (walk − 0.3 happy)/√1.09, renormalised;
  // its happy part is negative (sadder) and larger than its walk part.
  const std::vector<int32_t> one = {1};
  const StyleVectors r = subtract_style(*example, neighbour_offset(*hood, one));
  const Eigen::RowVector4d d =
      (kWalk - 0.5 * kHappy) / std::sqrt(1.25) - (kWalk - 0.3 * kHappy) / std::sqrt(1.09);
  CHECK((r.unit[2].row(0) - d.normalized()).norm() < 1e-12);
  CHECK(r.unit[2].row(0).dot(kHappy) < -2.0 * std::abs(r.unit[2].row(0).dot(kWalk)));
}

TEST_CASE("style residual: too many neighbours or mixed layouts are refused") {
  const std::vector<StyleVectors> library = {one_window(kWalk), one_window(kRun)};
  CHECK_FALSE(style_neighbourhood(library, StyleWeights{}, {}, 2).ok());
  std::vector<StyleVectors> mixed = library;
  mixed[1].unit[0].resize(1, 3);
  mixed[1].unit[0].setZero();
  CHECK_FALSE(style_neighbourhood(mixed, StyleWeights{}, {}, 1).ok());
  // One clip: nothing to subtract, its residual is itself.
  const std::vector<StyleVectors> single = {library[0]};
  Result<StyleNeighbourhood> alone = style_neighbourhood(single, StyleWeights{});
  REQUIRE(alone.ok());
  CHECK(alone->k == 0);
  CHECK((residual_library(single, *alone)[0].unit[1] - library[0].unit[1]).norm() < 1e-12);
}

TEST_CASE("style residual: a clip's mirrored copy, of the same take, is not its neighbour") {
  // Clip 1 is clip 0 again (its mirror: the same style); with one take for both, clip 0's
  // nearest other take is walk sad, and the residual is the quality again.
  const std::vector<StyleVectors> library = {
      one_window(kWalk + 0.3 * kHappy), one_window(kWalk + 0.3 * kHappy),
      one_window(kWalk - 0.3 * kHappy), one_window(kRun + 0.3 * kHappy)};
  Result<StyleNeighbourhood> alike = style_neighbourhood(library, StyleWeights{}, {}, 1);
  REQUIRE(alike.ok());
  CHECK(alike->nearest[0] == std::vector<int32_t>{1});  // without takes: its copy, S = 1
  const std::vector<int32_t> takes = {0, 0, 1, 2};
  Result<StyleNeighbourhood> hood = style_neighbourhood(library, StyleWeights{}, {}, 1, takes);
  REQUIRE(hood.ok());
  CHECK(hood->nearest == std::vector<std::vector<int32_t>>{{2}, {2}, {0}, {0}});
  CHECK((residual_library(library, *hood)[1].unit[3].row(0) - kHappy).norm() < 1e-12);
  const std::vector<int32_t> short_takes = {0, 0};
  CHECK_FALSE(style_neighbourhood(library, StyleWeights{}, {}, 1, short_takes).ok());
}
