// The composer (policy compose) on hand-made graphs whose loops, styles and segment lengths are
// known: it must not replay what the greedy walk replays, keep every segment at least
// min_segment long, stay out of excluded clips, follow a style target, explain each cut, and be
// reproducible.

#include <doctest/doctest.h>

#include <map>
#include <numbers>
#include <set>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "core/synthesis/policy.h"
#include "core/synthesis/style_guide.h"
#include "tests/core/synthesis/policy_fixtures.h"

using namespace ks;
using ks::test::angle_vectors;
using ks::test::lifted_motion;
using ks::test::PairLibrary;

namespace {

// Dance frames that play a (clip, frame) the dance played before, counted by brute force.
int64_t replayed_frames(const Composition& c) {
  std::map<std::pair<int32_t, int32_t>, int> seen;
  int64_t replays = 0;
  for (const CompositionSegment& s : c.segments) {
    for (int32_t f = s.first; f <= s.last; ++f) {
      if (seen[{s.clip, f}]++ > 0) ++replays;
    }
  }
  return replays;
}

// A guide over `clips` clips of 400 still frames, clip c with style angle angle(c).
struct ComposeGuide {
  std::vector<CanonicalMotion> motions;
  StyleGuide guide;
  ComposeGuide(int clips, double (*angle)(int)) {
    for (int c = 0; c < clips; ++c) {
      motions.push_back(lifted_motion(400, [](int) { return 0.0; }));
      const double a = angle(c);
      guide.library.push_back(angle_vectors(400, [a](int) { return a; }));
    }
    guide.library_motions = motions;
    guide.distance_min = 0.0;
    guide.distance_max = 1.0;
  }
};

double same_style(int) {
  return 0.0;
}

// Clips 0 and 1 share one style, clips 2 and 3 another, a right angle away.
double two_styles(int c) {
  return c < 2 ? 0.0 : std::numbers::pi / 2;
}

// Three clips; transitions between clips 0 and 1 score 0.99, those to or from clip 2 score 0.92
// (all above the default thresholds), so the best-scoring walk cuts between 0 and 1 only.
PairLibrary loop_library() {
  return PairLibrary(
      3, [](int, int) { return true; }, [](int a, int b) { return a + b == 1 ? 0.99f : 0.92f; },
      GraphMethod::lmamg);
}

PolicyOptions compose_options(const StyleGuide& guide) {
  PolicyOptions o;
  o.kind = PolicyKind::compose;
  o.guide = &guide;
  o.start_clip = 0;
  o.start_frame = 30;
  return o;
}

}  // namespace

TEST_CASE("the best-scoring walk replays its clips, the composer plays nothing twice") {
  const PairLibrary lib = loop_library();
  const ComposeGuide g(3, same_style);
  PolicyOptions o = compose_options(g.guide);
  // Transitions land on frames 21-201 of each clip, so a dance that enters each clip twice can
  // play some 900 frames without a replay; six cuts of 80-100 frames play under 700.
  Result<Composition> composed = compose(lib.graph, lib.table, o, 6);
  REQUIRE(composed.ok());
  CHECK(composed->transitions.size() == 6);
  CHECK(replayed_frames(*composed) == 0);
  o.kind = PolicyKind::highest;
  o.avoid_recent = 0;
  Result<Composition> greedy = compose(lib.graph, lib.table, o, 6);
  REQUIRE(greedy.ok());
  CHECK(replayed_frames(*greedy) > 0);
  for (const CompositionTransition& t : greedy->transitions) CHECK(t.dst_clip != 2);
}

TEST_CASE("the composer extending a dance does not replay the segments it already has") {
  const PairLibrary lib = loop_library();
  const ComposeGuide g(3, same_style);
  PolicyOptions o = compose_options(g.guide);
  o.compose.weights.replay = 100.0;  // replays far above every other term: avoided when possible
  Result<Composition> head = compose(lib.graph, lib.table, o, 3);
  REQUIRE(head.ok());
  Composition dance = *head;
  REQUIRE(extend_composition(lib.graph, lib.table, o, 3, dance).ok());
  REQUIRE(dance.transitions.size() == 6);
  // The head's segments but its last (which the extension ends anew) stay as they were, and no
  // frame of them is played again by the new segments.
  std::set<std::pair<int32_t, int32_t>> kept;
  const size_t fixed = head->segments.size() - 1;
  for (size_t k = 0; k < fixed; ++k) {
    CHECK(dance.segments[k] == head->segments[k]);
    for (int32_t f = head->segments[k].first; f <= head->segments[k].last; ++f)
      kept.insert({head->segments[k].clip, f});
  }
  int64_t again = 0;
  for (size_t k = fixed + 1; k < dance.segments.size(); ++k) {
    for (int32_t f = dance.segments[k].first; f <= dance.segments[k].last; ++f)
      again += kept.count({dance.segments[k].clip, f});
  }
  CHECK(again == 0);
}

TEST_CASE("every segment of a composed dance is at least min_segment long") {
  const PairLibrary lib = loop_library();
  const ComposeGuide g(3, same_style);
  for (int min_segment : {30, 45, 90}) {
    PolicyOptions o = compose_options(g.guide);
    o.min_segment = min_segment;
    Result<Composition> c = compose(lib.graph, lib.table, o, 8);
    REQUIRE(c.ok());
    for (const CompositionSegment& s : c->segments) CHECK(s.length() >= min_segment);
  }
  PolicyOptions o = compose_options(g.guide);
  o.min_segment = 0;
  CHECK_FALSE(compose(lib.graph, lib.table, o, 3).ok());
}

TEST_CASE("a plan's excluded clips never appear in the composed dance") {
  const PairLibrary lib = loop_library();
  const ComposeGuide g(3, same_style);
  ComposePlan plan;
  plan.allowed = {true, false, true};
  PolicyOptions o = compose_options(g.guide);
  o.plan = &plan;
  Result<Composition> c = compose(lib.graph, lib.table, o, 6);
  REQUIRE_MESSAGE(c.ok(), (c.ok() ? "" : c.error().message));
  for (const CompositionSegment& s : c->segments) CHECK(s.clip != 1);
  plan.allowed = {false, false, false};
  CHECK_FALSE(compose(lib.graph, lib.table, o, 6).ok());
}

// Dance frame at which segment k of `c` starts.
int64_t segment_start(const Composition& c, size_t k) {
  int64_t t = 0;
  for (size_t i = 0; i < k; ++i) t += c.segments[i].length();
  return t;
}

TEST_CASE("a plan's must passages play whole and its must clips appear, in plan order") {
  const PairLibrary lib = loop_library();
  const ComposeGuide g(3, same_style);
  PolicyOptions o = compose_options(g.guide);
  // Transitions land on frames 21-201 and leave from frames up to 380, so frames 201-379 of
  // clip 2 fit one segment only when it lands on 201 or before and leaves at 380: a segment far
  // longer than the 80-100 frames the composer plays without a plan.
  const auto plays = [](const CompositionSegment& s, int32_t clip, int32_t first, int32_t last) {
    return s.clip == clip && s.first <= first && s.last >= last;
  };
  Result<Composition> free = compose(lib.graph, lib.table, o, 8);
  REQUIRE(free.ok());
  for (const CompositionSegment& s : free->segments) CHECK_FALSE(plays(s, 2, 201, 379));
  ComposePlan plan;
  plan.must = {must_passage(2, 201, 379), must_passage(1, 150, 300), must_clip(0)};
  o.plan = &plan;
  PolicyStats stats;
  Result<Composition> c = compose(lib.graph, lib.table, o, 8, &stats);
  REQUIRE_MESSAGE(c.ok(), (c.ok() ? "" : c.error().message));
  // Brute force: the first segment playing each must, each after the one before.
  std::vector<int64_t> starts;
  size_t k = 0;
  for (const auto& [clip, first, last] : {std::tuple{2, 201, 379}, {1, 150, 300}, {0, -1, -1}}) {
    while (k < c->segments.size() &&
           !(first < 0 ? c->segments[k].clip == clip : plays(c->segments[k], clip, first, last))) {
      ++k;
    }
    REQUIRE(k < c->segments.size());
    starts.push_back(segment_start(*c, k) + (first < 0 ? 0 : first - c->segments[k].first));
    ++k;
  }
  CHECK(stats.must_starts == starts);
  for (const CompositionSegment& s : c->segments) CHECK(s.length() >= o.min_segment);
}

TEST_CASE("a must the graph cannot play, or the dance cannot reach, is an error naming it") {
  const PairLibrary lib = loop_library();
  const ComposeGuide g(3, same_style);
  PolicyOptions o = compose_options(g.guide);
  ComposePlan plan;
  o.plan = &plan;
  const auto error = [&](int transitions) {
    Result<Composition> c = compose(lib.graph, lib.table, o, transitions);
    return c.ok() ? std::string("(composed)") : c.error().message;
  };
  // 400-frame clips have windows centred on frames 17-382 only.
  plan.must = {must_passage(2, 0, 10, "P")};
  CHECK(error(6) ==
        "policy compose: P: the graph plays only frames 17 to 382 of the clip (those "
        "with a whole window)");
  // Only frames 26-380 are in the graph (its strongly connected part): the last transitions leave
  // from 380, and the earliest landing from a frame that can itself be reached is 26 (from frame
  // 205 to 205 - 180 = 25, the next segment starting one after it; a landing on frame i + 1 from
  // frame i <= 200 needs frame i reached first). So frames 100-382 (395 clamped to the windows)
  // and 25-300 cannot play whole.
  plan.must = {must_passage(2, 100, 395, "Q")};
  CHECK(error(6) == "policy compose: Q: no segment can play it whole at these thresholds: frame "
                    "381 is not in the graph");
  plan.must = {must_passage(2, 25, 300, "R")};
  CHECK(error(6) == "policy compose: R: no segment can play it whole at these thresholds: frame "
                    "25 is not in the graph");
  plan.must = {must_passage(2, 26, 380, "S")};  // the whole kept run: fine
  CHECK(error(6) == "(composed)");
  // One cut cannot play two passages in two other clips.
  plan.must = {must_passage(1, 100, 200, "A"), must_passage(2, 100, 200, "B")};
  CHECK(error(1) ==
        "policy compose: B was not reached before the dance ended (a longer dance, or "
        "fewer musts, gives it room)");
  CHECK(error(4) == "(composed)");
}

TEST_CASE("a style target leads the dance into the clips of that style, on time") {
  const PairLibrary lib(
      4, [](int, int) { return true; }, [](int, int) { return 0.95f; }, GraphMethod::lmamg);
  const ComposeGuide g(4, two_styles);
  Result<StyleVectors> target = mean_style(g.guide.library[2]);
  REQUIRE(target.ok());
  ComposePlan plan;
  plan.schedule.push_back({"clip 2", *target, false, 2, 3000});
  PolicyOptions o = compose_options(g.guide);
  o.plan = &plan;
  PolicyStats stats;
  // Clips 2 and 3 hold 800 frames: six cuts of at most 100 frames stay in them without a replay.
  Result<Composition> c = compose(lib.graph, lib.table, o, 6, &stats);
  REQUIRE(c.ok());
  for (size_t k = 1; k < c->segments.size(); ++k) CHECK(c->segments[k].clip >= 2);
  REQUIRE(stats.targets.size() == 1);
  CHECK(stats.targets[0].reached == c->segments[0].length());
  CHECK(stats.targets[0].on_time());
}

TEST_CASE("each composed cut carries its cost terms, and the same seed gives the same dance") {
  const PairLibrary lib = loop_library();
  const ComposeGuide g(3, same_style);
  PolicyOptions o = compose_options(g.guide);
  o.start_frame = -1;
  o.seed = 7;
  PolicyStats stats;
  Result<Composition> a = compose(lib.graph, lib.table, o, 8, &stats);
  Result<Composition> b = compose(lib.graph, lib.table, o, 8);
  REQUIRE(a.ok());
  REQUIRE(b.ok());
  CHECK(*a == *b);
  REQUIRE(stats.cut_terms.size() == 8);
  const ComposeWeights& w = o.compose.weights;
  for (size_t k = 0; k < stats.cut_terms.size(); ++k) {
    const ComposeCutTerms& t = stats.cut_terms[k];
    CHECK(t.total ==
          doctest::Approx(w.style * t.style + w.replay * t.replay + w.reuse * t.reuse +
                          w.cut * t.cut + w.match * t.match + w.velocity * t.velocity +
                          w.length * t.length));
    // Score 0.99 or 0.92 (the fixture's P = S) at the default T_MG 0.9 gives (1 − P) / 0.1.
    const double p = a->transitions[k].dst_clip + a->transitions[k].src_clip == 1 ? 0.99 : 0.92;
    CHECK(t.cut == doctest::Approx((1.0 - p) / (1.0 - GraphParams{}.t_mg)).epsilon(1e-5));
    // And S = P at the default T_LMA 0.8 gives (1 − S) / 0.2.
    CHECK(t.match == doctest::Approx((1.0 - p) / (1.0 - GraphParams{}.t_lma)).epsilon(1e-5));
    CHECK(t.velocity == 0.0);  // still clips: no velocity change anywhere
  }
}

TEST_CASE("the composer's options are checked") {
  const PairLibrary lib = loop_library();
  const ComposeGuide g(3, same_style);
  PolicyOptions o = compose_options(g.guide);
  o.compose.weights.reuse = -1.0;
  CHECK_FALSE(validate_policy_options(o).ok());
  o = compose_options(g.guide);
  o.compose.horizon = 0;
  CHECK_FALSE(validate_policy_options(o).ok());
  o = compose_options(g.guide);
  o.compose.max_segment = o.max_interval - 1;
  CHECK_FALSE(validate_policy_options(o).ok());
  o = compose_options(g.guide);
  o.guide = nullptr;
  CHECK_FALSE(validate_policy_options(o).ok());
  CHECK(parse_policy("compose").ok());
  CHECK(std::string(policy_name(PolicyKind::compose)) == "compose");
}
