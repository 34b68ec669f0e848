// Tests of the candidate budget of core/analysis/posture_tiles (candidates_per_frame): against a
// brute-force selection from the unbudgeted run (every local minimum, itself checked against the
// double brute force in posture_tiles_test.cpp), for several budgets, floors, tile sizes and
// thread counts.

#include <doctest/doctest.h>

#include <algorithm>
#include <map>
#include <tuple>
#include <vector>

#include "core/analysis/posture_tiles.h"
#include "tests/core/analysis/posture_test_motions.h"

namespace {

using ks::CandidateTable;
using ks::CanonicalMotion;
using BudgetRow = std::tuple<int, int, int, int, float>;  // src clip, frame, dst clip, frame, D

std::vector<CanonicalMotion> budget_library() {
  std::vector<CanonicalMotion> clips;
  clips.push_back(ks::test::synthetic_motion(11, 120, 0.02));
  clips.push_back(ks::test::synthetic_motion(12, 75, 0.03));
  clips.push_back(ks::test::synthetic_motion(13, 160, 0.02));
  return clips;
}

ks::PostureAnalysis run_budget(const std::vector<CanonicalMotion>& clips, int per_frame,
                               double floor, int tile, ks::ThreadPool& pool) {
  ks::PostureOptions o;
  o.candidates_per_frame = per_frame;
  o.min_posture = floor;
  o.tile_anchors = tile;
  o.pool = &pool;
  auto r = ks::analyze_posture(clips, o);
  REQUIRE(r.ok());
  REQUIRE_FALSE(r->cancelled);
  return std::move(*r);
}

std::vector<BudgetRow> rows_of(const CandidateTable& t) {
  std::vector<BudgetRow> out;
  for (size_t k = 0; k < t.size(); ++k)
    out.emplace_back(t.src_clip[k], t.src_frame[k], t.dst_clip[k], t.dst_frame[k], t.distance[k]);
  return out;
}

// The brute-force selection: all minima grouped by source frame, each group sorted by D (then
// destination), its first K kept, then the floor applied to what is left; in table order.
std::vector<BudgetRow> select_best(const CandidateTable& all, size_t per_frame, float floor) {
  std::map<std::pair<int, int>, std::vector<size_t>> by_source;
  for (size_t k = 0; k < all.size(); ++k)
    by_source[{all.src_clip[k], all.src_frame[k]}].push_back(k);
  std::vector<BudgetRow> out;
  for (auto& [source, rows] : by_source) {
    std::sort(rows.begin(), rows.end(), [&](size_t a, size_t b) {
      return std::tie(all.distance[a], all.dst_clip[a], all.dst_frame[a]) <
             std::tie(all.distance[b], all.dst_clip[b], all.dst_frame[b]);
    });
    rows.resize(std::min(rows.size(), per_frame));
    for (size_t k : rows)
      if (all.posture[k] >= floor)
        out.emplace_back(all.src_clip[k], all.src_frame[k], all.dst_clip[k], all.dst_frame[k],
                         all.distance[k]);
  }
  std::sort(out.begin(), out.end());
  return out;
}

size_t most_per_frame(const CandidateTable& t) {
  std::map<std::pair<int, int>, size_t> count;
  size_t most = 0;
  for (size_t k = 0; k < t.size(); ++k)
    most = std::max(most, ++count[{t.src_clip[k], t.src_frame[k]}]);
  return most;
}

}  // namespace

TEST_CASE("a candidate budget outside 0 to 4096 per frame is refused") {
  const std::vector<CanonicalMotion> clips{ks::test::synthetic_motion(1, 80)};
  for (int bad : {-1, 4097}) {
    ks::PostureOptions o;
    o.candidates_per_frame = bad;
    const auto r = ks::analyze_posture(clips, o);
    REQUIRE_FALSE(r.ok());
    CHECK(r.error().message.find("candidates per frame") != std::string::npos);
  }
}

TEST_CASE("a budget of K keeps each source frame's K best minima, as a brute-force selection") {
  const std::vector<CanonicalMotion> clips = budget_library();
  ks::ThreadPool pool(2);
  // The tile size changes D by float rounding only, but that may reorder near-ties: each tile
  // size has its own reference.
  for (int tile : {16, 40, 512}) {
    const ks::PostureAnalysis all = run_budget(clips, 0, 0.0, tile, pool);
    REQUIRE(most_per_frame(all.candidates) > 4);  // so that K = 1, 2, 4 do cut
    for (int per_frame : {1, 2, 4}) {
      for (double floor : {0.0, 0.8}) {
        CAPTURE(per_frame);
        CAPTURE(floor);
        CAPTURE(tile);
        const ks::PostureAnalysis got = run_budget(clips, per_frame, floor, tile, pool);
        const std::vector<BudgetRow> expected =
            select_best(all.candidates, static_cast<size_t>(per_frame), static_cast<float>(floor));
        CHECK(rows_of(got.candidates) == expected);
        CHECK(got.local_minima == all.local_minima);  // counted before the budget
        CHECK(got.distance_min == all.distance_min);
        CHECK(got.distance_max == all.distance_max);
        CHECK(most_per_frame(got.candidates) <= static_cast<size_t>(per_frame));
      }
    }
  }
}

TEST_CASE("a budget no frame reaches changes nothing, whatever the thread count") {
  const std::vector<CanonicalMotion> clips = budget_library();
  ks::ThreadPool one(1);
  const ks::PostureAnalysis all = run_budget(clips, 0, 0.5, 48, one);
  const int enough = static_cast<int>(most_per_frame(all.candidates));
  for (int threads : {1, 3}) {
    ks::ThreadPool pool(threads);
    const ks::PostureAnalysis got = run_budget(clips, enough, 0.5, 48, pool);
    const CandidateTable& a = all.candidates;
    const CandidateTable& b = got.candidates;
    CHECK(rows_of(b) == rows_of(a));
    CHECK(b.theta == a.theta);
    CHECK(b.x0 == a.x0);
    CHECK(b.z0 == a.z0);
    CHECK(b.posture == a.posture);
    const ks::PostureAnalysis cut = run_budget(clips, 2, 0.5, 48, pool);
    CHECK(rows_of(cut.candidates) == rows_of(run_budget(clips, 2, 0.5, 48, one).candidates));
  }
}
