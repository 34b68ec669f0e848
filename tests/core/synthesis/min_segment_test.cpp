// Tests of the minimum segment length (policy.h, segment_rule.h), the plan's allowed clips and
// within-clip candidates, on hand-made graphs whose kept runs and transitions are known: where
// segments may start (worked out by hand), slivers the rule without a minimum cuts and that no
// policy cuts with it, the errors when no segment can be long enough, excluded clips never
// entered, and same_clip.

#include <doctest/doctest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "core/synthesis/policy.h"
#include "core/synthesis/segment_rule.h"
#include "tests/core/synthesis/policy_fixtures.h"
#include "tests/test_support.h"

using namespace ks;
using ks::test::row;

namespace {

// A graph built from hand-made rows over clips of `frames` frames each.
struct HandGraph {
  std::vector<int32_t> frames;
  CandidateTable table;
  MotionGraph graph;

  HandGraph(std::vector<int32_t> frame_counts, const std::vector<Candidate>& rows,
            GraphMethod method = GraphMethod::mg)
      : frames(std::move(frame_counts)) {
    for (const Candidate& c : rows) table.push_back(c);
    GraphParams p;
    p.method = method;
    auto g = build_motion_graph(table, frames, p);
    REQUIRE_MESSAGE(g.ok(), (g.ok() ? "" : g.error().message));
    graph = std::move(*g);
  }
};

// Clips A, B, C of 200 frames. A120 → B50 scores 0.99, A150 → C30, B52 → A30 and C140 → A30
// 0.95 (a row (a, i) → (b, j) lands on b's frame j + 1). Kept runs: A30 … A150, B50 … B52 and
// C30 … C140. B's run is three frames long: a walk that takes A120 → B plays B50 … B52 and
// leaves at once. With 80-frame intervals from A30 the forced frame is A109, and A120 → B is
// the first (and best) transition at or after it, so every policy goes there without a minimum.
HandGraph sliver_graph(GraphMethod method = GraphMethod::mg) {
  return HandGraph({200, 200, 200},
                   {row(0, 120, 1, 49, 0.99f, 0.99f), row(0, 150, 2, 29, 0.95f, 0.95f),
                    row(1, 52, 0, 29, 0.95f, 0.95f), row(2, 140, 0, 29, 0.95f, 0.95f)},
                   method);
}

// Style guide for the sliver graph: clips at 0°, 20°, 40° and, with `example`, an example at 20°
// (nearest B). (global follows an example by posture on mg, which needs joints: it gets none.)
StyleGuide sliver_guide(bool example) {
  StyleGuide g;
  for (int c = 0; c < 3; ++c) {
    g.library.push_back(test::angle_vectors(200, [c](int) { return 20.0 * c * test::kDegree; }));
  }
  if (example) g.example = test::angle_vectors(1200, [](int) { return 20.0 * test::kDegree; });
  g.distance_min = 0.0;
  g.distance_max = 1.0;
  return g;
}

PolicyOptions options_for(PolicyKind kind, const StyleGuide* guide, int min_segment) {
  PolicyOptions o;
  o.kind = kind;
  o.guide = guide;
  o.min_segment = min_segment;
  o.min_interval = o.max_interval = 80;
  o.start_clip = 0;
  o.start_frame = 30;
  return o;
}

int shortest_segment(const Composition& c) {
  int shortest = 1 << 30;
  for (const CompositionSegment& s : c.segments) shortest = std::min(shortest, s.length());
  return shortest;
}

// Frames of `clip` where the rule lets a segment start, as [first, last] ranges.
std::vector<std::pair<int32_t, int32_t>> start_ranges(const MotionGraph& g, const SegmentRule& r,
                                                      int32_t clip) {
  std::vector<std::pair<int32_t, int32_t>> out;
  for (int32_t f = 0; f < g.library->frame_counts[clip]; ++f) {
    if (!r.can_start(g.node(clip, f))) continue;
    if (!out.empty() && out.back().second == f - 1) {
      out.back().second = f;
    } else {
      out.push_back({f, f});
    }
  }
  return out;
}

using Ranges = std::vector<std::pair<int32_t, int32_t>>;

}  // namespace

TEST_CASE("min_segment below one frame is refused") {
  PolicyOptions o;
  CHECK(o.min_segment == 30);
  o.min_segment = 0;
  CHECK_FALSE(validate_policy_options(o).ok());
  const HandGraph lib = sliver_graph();
  Result<Composition> r = compose(lib.graph, lib.table, o, 3);
  REQUIRE_FALSE(r.ok());
  CHECK(r.error().message.find("min_segment") != std::string::npos);
}

TEST_CASE("where segments may start: by hand, with the drops passed on from run to run") {
  // Clips A, B, C, D of 200 frames: A100 → C30, A150 → D30, C140 → A30, D100 → B50,
  // B52 → A30. Kept runs A30 … A150, B50 … B52, C30 … C140, D30 … D100 (one cycle through
  // all of them).
  const HandGraph lib({200, 200, 200, 200}, {row(0, 100, 2, 29, 0.95f), row(0, 150, 3, 29, 0.95f),
                                             row(1, 52, 0, 29, 0.95f), row(2, 140, 0, 29, 0.95f),
                                             row(3, 100, 1, 49, 0.95f)});
  const MotionGraph& g = lib.graph;
  // m = 1: every kept frame.
  const SegmentRule one(g, 1);
  CHECK(start_ranges(g, one, 0) == Ranges{{30, 150}});
  CHECK(start_ranges(g, one, 1) == Ranges{{50, 52}});
  CHECK(start_ranges(g, one, 2) == Ranges{{30, 140}});
  CHECK(start_ranges(g, one, 3) == Ranges{{30, 100}});
  // m = 3: a segment from f leaves at f + 2 or later. B50 (leaving at B52) only; D up to 98, A up
  // to 148, C up to 138.
  const SegmentRule three(g, 3);
  CHECK(start_ranges(g, three, 0) == Ranges{{30, 148}});
  CHECK(start_ranges(g, three, 1) == Ranges{{50, 50}});
  CHECK(start_ranges(g, three, 2) == Ranges{{30, 138}});
  CHECK(start_ranges(g, three, 3) == Ranges{{30, 98}});
  CHECK(three.earliest_exit(g.node(0, 30)) == g.node(0, 32));
  // m = 30: B's three frames cannot hold a segment; so D's only exit leads nowhere and D goes;
  // so A150 → D is unusable and A's last usable exit is A100: A30 … A71 (100 − 29). C is left
  // by C140 into A30: C30 … C111.
  const SegmentRule thirty(g, 30);
  CHECK(start_ranges(g, thirty, 0) == Ranges{{30, 71}});
  CHECK(start_ranges(g, thirty, 1).empty());
  CHECK(start_ranges(g, thirty, 2) == Ranges{{30, 111}});
  CHECK(start_ranges(g, thirty, 3).empty());
  CHECK(thirty.any());
  // Excluding C leaves A nothing to go on to: nothing may start anywhere.
  const SegmentRule no_c(g, 30, {true, true, false, true});
  CHECK_FALSE(no_c.any());
  // Excluding D with m = 1: A's last exit into an allowed clip is A100, and B (entered only from
  // D) still starts segments, since it is left into A.
  const SegmentRule no_d(g, 1, {true, true, true, false});
  CHECK(start_ranges(g, no_d, 0) == Ranges{{30, 100}});
  CHECK(start_ranges(g, no_d, 1) == Ranges{{50, 52}});
  CHECK(start_ranges(g, no_d, 3).empty());
}

TEST_CASE("no policy cuts a sliver where the rule without a minimum cuts a 3-frame segment") {
  const StyleGuide with_example = sliver_guide(true), plain = sliver_guide(false);
  for (GraphMethod method : {GraphMethod::mg, GraphMethod::lmamg}) {
    const HandGraph lib = sliver_graph(method);
    for (PolicyKind kind :
         {PolicyKind::highest, PolicyKind::random, PolicyKind::example, PolicyKind::global}) {
      if (kind == PolicyKind::example && method == GraphMethod::mg) continue;  // needs joints
      CAPTURE(policy_name(kind));
      CAPTURE(graph_method_name(method));
      const StyleGuide& guide = kind == PolicyKind::global ? plain : with_example;
      // Without a minimum (1 frame): A30 … A120, then B50 … B52.
      Result<Composition> loose = compose(lib.graph, lib.table, options_for(kind, &guide, 1), 6);
      REQUIRE_MESSAGE(loose.ok(), (loose.ok() ? "" : loose.error().message));
      REQUIRE(loose->segments.size() >= 2);
      CHECK(loose->segments[1] == CompositionSegment{1, 50, 52});
      CHECK(shortest_segment(*loose) == 3);
      // With the default 30 frames B cannot be entered: A30 … A150, then C from C30.
      PolicyStats stats;
      Result<Composition> c =
          compose(lib.graph, lib.table, options_for(kind, &guide, 30), 6, &stats);
      REQUIRE_MESSAGE(c.ok(), (c.ok() ? "" : c.error().message));
      REQUIRE(validate_composition(*c, lib.frames).ok());
      REQUIRE(c->segments.size() == 7);
      CHECK(c->segments[0] == CompositionSegment{0, 30, 150});
      CHECK(c->segments[1].clip == 2);
      CHECK(c->segments[1].first == 30);
      CHECK(shortest_segment(*c) >= 30);  // the first and the last included
      for (const CompositionSegment& s : c->segments) CHECK(s.clip != 1);
      // From random starts too.
      for (uint64_t seed = 1; seed <= 8; ++seed) {
        PolicyOptions o = options_for(kind, &guide, 30);
        o.start_clip = o.start_frame = -1;
        o.seed = seed;
        o.min_interval = 20;  // the forced frame comes before the earliest exit
        o.max_interval = 100;
        Result<Composition> r = compose(lib.graph, lib.table, o, 8);
        REQUIRE_MESSAGE(r.ok(), (r.ok() ? "" : r.error().message));
        CHECK(shortest_segment(*r) >= 30);
      }
    }
  }
}

TEST_CASE("a walk that cannot keep segments long enough fails, naming the clip and frame") {
  // Two clips of 100 frames left after 11 frames: A40 → B30 and B40 → A30 (runs A30 … A40 and
  // B30 … B40).
  const HandGraph tight({100, 100}, {row(0, 40, 1, 29, 0.95f), row(1, 40, 0, 29, 0.95f)});
  PolicyOptions o;
  Result<Composition> r = compose(tight.graph, tight.table, o, 4);
  REQUIRE_FALSE(r.ok());
  CHECK(r.error().message.find("30 frames") != std::string::npos);
  CHECK(r.error().message.find("min_segment") != std::string::npos);
  o.start_clip = 0;
  o.start_frame = 30;
  r = compose(tight.graph, tight.table, o, 4);
  REQUIRE_FALSE(r.ok());
  CHECK(r.error().message.find("clip 0 frame 30") != std::string::npos);
  // 11 frames is exactly what the runs hold: every segment plays A30 … A40 or B30 … B40.
  o.min_segment = 11;
  r = compose(tight.graph, tight.table, o, 4);
  REQUIRE_MESSAGE(r.ok(), (r.ok() ? "" : r.error().message));
  for (const CompositionSegment& s : r->segments) CHECK(s.length() == 11);
  o.min_segment = 12;
  CHECK_FALSE(compose(tight.graph, tight.table, o, 4).ok());

  // Extending a dance whose last segment starts where no long segment can: B50 of the sliver
  // graph, reached without a minimum.
  const HandGraph lib = sliver_graph();
  PolicyOptions loose = options_for(PolicyKind::highest, nullptr, 1);
  Result<Composition> head = compose(lib.graph, lib.table, loose, 1);
  REQUIRE(head.ok());
  REQUIRE(head->segments.back() == CompositionSegment{1, 50, 52});
  Composition dance = *head;
  const Status s = extend_composition(lib.graph, lib.table,
                                      options_for(PolicyKind::highest, nullptr, 30), 2, dance);
  REQUIRE_FALSE(s.ok());
  CHECK(s.error().message.find("clip 1 frame 50") != std::string::npos);
  CHECK(dance == *head);  // unchanged
}

TEST_CASE("a plan's excluded clips are never started in or entered, by any policy") {
  // Four clips, every one joined to every other; transitions into clip 2 score highest, and the
  // example's style is clip 2's.
  const test::PairLibrary lib(
      4, [](int, int) { return true; }, [](int, int b) { return b == 2 ? 0.99f : 0.95f; },
      GraphMethod::lmamg);
  StyleGuide guide;
  for (int c = 0; c < 4; ++c) {
    guide.library.push_back(
        test::angle_vectors(400, [c](int) { return 40.0 * c * test::kDegree; }));
  }
  guide.example = test::angle_vectors(1200, [](int) { return 80.0 * test::kDegree; });  // clip 2
  guide.distance_max = 1.0;
  ComposePlan plan;
  plan.allowed = {true, true, false, true};
  for (PolicyKind kind :
       {PolicyKind::highest, PolicyKind::random, PolicyKind::example, PolicyKind::global}) {
    CAPTURE(policy_name(kind));
    for (uint64_t seed = 1; seed <= 6; ++seed) {
      PolicyOptions o;
      o.kind = kind;
      o.guide = &guide;
      o.seed = seed;
      o.avoid_recent = 1;
      Result<Composition> free = compose(lib.graph, lib.table, o, 10);
      REQUIRE(free.ok());
      o.plan = &plan;
      Result<Composition> c = compose(lib.graph, lib.table, o, 10);
      REQUIRE_MESSAGE(c.ok(), (c.ok() ? "" : c.error().message));
      CHECK(c->transitions.size() == 10);
      for (const CompositionSegment& s : c->segments) CHECK(s.clip != 2);
      if (kind == PolicyKind::highest || kind == PolicyKind::example) {
        // Without the plan the walk goes to clip 2, the best target (and the example's style).
        bool entered = false;
        for (const CompositionSegment& s : free->segments) entered = entered || s.clip == 2;
        CHECK(entered);
      }
    }
  }
  PolicyOptions o;
  o.plan = &plan;
  o.start_clip = 2;
  Result<Composition> r = compose(lib.graph, lib.table, o, 3);
  REQUIRE_FALSE(r.ok());
  CHECK(r.error().message.find("excluded") != std::string::npos);
  ComposePlan wrong;
  wrong.allowed = {true, true};  // two flags for four clips
  o.plan = &wrong;
  o.start_clip = -1;
  r = compose(lib.graph, lib.table, o, 3);
  REQUIRE_FALSE(r.ok());
  CHECK(r.error().message.find("plan") != std::string::npos);
}

TEST_CASE("same_clip makes transitions inside a clip candidates like any other") {
  // Clips A, B of 200 frames: A100 → A40 (0.99), A100 → B30 (0.95), B150 → A30 (0.95). Kept
  // runs A30 … A100, B30 … B150. From A30 with 60-frame intervals the forced frame is A89 and
  // the first frame with a transition after it is A100.
  const HandGraph lib({200, 200},
                      {row(0, 100, 0, 39, 0.99f, 0.99f), row(0, 100, 1, 29, 0.95f, 0.95f),
                       row(1, 150, 0, 29, 0.95f, 0.95f)});
  PolicyOptions o = options_for(PolicyKind::highest, nullptr, 30);
  o.min_interval = o.max_interval = 60;
  o.avoid_recent = 0;
  PolicyStats stats;
  Result<Composition> other = compose(lib.graph, lib.table, o, 3, &stats);
  REQUIRE(other.ok());
  CHECK(other->transitions[0].dst_clip == 1);  // another clip, although A → A scores higher
  CHECK(stats.same_clip_fallbacks == 0);
  o.same_clip = true;
  Result<Composition> same = compose(lib.graph, lib.table, o, 3, &stats);
  REQUIRE(same.ok());
  // A30 … A100, then A40 … A100 again and again (the best transition, with no anti-cycle memory).
  CHECK(same->segments[0] == CompositionSegment{0, 30, 100});
  for (const CompositionTransition& t : same->transitions) {
    CHECK(t.dst_clip == 0);
    CHECK(t.dst_frame == 39);
  }
  CHECK(shortest_segment(*same) >= 30);
}
