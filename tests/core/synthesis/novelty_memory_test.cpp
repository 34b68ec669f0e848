// The novelty memory of highest and random (policy.h) on a hand-made three-clip graph where the
// best-scoring walk cuts back into the frames it has just played: with the memory it lands only
// on frames it has not played within the memory, falls back as the anti-cycle rule does when it
// must, and is off by default. Landings are checked by brute force over the dance's frames.

#include <doctest/doctest.h>

#include <map>
#include <utility>
#include <vector>

#include "core/synthesis/policy.h"
#include "tests/core/synthesis/policy_fixtures.h"

using namespace ks;
using ks::test::PairLibrary;

namespace {

// Cuts between clips 0 and 1 score 0.99, those touching clip 2 0.92, so the best-scoring walk
// goes 0 → 1 → 0 … and, as transitions from frame i > 200 land on i − 180, back into the frames
// it played one segment before.
PairLibrary two_clip_loop() {
  return PairLibrary(
      3, [](int, int) { return true; }, [](int a, int b) { return a + b == 1 ? 0.99f : 0.92f; },
      GraphMethod::lmamg);
}

PolicyOptions loop_options(PolicyKind kind, int memory) {
  PolicyOptions o;
  o.kind = kind;
  o.avoid_recent = 1;  // only the current clip: the anti-cycle rule allows the ping-pong
  o.start_clip = 0;
  o.start_frame = 30;
  o.novelty_memory = memory;
  return o;
}

// Cuts whose landing (the first min_segment frames after the cut) holds a (clip, frame) that the
// dance played at most `memory` dance frames before the frame the cut leaves from.
int stale_landings(const Composition& c, int min_segment, int64_t memory) {
  std::map<std::pair<int32_t, int32_t>, std::vector<int64_t>> played;
  int64_t t = 0;
  int stale = 0;
  for (size_t k = 0; k < c.segments.size(); ++k) {
    const CompositionSegment& s = c.segments[k];
    if (k > 0) {
      const int64_t leave = t - 1;  // the last frame before the cut
      bool recent = false;
      for (int32_t f = s.first; f < s.first + min_segment; ++f) {
        for (int64_t when : played[{s.clip, f}]) recent = recent || leave - when <= memory;
      }
      stale += recent ? 1 : 0;
    }
    for (int32_t f = s.first; f <= s.last; ++f) played[{s.clip, f}].push_back(t++);
  }
  return stale;
}

}  // namespace

TEST_CASE("novelty memory: highest loops into the frames it just played without it, not with it") {
  const PairLibrary lib = two_clip_loop();
  constexpr int kMemory = 1800;  // 60 s
  PolicyStats off_stats, on_stats;
  Result<Composition> off =
      compose(lib.graph, lib.table, loop_options(PolicyKind::highest, 0), 4, &off_stats);
  Result<Composition> on =
      compose(lib.graph, lib.table, loop_options(PolicyKind::highest, kMemory), 4, &on_stats);
  REQUIRE(off.ok());
  REQUIRE(on.ok());
  REQUIRE(validate_composition(*on, lib.frames).ok());
  // Without the memory: 0 → 1 → 0 → 1 → 0, each return landing 180 frames back, on frames played
  // one segment before.
  CHECK(stale_landings(*off, 30, kMemory) > 0);
  for (const CompositionTransition& t : off->transitions) CHECK(t.dst_clip != 2);
  CHECK(off_stats.novelty_skips == 0);
  // With it: every landing is on frames not played for a minute, without a fallback, by skipping
  // better-scoring cuts back.
  CHECK(on->transitions.size() == 4);
  CHECK(stale_landings(*on, 30, kMemory) == 0);
  CHECK(on_stats.recent_fallbacks == 0);
  CHECK(on_stats.same_clip_fallbacks == 0);
  CHECK(on_stats.novelty_skips > 0);
}

TEST_CASE("novelty memory: when every landing was just played, the fallbacks take one") {
  // The graph lands only on frames 21 … 201 of each clip, so eight cuts of 80 … 100 frames
  // within one minute may run out of fresh landings: a stale landing is then a counted fallback,
  // never a choice, and the walk goes on.
  const PairLibrary lib = two_clip_loop();
  constexpr int kMemory = 1800;
  for (PolicyKind kind : {PolicyKind::highest, PolicyKind::random}) {
    CAPTURE(policy_name(kind));
    PolicyStats stats;
    Result<Composition> c = compose(lib.graph, lib.table, loop_options(kind, kMemory), 8, &stats);
    REQUIRE(c.ok());
    REQUIRE(validate_composition(*c, lib.frames).ok());
    CHECK(c->transitions.size() == 8);
    const int stale = stale_landings(*c, 30, kMemory);
    CHECK(stale <= stats.recent_fallbacks + stats.same_clip_fallbacks);
  }
}

TEST_CASE("novelty memory: off by default, and a negative memory is refused") {
  CHECK(PolicyOptions{}.novelty_memory == 0);
  PolicyOptions o;
  o.novelty_memory = -1;
  const Status s = validate_policy_options(o);
  REQUIRE_FALSE(s.ok());
  CHECK(s.error().message == "policy: novelty_memory must be >= 0 frames");
}
