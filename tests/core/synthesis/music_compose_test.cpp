// The composer on music: on a hand-made graph whose transitions leave every 5 frames and a
// 120 BPM beat (every 15 frames), every cut falls on a beat at a mean speed within ±warp/3 of the
// dance's own, and the same seed places the same cuts.

#include <doctest/doctest.h>

#include <cmath>
#include <vector>

#include "core/synthesis/music_cuts.h"
#include "core/synthesis/policy.h"
#include "core/synthesis/style_guide.h"
#include "tests/core/synthesis/policy_fixtures.h"

using namespace ks;
using ks::test::angle_vectors;
using ks::test::lifted_motion;
using ks::test::PairLibrary;

namespace {

// A guide over three clips of 400 still frames of one style.
struct OneStyleGuide {
  std::vector<CanonicalMotion> motions;
  StyleGuide guide;
  OneStyleGuide() {
    for (int c = 0; c < 3; ++c) {
      motions.push_back(lifted_motion(400, [](int) { return 0.0; }));
      guide.library.push_back(angle_vectors(400, [](int) { return 0.0; }));
    }
    guide.library_motions = motions;
    guide.distance_min = 0.0;
    guide.distance_max = 1.0;
  }
};

PolicyOptions music_options(const StyleGuide& guide) {
  PolicyOptions o;
  o.kind = PolicyKind::compose;
  o.guide = &guide;
  o.start_clip = 0;
  o.start_frame = 30;
  return o;
}

MusicCuts beats_at_120(double warp) {
  MusicCuts m;
  for (int k = 1; k <= 240; ++k) m.times.push_back(0.5 * k);
  m.warp = warp;
  return m;
}

}  // namespace

TEST_CASE("the composer on music puts every cut on a beat within the warp's reach") {
  const PairLibrary lib(
      3, [](int, int) { return true; }, [](int, int) { return 0.95f; }, GraphMethod::mg);
  const MusicCuts music = beats_at_120(0.15);
  const OneStyleGuide g;
  PolicyOptions o = music_options(g.guide);
  o.music = &music;
  PolicyStats stats;
  Result<Composition> dance = compose(lib.graph, lib.table, o, 8, &stats);
  REQUIRE(dance.ok());
  REQUIRE(stats.cut_music_times.size() == 8);
  CHECK(stats.cuts_off_music == 0);
  double before = 0.0;
  for (size_t k = 0; k < 8; ++k) {
    const double t = stats.cut_music_times[k];
    // On a beat: a multiple of 0.5 s.
    CHECK(std::abs(t * 2.0 - std::round(t * 2.0)) < 1e-9);
    const double own = dance->segments[k].length() / 30.0;
    CHECK(std::abs((t - before) / own - 1.0) <= 0.05 + 1e-9);
    CHECK(stats.cut_terms[k].beat == 0.0);
    before = t;
  }
  PolicyStats again;
  Result<Composition> same = compose(lib.graph, lib.table, o, 8, &again);
  REQUIRE(same.ok());
  CHECK(*same == *dance);
  CHECK(again.cut_music_times == stats.cut_music_times);
}

TEST_CASE("without music the composer places no cut on it") {
  const PairLibrary lib(
      3, [](int, int) { return true; }, [](int, int) { return 0.95f; }, GraphMethod::mg);
  const OneStyleGuide g;
  const PolicyOptions o = music_options(g.guide);
  PolicyStats stats;
  REQUIRE(compose(lib.graph, lib.table, o, 4, &stats).ok());
  CHECK(stats.cut_music_times.empty());
  CHECK(stats.cuts_off_music == 0);
}
