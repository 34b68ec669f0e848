// The composer's style target measured in movement-normalised styles (StyleTargetSpace::residual)
// on a hand-made library of two movements danced in four qualities each, where S to a clip's
// mean style prefers the same movement and the residual the same quality, both known exactly.

#include <doctest/doctest.h>

#include <vector>

#include "core/synthesis/policy.h"
#include "core/synthesis/style_guide.h"
#include "tests/core/synthesis/policy_fixtures.h"

using namespace ks;
using ks::test::lifted_motion;
using ks::test::PairLibrary;

namespace {

// Clip 4m + q dances movement m in quality q (quality_vectors): raw r to clip (m, q) is 1 for the
// clip, 0.8 for the other qualities of its movement, 0.2 for its quality in the other movement,
// 0 otherwise.
// Each clip's √8 → 3 nearest clips are the other qualities of its movement, so its residual is
// quality q minus the mean of the other three: r = 1 between clips of one quality, −1/3 otherwise.
struct QualityGuide {
  std::vector<CanonicalMotion> motions;
  StyleGuide guide;
  QualityGuide() {
    for (int c = 0; c < 8; ++c) {
      motions.push_back(lifted_motion(400, [](int) { return 0.0; }));
      guide.library.push_back(ks::test::quality_vectors(400, c / 4, c % 4));
    }
    guide.library_motions = motions;
    guide.distance_min = 0.0;
    guide.distance_max = 1.0;
  }
};

}  // namespace

TEST_CASE("a movement-normalised style target leads to its quality, a mean one to its movement") {
  // Every clip cuts to every other at the same score, so only the style term chooses.
  const PairLibrary lib(
      8, [](int, int) { return true; }, [](int, int) { return 0.95f; }, GraphMethod::lmamg);
  const QualityGuide g;
  Result<StyleVectors> target = mean_style(g.guide.library[1]);  // movement 0, quality 1
  REQUIRE(target.ok());
  ComposePlan plan;
  plan.schedule.push_back({"clip 1", *target, false, 1, 3000});
  for (StyleTargetSpace space : {StyleTargetSpace::mean, StyleTargetSpace::residual}) {
    CAPTURE(style_target_name(space));
    PolicyOptions o;
    o.kind = PolicyKind::compose;
    o.guide = &g.guide;
    o.plan = &plan;
    o.start_clip = 6;  // movement 1, quality 2: neither the target's movement nor its quality
    o.start_frame = 30;
    o.compose.style_target = space;
    PolicyStats stats;
    // Four cuts: a clip is entered at frames 20 … 200 only, so clips 1 and 5 hold about four
    // segments that replay nothing; more, and novelty rightly outweighs the style term.
    Result<Composition> c = compose(lib.graph, lib.table, o, 4, &stats);
    REQUIRE(c.ok());
    for (size_t k = 1; k < c->segments.size(); ++k) {
      const int32_t clip = c->segments[k].clip;
      CAPTURE(clip);
      if (space == StyleTargetSpace::mean) {
        CHECK(clip / 4 == 0);  // the target's movement, clips 0 … 3
      } else {
        CHECK(clip % 4 == 1);  // the target's quality, clips 1 and 5
      }
    }
    REQUIRE(stats.targets.size() == 1);
    CHECK(stats.targets[0].on_time());
  }
}
