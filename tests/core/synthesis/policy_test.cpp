// Tests of core/synthesis/policy: option checks, the highest-similarity schedule, the
// anti-cycle rule, and reproducibility of every policy.

#include "core/synthesis/policy.h"

#include <doctest/doctest.h>

#include <set>
#include <vector>

#include "tests/core/synthesis/policy_fixtures.h"
#include "tests/test_support.h"

namespace {

using ks::test::row;

// Three clips of 400 frames (valid frames 17..382). Every fifth frame i = 20..380 of each clip
// has transitions to the other two clips, landing on frame i up to 200 and on i − 180 after it
// (so the walk can go back in time and the graph has cycles). Frames 26..380 of each clip are
// kept: 21..25 are entered only from frame 20, which nothing reaches; 26 is entered from 205. A ⇄ B
// score 0.99, every transition touching C scores 0.95 (P and S alike), so pure greedy choice cycles
// between A and B.
struct Library {
  std::vector<int32_t> frames = {400, 400, 400};
  ks::CandidateTable table;
  ks::MotionGraph graph;

  explicit Library(ks::GraphMethod method = ks::GraphMethod::mg) {
    for (int a = 0; a < 3; ++a) {
      for (int i = 20; i <= 380; i += 5) {
        for (int b = 0; b < 3; ++b) {
          if (b == a) continue;
          const float s = (a == 2 || b == 2) ? 0.95f : 0.99f;
          table.push_back(row(a, i, b, i <= 200 ? i : i - 180, s, s));
        }
      }
    }
    ks::GraphParams p;
    p.method = method;
    auto g = ks::build_motion_graph(table, frames, p);
    REQUIRE_MESSAGE(g.ok(), (g.ok() ? "" : g.error().message));
    graph = std::move(*g);
  }
};

// Every transition is a kept graph transition and every frame is kept.
void check_walk(const Library& lib, const ks::Composition& c) {
  REQUIRE(ks::validate_composition(c, lib.frames).ok());
  for (const auto& s : c.segments) {
    for (int f = s.first; f <= s.last; ++f) REQUIRE(lib.graph.kept(s.clip, f));
  }
  for (const auto& t : c.transitions) {
    REQUIRE(t.candidate_row >= 0);
    const ks::Candidate r = lib.table.row(static_cast<size_t>(t.candidate_row));
    CHECK(r.src_clip == t.src_clip);
    CHECK(r.src_frame == t.src_frame);
    CHECK(r.dst_clip == t.dst_clip);
    CHECK(r.dst_frame == t.dst_frame);
    CHECK(t.src_clip != t.dst_clip);
  }
}

}  // namespace

TEST_CASE("invalid policy options and inputs are rejected with an error") {
  const Library lib;
  CHECK(ks::validate_policy_options({}).ok());
  ks::PolicyOptions o;
  o.min_interval = 0;
  CHECK_FALSE(ks::validate_policy_options(o).ok());
  o = {};
  o.max_interval = 79;
  CHECK_FALSE(ks::validate_policy_options(o).ok());
  o = {};
  o.avoid_recent = -1;
  CHECK_FALSE(ks::validate_policy_options(o).ok());
  o = {};
  o.lookahead = 0;
  CHECK_FALSE(ks::validate_policy_options(o).ok());
  o = {};
  o.start_frame = 50;  // without a start clip
  CHECK_FALSE(ks::validate_policy_options(o).ok());
  o.kind = static_cast<ks::PolicyKind>(9);
  o.start_frame = -1;
  CHECK_FALSE(ks::validate_policy_options(o).ok());

  CHECK(ks::parse_policy("random").value() == ks::PolicyKind::random);
  CHECK(ks::parse_policy("example").value() == ks::PolicyKind::example);
  CHECK(ks::parse_policy("global").value() == ks::PolicyKind::global);
  CHECK_FALSE(ks::parse_policy("greedy").ok());

  o = {};
  CHECK_FALSE(ks::compose(lib.graph, lib.table, o, -1).ok());
  o.start_clip = 3;  // out of range
  CHECK_FALSE(ks::compose(lib.graph, lib.table, o, 5).ok());
  o.start_clip = 0;
  o.start_frame = 10;  // no window
  CHECK_FALSE(ks::compose(lib.graph, lib.table, o, 5).ok());
  o.start_frame = 390;
  CHECK_FALSE(ks::compose(lib.graph, lib.table, o, 5).ok());
  ks::CandidateTable other = lib.table;
  other.push_back(row(0, 20, 1, 30, 0.9f, 0.9f));  // not the table the graph was built from
  CHECK_FALSE(ks::compose(lib.graph, other, {}, 5).ok());
  CHECK_FALSE(ks::compose(ks::MotionGraph{}, lib.table, {}, 5).ok());  // never built
  ks::Composition off_graph;
  off_graph.segments.push_back({0, 10, 10});
  CHECK_FALSE(ks::extend_composition(lib.graph, lib.table, {}, 3, off_graph).ok());
  CHECK(off_graph.segments.size() == 1);  // unchanged on error
}

TEST_CASE("bounded draws are unbiased integers in range and reproducible") {
  ks::SeededRandom a(42), b(42);
  std::vector<int> counts(7, 0);
  for (int n = 0; n < 70000; ++n) {
    const uint64_t x = a.below(7);
    REQUIRE(x < 7);
    CHECK(x == b.below(7));
    ++counts[x];
  }
  for (int c : counts) CHECK(std::abs(c - 10000) < 500);  // > 5 standard deviations
  for (int n = 0; n < 1000; ++n) {
    const int64_t x = a.between(80, 100);
    REQUIRE(x >= 80);
    REQUIRE(x <= 100);
    const double u = a.unit();
    REQUIRE(u >= 0.0);
    REQUIRE(u < 1.0);
  }
  CHECK(a.below(1) == 0);
  CHECK(a.between(5, 5) == 5);
  // std::mt19937_64's 10000th output for the default seed is fixed by the standard.
  std::mt19937_64 e;
  e.discard(9999);
  CHECK(e() == 9981545732273789042ull);
}

TEST_CASE("highest takes the best transition after every 80-100 frames") {
  const Library lib;
  ks::PolicyOptions o;
  o.avoid_recent = 1;  // only "another clip": the greedy A ⇄ B loop
  o.start_clip = 0;
  o.start_frame = 26;
  ks::PolicyStats stats;
  auto c = ks::compose(lib.graph, lib.table, o, 12, &stats);
  REQUIRE_MESSAGE(c.ok(), (c.ok() ? "" : c.error().message));
  check_walk(lib, *c);
  REQUIRE(c->transitions.size() == 12);
  CHECK(stats.transitions == 12);
  CHECK(stats.recent_skips == 0);
  CHECK(stats.early_takes == 0);
  for (size_t k = 0; k < c->segments.size(); ++k) {
    CHECK(c->segments[k].clip == static_cast<int>(k % 2));  // A, B, A, B, ...
  }
  for (size_t k = 0; k + 1 < c->segments.size(); ++k) {
    // The forced frame is first + L − 1 with L in 80..100; the transition leaves from the first
    // multiple of 5 at or after it, so the segment plays 80..104 frames.
    const int length = c->segments[k].length();
    CHECK(length >= 80);
    CHECK(length <= 104);
    CHECK(c->segments[k].last % 5 == 0);
    CHECK(c->transitions[k].score == doctest::Approx(0.99));
  }
}

TEST_CASE("the anti-cycle rule breaks the two-clip loop and counts its skips") {
  const Library lib(ks::GraphMethod::lmamg);
  ks::PolicyOptions o;
  o.avoid_recent = 2;  // skip the current and the previous segment's clip
  o.start_clip = 0;
  o.start_frame = 26;
  ks::PolicyStats stats;
  auto c = ks::compose(lib.graph, lib.table, o, 12, &stats);
  REQUIRE_MESSAGE(c.ok(), (c.ok() ? "" : c.error().message));
  check_walk(lib, *c);
  // From A the best is B; from B (after A) only C is allowed; from C (after B) only A; ...
  for (size_t k = 0; k < c->segments.size(); ++k) {
    CHECK(c->segments[k].clip == static_cast<int>(k % 3));
  }
  // Skipped a better target at every transition out of B (to C instead of A at 0.99): k = 1,
  // 4, 7, 10.
  CHECK(stats.recent_skips == 4);
}

TEST_CASE("policies are reproducible: same seed, same dance, another seed, another dance") {
  const Library lib;
  for (ks::PolicyKind kind : {ks::PolicyKind::highest, ks::PolicyKind::random}) {
    ks::PolicyOptions o;
    o.kind = kind;
    o.seed = 7;
    auto a = ks::compose(lib.graph, lib.table, o, 30);
    auto b = ks::compose(lib.graph, lib.table, o, 30);
    o.seed = 8;
    auto d = ks::compose(lib.graph, lib.table, o, 30);
    REQUIRE_MESSAGE(a.ok(), (a.ok() ? "" : a.error().message));
    REQUIRE_MESSAGE(b.ok(), (b.ok() ? "" : b.error().message));
    REQUIRE_MESSAGE(d.ok(), (d.ok() ? "" : d.error().message));
    check_walk(lib, *a);
    check_walk(lib, *d);
    CHECK(*a == *b);
    CHECK_FALSE(*a == *d);
    // Regenerating from a cut is reproducible too.
    ks::Composition head = *a;
    head.segments.resize(11);
    head.transitions.resize(10);
    ks::Composition again = head;
    o.seed = 7;
    REQUIRE(ks::extend_composition(lib.graph, lib.table, o, 20, head).ok());
    REQUIRE(ks::extend_composition(lib.graph, lib.table, o, 20, again).ok());
    CHECK(head == again);
    CHECK(head.transitions.size() == 30);
  }
}

TEST_CASE("random favours transitions it has not taken yet") {
  const Library lib;
  ks::PolicyOptions o;
  o.kind = ks::PolicyKind::random;
  o.avoid_recent = 1;
  ks::PolicyStats stats;
  auto c = ks::compose(lib.graph, lib.table, o, 200, &stats);
  REQUIRE_MESSAGE(c.ok(), (c.ok() ? "" : c.error().message));
  check_walk(lib, *c);
  std::set<int64_t> rows;
  for (const auto& t : c->transitions) rows.insert(t.candidate_row);
  // 200 transitions over 438 rows: a walk that favours new edges repeats few of them.
  CHECK(rows.size() >= 150);
  std::set<int> clips;
  for (const auto& s : c->segments) clips.insert(s.clip);
  CHECK(clips.size() == 3);
}

TEST_CASE("when the clip ends before the forced frame the dance plays as long as it can") {
  // Clips of 120 frames (valid 17..102). A30 → B20 (0.99), A60 → B20 (0.95), B90 → A20 (0.95):
  // the graph keeps A21..A60 and B21..B90. From A21 the forced frame (≥ A100) lies past the
  // kept run, so the latest frame with a transition (A60) is taken, not the best-scoring A30.
  const std::vector<int32_t> frames = {120, 120};
  ks::CandidateTable t;
  t.push_back(row(0, 30, 1, 20, 0.99f, 0.99f));
  t.push_back(row(0, 60, 1, 20, 0.95f, 0.95f));
  t.push_back(row(1, 90, 0, 20, 0.95f, 0.95f));
  auto g = ks::build_motion_graph(t, frames, {});
  REQUIRE(g.ok());
  REQUIRE(g->stats.frames_kept == 40 + 70);
  ks::PolicyOptions o;
  o.avoid_recent = 1;
  o.start_clip = 0;
  o.start_frame = 21;
  ks::PolicyStats stats;
  auto c = ks::compose(*g, t, o, 3, &stats);
  REQUIRE_MESSAGE(c.ok(), (c.ok() ? "" : c.error().message));
  REQUIRE(c->segments.size() == 4);
  CHECK(c->segments[0].last == 60);
  CHECK(c->transitions[0].candidate_row == 1);
  CHECK(c->segments[1].first == 21);
  CHECK(c->segments[1].last == 90);
  CHECK(c->segments[2].clip == 0);
  CHECK(c->segments[2].last == 60);
  CHECK(c->segments[3].last == 90);  // the final segment ends with its kept run
  CHECK(stats.early_takes == 3);
  CHECK(stats.recent_skips == 0);
}
