// Step 1 of a graph rebuild: the style similarity S of every entry for the current weights, and
// the threshold filter (P ≥ T_MG, and S ≥ T_LMA for the LMA methods); the same weights rank
// transitions (MotionGraph::score).

#include <algorithm>

#include "core/graph/graph_kernels.h"
#include "core/graph/motion_graph.h"

namespace ks {

namespace {

// The normalised weights a method uses, in float, with 1 appended so that MG and the LMA
// methods never share a cache key.
void normalised_weights(const GraphParams& p, float key[5]) {
  const std::array<double, kStyleComponentCount> w = used_style_weights(p).w;
  const double sum = w[0] + w[1] + w[2] + w[3];
  for (int c = 0; c < kStyleComponentCount; ++c) key[c] = static_cast<float>(w[c] / sum);
  key[4] = 1.0f;
}

}  // namespace

float MotionGraph::score(int32_t k) const {
  const GraphLibrary& lib = *library;
  if (params.method == GraphMethod::mg) return lib.posture[k];
  // The weighted sum the filter compared with T_LMA, term by term in the same order (the
  // compiler may fuse multiply-adds differently here, which moves at most the last float bit).
  float w[5];
  normalised_weights(params, w);
  const float x[4] = {lib.s_body[k], lib.s_effort[k], lib.s_shape[k], lib.s_space[k]};
  float s = 0.0f;
  for (int c = 0; c < 4; ++c) {
    if (w[c] != 0.0f) s += w[c] * x[c];
  }
  return s;
}

MotionGraphBuilder::RebuildPass MotionGraphBuilder::prepare_pass(const GraphParams& params,
                                                                 uint8_t* pass) const {
  RebuildPass rebuild;
  rebuild.pass = pass;
  rebuild.lma = params.method != GraphMethod::mg;
  if (rebuild.lma) normalised_weights(params, rebuild.key);
  rebuild.restyle = rebuild.lma && !std::equal(std::begin(rebuild.key), std::end(rebuild.key),
                                               std::begin(style_key_));
  rebuild.t_mg = static_cast<float>(applied_posture_threshold(params, *library_));
  rebuild.t_lma = static_cast<float>(params.t_lma);
  return rebuild;
}

void MotionGraphBuilder::threshold_chunk(int64_t item, const RebuildPass& rebuild) {
  const GraphLibrary& lib = *library_;
  const graph_detail::GraphKernels& kernels = graph_detail::graph_kernels(isa_);
  Chunk& ch = chunks_[item];
  const int32_t c0 = chunk_clip_begin_[item], c1 = chunk_clip_begin_[item + 1];
  const int32_t r0 = lib.row_begin[lib.clip_node_begin[c0]];
  const int32_t r1 = lib.row_begin[lib.clip_node_begin[c1]];
  // S is recomputed only when the normalised weights change.
  float* style = style_.data();
  if (rebuild.restyle) {
    kernels.weigh_style(lib.s_body.data(), lib.s_effort.data(), lib.s_shape.data(),
                        lib.s_space.data(), rebuild.key, r0, r1, style);
  }
  // Thresholds in float (the table's precision, so a stored 0.9f passes T = 0.9). Passing
  // entries with nowhere to continue are counted, then dropped.
  int64_t unplayable = 0;
  ch.playable = kernels.apply_thresholds(lib.posture.data(), rebuild.lma ? style : nullptr,
                                         rebuild.t_mg, rebuild.lma ? rebuild.t_lma : 0.0f,
                                         playable_.data(), r0, r1, rebuild.pass, &unplayable);
  ch.unplayable = unplayable;
}

}  // namespace ks
