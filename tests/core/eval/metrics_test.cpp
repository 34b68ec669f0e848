// Tests of core/eval/metrics on hand-made graphs, compositions and label vectors; every expected
// value is worked out by hand in the comment beside it.

#include "core/eval/metrics.h"

#include <doctest/doctest.h>

#include <cmath>

#include "tests/core/synthesis/policy_fixtures.h"
#include "tests/test_support.h"

using namespace ks;

namespace {

using ks::test::row;

// Three clips of 100 frames (windows at 17 … 82); clips 0 and 1 are labelled a, clip 2 b.
// Every cross-clip pair is linked, so each clip is entered at 21 or higher and left at 70 or
// lower and the whole cycle 0 → 1 → 2 → 0 is one strongly connected component.
CandidateTable three_clip_table() {
  CandidateTable t;
  t.push_back(row(0, 50, 1, 30, 0.95f, 0.9f));  // a → a
  t.push_back(row(0, 70, 2, 20, 0.92f, 0.9f));  // a → b
  t.push_back(row(0, 80, 0, 40, 0.95f, 0.9f));  // within clip 0 (|i − j| = 40)
  t.push_back(row(1, 60, 2, 40, 0.95f, 0.5f));  // a → b, fails T_LMA = 0.8
  t.push_back(row(1, 70, 0, 20, 0.95f, 0.9f));  // a → a
  t.push_back(row(2, 60, 0, 30, 0.95f, 0.9f));  // b → a
  t.push_back(row(2, 70, 1, 20, 0.95f, 0.9f));  // b → a
  t.push_back(row(2, 75, 1, 25, 0.85f, 0.9f));  // fails T_MG = 0.9
  return t;
}

const std::vector<int32_t> kFrames = {100, 100, 100};

MotionGraph graph(GraphMethod method) {
  GraphParams p;
  p.method = method;
  Result<MotionGraph> g = build_motion_graph(three_clip_table(), kFrames, p);
  REQUIRE(g.ok());
  return std::move(*g);
}

LabelCosts unit_costs(std::vector<int32_t> clip_label, int32_t labels) {
  LabelCosts c;
  c.clip_label = std::move(clip_label);
  c.label_count = labels;
  c.distance.assign(labels * labels, 1.0);
  for (int32_t l = 0; l < labels; ++l) c.distance[l * labels + l] = 0.0;
  return c;
}

CompositionTransition cut(int32_t a, int32_t i, int32_t b, int32_t j) {
  CompositionTransition t;
  t.src_clip = a;
  t.src_frame = i;
  t.dst_clip = b;
  t.dst_frame = j;
  return t;
}

}  // namespace

TEST_CASE("label costs are validated") {
  LabelCosts c = unit_costs({0, 1, -1}, 2);
  CHECK(validate_label_costs(c, 3).ok());
  CHECK_FALSE(validate_label_costs(c, 2).ok());  // one label per clip
  c.clip_label[2] = 2;
  CHECK_FALSE(validate_label_costs(c, 3).ok());  // label out of range
  c = unit_costs({0, 1, -1}, 2);
  c.distance.pop_back();
  CHECK_FALSE(validate_label_costs(c, 3).ok());  // not 2 × 2
  c = unit_costs({0, 1, -1}, 2);
  c.distance[1] = std::nan("");
  CHECK_FALSE(validate_label_costs(c, 3).ok());
}

TEST_CASE("chance level of the same-label share from label counts") {
  // Labels a, a, b: ordered pairs of distinct clips 3·2 = 6, same-label pairs 2·1 = 2 → 1/3.
  CHECK(same_label_chance(unit_costs({0, 0, 1}, 2)) == doctest::Approx(1.0 / 3.0));
  // 15 labels × 2 clips: 15·2·1 / (30·29) = 30/870 = 1/29.
  std::vector<int32_t> l;
  for (int i = 0; i < 30; ++i) l.push_back(i / 2);
  CHECK(same_label_chance(unit_costs(l, 15)) == doctest::Approx(1.0 / 29.0));
  // Unlabelled clips do not count; one labelled clip has no pair.
  CHECK(same_label_chance(unit_costs({0, -1, -1}, 1)) == 0.0);
}

TEST_CASE("transition cost and same-label share of a composition") {
  // Clips: 0 Angry, 1 Happy, 2 Angry, 3 unlabelled; D(Angry, Happy) = 0.51.
  LabelCosts c;
  c.clip_label = {0, 1, 0, -1};
  c.label_count = 2;
  c.distance = {0.0, 0.51, 0.51, 0.0};
  Composition comp;
  comp.segments = {{0, 10, 50}, {1, 31, 60}, {2, 21, 70}, {0, 41, 90}, {0, 11, 40}, {3, 5, 9}};
  comp.transitions = {cut(0, 50, 1, 30), cut(1, 60, 2, 20), cut(2, 70, 0, 40), cut(0, 90, 0, 10),
                      cut(0, 40, 3, 4)};
  const TransitionScore s = score_transitions(comp, c);
  CHECK(s.transitions == 5);
  CHECK(s.labelled == 4);  // the cut into unlabelled clip 3 is not scored
  // Costs 0.51 (0→1) + 0.51 (1→2) + 0 (2→0, same label) + 0 (0→0, one clip) = 1.02 over 4.
  CHECK(s.cost_sum == doctest::Approx(1.02));
  CHECK(s.cost() == doctest::Approx(0.255));
  CHECK(s.same_label == 2);
  CHECK(s.same_label_share() == doctest::Approx(0.5));
  // One of the 4 scored cuts (0→0) stays in its clip; of the 3 between clips, 2→0 alone keeps
  // its label: 1/3.
  CHECK(s.within_clip == 1);
  CHECK(s.within_clip_share() == doctest::Approx(0.25));
  CHECK(s.cross_clip_same_label_share() == doctest::Approx(1.0 / 3.0));
  CHECK(s.distinct_clips == 4);
  CHECK(s.distinct_transitions == 5);
  CHECK(score_transitions(Composition{}, c).cost() == 0.0);
}

TEST_CASE("runs: mean and sample standard deviation over runs") {
  std::vector<TransitionScore> runs(3);
  // Run costs 0.2, 0.3, 0.4 (sums over 10 scored transitions each).
  for (int r = 0; r < 3; ++r) {
    runs[r].transitions = runs[r].labelled = 10;
    runs[r].cost_sum = 2.0 + r;
    runs[r].same_label = 5;
    runs[r].distinct_transitions = 10 - 5 * (r == 2);
    runs[r].distinct_clips = 3 + r;
  }
  const RunSummary s = summarize_runs(runs);
  CHECK(s.runs == 3);
  CHECK(s.transitions == 30);
  CHECK(s.cost == doctest::Approx(0.3));
  // sqrt(((0.2 − 0.3)² + 0 + (0.4 − 0.3)²) / (3 − 1)) = sqrt(0.01) = 0.1.
  CHECK(s.cost_sd == doctest::Approx(0.1));
  CHECK(s.same_label_share == doctest::Approx(0.5));
  CHECK(s.same_label_share_sd == doctest::Approx(0.0));
  CHECK(s.distinct_transition_share == doctest::Approx((1.0 + 1.0 + 0.5) / 3.0));
  CHECK(s.distinct_clips == doctest::Approx(4.0));
  CHECK(summarize_runs(std::span(runs.data(), 1)).cost_sd == 0.0);
}

TEST_CASE("same-label share of the graph's edges between different clips (Fig. 6)") {
  const LabelCosts c = unit_costs({0, 0, 1}, 2);
  const MotionGraph mg = graph(GraphMethod::mg);
  const MotionGraph lma = graph(GraphMethod::lmamg);
  REQUIRE(mg.stats.transitions_kept == 7);   // every row with P ≥ 0.9
  REQUIRE(lma.stats.transitions_kept == 6);  // minus 1 → 2 with S = 0.5

  const EdgeLabelScore m = score_graph_edges(mg, c);
  CHECK(m.edges == 7);
  CHECK(m.cross_clip_edges == 6);  // 0 → 0 is inside a clip
  CHECK(m.labelled == 6);
  // Same label: 0 → 1 and 1 → 0, so 2 of 6; cost 4 different-label edges × 1 over 6.
  CHECK(m.same_label == 2);
  CHECK(m.same_label_share() == doctest::Approx(1.0 / 3.0));
  CHECK(m.cost() == doctest::Approx(4.0 / 6.0));
  // Chance per source label: a (2 − 1)/(3 − 1) = 0.5, b (1 − 1)/2 = 0; 4 edges leave a-clips
  // (0→1, 0→2, 1→2, 1→0) and 2 leave b: (4·0.5 + 2·0)/6 = 1/3.
  CHECK(m.chance == doctest::Approx(1.0 / 3.0));
  REQUIRE(m.per_label.size() == 2);
  CHECK(m.per_label[0].edges == 4);
  CHECK(m.per_label[0].same_label == 2);
  CHECK(m.per_label[0].share() == doctest::Approx(0.5));
  CHECK(m.per_label[0].chance == doctest::Approx(0.5));
  CHECK(m.per_label[1].edges == 2);
  CHECK(m.per_label[1].share() == 0.0);

  const EdgeLabelScore l = score_graph_edges(lma, c);
  CHECK(l.cross_clip_edges == 5);
  // 2 of the 5 remaining cross-clip edges are a → a.
  CHECK(l.same_label_share() == doctest::Approx(0.4));
  CHECK(l.same_label_share() > m.same_label_share());

  // 7 passing MG rows (8 minus the one below T_MG), 6 for LMA MG: 1 − 6/7.
  CHECK(mg.stats.passing == 7);
  CHECK(edge_reduction(mg.stats.passing, lma.stats.passing) == doctest::Approx(1.0 / 7.0));
  CHECK(edge_reduction(0, 0) == 0.0);
  // The paper's §6 counts: 1 − 579/3544 = 2965/3544.
  CHECK(edge_reduction(3544, 579) == doctest::Approx(2965.0 / 3544.0));
}

TEST_CASE("transitions along a stretch of a dance") {
  const MotionGraph mg = graph(GraphMethod::mg);
  Composition comp;
  comp.segments = {{0, 40, 60}};  // dance frames 0 … 20 = clip 0 frames 40 … 60
  // Clip 0 frame 50 (dance frame 10) is the only frame with a row in that range.
  CHECK(transitions_along(mg, comp, 0, 21) == 1);
  CHECK(transitions_along(mg, comp, 0, 10) == 0);    // frames 40 … 49
  CHECK(transitions_along(mg, comp, 10, 1) == 1);    // frame 50 alone
  CHECK(transitions_along(mg, comp, 0, 1000) == 1);  // past the end is ignored
}

TEST_CASE("the common start is kept in every graph, seeded and reproducible") {
  const MotionGraph mg = graph(GraphMethod::mg);
  const MotionGraph lma = graph(GraphMethod::lmamg);
  const MotionGraph* both[] = {&mg, &lma};
  for (uint64_t seed = 0; seed < 20; ++seed) {
    Result<StartFrame> s = common_start(both, seed);
    REQUIRE(s.ok());
    CHECK(mg.kept(s->clip, s->frame));
    CHECK(lma.kept(s->clip, s->frame));
    Result<StartFrame> again = common_start(both, seed);
    CHECK(again->clip == s->clip);
    CHECK(again->frame == s->frame);
  }
  CHECK_FALSE(common_start(std::span<const MotionGraph* const>(), 1).ok());
  // With a policy, only frames where its segments may start. In both graphs clip 0 is kept from
  // 21 to its last exit, 80 (to itself, at 41), clips 1 and 2 from 21 to their last exits at 70.
  // Segments of 30 frames may start at 21 … 51 (80 − 29) in clip 0 and 21 … 41 in clips 1 and
  // 2; without the policy any kept frame up to 80 could be drawn.
  PolicyOptions policy;
  for (uint64_t seed = 0; seed < 20; ++seed) {
    Result<StartFrame> s = common_start(both, seed, &policy);
    REQUIRE(s.ok());
    CHECK(s->frame >= 21);
    CHECK(s->frame <= 51);
  }
  policy.min_segment = 61;  // the longest run, 21 … 80, is 60 frames
  Result<StartFrame> none = common_start(both, 1, &policy);
  REQUIRE_FALSE(none.ok());
  CHECK(none.error().message.find("61 frames") != std::string::npos);
}

TEST_CASE("a common start given by the policy: drawn in its clip, or its frame when given") {
  const MotionGraph mg = graph(GraphMethod::mg);
  const MotionGraph lma = graph(GraphMethod::lmamg);
  const MotionGraph* both[] = {&mg, &lma};
  // Segments of 30 frames may start at frames 21 … 41 of clip 1 in both graphs (see above).
  PolicyOptions policy;
  policy.start_clip = 1;
  for (uint64_t seed = 0; seed < 20; ++seed) {
    Result<StartFrame> s = common_start(both, seed, &policy);
    REQUIRE(s.ok());
    CHECK(s->clip == 1);
    CHECK(s->frame >= 21);
    CHECK(s->frame <= 41);
  }
  policy.start_frame = 30;
  Result<StartFrame> given = common_start(both, 5, &policy);
  REQUIRE(given.ok());
  CHECK(given->clip == 1);
  CHECK(given->frame == 30);
  policy.start_frame = 42;  // kept, but fewer than 30 frames before the clip's last exit at 70
  Result<StartFrame> late = common_start(both, 5, &policy);
  REQUIRE_FALSE(late.ok());
  CHECK(late.error().message ==
        "frame 42 of start clip 1 cannot start a segment of 30 frames in every graph");
  // A plan that leaves clip 1 out: clips 0 and 2 still cycle (0 → 2 at 70, 2 → 0 at 60), so
  // only the start clip is refused.
  ComposePlan plan;
  plan.allowed = {true, false, true};
  policy.plan = &plan;
  policy.start_frame = -1;
  Result<StartFrame> excluded = common_start(both, 5, &policy);
  REQUIRE_FALSE(excluded.ok());
  CHECK(excluded.error().message ==
        "no frame of start clip 1 can start a segment of 30 frames in every graph");
  policy.start_clip = 2;
  CHECK(common_start(both, 5, &policy)->clip == 2);
}

TEST_CASE("by-example divergence: expected label at each cut versus the destination's label") {
  // Labels 0 and 1 with D = 0.5 between them; clips 0 and 2 have label 0, clip 1 label 1.
  LabelCosts c;
  c.clip_label = {0, 1, 0};
  c.label_count = 2;
  c.distance = {0.0, 0.5, 0.5, 0.0};
  LabelSchedule s;
  s.start_frame = {0, 100};
  s.label = {0, 1};
  CHECK(validate_label_schedule(s, 2).ok());
  CHECK(s.at(0) == 0);
  CHECK(s.at(99) == 0);
  CHECK(s.at(100) == 1);
  CHECK(s.at(5000) == 1);
  Composition comp;
  // Segment lengths 90, 41, 60: the transitions leave from dance frames 89 and 130, which the
  // example policy matches with example anchors 89 + 17 = 106 and 130 + 17 = 147 (an example of
  // 200 frames has anchors 17 … 182).
  comp.segments = {{0, 20, 109}, {1, 30, 70}, {2, 20, 79}};
  comp.transitions = {cut(0, 109, 1, 29), cut(1, 70, 2, 19)};
  StyleGuide guide;
  guide.example_motion = test::lifted_motion(200, [](int) { return 0.0; });
  // Anchor 106 expects 1, lands on clip 1 (label 1): 0. Anchor 147 expects 1, lands on clip 2
  // (label 0): 0.5. Mean 0.25.
  int64_t scored = 0;
  CHECK(example_divergence(comp, c, s, guide, &scored) == doctest::Approx(0.25));
  CHECK(scored == 2);
  s.start_frame = {0, 107};  // anchor 106 now expects 0 (0.5), 147 still 1 (0.5): 0.5
  CHECK(example_divergence(comp, c, s, guide) == doctest::Approx(0.5));
  s.start_frame = {0, 148};  // both expect 0: 0.5 (clip 1) and 0 (clip 2) → 0.25
  CHECK(example_divergence(comp, c, s, guide) == doctest::Approx(0.25));
  // Labels 0 from 0, 1 from 83 and 0 again from 120: anchors 106 and 147 expect 1 and 0, what
  // the destinations have: 0. An example of 100 frames (anchors 17 … 82) matches both cuts with
  // its last window, 82, which expects 0: 0.5 and 0 → 0.25.
  LabelSchedule three;
  three.start_frame = {0, 83, 120};
  three.label = {0, 1, 0};
  CHECK(example_divergence(comp, c, three, guide) == doctest::Approx(0.0));
  guide.example_motion = test::lifted_motion(100, [](int) { return 0.0; });
  CHECK(example_divergence(comp, c, three, guide) == doctest::Approx(0.25));

  LabelSchedule bad;
  CHECK_FALSE(validate_label_schedule(bad, 2).ok());
  bad.start_frame = {5};
  bad.label = {0};
  CHECK_FALSE(validate_label_schedule(bad, 2).ok());  // must start at 0
  bad.start_frame = {0, 0};
  bad.label = {0, 1};
  CHECK_FALSE(validate_label_schedule(bad, 2).ok());  // frames must ascend
  bad.start_frame = {0};
  bad.label = {2};
  CHECK_FALSE(validate_label_schedule(bad, 2).ok());  // label out of range
}

TEST_CASE("velocity changes, quantiles and per-cut jumps") {
  // One joint moving x = t² (frames 0 … 4) and one at rest: second difference 2 at every inner
  // frame, times fps 30 → 60 m/s; 0 at both ends.
  std::vector<Vec3> p;
  for (int t = 0; t < 5; ++t) {
    p.push_back(Vec3(t * t, 0, 0));
    p.push_back(Vec3(1, 1, 1));
  }
  const std::vector<double> v = velocity_changes(p, 2, 30.0);
  CHECK(v == std::vector<double>{0, 60, 60, 60, 0});

  // q = 0.95 of {1 … 5}: position 0.95·4 = 3.8 → 4 + 0.8·(5 − 4) = 4.8.
  CHECK(quantile({5, 1, 4, 2, 3}, 0.95) == doctest::Approx(4.8));
  CHECK(quantile({5, 1, 4, 2, 3}, 0.5) == doctest::Approx(3.0));
  CHECK(quantile({}, 0.5) == 0.0);

  // Jumps {1, 3} against clip changes {0, 1, 2}: clip p95 = 1 + 0.9·1 = 1.9 (position 1.9);
  // median 2, p95 = 1 + 0.95·2 = 2.9, max 3, one of two cuts above 1.9.
  const SmoothnessScore s =
      score_smoothness(std::vector<double>{1, 3}, std::vector<double>{0, 1, 2});
  CHECK(s.transitions == 2);
  CHECK(s.median == doctest::Approx(2.0));
  CHECK(s.p95 == doctest::Approx(2.9));
  CHECK(s.max == 3.0);
  CHECK(s.clip_p95 == doctest::Approx(1.9));
  CHECK(s.share_above_clip_p95 == doctest::Approx(0.5));
}

TEST_CASE("dance positions: placement and Kovar blend of a cut") {
  // Clip 0 rests at the origin, clip 1 at (1, 0, 0); 10 frames each, one joint.
  const std::vector<std::vector<Vec3>> clips = {std::vector<Vec3>(10, Vec3(0, 0, 0)),
                                                std::vector<Vec3>(10, Vec3(1, 0, 0))};
  Composition comp;
  comp.segments = {{0, 0, 4}, {1, 3, 7}};
  comp.transitions = {cut(0, 4, 1, 2)};
  // A plain cut (window 1): frames 0 … 4 at 0, frames 5 … 9 at x = 1. Velocity change at dance
  // frame 4: |p5 − 2 p4 + p3| = 1, at 5: |p6 − 2 p5 + p4| = 1; × fps 1.
  std::vector<Vec3> d = dance_positions(comp, clips, 1, 1);
  REQUIRE(d.size() == 10);
  CHECK(d[4].x() == 0.0);
  CHECK(d[5].x() == 1.0);
  std::vector<double> v = velocity_changes(d, 1, 1.0);
  std::vector<double> j = transition_jumps(comp, v, 1);
  REQUIRE(j.size() == 1);
  CHECK(j[0] == doctest::Approx(1.0));

  // The same cut aligned by θ = π/2, z0 = 1: R_y(π/2)(1, 0, 0) = (0, 0, −1), + (0, 0, 1) = origin,
  // so the dance stands still and the jump is 0.
  comp.transitions[0].theta = M_PI / 2;
  comp.transitions[0].z0 = 1.0;
  d = dance_positions(comp, clips, 1, 1);
  CHECK(d[7].norm() == doctest::Approx(0.0));
  j = transition_jumps(comp, velocity_changes(d, 1, 1.0), 1);
  CHECK(j[0] == doctest::Approx(0.0));

  // Unaligned with a 3-frame blend: α(0) = 2/27 − 3/9 + 1 = 20/27, α(1) = 16/27 − 12/9 + 1 = 7/27,
  // α(2) = 0; x = 1 − α gives 7/27, 20/27, 1 at dance frames 5, 6, 7.
  comp.transitions[0].theta = 0.0;
  comp.transitions[0].z0 = 0.0;
  d = dance_positions(comp, clips, 1, 3);
  CHECK(d[4].x() == 0.0);
  CHECK(d[5].x() == doctest::Approx(7.0 / 27.0));
  CHECK(d[6].x() == doctest::Approx(20.0 / 27.0));
  CHECK(d[7].x() == doctest::Approx(1.0));
  // Velocity changes: frame 4: 7/27; 5: 20/27 − 14/27 = 6/27; 6: 1 − 40/27 + 7/27 = −6/27;
  // 7: 1 − 2 + 20/27 = −7/27; the cut's largest over frames 4 … 8 is 7/27 (smaller than 1).
  j = transition_jumps(comp, velocity_changes(d, 1, 1.0), 3);
  CHECK(j[0] == doctest::Approx(7.0 / 27.0));
}

TEST_CASE("example label schedules parse against the library's labels") {
  const std::vector<std::string> names = {"angry", "happy", "relaxed", "sad"};
  Result<LabelSchedule> s = parse_label_schedule("Relaxed@0,sad@900,angry@1800,happy@2700", names);
  REQUIRE_MESSAGE(s.ok(), s.error().message);
  CHECK(s->start_frame == std::vector<int64_t>{0, 900, 1800, 2700});
  CHECK(s->label == std::vector<int32_t>{2, 3, 0, 1});
  s = parse_label_schedule("sad", names);  // one label for the whole example
  REQUIRE(s.ok());
  CHECK(s->at(12345) == 3);
  s = parse_label_schedule("bored@0", names);
  REQUIRE_FALSE(s.ok());
  CHECK(s.error().message == "example labels: 'bored' is not a label of the library");
  s = parse_label_schedule("sad@x", names);
  REQUIRE_FALSE(s.ok());
  CHECK(s.error().message.find("bad frame in 'sad@x'") != std::string::npos);
  CHECK_FALSE(parse_label_schedule("sad@10,happy@20", names).ok());  // must start at 0
  CHECK_FALSE(parse_label_schedule("sad@0,happy@0", names).ok());    // frames must ascend
  CHECK_FALSE(parse_label_schedule("", names).ok());
}

TEST_CASE("window maxima compare cuts with clip stretches of the same length") {
  const std::vector<double> v = {1, 3, 2, 0, 5, 4};
  // Width 2: max(1,3) 3, max(3,2) 3, max(2,0) 2, max(0,5) 5, max(5,4) 5.
  CHECK(window_maxima(v, 2) == std::vector<double>{3, 3, 2, 5, 5});
  // Width 3: 3, 3, 5, 5.
  CHECK(window_maxima(v, 3) == std::vector<double>{3, 3, 5, 5});
  CHECK(window_maxima(v, 1) == v);
  CHECK(window_maxima(v, 7).empty());
  // Cuts {1, 3} against stretches {2, 2, 2, 2}: p95 2, one cut of two above.
  const SmoothnessScore s = score_smoothness(std::vector<double>{1, 3}, std::vector<double>{0, 1},
                                             std::vector<double>{2, 2, 2, 2});
  CHECK(s.clip_window_p95 == doctest::Approx(2.0));
  CHECK(s.share_above_clip_window_p95 == doctest::Approx(0.5));
}

TEST_CASE("style drift: mean 1 - S from the dance's first window to each destination") {
  // Style angles: clip 0 constant 0, clip 1 constant pi/2, clip 2 constant pi, so with the
  // (r + 1)/2 mapping S(0, pi/2) = 1/2 and S(0, pi) = 0: a dance starting in clip 0 that cuts
  // to clip 1, then clip 2, then clip 0 drifts (1/2 + 1 + 0) / 3 = 1/2.
  StyleGuide guide;
  for (double a : {0.0, M_PI / 2, M_PI}) {
    guide.library.push_back(test::angle_vectors(100, [a](int) { return a; }));
  }
  const StyleWeights equal;
  Composition dance;
  dance.segments = {{0, 20, 50}, {1, 31, 60}, {2, 41, 70}, {0, 61, 80}};
  dance.transitions = {cut(0, 50, 1, 30), cut(1, 60, 2, 40), cut(2, 70, 0, 60)};
  Result<double> d = style_drift(dance, guide, equal);
  REQUIRE(d.ok());
  CHECK(*d == doctest::Approx(0.5).epsilon(1e-12));

  Composition still;
  still.segments = {{1, 20, 80}};
  CHECK(*style_drift(still, guide, equal) == 0.0);

  dance.transitions[1].dst_clip = 5;
  CHECK_FALSE(style_drift(dance, guide, equal).ok());
}
