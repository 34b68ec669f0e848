// Ranking the alternatives at a cut: the kept transitions out of the cut's source frame and its
// neighbours, best score first, ties to the nearest frame.

#include "ui/transition_alternatives.h"

#include <doctest/doctest.h>

#include <vector>

#include "tests/candidate_fixtures.h"

namespace {

// Rows whose style similarities equal their P.
ks::Candidate row(int a, int i, int b, int j, float p) {
  return ks::test::row(a, i, b, j, p, p);
}

// Two clips of 200 frames. Clip 0 leaves for clip 1 at frames 60, 62 (twice), 70 and 100; clip 1
// comes back from frame 150 to clip 0 frame 30, so frames 31..100 of clip 0 are in the graph.
struct Graph {
  ks::CandidateTable table;
  ks::MotionGraph graph;
  explicit Graph(double t_mg = 0.9) {
    table.push_back(row(0, 60, 1, 40, 0.95f));   // row 0
    table.push_back(row(0, 62, 1, 50, 0.95f));   // row 1: ties with row 0, nearer frame 62
    table.push_back(row(0, 62, 1, 60, 0.97f));   // row 2: the best
    table.push_back(row(0, 70, 1, 80, 0.91f));   // row 3
    table.push_back(row(0, 100, 1, 45, 0.99f));  // row 4: outside a 10-frame window of 62
    table.push_back(row(1, 150, 0, 30, 0.93f));  // row 5: the way back
    ks::GraphParams p;
    p.method = ks::GraphMethod::mg;
    p.t_mg = t_mg;
    const std::vector<int32_t> frames{200, 200};
    auto built = ks::build_motion_graph(table, frames, p);
    REQUIRE(built.ok());
    graph = std::move(*built);
  }
};

}  // namespace

TEST_CASE("no graph, no clip or a negative window gives no alternative") {
  const Graph g;
  ks::ui::AlternativeQuery q;
  CHECK(ks::ui::rank_alternatives(ks::MotionGraph{}, q).empty());
  q.src_clip = 7;
  CHECK(ks::ui::rank_alternatives(g.graph, q).empty());
  q.src_clip = 0;
  q.src_frame = 62;
  q.window = -1;
  CHECK(ks::ui::rank_alternatives(g.graph, q).empty());
  q.window = 5;
  q.src_frame = 190;  // not a kept frame, and none near it is
  CHECK(ks::ui::rank_alternatives(g.graph, q).empty());
}

TEST_CASE("alternatives near the cut, best first, ties to the nearest source frame") {
  const Graph g;
  ks::ui::AlternativeQuery q;
  q.src_clip = 0;
  q.src_frame = 62;
  q.earliest_frame = 40;
  q.window = 10;
  q.current_row = 0;
  const auto alts = ks::ui::rank_alternatives(g.graph, q);
  REQUIRE(alts.size() == 4);
  CHECK(alts[0].row == 2);
  CHECK(alts[0].score == doctest::Approx(0.97f));
  CHECK(alts[0].src_frame == 62);
  CHECK(alts[0].dst_clip == 1);
  CHECK(alts[0].dst_frame == 60);
  CHECK(alts[1].row == 1);  // 0.95 at frame 62 before 0.95 at frame 60
  CHECK(alts[2].row == 0);
  CHECK(alts[2].current);
  CHECK_FALSE(alts[1].current);
  CHECK(alts[3].row == 3);
  for (const auto& a : alts) {
    CHECK(g.graph.entry_kept(a.entry));
    CHECK(g.table.src_frame[static_cast<size_t>(a.row)] == a.src_frame);
  }
}

TEST_CASE("the earliest frame and the limit cut the list, keeping the current transition") {
  const Graph g;
  ks::ui::AlternativeQuery q;
  q.src_clip = 0;
  q.src_frame = 62;
  q.earliest_frame = 61;  // frame 60 is before the segment starts
  q.window = 10;
  auto alts = ks::ui::rank_alternatives(g.graph, q);
  REQUIRE(alts.size() == 3);
  for (const auto& a : alts) CHECK(a.row != 0);

  q.earliest_frame = 0;
  q.limit = 2;
  q.current_row = 3;  // the worst of the four
  alts = ks::ui::rank_alternatives(g.graph, q);
  REQUIRE(alts.size() == 2);
  CHECK(alts[0].row == 2);
  CHECK(alts[1].row == 3);
  CHECK(alts[1].current);
}

TEST_CASE("the current transition is listed even when the graph as set now drops it") {
  // At T_MG 0.92 row 3 (P 0.91, frame 70 to clip 1) is dropped; frames 31-100 of clip 0 stay in
  // the graph by rows 0-2, 4 and 5.
  const Graph g(0.92);
  ks::ui::AlternativeQuery q;
  q.src_clip = 0;
  q.src_frame = 70;
  q.window = 10;
  q.current_row = 3;
  auto alts = ks::ui::rank_alternatives(g.graph, q);
  REQUIRE(alts.size() == 4);  // rows 2, 1, 0 kept (frames 60-62), then the current row 3
  CHECK(alts[0].row == 2);
  CHECK(alts[3].row == 3);
  CHECK(alts[3].current);
  CHECK_FALSE(alts[3].kept);
  CHECK(alts[3].score == doctest::Approx(0.91f));
  CHECK(alts[3].src_frame == 70);
  CHECK(alts[3].dst_clip == 1);
  CHECK(alts[3].dst_frame == 80);
  for (size_t i = 0; i < 3; ++i) CHECK(alts[i].kept);
  q.limit = 2;  // still in the list, in the last place
  alts = ks::ui::rank_alternatives(g.graph, q);
  REQUIRE(alts.size() == 2);
  CHECK(alts[1].row == 3);
  CHECK_FALSE(alts[1].kept);
}
