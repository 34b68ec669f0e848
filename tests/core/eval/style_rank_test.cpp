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
