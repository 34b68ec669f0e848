// Tests of the `example` policy (LMA_SPEC §10.3, C-44) and of the style guide it reads: missing
// or unusable guides are errors; on hand-made libraries whose style vectors (LMA) or postures
// (MG) are known in closed form, every transition lands on the clip nearest the example's
// current window; reproducibility; and a run on the CMU files.

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/analysis/library_analysis.h"
#include "core/synthesis/policy.h"
#include "core/synthesis/style_guide.h"
#include "tests/core/synthesis/policy_fixtures.h"
#include "tests/test_support.h"

using namespace ks;
using namespace ks::test;

namespace {

using ks::test::kDegree;

// Four clips, every clip reachable from every other; transitions into clip 3 score highest, so
// `highest` would keep going there whatever the example does.
PairLibrary four_clips(GraphMethod method) {
  return PairLibrary(
      4, [](int, int) { return true; }, [](int, int b) { return b == 3 ? 0.99f : 0.95f; }, method);
}

// Style angle of each clip (constant over the clip) and of the example (blocks of 300 frames).
const double kClipAngle[4] = {0.0, 50.0 * kDegree, 130.0 * kDegree, 250.0 * kDegree};
double example_angle(int frame) {
  const double block[4] = {45.0 * kDegree, 140.0 * kDegree, 240.0 * kDegree, 10.0 * kDegree};
  return block[std::min(frame / 300, 3)];
}

StyleGuide angle_guide(int example_frames) {
  StyleGuide g;
  for (int c = 0; c < 4; ++c) {
    g.library.push_back(angle_vectors(400, [c](int) { return kClipAngle[c]; }));
  }
  g.example = angle_vectors(example_frames, example_angle);
  g.distance_min = 0.0;
  g.distance_max = 1.0;
  g.style.smoothing = StyleSmoothing::none;  // the example changes style at block boundaries
  return g;
}

// Dance frame of the source of each transition (the last frame of the segment before the cut).
std::vector<int64_t> transition_dance_frames(const Composition& c) {
  std::vector<int64_t> out;
  int64_t t = 0;
  for (size_t k = 0; k + 1 < c.segments.size(); ++k) {
    t += c.segments[k].length();
    out.push_back(t - 1);
  }
  return out;
}

void check_valid(const PairLibrary& lib, const Composition& c) {
  REQUIRE(validate_composition(c, lib.frames).ok());
  for (const auto& s : c.segments) {
    for (int f = s.first; f <= s.last; ++f) REQUIRE(lib.graph.kept(s.clip, f));
  }
  for (const auto& t : c.transitions) CHECK(t.src_clip != t.dst_clip);
}

}  // namespace

TEST_CASE("example: a missing or unusable guide is an error") {
  const PairLibrary lib = four_clips(GraphMethod::lmamg);
  PolicyOptions o;
  o.kind = PolicyKind::example;
  CHECK_FALSE(validate_policy_options(o).ok());  // no guide
  Result<Composition> r = compose(lib.graph, lib.table, o, 3);
  REQUIRE_FALSE(r.ok());
  CHECK(r.error().message.find("guide") != std::string::npos);

  StyleGuide no_example = angle_guide(1200);
  no_example.example.reset();
  o.guide = &no_example;
  r = compose(lib.graph, lib.table, o, 3);
  REQUIRE_FALSE(r.ok());
  CHECK(r.error().message.find("example") != std::string::npos);

  StyleGuide three = angle_guide(1200);
  three.library.pop_back();  // not the graph's clip count
  o.guide = &three;
  CHECK_FALSE(compose(lib.graph, lib.table, o, 3).ok());

  // mg scores by posture: the example's joints and the library's are needed.
  const PairLibrary mg = four_clips(GraphMethod::mg);
  StyleGuide vectors_only = angle_guide(1200);
  o.guide = &vectors_only;
  r = compose(mg.graph, mg.table, o, 3);
  REQUIRE_FALSE(r.ok());
  CHECK(r.error().message.find("example motion") != std::string::npos);

  // An example shorter than one window cannot be scored.
  const std::vector<CanonicalMotion> clips(4, lifted_motion(400, [](int) { return 0.0; }));
  const CanonicalMotion short_example = lifted_motion(20, [](int) { return 0.0; });
  ZScoreStats stats;
  stats.window_count = 1;
  Result<StyleGuide> g = make_style_guide(clips, stats, 0.0, 1.0, &short_example);
  REQUIRE_FALSE(g.ok());
  CHECK(g.error().message.find("35") != std::string::npos);
  // A library analysed without the style stage has no statistics.
  CHECK_FALSE(make_style_guide(clips, ZScoreStats{}, 0.0, 1.0).ok());
  CHECK_FALSE(make_style_guide(clips, stats, 1.0, 1.0).ok());  // empty distance range
}

TEST_CASE("example time base: dance frame t follows example anchor 17 + t, without a lag") {
  // An example of 100 frames has windows anchored at 17 … 82 (35 frames, half-width 17): dance
  // frame 0 is the first window (17), frame 1 the next (18), frame 30 anchor 47, frame 65 the
  // last (82), and later frames stay on it. The old base matched frame t with max(t, 17): frame 30
  // with 30, 17 frames behind the pace set at frame 0.
  StyleGuide g;
  g.example = angle_vectors(100, [](int) { return 0.0; });
  REQUIRE(g.example->anchors.front() == 17);
  REQUIRE(g.example->anchors.back() == 82);
  CHECK(g.example_frame(0) == 17);
  CHECK(g.example_frame(1) == 18);
  CHECK(g.example_frame(30) == 47);
  CHECK(g.example_frame(65) == 82);
  CHECK(g.example_frame(66) == 82);
  CHECK(g.example_frame(5000) == 82);
  // Joints only (60 frames: anchors 17 … 42): the same base.
  StyleGuide joints;
  joints.example_motion = lifted_motion(60, [](int) { return 0.0; });
  CHECK(joints.example_frame(0) == 17);
  CHECK(joints.example_frame(25) == 42);
  CHECK(joints.example_frame(26) == 42);
  CHECK(StyleGuide{}.example_frame(10) == -1);  // no example
}

TEST_CASE("example (LMA): every transition goes to the clip whose style is nearest the example") {
  const PairLibrary lib = four_clips(GraphMethod::lmamg);
  const StyleGuide guide = angle_guide(1200);
  PolicyOptions o;
  o.kind = PolicyKind::example;
  o.guide = &guide;
  o.avoid_recent = 1;  // only "another clip", so the nearest other clip is the expected target
  PolicyStats stats;
  Result<Composition> c = compose(lib.graph, lib.table, o, 14, &stats);
  REQUIRE_MESSAGE(c.ok(), (c.ok() ? "" : c.error().message));
  check_valid(lib, *c);
  // Start: the example's first window is at 45°, nearest clip 1 (50°); every kept frame of it is
  // equally similar, so the first one (26) is taken.
  CHECK(c->segments[0].clip == 1);
  CHECK(c->segments[0].first == 26);
  REQUIRE(stats.example_frames.size() == 14);
  REQUIRE(stats.guide_scores.size() == 14);
  const std::vector<int64_t> at = transition_dance_frames(*c);
  std::vector<int> seen_blocks;
  for (size_t k = 0; k < c->transitions.size(); ++k) {
    // The example anchor is the transition's dance frame + 17 (dance frame 0 is the example's
    // first window, anchored at 17), clamped to the example's last anchor.
    CHECK(stats.example_frames[k] == std::min<int64_t>(at[k] + 17, 1200 - 18));
    const double alpha = example_angle(stats.example_frames[k]);
    int expected = -1;
    for (int b = 0; b < 4; ++b) {
      if (b == c->segments[k].clip) continue;
      if (expected < 0 || std::cos(alpha - kClipAngle[b]) > std::cos(alpha - kClipAngle[expected]))
        expected = b;
    }
    CHECK(c->transitions[k].dst_clip == expected);
    CHECK(stats.guide_scores[k] == doctest::Approx(angle_similarity(alpha, kClipAngle[expected])));
    seen_blocks.push_back(std::min(stats.example_frames[k] / 300, 3));
  }
  // The dance is long enough to cross every block of the example (and to clamp at its end).
  CHECK(std::find(seen_blocks.begin(), seen_blocks.end(), 3) != seen_blocks.end());
  CHECK(stats.example_frames.back() == 1200 - 18);

  // highest on the same graph ignores the example: it goes to clip 3 whenever it can.
  o.kind = PolicyKind::highest;
  o.start_clip = 1;
  o.start_frame = 26;
  Result<Composition> h = compose(lib.graph, lib.table, o, 14);
  REQUIRE(h.ok());
  CHECK(h->transitions[0].dst_clip == 3);
}

TEST_CASE("example (MG): every transition goes to the clip whose posture is nearest") {
  // Static poses lifted by a height per clip; D between two windows is 16 Σ (Δ height)² over
  // the 35 frame pairs, so the best P is the smallest summed squared height difference.
  const PairLibrary lib = four_clips(GraphMethod::mg);
  const double clip_height[4] = {0.0, 0.5, 1.3, 2.5};
  auto example_height = [](int f) {
    const double block[4] = {0.45, 1.4, 2.4, 0.1};
    return block[std::min(f / 300, 3)];
  };
  std::vector<CanonicalMotion> clips;
  for (double h : clip_height) clips.push_back(lifted_motion(400, [h](int) { return h; }));
  StyleGuide guide;
  guide.library_motions = clips;
  guide.example_motion = lifted_motion(1200, example_height);
  guide.distance_min = 0.0;
  guide.distance_max = 100.0;
  PolicyOptions o;
  o.kind = PolicyKind::example;
  o.guide = &guide;
  o.avoid_recent = 1;
  PolicyStats stats;
  Result<Composition> c = compose(lib.graph, lib.table, o, 14, &stats);
  REQUIRE_MESSAGE(c.ok(), (c.ok() ? "" : c.error().message));
  check_valid(lib, *c);
  CHECK(c->segments[0].clip == 1);  // 0.45 m is nearest 0.5 m
  REQUIRE(stats.example_frames.size() == 14);
  auto cost = [&](int ex, int clip) {
    double d = 0.0;
    for (int t = ex - 17; t <= ex + 17; ++t) {
      d += 16.0 * std::pow(example_height(t) - clip_height[clip], 2);
    }
    return d;
  };
  int crossing = 0;
  for (size_t k = 0; k < c->transitions.size(); ++k) {
    const int ex = stats.example_frames[k];
    int expected = -1;
    for (int b = 0; b < 4; ++b) {
      if (b == c->segments[k].clip) continue;
      if (expected < 0 || cost(ex, b) < cost(ex, expected)) expected = b;
    }
    CHECK(c->transitions[k].dst_clip == expected);
    CHECK(stats.guide_scores[k] == doctest::Approx(1.0 - cost(ex, expected) / 100.0));
    if (ex % 300 < 17 || ex % 300 > 283) ++crossing;  // windows straddling a block boundary
  }
  MESSAGE("transitions whose example window straddles a block boundary: " << crossing);
}

TEST_CASE("example: same seed, same dance, extension from a cut is reproducible") {
  const PairLibrary lib = four_clips(GraphMethod::lmamg);
  const StyleGuide guide = angle_guide(1200);
  PolicyOptions o;
  o.kind = PolicyKind::example;
  o.guide = &guide;
  o.seed = 11;
  Result<Composition> a = compose(lib.graph, lib.table, o, 20);
  Result<Composition> b = compose(lib.graph, lib.table, o, 20);
  REQUIRE(a.ok());
  REQUIRE(b.ok());
  REQUIRE(a->segments.size() == b->segments.size());
  for (size_t k = 0; k < a->transitions.size(); ++k) {
    CHECK(a->transitions[k].candidate_row == b->transitions[k].candidate_row);
  }
  // Extending keeps following the example at the right dance frames.
  Composition head = *a;
  head.segments.resize(6);
  head.transitions.resize(5);
  PolicyStats stats;
  REQUIRE(extend_composition(lib.graph, lib.table, o, 4, head, &stats).ok());
  REQUIRE(stats.example_frames.size() == 4);
  const std::vector<int64_t> at = transition_dance_frames(head);
  for (size_t k = 0; k < 4; ++k) {
    CHECK(stats.example_frames[k] == std::min<int64_t>(at[5 + k] + 17, 1200 - 18));
  }
}

TEST_CASE("example on the CMU files: an example from the library starts on its own first window") {
  KS_REQUIRE_CMU();
  Result<LibraryAnalysis> a = analyze_library({KS_CMU_BVH});
  REQUIRE_MESSAGE(a.ok(), (a.ok() ? "" : a.error().message));
  REQUIRE(a->canonical.size() >= 2);
  const int last = static_cast<int>(a->canonical.size()) - 1;
  std::vector<int32_t> frames;
  for (const LibraryClip& clip : a->clips) frames.push_back(clip.frames);
  ThreadPool one(1), two(2);
  StyleLibraryOptions so;
  so.pool = &one;
  Result<StyleGuide> g1 = make_style_guide(a->canonical, a->style_stats, a->distance_min,
                                           a->distance_max, &a->canonical[last], so);
  so.pool = &two;
  Result<StyleGuide> g2 = make_style_guide(a->canonical, a->style_stats, a->distance_min,
                                           a->distance_max, &a->canonical[last], so);
  REQUIRE_MESSAGE(g1.ok(), (g1.ok() ? "" : g1.error().message));
  REQUIRE(g2.ok());
  // Thread count does not change the vectors.
  for (size_t c = 0; c < g1->library.size(); ++c) {
    for (int k = 0; k < kStyleComponentCount; ++k) {
      CHECK(g1->library[c].unit[k] == g2->library[c].unit[k]);
    }
  }
  for (GraphMethod method : {GraphMethod::mg, GraphMethod::lmamg}) {
    CAPTURE(graph_method_name(method));
    GraphParams p;
    p.method = method;
    p.t_mg = 0.6;  // a small library: loose thresholds so that the graph has a cycle
    p.t_lma = 0.6;
    Result<MotionGraph> graph = build_motion_graph(a->candidates, frames, p);
    REQUIRE_MESSAGE(graph.ok(), (graph.ok() ? "" : graph.error().message));
    if (graph->stats.frames_kept == 0) {
      MESSAGE("no cycle at these thresholds; skipped");
      continue;
    }
    PolicyOptions o;
    o.kind = PolicyKind::example;
    o.guide = &*g1;
    PolicyStats stats;
    Result<Composition> c = compose(*graph, a->candidates, o, 8, &stats);
    REQUIRE_MESSAGE(c.ok(), (c.ok() ? "" : c.error().message));
    REQUIRE(validate_composition(*c, frames).ok());
    // The example is library clip `last`; its first window is identical to that clip's window
    // at frame 17, the most similar window there is (S = 1, or P at least 1 for D = 0) — when
    // that frame is in the graph.
    if (graph->kept(last, first_anchor())) {
      CHECK(c->segments[0].clip == last);
      CHECK(c->segments[0].first == first_anchor());
    }
    o.guide = &*g2;
    Result<Composition> d = compose(*graph, a->candidates, o, 8);
    REQUIRE(d.ok());
    REQUIRE(d->transitions.size() == c->transitions.size());
    for (size_t k = 0; k < c->transitions.size(); ++k) {
      CHECK(c->transitions[k].candidate_row == d->transitions[k].candidate_row);
    }
  }
}
