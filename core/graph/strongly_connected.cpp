#include "core/graph/strongly_connected.h"

#include <string>

namespace ks {

Status validate_csr_graph(const CsrGraphView& g) {
  if (g.node_count < 0) return Error{"graph: negative node count"};
  if (g.begin.size() != static_cast<size_t>(g.node_count) + 1) {
    return Error{"graph: edge offsets need node_count + 1 entries, got " +
                 std::to_string(g.begin.size())};
  }
  if (g.begin[0] != 0) return Error{"graph: edge offsets must start at 0"};
  for (int32_t v = 0; v < g.node_count; ++v) {
    if (g.begin[v + 1] < g.begin[v]) {
      return Error{"graph: edge offsets decrease at node " + std::to_string(v)};
    }
  }
  if (static_cast<size_t>(g.begin[g.node_count]) != g.targets.size()) {
    return Error{"graph: last edge offset " + std::to_string(g.begin[g.node_count]) +
                 " does not match " + std::to_string(g.targets.size()) + " targets"};
  }
  for (size_t e = 0; e < g.targets.size(); ++e) {
    if (g.targets[e] < 0 || g.targets[e] >= g.node_count) {
      return Error{"graph: edge " + std::to_string(e) + " targets unknown node " +
                   std::to_string(g.targets[e])};
    }
  }
  if (!g.next.empty()) {
    if (g.next.size() != static_cast<size_t>(g.node_count)) {
      return Error{"graph: implicit successors need one entry per node"};
    }
    for (int32_t v = 0; v < g.node_count; ++v) {
      if (g.next[v] < -1 || g.next[v] >= g.node_count) {
        return Error{"graph: node " + std::to_string(v) + " has unknown implicit successor " +
                     std::to_string(g.next[v])};
      }
    }
  }
  return Ok{};
}

void strongly_connected_components(const CsrGraphView& g, SccResult& out, SccScratch& s) {
  const int32_t n = g.node_count;
  const bool has_next = !g.next.empty();
  s.index.assign(n, -1);
  s.low.resize(n);
  s.on_stack.assign(n, 0);
  s.self_loop.assign(n, 0);
  s.stack.clear();
  s.path_node.clear();
  s.path_edge.clear();
  out.component.assign(n, -1);
  out.size.clear();
  out.cyclic.clear();

  int32_t counter = 0;
  for (int32_t root = 0; root < n; ++root) {
    if (s.index[root] >= 0) continue;
    // Entering a node: number it, push it, start at its first edge.
    auto enter = [&](int32_t v) {
      s.index[v] = s.low[v] = counter++;
      s.stack.push_back(v);
      s.on_stack[v] = 1;
      s.path_node.push_back(v);
      s.path_edge.push_back(g.begin[v]);
    };
    enter(root);
    while (!s.path_node.empty()) {
      const int32_t v = s.path_node.back();
      int32_t& e = s.path_edge.back();
      const int32_t end = g.begin[v + 1];
      int32_t w = -1;
      if (e < end) {
        w = g.targets[e++];
      } else if (e == end) {
        ++e;
        if (has_next) w = g.next[v];
        if (w < 0) continue;
      } else {
        // Every edge of v followed: close v and hand its low link to the parent.
        s.path_node.pop_back();
        s.path_edge.pop_back();
        if (s.low[v] == s.index[v]) {
          const int32_t id = static_cast<int32_t>(out.size.size());
          int32_t members = 0;
          int32_t u;
          do {
            u = s.stack.back();
            s.stack.pop_back();
            s.on_stack[u] = 0;
            out.component[u] = id;
            ++members;
          } while (u != v);
          out.size.push_back(members);
          out.cyclic.push_back(members > 1 || s.self_loop[v] ? 1 : 0);
        }
        if (!s.path_node.empty()) {
          const int32_t parent = s.path_node.back();
          if (s.low[v] < s.low[parent]) s.low[parent] = s.low[v];
        }
        continue;
      }
      if (w == v) {
        // A self-loop only matters when v ends up alone in its component.
        s.self_loop[v] = 1;
        continue;
      }
      if (s.index[w] < 0) {
        enter(w);
      } else if (s.on_stack[w] && s.index[w] < s.low[v]) {
        s.low[v] = s.index[w];
      }
    }
  }
}

}  // namespace ks
