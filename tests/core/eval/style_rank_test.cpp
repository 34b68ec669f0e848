// The style-rank figure on hand-made style vectors whose similarities are known exactly.

#include "core/eval/style_rank.h"

#include <doctest/doctest.h>

#include <numbers>
#include <vector>

#include "tests/core/synthesis/policy_fixtures.h"

using namespace ks;

namespace {

// A guide of 100-frame clips (66 windows each), clip c's windows all at style angle angles[c]:
// S between clips at angles α and β is (1 + cos(α − β)) / 2.
StyleGuide guide_of(const std::vector<double>& angles) {
  StyleGuide g;
  for (double a : angles) g.library.push_back(test::angle_vectors(100, [a](int) { return a; }));
  return g;
}

ClipLabels labels_of(const std::vector<int32_t>& clip_label, int label_count) {
  ClipLabels l;
  l.clip_label = clip_label;
  l.label_clip_count.assign(static_cast<size_t>(label_count), 0);
  for (int32_t c : clip_label) {
    if (c >= 0) ++l.label_clip_count[static_cast<size_t>(c)];
  }
  return l;
}

}  // namespace

TEST_CASE("style rank: same-label windows first, last, or tied with the rest") {
  const StyleWeights w;
  const double pi = std::numbers::pi;
  // Clips 0 and 1 (label 0) share a style, clip 2 (label 1) is a right angle away: clip 1's
  // windows rank first for clip 0's target and the other way round; label 1 has one clip only.
  Result<StyleRank> r = style_rank(guide_of({0.0, 0.0, pi / 2}), w, labels_of({0, 0, 1}, 2));
  REQUIRE(r.ok());
  CHECK(r->clips == 2);
  CHECK(r->same_label == doctest::Approx(1.0));
  // Clip 1 opposite clip 0 (S = 0) and clip 2 in clip 0's style, labelled 1. For clip 0, clip 1's
  // 66 windows come after clip 2's: ranks 66 … 131, sharing 66, so 1 − 66/131. For clip 1, both
  // other clips are at S = 0: all tied at rank 0, so 1.
  r = style_rank(guide_of({0.0, pi, 0.0}), w, labels_of({0, 0, 1}, 2));
  REQUIRE(r.ok());
  CHECK(r->clips == 2);
  CHECK(r->same_label == doctest::Approx((1.0 - 66.0 / 131.0 + 1.0) / 2.0));
  // Unlabelled clips are neither targets nor ranked.
  r = style_rank(guide_of({0.0, pi, 0.0, 0.0}), w, labels_of({0, 0, 1, -1}, 2));
  REQUIRE(r.ok());
  CHECK(r->same_label == doctest::Approx((1.0 - 66.0 / 131.0 + 1.0) / 2.0));
  CHECK_FALSE(style_rank(guide_of({0.0, 0.0}), w, labels_of({0, 0, 1}, 2)).ok());
}

TEST_CASE(
    "style rank: the movement-normalised variant ranks by quality where S ranks by movement") {
  // Eight 100-frame clips (66 windows each): two movements in four qualities, labelled by
  // quality (test::quality_vectors). For clip (m, q), the other 7 clips rank by S: its movement's
  // 3 other clips (r 0.8), then its quality's clip (0.2, ranks 198 … 263, sharing 198), then the
  // rest (0): percentile 1 − 198/461. Each clip's 3 nearest clips (√8 → 3) are its movement's
  // others, so in the residual its quality's clip has r = 1 and the rest −1/3: percentile 1.
  StyleGuide g;
  std::vector<int32_t> quality;
  for (int c = 0; c < 8; ++c) {
    g.library.push_back(test::quality_vectors(100, c / 4, c % 4));
    quality.push_back(c % 4);
  }
  const StyleWeights w;
  Result<StyleRank> raw = style_rank(g, w, labels_of(quality, 4));
  REQUIRE(raw.ok());
  CHECK(raw->clips == 8);
  CHECK(raw->same_label == doctest::Approx(1.0 - 198.0 / 461.0));
  Result<StyleRank> residual = style_rank(g, w, labels_of(quality, 4), StyleTargetSpace::residual);
  REQUIRE(residual.ok());
  CHECK(residual->clips == 8);
  CHECK(residual->same_label == doctest::Approx(1.0));
}
