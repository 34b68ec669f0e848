// The graph's methods, parameters and accessors, and MotionGraphBuilder::build, which runs the
// stages of a rebuild: thresholds (graph_thresholds.cpp), reductions (graph_reduction.cpp),
// segments and components (graph_components.cpp), statistics (graph_statistics.cpp).

#include "core/graph/motion_graph.h"

#include <algorithm>
#include <cmath>

#include "core/base/huge_pages.h"

namespace ks {

namespace {

bool in_unit_interval(double x) {
  return std::isfinite(x) && x >= 0.0 && x <= 1.0;
}

}  // namespace

const char* graph_method_name(GraphMethod method) {
  switch (method) {
    case GraphMethod::mg:
      return "mg";
    case GraphMethod::lmamg:
      return "lmamg";
    case GraphMethod::lmamg27:
      return "lmamg27";
  }
  return "?";
}

Result<GraphMethod> parse_graph_method(const std::string& name) {
  for (GraphMethod m : {GraphMethod::mg, GraphMethod::lmamg, GraphMethod::lmamg27}) {
    if (name == graph_method_name(m)) return m;
  }
  return Error{"unknown graph method '" + name + "' (expected mg, lmamg or lmamg27)"};
}

Status validate_graph_ranges(const GraphParams& p) {
  if (!in_unit_interval(p.t_mg)) return Error{"graph: T_MG must be a number in [0, 1]"};
  if (!in_unit_interval(p.t_lma)) return Error{"graph: T_LMA must be a number in [0, 1]"};
  double sum = 0.0;
  for (double x : p.weights.w) {
    if (!std::isfinite(x) || x < 0.0) {
      return Error{"graph: style weights must be finite and non-negative"};
    }
    sum += x;
  }
  // Each is finite, but their sum, which normalises them, must be too (else every weight is 0).
  if (!std::isfinite(sum)) return Error{"graph: the style weights are too large to add up"};
  if (p.method != GraphMethod::mg && p.method != GraphMethod::lmamg &&
      p.method != GraphMethod::lmamg27) {
    return Error{"graph: unknown method"};
  }
  if (p.posture_norm != PostureNormalisation::paper &&
      p.posture_norm != PostureNormalisation::robust) {
    return Error{"graph: unknown posture normalisation"};
  }
  return Ok{};
}

Status validate_graph_params(const GraphParams& p) {
  if (Status s = validate_graph_ranges(p); !s) return s;
  const std::array<double, kStyleComponentCount>& w = used_style_weights(p).w;
  const double used = w[0] + w[1] + w[2] + w[3];
  if (p.method != GraphMethod::mg && !(used > 0.0)) {
    return Error{"graph: the style weights the method uses are all zero"};
  }
  return Ok{};
}

double applied_posture_threshold(const GraphParams& params, const GraphLibrary& library) {
  return paper_posture_threshold(params.t_mg, params.posture_norm, library.robust_posture_ref);
}

StyleWeights used_style_weights(const GraphParams& params) {
  StyleWeights used = params.weights;
  if (params.method == GraphMethod::lmamg27) used[StyleComponent::space] = 0.0;
  return used;
}

int32_t MotionGraph::clip_count() const {
  return library ? static_cast<int32_t>(library->frame_counts.size()) : 0;
}

int32_t MotionGraph::node_count() const {
  return library ? library->clip_node_begin.back() : 0;
}

int32_t MotionGraph::node(int32_t clip, int32_t frame) const {
  if (clip < 0 || clip >= clip_count()) return -1;
  const int32_t local = frame - kWindowHalfWidth;
  if (local < 0 || local >= anchor_count(library->frame_counts[clip])) return -1;
  return library->clip_node_begin[clip] + local;
}

bool MotionGraphBuilder::set_isa(Isa isa) {
  if (!cpu_supports(isa)) return false;
  isa_ = isa;
  return true;
}

Status MotionGraphBuilder::build(const GraphParams& params, MotionGraph& out) {
  if (!library_) return Error{"graph: no library to build from"};
  if (Status s = validate_graph_params(params); !s) return s;
  resize_on_huge_pages(out.entry_pass, library_->row.size());
  const RebuildPass rebuild = prepare_pass(params, out.entry_pass.data());
  // Steps 1 and 2 run per chunk of consecutive clips (one chunk without a pool); a chunk owns
  // its entries, so chunks run in parallel and the result does not depend on the chunking.
  auto run_chunk = [this, &rebuild](int64_t item, int) {
    threshold_chunk(item, rebuild);
    if (rebuild.lma) {
      reduce_lma_chunk(item, rebuild.pass);
    } else {
      reduce_mg_chunk(item, rebuild.t_mg);
    }
  };
  const int64_t chunk_count = static_cast<int64_t>(chunks_.size());
  if (pool_ && chunk_count > 1) {
    pool_->parallel_for(chunk_count, run_chunk);
  } else {
    for (int64_t item = 0; item < chunk_count; ++item) run_chunk(item, 0);
  }
  if (rebuild.restyle) std::copy(std::begin(rebuild.key), std::end(rebuild.key), style_key_);
  playable_total_ = unplayable_total_ = 0;
  reduced_total_ = 0;
  for (const Chunk& ch : chunks_) {
    playable_total_ += ch.playable;
    unplayable_total_ += ch.unplayable;
    reduced_total_ += ch.reduced;
  }
  build_segments();
  int64_t cyclic = 0;
  const int32_t best = largest_component(cyclic);
  write_graph(params, rebuild.pass, best, cyclic, out);
  return Ok{};
}

Result<MotionGraph> build_motion_graph(const CandidateTable& table,
                                       std::span<const int32_t> frame_counts,
                                       const GraphParams& params,
                                       std::span<const int32_t> clip_group) {
  MotionGraphBuilder builder;
  if (Status s = builder.set_library(table, frame_counts, clip_group); !s) return s.error();
  MotionGraph graph;
  if (Status s = builder.build(params, graph); !s) return s.error();
  return graph;
}

}  // namespace ks
