// Tests of the `global` policy: a beam search that minimises the accumulated style drift. On a
// hand-made library where the greedy choice walks into a trap, the search finds the optimum an
// exhaustive enumeration finds, beats highest, and with a beam of 1 is exactly greedy; errors;
// reproducibility; a run on the CMU files for mg and lmamg.

#include <doctest/doctest.h>

#include <cmath>
#include <functional>
#include <numbers>
#include <vector>

#include "core/analysis/library_analysis.h"
#include "core/synthesis/policy.h"
#include "core/synthesis/style_guide.h"
#include "tests/core/synthesis/policy_fixtures.h"
#include "tests/test_support.h"

using namespace ks;
using namespace ks::test;

namespace {

using ks::test::kDegree;

// Clips S, T, X, Y, F at style angles 0°, 10°, 40°, 20°, 170°. S → T is the cheapest first step
// (and scores highest for `highest`), but T's only exit is the far clip F; S → X → Y costs a
// little more at first and stays close to S.
enum Clip { S = 0, T = 1, X = 2, Y = 3, F = 4 };
const double kAngle[5] = {0.0, 10.0 * kDegree, 40.0 * kDegree, 20.0 * kDegree, 170.0 * kDegree};
const std::vector<std::vector<int>> kExits = {{T, X}, {F}, {Y}, {S, T}, {S, X}};

PairLibrary trap_library(GraphMethod method) {
  return PairLibrary(
      5,
      [](int a, int b) {
        for (int e : kExits[a]) {
          if (e == b) return true;
        }
        return false;
      },
      [](int, int b) { return b == T ? 0.99f : 0.95f; }, method);
}

StyleGuide trap_guide() {
  StyleGuide g;
  for (int c = 0; c < 5; ++c)
    g.library.push_back(angle_vectors(400, [c](int) { return kAngle[c]; }));
  g.distance_min = 0.0;
  g.distance_max = 1.0;
  return g;
}

double drift(int clip) {
  return 1.0 - angle_similarity(kAngle[S], kAngle[clip]);
}

// Drift of a dance's transitions against its start clip S.
double dance_drift(const Composition& c) {
  double d = 0.0;
  for (const auto& t : c.transitions) d += drift(t.dst_clip);
  return d;
}

// Exhaustive search over clip sequences from S with `n` transitions under the anti-cycle rule
// with K = 2 (not the current clip, not the previous one): the optimum, and the greedy walk.
double best_sequence(std::vector<int>& path, int n) {
  if (n == 0) return 0.0;
  double best = 1e9;
  const int cur = path.back(), prev = path.size() > 1 ? path[path.size() - 2] : -1;
  for (int b : kExits[cur]) {
    if (b == cur || b == prev) continue;
    path.push_back(b);
    best = std::min(best, drift(b) + best_sequence(path, n - 1));
    path.pop_back();
  }
  return best;
}

double greedy_sequence(int n) {
  std::vector<int> path = {S};
  double total = 0.0;
  for (int k = 0; k < n; ++k) {
    const int cur = path.back(), prev = path.size() > 1 ? path[path.size() - 2] : -1;
    int pick = -1;
    for (int b : kExits[cur]) {
      if (b == cur || b == prev) continue;
      if (pick < 0 || drift(b) < drift(pick)) pick = b;
    }
    REQUIRE(pick >= 0);
    total += drift(pick);
    path.push_back(pick);
  }
  return total;
}

}  // namespace

TEST_CASE("global: missing guide, wrong guide and bad beam width are errors") {
  const PairLibrary lib = trap_library(GraphMethod::lmamg);
  PolicyOptions o;
  o.kind = PolicyKind::global;
  CHECK_FALSE(validate_policy_options(o).ok());
  Result<Composition> r = compose(lib.graph, lib.table, o, 3);
  REQUIRE_FALSE(r.ok());
  CHECK(r.error().message.find("guide") != std::string::npos);
  StyleGuide g = trap_guide();
  o.guide = &g;
  o.beam_width = 0;
  CHECK_FALSE(validate_policy_options(o).ok());
  o.beam_width = 16;
  g.library.pop_back();
  CHECK_FALSE(compose(lib.graph, lib.table, o, 3).ok());
  // mg needs the style vectors too: drift is measured in style space.
  const PairLibrary mg = trap_library(GraphMethod::mg);
  CHECK_FALSE(compose(mg.graph, mg.table, o, 3).ok());
}

TEST_CASE("global finds the least-drift dance where greedy choices get trapped") {
  const int n = 6;
  std::vector<int> path = {S};
  const double optimum = best_sequence(path, n);
  const double greedy = greedy_sequence(n);
  REQUIRE(greedy > optimum + 0.5);  // the construction really is a trap
  for (GraphMethod method : {GraphMethod::lmamg, GraphMethod::mg}) {
    CAPTURE(graph_method_name(method));
    const PairLibrary lib = trap_library(method);
    const StyleGuide guide = trap_guide();
    PolicyOptions o;
    o.guide = &guide;
    o.avoid_recent = 2;
    o.start_clip = S;
    o.start_frame = 26;
    o.kind = PolicyKind::global;
    PolicyStats stats;
    Result<Composition> c = compose(lib.graph, lib.table, o, n, &stats);
    REQUIRE_MESSAGE(c.ok(), (c.ok() ? "" : c.error().message));
    REQUIRE(validate_composition(*c, lib.frames).ok());
    REQUIRE(c->transitions.size() == n);
    CHECK(dance_drift(*c) == doctest::Approx(optimum));
    CHECK(stats.total_drift == doctest::Approx(optimum));
    CHECK(stats.guide_scores.size() == n);
    CHECK(stats.example_frames.empty());  // no example
    for (const auto& s : c->segments) {
      for (int f = s.first; f <= s.last; ++f) REQUIRE(lib.graph.kept(s.clip, f));
    }
    for (size_t k = 0; k + 1 < c->segments.size(); ++k) {
      CHECK(c->segments[k].length() >= 80);  // the schedule still holds
      CHECK(c->segments[k + 1].clip != c->segments[k].clip);
      if (k > 0) CHECK(c->segments[k + 1].clip != c->segments[k - 1].clip);
    }

    // highest follows the best scores into the trap.
    o.kind = PolicyKind::highest;
    Result<Composition> h = compose(lib.graph, lib.table, o, n);
    REQUIRE(h.ok());
    CHECK(dance_drift(*h) > dance_drift(*c) + 0.5);

    // A beam of one is the greedy walk.
    o.kind = PolicyKind::global;
    o.beam_width = 1;
    Result<Composition> b1 = compose(lib.graph, lib.table, o, n);
    REQUIRE(b1.ok());
    CHECK(dance_drift(*b1) == doctest::Approx(greedy));
  }
}

TEST_CASE("global with an example follows the example's windows") {
  // The example stays at clip Y's style (20°) for the whole dance: the cheapest dances go
  // through Y as often as the anti-cycle rule lets them.
  const PairLibrary lib = trap_library(GraphMethod::lmamg);
  StyleGuide guide = trap_guide();
  guide.example = angle_vectors(3000, [](int) { return kAngle[Y]; });
  PolicyOptions o;
  o.kind = PolicyKind::global;
  o.guide = &guide;
  o.avoid_recent = 2;
  o.start_clip = S;  // start frame chosen by the example within S
  PolicyStats stats;
  Result<Composition> c = compose(lib.graph, lib.table, o, 6, &stats);
  REQUIRE_MESSAGE(c.ok(), (c.ok() ? "" : c.error().message));
  CHECK(c->segments[0].clip == S);
  REQUIRE(stats.example_frames.size() == 6);
  // Exhaustive optimum against 20°.
  std::function<double(std::vector<int>&, int)> best = [&](std::vector<int>& p, int k) {
    if (k == 0) return 0.0;
    double m = 1e9;
    const int cur = p.back(), prev = p.size() > 1 ? p[p.size() - 2] : -1;
    for (int b : kExits[cur]) {
      if (b == cur || b == prev) continue;
      p.push_back(b);
      m = std::min(m, 1.0 - angle_similarity(kAngle[Y], kAngle[b]) + best(p, k - 1));
      p.pop_back();
    }
    return m;
  };
  std::vector<int> p = {S};
  CHECK(stats.total_drift == doctest::Approx(best(p, 6)));
}

TEST_CASE("global: same seed, same dance, another seed, another schedule") {
  const PairLibrary lib = trap_library(GraphMethod::lmamg);
  const StyleGuide guide = trap_guide();
  PolicyOptions o;
  o.kind = PolicyKind::global;
  o.guide = &guide;
  o.seed = 5;
  Result<Composition> a = compose(lib.graph, lib.table, o, 25);
  Result<Composition> b = compose(lib.graph, lib.table, o, 25);
  o.seed = 6;
  Result<Composition> d = compose(lib.graph, lib.table, o, 25);
  REQUIRE(a.ok());
  REQUIRE(b.ok());
  REQUIRE(d.ok());
  CHECK(*a == *b);
  CHECK_FALSE(*a == *d);
}

TEST_CASE("global on the CMU files, for mg and lmamg, drifts no more than highest") {
  KS_REQUIRE_CMU();
  Result<LibraryAnalysis> a = analyze_library({KS_CMU_BVH});
  REQUIRE_MESSAGE(a.ok(), (a.ok() ? "" : a.error().message));
  std::vector<int32_t> frames;
  for (const LibraryClip& clip : a->clips) frames.push_back(clip.frames);
  Result<StyleGuide> guide =
      make_style_guide(a->canonical, a->style_stats, a->distance_min, a->distance_max);
  REQUIRE_MESSAGE(guide.ok(), (guide.ok() ? "" : guide.error().message));
  for (GraphMethod method : {GraphMethod::mg, GraphMethod::lmamg}) {
    CAPTURE(graph_method_name(method));
    GraphParams p;
    p.method = method;
    p.t_mg = 0.6;
    p.t_lma = 0.6;
    Result<MotionGraph> graph = build_motion_graph(a->candidates, frames, p);
    REQUIRE(graph.ok());
    if (graph->stats.frames_kept == 0) {
      MESSAGE("no cycle at these thresholds; skipped");
      continue;
    }
    PolicyOptions o;
    o.guide = &*guide;
    o.seed = 3;
    o.kind = PolicyKind::highest;
    Result<Composition> h = compose(*graph, a->candidates, o, 10);
    REQUIRE(h.ok());
    o.kind = PolicyKind::global;
    o.start_clip = h->segments[0].clip;  // the same start
    o.start_frame = h->segments[0].first;
    PolicyStats stats;
    Result<Composition> g = compose(*graph, a->candidates, o, 10, &stats);
    REQUIRE_MESSAGE(g.ok(), (g.ok() ? "" : g.error().message));
    REQUIRE(validate_composition(*g, frames).ok());
    // Drift of highest's dance against the same reference window.
    const StyleWeights w = guide_weights(p);
    const auto& start = h->segments[0];
    double hd = 0.0;
    for (const auto& t : h->transitions) {
      Result<double> s = guide_style_similarity(*guide, w, guide->library[start.clip], start.first,
                                                guide->library[t.dst_clip], t.dst_frame);
      REQUIRE(s.ok());
      hd += 1.0 - *s;
    }
    MESSAGE("drift over 10 transitions: global " << stats.total_drift << ", highest " << hd);
    // Not a theorem (the schedules diverge), but a search over the same schedule should not do
    // worse than one fixed greedy path on this library.
    CHECK(stats.total_drift <= hd + 1e-9);
  }
}
