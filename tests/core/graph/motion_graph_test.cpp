// Tests of core/graph/motion_graph: thresholds, transition semantics, pruning to the largest
// strongly connected component (against a frame-level brute force), and rebuild reuse.

#include "core/graph/motion_graph.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <set>
#include <vector>

#include "tests/candidate_fixtures.h"
#include "tests/test_support.h"

namespace {

const float kNaN = std::numeric_limits<float>::quiet_NaN();

using ks::test::row;

ks::GraphParams params(ks::GraphMethod m, double t_mg, double t_lma) {
  ks::GraphParams p;
  p.method = m;
  p.t_mg = t_mg;
  p.t_lma = t_lma;
  return p;
}

}  // namespace

TEST_CASE("the weights a method uses, and parameters compared as a whole") {
  using ks::GraphMethod;
  ks::GraphParams p;
  p.weights.w = {1.0, 2.0, 3.0, 4.0};
  CHECK(ks::used_style_weights(p).w == std::array<double, 4>{1.0, 2.0, 3.0, 4.0});
  p.method = GraphMethod::mg;
  CHECK(ks::used_style_weights(p).w == std::array<double, 4>{1.0, 2.0, 3.0, 4.0});
  p.method = GraphMethod::lmamg27;  // the ablation drops SPACE
  CHECK(ks::used_style_weights(p).w == std::array<double, 4>{1.0, 2.0, 3.0, 0.0});
  ks::GraphParams q = p;
  CHECK(q == p);
  q.weights[ks::StyleComponent::shape] = 3.5;
  CHECK(q != p);
  q = p;
  q.method = GraphMethod::lmamg;
  CHECK(q != p);
  q = p;
  q.t_lma = 0.5;
  CHECK(q != p);
}

TEST_CASE("invalid parameters and libraries are rejected with an error") {
  using ks::GraphMethod;
  CHECK(ks::validate_graph_params({}).ok());
  ks::GraphParams p;
  p.t_mg = std::nan("");
  CHECK_FALSE(ks::validate_graph_params(p).ok());
  p = {};
  p.t_lma = std::numeric_limits<double>::infinity();
  CHECK_FALSE(ks::validate_graph_params(p).ok());
  p = {};
  p.t_mg = 1.5;
  CHECK_FALSE(ks::validate_graph_params(p).ok());
  CHECK_FALSE(ks::validate_graph_ranges(p).ok());
  p = {};
  p.t_lma = -0.1;
  CHECK_FALSE(ks::validate_graph_params(p).ok());
  p = {};
  p.weights[ks::StyleComponent::shape] = -1.0;
  CHECK_FALSE(ks::validate_graph_params(p).ok());
  CHECK_FALSE(ks::validate_graph_ranges(p).ok());
  p = {};
  p.weights[ks::StyleComponent::body] = std::nan("");
  CHECK_FALSE(ks::validate_graph_params(p).ok());
  p = {};
  p.weights.w = {0.0, 0.0, 0.0, 0.0};
  CHECK_FALSE(ks::validate_graph_params(p).ok());
  CHECK(ks::validate_graph_ranges(p).ok());  // a setting to keep, only not to build LMA from
  p.method = GraphMethod::mg;                // MG does not use the weights
  CHECK(ks::validate_graph_params(p).ok());
  p.method = GraphMethod::lmamg27;
  p.weights[ks::StyleComponent::space] =
      1.0;  // the only positive weight is the one the ablation drops
  CHECK_FALSE(ks::validate_graph_params(p).ok());
  p.method = static_cast<GraphMethod>(7);
  p.weights[ks::StyleComponent::body] = 1.0;
  CHECK_FALSE(ks::validate_graph_params(p).ok());

  CHECK(ks::parse_graph_method("lmamg27").ok());
  CHECK(ks::parse_graph_method("mg").value() == GraphMethod::mg);
  CHECK_FALSE(ks::parse_graph_method("LMA").ok());

  const std::vector<int32_t> frames = {100, 60};
  ks::CandidateTable t;
  t.push_back(row(0, 50, 1, 30, 0.95f));
  CHECK(ks::build_motion_graph(t, frames, {}).ok());

  ks::CandidateTable bad = t;
  bad.push_back(row(2, 50, 1, 30, 0.95f));  // clip 2 does not exist
  CHECK_FALSE(ks::build_motion_graph(bad, frames, {}).ok());
  bad = t;
  bad.push_back(row(0, 50, -1, 30, 0.95f));
  CHECK_FALSE(ks::build_motion_graph(bad, frames, {}).ok());
  bad = t;
  bad.push_back(row(0, 16, 1, 30, 0.95f));  // frame 16 has no full window
  CHECK_FALSE(ks::build_motion_graph(bad, frames, {}).ok());
  bad = t;
  bad.push_back(row(0, 50, 1, 43, 0.95f));  // last valid frame of a 60-frame clip is 42
  CHECK_FALSE(ks::build_motion_graph(bad, frames, {}).ok());
  bad = t;
  bad.posture.pop_back();  // columns of different lengths
  CHECK_FALSE(ks::build_motion_graph(bad, frames, {}).ok());
  const std::vector<int32_t> negative = {100, -3};
  CHECK_FALSE(ks::build_motion_graph(t, negative, {}).ok());
  p = {};
  p.t_mg = std::nan("");
  CHECK_FALSE(ks::build_motion_graph(t, frames, p).ok());

  ks::MotionGraphBuilder builder;
  ks::MotionGraph g;
  CHECK_FALSE(builder.build({}, g).ok());  // no library yet
  CHECK(builder.set_library(t, frames).ok());
  CHECK(builder.has_library());
  CHECK_FALSE(builder.set_library(bad, frames).ok());
  CHECK_FALSE(builder.has_library());  // a failed set_library leaves no library behind
}

TEST_CASE("thresholds keep P >= T_MG and, for LMA MG, S >= T_LMA") {
  // Two clips of 100 frames: valid frames 17..82. Rows from clip 0 to clip 1 at distinct
  // frames; P and S chosen by hand.
  const std::vector<int32_t> frames = {100, 100};
  ks::CandidateTable t;
  t.push_back(row(0, 20, 1, 20, 0.95f, 0.85f));  // passes MG 0.9, LMA 0.8
  t.push_back(row(0, 30, 1, 30, 0.90f, 0.80f));  // exactly at both thresholds: passes
  t.push_back(row(0, 40, 1, 40, 0.89f, 0.95f));  // fails T_MG
  t.push_back(row(0, 50, 1, 50, 0.99f, 0.70f));  // passes MG, fails LMA
  t.push_back(row(0, 60, 1, 60, 0.99f, kNaN));   // style unknown: MG only
  ks::Candidate mixed = row(0, 70, 1, 70, 0.97f);
  // S = (0.6 + 1.0 + 0.8 + 0.6) / 4 = 0.75; without SPACE (0.6 + 1.0 + 0.8) / 3 = 0.8.
  mixed.s_body = 0.6f;
  mixed.s_effort = 1.0f;
  mixed.s_shape = 0.8f;
  mixed.s_space = 0.6f;
  t.push_back(mixed);
  ks::Candidate no_space = row(0, 75, 1, 75, 0.97f, 0.9f);
  no_space.s_space = kNaN;  // e.g. computed without SPACE: only the ablation can use it
  t.push_back(no_space);

  using ks::GraphMethod;
  auto passing = [&](const ks::GraphParams& p) {
    auto g = ks::build_motion_graph(t, frames, p);
    REQUIRE(g.ok());
    return g->stats.passing;
  };
  CHECK(passing(params(GraphMethod::mg, 0.9, 0.8)) == 6);
  CHECK(passing(params(GraphMethod::mg, 0.96, 0.8)) == 4);
  CHECK(passing(params(GraphMethod::mg, 0.0, 0.8)) == 7);
  CHECK(passing(params(GraphMethod::mg, 1.0, 0.8)) == 0);
  CHECK(passing(params(GraphMethod::lmamg, 0.9, 0.8)) == 2);
  CHECK(passing(params(GraphMethod::lmamg, 0.9, 0.7)) == 4);  // + rows 50 and 70
  CHECK(passing(params(GraphMethod::lmamg, 0.9, 0.86)) == 0);
  CHECK(passing(params(GraphMethod::lmamg27, 0.9, 0.8)) == 4);  // rows 20, 30, 70, 75

  // Weights: BODY alone makes row 70's S = 0.6, EFFORT alone 1.0.
  ks::GraphParams body = params(GraphMethod::lmamg, 0.9, 0.95);
  body.weights.w = {1.0, 0.0, 0.0, 0.0};
  CHECK(passing(body) == 0);
  ks::GraphParams effort = body;
  effort.weights[ks::StyleComponent::body] = 0.0;
  effort.weights[ks::StyleComponent::effort] = 2.0;
  CHECK(passing(effort) == 1);
  // Weights 1:1:2:0 on row 70: (0.6 + 1.0 + 1.6) / 4 = 0.8; on row 75 (NaN SPACE, weight 0):
  // 0.9; rows 20 and 30 have S = 0.85 and 0.8.
  ks::GraphParams uneven = params(GraphMethod::lmamg, 0.9, 0.8);
  uneven.weights[ks::StyleComponent::body] = 1.0;
  uneven.weights[ks::StyleComponent::effort] = 1.0;
  uneven.weights[ks::StyleComponent::shape] = 2.0;
  uneven.weights[ks::StyleComponent::space] = 0.0;
  CHECK(passing(uneven) == 4);
}

TEST_CASE("a transition from frame i of A to frame j of B continues at j + 1") {
  // Clips of 100 frames (valid 17..82). A50 → B40 and B70 → A30 close a loop:
  // A31..A50 → B41..B70 → A31.
  const std::vector<int32_t> frames = {100, 100};
  ks::CandidateTable t;
  t.push_back(row(0, 50, 1, 40, 0.95f));
  t.push_back(row(1, 70, 0, 30, 0.95f));
  auto g = ks::build_motion_graph(t, frames, params(ks::GraphMethod::mg, 0.9, 0.8));
  REQUIRE(g.ok());
  const ks::GraphStats& s = g->stats;
  CHECK(s.frames_total == 200);
  CHECK(s.frames_valid == 132);
  CHECK(s.frames_kept == 20 + 30);
  CHECK(s.frames_removed == 132 - 50);
  CHECK(s.transitions_kept == 2);
  CHECK(s.transitions_removed == 0);
  CHECK(s.continuity_edges == 2 * 65);
  CHECK(s.continuity_kept == 19 + 29);
  CHECK(s.cyclic_components == 1);
  CHECK(s.coverage == doctest::Approx(50.0 / 132.0));
  for (int f = 17; f <= 82; ++f) {
    CHECK(g->kept(0, f) == (f >= 31 && f <= 50));
    CHECK(g->kept(1, f) == (f >= 41 && f <= 70));
  }
  std::vector<int32_t> entries;
  g->for_each_transition(g->node(0, 50), [&](int32_t k) { entries.push_back(k); });
  REQUIRE(entries.size() == 1);
  const int32_t e = entries[0];
  CHECK(g->library->row[e] == 0);
  CHECK(g->node_clip(g->library->next_node[e]) == 1);
  CHECK(g->node_frame(g->library->next_node[e]) == 41);
  CHECK(g->score(e) == 0.95f);
  entries.clear();
  g->for_each_transition(g->node(0, 49), [&](int32_t k) { entries.push_back(k); });
  CHECK(entries.empty());
  CHECK(g->node(0, 16) == -1);
  CHECK(g->node(0, 83) == -1);
  CHECK(g->node(2, 50) == -1);

  // A80 → B20 enlarges the loop through continuity: A31..A80 → B21..B70 → A31.
  t.push_back(row(0, 80, 1, 20, 0.95f));
  g = ks::build_motion_graph(t, frames, params(ks::GraphMethod::mg, 0.9, 0.8));
  REQUIRE(g.ok());
  CHECK(g->stats.frames_kept == 50 + 50);
  CHECK(g->stats.transitions_kept == 3);
  CHECK(g->kept(0, 80));
  CHECK_FALSE(g->kept(0, 81));
  CHECK(g->kept(1, 21));
  CHECK_FALSE(g->kept(1, 20));

  // A row landing on B's last valid frame (82) has no frame with a window to continue at.
  t.push_back(row(0, 60, 1, 82, 0.95f));
  // A row that leaves the component (to B75, from where B only runs to its end) is removed.
  t.push_back(row(0, 65, 1, 74, 0.95f));
  g = ks::build_motion_graph(t, frames, params(ks::GraphMethod::mg, 0.9, 0.8));
  REQUIRE(g.ok());
  CHECK(g->stats.passing == 5);
  CHECK(g->stats.unplayable == 1);
  CHECK(g->stats.transitions_kept == 3);
  CHECK(g->stats.transitions_removed == 1);
  CHECK(g->stats.frames_kept == 100);
}

TEST_CASE("an acyclic graph keeps nothing") {
  const std::vector<int32_t> frames = {100, 100, 20};  // clip 2 is too short for a window
  ks::CandidateTable t;
  t.push_back(row(0, 50, 1, 40, 0.95f));
  auto g = ks::build_motion_graph(t, frames, params(ks::GraphMethod::mg, 0.9, 0.8));
  REQUIRE(g.ok());
  CHECK(g->stats.frames_kept == 0);
  CHECK(g->stats.transitions_kept == 0);
  CHECK(g->stats.transitions_removed == 1);
  CHECK(g->stats.coverage == 0.0);
  CHECK(g->node_count() == 132);
  CHECK(g->node(2, 17) == -1);
}

namespace {

// Frame-level reference: nodes are (clip, frame) with windows, edges continuity plus passing
// playable rows to (dst, j + 1); SCCs by explicit reachability.
struct BruteForce {
  std::vector<std::pair<int, int>> nodes;
  std::vector<std::vector<int>> out;
  std::vector<std::vector<char>> reach;
};

BruteForce brute_force(const ks::CandidateTable& t, const std::vector<int32_t>& frames,
                       const ks::GraphParams& p, std::vector<int>& passing_rows) {
  BruteForce b;
  std::vector<std::vector<int>> id(frames.size());
  for (size_t c = 0; c < frames.size(); ++c) {
    id[c].assign(frames[c] + 1, -1);
    for (int f = 17; f <= frames[c] - 18; ++f) {
      id[c][f] = static_cast<int>(b.nodes.size());
      b.nodes.push_back({static_cast<int>(c), f});
    }
  }
  b.out.resize(b.nodes.size());
  for (size_t v = 0; v < b.nodes.size(); ++v) {
    const auto [c, f] = b.nodes[v];
    if (id[c][f + 1] >= 0) b.out[v].push_back(id[c][f + 1]);
  }
  for (size_t r = 0; r < t.size(); ++r) {
    bool ok = t.posture[r] >= static_cast<float>(p.t_mg);
    if (p.method != ks::GraphMethod::mg) {
      const double w[4] = {p.weights.w[0], p.weights.w[1], p.weights.w[2],
                           p.method == ks::GraphMethod::lmamg27 ? 0.0 : p.weights.w[3]};
      const double sum = w[0] + w[1] + w[2] + w[3];
      const double s =
          (w[0] * t.s_body[r] + w[1] * t.s_effort[r] + w[2] * t.s_shape[r] + w[3] * t.s_space[r]) /
          sum;
      // The random tables keep S away from T_LMA by more than float rounding.
      ok = ok && s >= p.t_lma;
    }
    const int next = id[t.dst_clip[r]][t.dst_frame[r] + 1];
    if (!ok || next < 0) continue;
    passing_rows.push_back(static_cast<int>(r));
    b.out[id[t.src_clip[r]][t.src_frame[r]]].push_back(next);
  }
  const size_t n = b.nodes.size();
  b.reach.assign(n, std::vector<char>(n, 0));
  for (size_t u = 0; u < n; ++u) {
    std::vector<int> todo(b.out[u]);
    while (!todo.empty()) {
      const int v = todo.back();
      todo.pop_back();
      if (b.reach[u][v]) continue;
      b.reach[u][v] = 1;
      todo.insert(todo.end(), b.out[v].begin(), b.out[v].end());
    }
  }
  return b;
}

// Candidate rows of every kept transition, in graph order.
std::vector<int> kept_rows(const ks::MotionGraph& g) {
  std::vector<int> rows;
  for (int32_t v = 0; v < g.node_count(); ++v) {
    g.for_each_transition(v, [&](int32_t k) { rows.push_back(g.library->row[k]); });
  }
  return rows;
}

// Checks a built graph against the frame-level brute force: passing rows, the largest cyclic
// component, its mutual reachability, and the kept transitions.
void check_against_brute_force(const ks::MotionGraph& g, const ks::CandidateTable& t,
                               const std::vector<int32_t>& frames, const ks::GraphParams& p) {
  std::vector<int> passing_rows;
  const BruteForce b = brute_force(t, frames, p, passing_rows);
  CHECK(g.stats.passing - g.stats.unplayable == static_cast<int64_t>(passing_rows.size()));
  // Largest cyclic component size by brute force.
  size_t best = 0;
  for (size_t u = 0; u < b.nodes.size(); ++u) {
    if (!b.reach[u][u]) continue;
    size_t size = 0;
    for (size_t v = 0; v < b.nodes.size(); ++v) {
      size += u == v || (b.reach[u][v] && b.reach[v][u]);
    }
    best = std::max(best, size);
  }
  REQUIRE(g.stats.frames_kept == static_cast<int64_t>(best));
  // The kept frames form one strongly connected set, closed under mutual reachability.
  std::vector<int> kept;
  for (size_t v = 0; v < b.nodes.size(); ++v) {
    if (g.kept(b.nodes[v].first, b.nodes[v].second)) kept.push_back(static_cast<int>(v));
  }
  REQUIRE(kept.size() == best);
  for (int u : kept) {
    for (int v : kept) CHECK((u == v ? b.reach[u][u] : b.reach[u][v]) != 0);
  }
  // Kept transitions are exactly the passing rows with both ends kept.
  std::set<int> expected;
  for (int r : passing_rows) {
    if (g.kept(t.src_clip[r], t.src_frame[r]) && g.kept(t.dst_clip[r], t.dst_frame[r] + 1)) {
      expected.insert(r);
    }
  }
  const std::vector<int> actual = kept_rows(g);
  CHECK(std::set<int>(actual.begin(), actual.end()) == expected);
  CHECK(actual.size() == expected.size());
  CHECK(g.stats.transitions_kept == static_cast<int64_t>(expected.size()));
  CHECK(g.stats.transitions_removed == static_cast<int64_t>(passing_rows.size() - expected.size()));
}
}  // namespace

TEST_CASE("pruning matches a frame-level brute force on random small libraries") {
  std::mt19937_64 rng(2024);
  auto uniform = [&](double lo, double hi) {
    return lo + (hi - lo) * static_cast<double>(rng() >> 11) * 0x1.0p-53;
  };
  ks::MotionGraphBuilder builder;  // reused across libraries and parameters
  ks::ThreadPool pool(2);
  ks::MotionGraphBuilder pooled(&pool);  // must give the same graphs
  ks::MotionGraph g, h;
  for (int trial = 0; trial < 60; ++trial) {
    const int clips = 1 + static_cast<int>(rng() % 3);
    std::vector<int32_t> frames;
    for (int c = 0; c < clips; ++c) frames.push_back(35 + static_cast<int32_t>(rng() % 30));
    ks::CandidateTable t;
    const int rows = static_cast<int>(rng() % 12);
    for (int r = 0; r < rows; ++r) {
      const int a = static_cast<int>(rng() % clips), b = static_cast<int>(rng() % clips);
      const int i = 17 + static_cast<int>(rng() % (frames[a] - 34));
      const int j = 17 + static_cast<int>(rng() % (frames[b] - 34));
      // Style values on a 0.05 grid offset by 0.00625: the mean of three or four of them is
      // never within float rounding of a threshold 0.x.
      auto style = [&] { return static_cast<float>(0.00625 + 0.05 * (rng() % 20)); };
      ks::Candidate c = row(a, i, b, j, static_cast<float>(uniform(0.5, 1.0)));
      c.s_body = style();
      c.s_effort = style();
      c.s_shape = style();
      c.s_space = style();
      t.push_back(c);
    }
    REQUIRE(builder.set_library(t, frames).ok());
    REQUIRE(pooled.set_library(t, frames).ok());
    for (int variant = 0; variant < 3; ++variant) {
      ks::GraphParams p;
      p.method = static_cast<ks::GraphMethod>(variant);
      p.t_mg = 0.5 + 0.1 * static_cast<double>(rng() % 5);
      p.t_lma = 0.1 * static_cast<double>(rng() % 10);
      REQUIRE(builder.build(p, g).ok());
      REQUIRE(pooled.build(p, h).ok());
      CHECK(h.node_kept == g.node_kept);
      CHECK(h.entry_pass == g.entry_pass);
      CHECK(h.stats.transitions_kept == g.stats.transitions_kept);
      CHECK(h.stats.segments == g.stats.segments);
      check_against_brute_force(g, t, frames, p);
    }
  }
}

TEST_CASE("rows in any order and repeated rebuilds give the same graph") {
  const std::vector<int32_t> frames = {120, 90, 150};
  ks::CandidateTable sorted;
  sorted.push_back(row(0, 40, 1, 30, 0.95f, 0.9f));
  sorted.push_back(row(0, 60, 2, 50, 0.92f, 0.7f));
  sorted.push_back(row(1, 60, 2, 100, 0.97f, 0.85f));
  sorted.push_back(row(2, 70, 0, 20, 0.93f, 0.95f));
  sorted.push_back(row(2, 120, 1, 25, 0.99f, 0.82f));
  ks::CandidateTable shuffled;
  for (int r : {3, 0, 4, 2, 1}) shuffled.push_back(sorted.row(r));
  const std::vector<int> shuffled_to_sorted = {3, 0, 4, 2, 1};

  ks::MotionGraphBuilder a, b;
  REQUIRE(a.set_library(sorted, frames).ok());
  REQUIRE(b.set_library(shuffled, frames).ok());
  const ks::GraphParams p1 = params(ks::GraphMethod::mg, 0.9, 0.8);
  const ks::GraphParams p2 = params(ks::GraphMethod::lmamg, 0.9, 0.8);
  ks::MotionGraph first, again, other;
  REQUIRE(a.build(p1, first).ok());
  REQUIRE(b.build(p1, other).ok());
  CHECK(first.stats.frames_kept == other.stats.frames_kept);
  CHECK(first.node_kept == other.node_kept);
  const std::vector<int> first_rows = kept_rows(first), other_rows = kept_rows(other);
  REQUIRE(first_rows.size() == other_rows.size());
  // By hand: {A21..A60, C51..C70} (60 frames, rows 1 and 3) and {B26..B60, C101..C120} (55
  // frames) are the two cyclic components; C101.. cannot get back to C51.
  CHECK(first.stats.frames_kept == 60);
  CHECK(first_rows == std::vector<int>{1, 3});
  for (size_t e = 0; e < first_rows.size(); ++e) {
    CHECK(first_rows[e] == shuffled_to_sorted[other_rows[e]]);
  }
  REQUIRE(a.build(p2, again).ok());
  CHECK(again.stats.passing == 4);
  REQUIRE(a.build(p1, again).ok());  // back to the first parameters on the same buffers
  CHECK(again.node_kept == first.node_kept);
  CHECK(kept_rows(again) == first_rows);
  CHECK(again.entry_pass == first.entry_pass);
  CHECK(again.stats.transitions_kept == first.stats.transitions_kept);
}

TEST_CASE("the Motion Graph reduction matches the brute force on dense tables as T_MG moves") {
  // Many rows per clip pair, so rows imply one another (a later source, an earlier
  // destination) and which of them the reduction needs changes with the threshold.
  std::mt19937_64 rng(77);
  ks::MotionGraphBuilder builder;
  ks::ThreadPool pool(2);
  ks::MotionGraphBuilder pooled(&pool);
  ks::MotionGraph g, h;
  for (int trial = 0; trial < 12; ++trial) {
    const int clips = 2 + static_cast<int>(rng() % 2);
    std::vector<int32_t> frames;
    for (int c = 0; c < clips; ++c) frames.push_back(40 + static_cast<int32_t>(rng() % 40));
    ks::CandidateTable t;
    for (int r = 0; r < 150; ++r) {
      const int a = static_cast<int>(rng() % clips), b = static_cast<int>(rng() % clips);
      const int i = 17 + static_cast<int>(rng() % (frames[a] - 34));
      const int j = 17 + static_cast<int>(rng() % (frames[b] - 34));
      // P on a grid between the thresholds below, so no row sits on one.
      t.push_back(row(a, i, b, j, static_cast<float>(0.5025 + 0.005 * (rng() % 100))));
    }
    REQUIRE(builder.set_library(t, frames).ok());
    REQUIRE(pooled.set_library(t, frames).ok());
    for (int step = 0; step <= 10; ++step) {
      ks::GraphParams p;
      p.method = ks::GraphMethod::mg;
      p.t_mg = 1.0 - 0.05 * step;
      REQUIRE(builder.build(p, g).ok());
      REQUIRE(pooled.build(p, h).ok());
      CHECK(h.node_kept == g.node_kept);
      CHECK(h.stats.segments == g.stats.segments);
      check_against_brute_force(g, t, frames, p);
    }
  }
}

TEST_CASE("clip groups leave out the rows between groups, entries keep their row numbers") {
  // Clips 0 and 1 share a skeleton, clip 2 has another: of rows 0 → 1, 1 → 0, 0 → 2 and
  // 2 → 1 only the first two may become transitions.
  const std::vector<int32_t> frames = {120, 120, 120};
  ks::CandidateTable t;
  t.push_back(row(0, 40, 1, 30, 0.95f));
  t.push_back(row(1, 80, 0, 20, 0.95f));
  t.push_back(row(0, 60, 2, 50, 0.99f));
  t.push_back(row(2, 70, 1, 40, 0.99f));
  const std::vector<int32_t> groups = {0, 0, 1};
  ks::GraphParams p;
  p.method = ks::GraphMethod::mg;
  ks::Result<ks::MotionGraph> g = ks::build_motion_graph(t, frames, p, groups);
  REQUIRE(g.ok());
  CHECK(g->stats.candidates == 4);
  CHECK(g->stats.left_out == 2);
  CHECK(g->library->row == std::vector<int32_t>{0, 1});
  // Clips 0 and 1 form a cycle through both rows; clip 2 is cut off.
  CHECK(kept_rows(*g) == std::vector<int>{0, 1});
  CHECK_FALSE(g->kept(2, 60));
  CHECK(g->kept(0, 40));

  const std::vector<int32_t> too_few = {0, 0};
  CHECK_FALSE(ks::build_motion_graph(t, frames, p, too_few).ok());
}

TEST_CASE("every instruction set's rebuild kernels give the baseline path's graph") {
  // Enough rows that the vector loops and the eight-entry compaction run, P and S on grids
  // that keep float rounding away from the thresholds.
  std::mt19937_64 rng(16);
  const std::vector<int32_t> frames = {400, 333, 517, 260};
  ks::CandidateTable t;
  for (int r = 0; r < 6000; ++r) {
    const int a = static_cast<int>(rng() % 4), b = static_cast<int>(rng() % 4);
    const int i = 17 + static_cast<int>(rng() % (frames[a] - 34));
    const int j = 17 + static_cast<int>(rng() % (frames[b] - 34));
    auto grid = [&] { return static_cast<float>(0.00625 + 0.05 * (rng() % 20)); };
    ks::Candidate c = row(a, i, b, j, 0.5f + 0.5f * grid());
    c.s_body = grid();
    c.s_effort = grid();
    c.s_shape = grid();
    c.s_space = rng() % 7 == 0 ? kNaN : grid();
    t.push_back(c);
  }
  ks::MotionGraphBuilder baseline;
  REQUIRE(baseline.set_isa(ks::Isa::baseline));
  REQUIRE(baseline.set_library(t, frames).ok());
  for (ks::Isa isa : ks::kAllIsas) {
    CAPTURE(ks::isa_name(isa));
    ks::MotionGraphBuilder other;
    if (!other.set_isa(isa)) {
      MESSAGE("this CPU cannot run " << ks::isa_name(isa) << ": that path is not tested here");
      continue;
    }
    REQUIRE(other.set_library(t, frames).ok());
    for (int variant = 0; variant < 3; ++variant) {
      for (double t_lma : {0.2, 0.5, 0.8}) {
        const ks::GraphParams p = params(static_cast<ks::GraphMethod>(variant), 0.7, t_lma);
        ks::MotionGraph g, h;
        REQUIRE(baseline.build(p, g).ok());
        REQUIRE(other.build(p, h).ok());
        CHECK(h.entry_pass == g.entry_pass);
        CHECK(h.node_kept == g.node_kept);
        CHECK(h.stats.passing == g.stats.passing);
        CHECK(h.stats.transitions_kept == g.stats.transitions_kept);
        CHECK(g.stats.passing > 0);
        // The brute force weighs a NaN SPACE by 0 into NaN; the 27-feature method ignores it.
        if (t_lma == 0.5 && p.method != ks::GraphMethod::lmamg27) {
          check_against_brute_force(h, t, frames, p);
        }
      }
    }
  }
}
