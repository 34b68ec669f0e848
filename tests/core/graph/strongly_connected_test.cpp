// Tests of core/graph/strongly_connected: the iterative Tarjan against brute-force reachability.

#include "core/graph/strongly_connected.h"

#include <doctest/doctest.h>

#include <random>
#include <vector>

#include "tests/test_support.h"

namespace {

// A graph owned by the test, viewed as CsrGraphView.
struct OwnedGraph {
  int32_t n = 0;
  std::vector<int32_t> begin{0};
  std::vector<int32_t> targets;
  std::vector<int32_t> next;
  ks::CsrGraphView view() const { return {n, begin, targets, next}; }
};

OwnedGraph from_lists(const std::vector<std::vector<int32_t>>& out,
                      std::vector<int32_t> next = {}) {
  OwnedGraph g;
  g.n = static_cast<int32_t>(out.size());
  for (const auto& list : out) {
    g.targets.insert(g.targets.end(), list.begin(), list.end());
    g.begin.push_back(static_cast<int32_t>(g.targets.size()));
  }
  g.next = std::move(next);
  return g;
}

// reach[u][v]: v reachable from u by a path of at least one edge.
std::vector<std::vector<char>> reachability(const OwnedGraph& g) {
  std::vector<std::vector<char>> reach(g.n, std::vector<char>(g.n, 0));
  for (int32_t u = 0; u < g.n; ++u) {
    std::vector<int32_t> todo;
    auto push_successors = [&](int32_t v) {
      for (int32_t e = g.begin[v]; e < g.begin[v + 1]; ++e) todo.push_back(g.targets[e]);
      if (!g.next.empty() && g.next[v] >= 0) todo.push_back(g.next[v]);
    };
    push_successors(u);
    while (!todo.empty()) {
      const int32_t v = todo.back();
      todo.pop_back();
      if (reach[u][v]) continue;
      reach[u][v] = 1;
      push_successors(v);
    }
  }
  return reach;
}

}  // namespace

TEST_CASE("malformed graphs are rejected with an error") {
  OwnedGraph g = from_lists({{1}, {0}});
  CHECK(ks::validate_csr_graph(g.view()).ok());

  OwnedGraph short_begin = g;
  short_begin.begin.pop_back();
  CHECK_FALSE(ks::validate_csr_graph(short_begin.view()).ok());

  OwnedGraph nonzero_start = g;
  nonzero_start.begin = {1, 1, 2};
  CHECK_FALSE(ks::validate_csr_graph(nonzero_start.view()).ok());

  OwnedGraph decreasing = from_lists({{1, 1}, {0}});
  decreasing.begin = {0, 2, 1};
  CHECK_FALSE(ks::validate_csr_graph(decreasing.view()).ok());

  OwnedGraph bad_target = from_lists({{2}, {0}});
  CHECK_FALSE(ks::validate_csr_graph(bad_target.view()).ok());

  OwnedGraph negative_target = from_lists({{-1}, {0}});
  CHECK_FALSE(ks::validate_csr_graph(negative_target.view()).ok());

  OwnedGraph bad_next = from_lists({{1}, {0}}, {1, 5});
  CHECK_FALSE(ks::validate_csr_graph(bad_next.view()).ok());

  OwnedGraph wrong_next_size = from_lists({{1}, {0}}, {1});
  CHECK_FALSE(ks::validate_csr_graph(wrong_next_size.view()).ok());

  OwnedGraph negative_count;
  negative_count.n = -1;
  CHECK_FALSE(ks::validate_csr_graph(negative_count.view()).ok());
}

TEST_CASE("a hand-drawn graph splits into the expected components") {
  // 0 → 1 → 2 → 0 is a cycle; 3 → 3 is a self-loop; 4 → 0 is a lone node; 5 ⇄ 6 via the
  // implicit successor of 5 and an explicit edge back.
  OwnedGraph g = from_lists({{1}, {2}, {0}, {3}, {0}, {}, {5}}, {-1, -1, -1, -1, -1, 6, -1});
  REQUIRE(ks::validate_csr_graph(g.view()).ok());
  ks::SccResult r;
  ks::SccScratch s;
  ks::strongly_connected_components(g.view(), r, s);
  REQUIRE(r.count() == 4);
  CHECK(r.component[0] == r.component[1]);
  CHECK(r.component[1] == r.component[2]);
  CHECK(r.component[5] == r.component[6]);
  CHECK(r.size[r.component[0]] == 3);
  CHECK(r.cyclic[r.component[0]] == 1);
  CHECK(r.size[r.component[3]] == 1);
  CHECK(r.cyclic[r.component[3]] == 1);
  CHECK(r.cyclic[r.component[4]] == 0);
  CHECK(r.cyclic[r.component[5]] == 1);
  CHECK(r.component[4] > r.component[0]);  // 4 reaches 0: reverse topological numbering
}

TEST_CASE("components match brute-force reachability on random small graphs") {
  std::mt19937_64 rng(12345);
  ks::SccResult r;
  ks::SccScratch s;  // reused across graphs on purpose
  for (int trial = 0; trial < 300; ++trial) {
    const int32_t n = 1 + static_cast<int32_t>(rng() % 24);
    const int density = 1 + static_cast<int>(rng() % 3);
    std::vector<std::vector<int32_t>> out(n);
    for (int32_t v = 0; v < n; ++v) {
      const int edges = static_cast<int>(rng() % (density + 1));
      for (int e = 0; e < edges; ++e) out[v].push_back(static_cast<int32_t>(rng() % n));
    }
    std::vector<int32_t> next;
    if (trial % 2 == 0) {
      next.assign(n, -1);
      for (int32_t v = 0; v + 1 < n; ++v) {
        if (rng() % 3 != 0) next[v] = v + 1;
      }
    }
    OwnedGraph g = from_lists(out, next);
    REQUIRE(ks::validate_csr_graph(g.view()).ok());
    ks::strongly_connected_components(g.view(), r, s);
    const auto reach = reachability(g);
    std::vector<int32_t> expected_size(r.count(), 0);
    for (int32_t u = 0; u < n; ++u) {
      REQUIRE(r.component[u] >= 0);
      REQUIRE(r.component[u] < r.count());
      ++expected_size[r.component[u]];
      for (int32_t v = 0; v < n; ++v) {
        const bool same = u == v || (reach[u][v] && reach[v][u]);
        CHECK((r.component[u] == r.component[v]) == same);
        // Edges between different components go from a higher to a lower number.
        if (reach[u][v] && r.component[u] != r.component[v]) {
          CHECK(r.component[u] > r.component[v]);
        }
      }
      const bool cyclic = reach[u][u] != 0;  // on a cycle (self-loop included)
      CHECK((r.cyclic[r.component[u]] != 0) == cyclic);
    }
    for (int32_t c = 0; c < r.count(); ++c) CHECK(r.size[c] == expected_size[c]);
  }
}

TEST_CASE("a chain of 200000 nodes closed into a ring is one component (no recursion)") {
  const int32_t n = 200000;
  OwnedGraph g;
  g.n = n;
  g.begin.assign(n + 1, 0);
  g.begin[n] = 1;
  g.targets = {0};  // the last node leads back to the first
  g.next.resize(n);
  for (int32_t v = 0; v < n; ++v) g.next[v] = v + 1 < n ? v + 1 : -1;
  REQUIRE(ks::validate_csr_graph(g.view()).ok());
  ks::SccResult r;
  ks::SccScratch s;
  ks::strongly_connected_components(g.view(), r, s);
  CHECK(r.count() == 1);
  CHECK(r.size[0] == n);
  CHECK(r.cyclic[0] == 1);
}
