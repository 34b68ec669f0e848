#pragma once
// Strongly connected components of a directed graph in compressed (CSR) form, by an iterative
// Tarjan: no recursion, so deep chains (a long clip cut into thousands of segments) cannot
// overflow the call stack, and every buffer lives in a reusable scratch object.
//
// Besides its explicit edges, every node may have one implicit successor (`next[v]`, or -1).
// The motion graph uses it for clip continuity, so it never has to merge two edge lists.

#include <cstdint>
#include <span>
#include <vector>

#include "core/base/result.h"

namespace ks {

/// A directed graph as read-only views: node v has explicit successors
/// targets[begin[v]] … targets[begin[v + 1] − 1] and, when next[v] ≥ 0, the successor next[v].
struct CsrGraphView {
  /// Number of nodes.
  int32_t node_count = 0;
  /// Edge offsets per node, node_count + 1 entries, non-decreasing, begin[0] = 0.
  std::span<const int32_t> begin;
  /// Successor of each explicit edge.
  std::span<const int32_t> targets;
  /// Optional implicit successor per node (−1 for none); empty means no implicit edges.
  std::span<const int32_t> next;
};

/// The components found by strongly_connected_components.
struct SccResult {
  /// Component of each node, numbered in the order Tarjan completes them (reverse topological
  /// order of the condensation: edges between components go from higher to lower numbers).
  std::vector<int32_t> component;
  /// Number of nodes in each component.
  std::vector<int32_t> size;
  /// Whether each component contains a cycle (more than one node, or a node with a self-loop).
  /// Only such components let a walk continue forever.
  std::vector<uint8_t> cyclic;
  /// Number of components.
  int32_t count() const { return static_cast<int32_t>(size.size()); }
};

/// Working memory of the search, kept between calls so that repeated searches do not allocate.
struct SccScratch {
  /// Discovery order of each node (−1 while unvisited).
  std::vector<int32_t> index;
  /// Smallest discovery order reachable from each node's subtree through the stack.
  std::vector<int32_t> low;
  /// Nodes of the components still open, in discovery order.
  std::vector<int32_t> stack;
  /// Whether each node is on `stack`.
  std::vector<uint8_t> on_stack;
  /// Whether each node has an edge to itself.
  std::vector<uint8_t> self_loop;
  /// The depth-first path: node and the position of its next edge to follow.
  std::vector<int32_t> path_node;
  /// Position of the next edge per path entry (begin..end explicit, end = implicit, end+1 done).
  std::vector<int32_t> path_edge;
};

/// Checks that a view is well formed: sizes match, offsets non-decreasing from 0, every target
/// and implicit successor a node (or −1 for the latter).
Status validate_csr_graph(const CsrGraphView& graph);

/// Finds the strongly connected components of a well-formed graph (see validate_csr_graph;
/// this function trusts its input, so hot callers validate once). O(nodes + edges).
void strongly_connected_components(const CsrGraphView& graph, SccResult& out, SccScratch& scratch);

}  // namespace ks
