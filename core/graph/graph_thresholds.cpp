// Step 1 of a graph rebuild: the style similarity S of every entry for the current weights, and
// the threshold filter (P ≥ T_MG, and S ≥ T_LMA for the LMA methods); the same weights rank
// transitions (MotionGraph::score).

#include <algorithm>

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

// pass[k] = P ≥ T_MG (and S ≥ T_LMA when `style` is given) for playable entries r0 … r1 − 1,
// 0 otherwise. Returns the passing count; passing entries with nowhere to continue are added
// to `unplayable`. A function of its own, with unaliased pointers, so the loops vectorise.
int64_t apply_thresholds(const float* __restrict posture, const float* __restrict style, float t_mg,
                         float t_lma, const uint8_t* __restrict playable, int32_t r0, int32_t r1,
                         uint8_t* __restrict pass, int64_t& unplayable) {
  int64_t kept_count = 0, dropped = 0;
  if (style) {
    for (int32_t k = r0; k < r1; ++k) {
      const uint8_t raw = (posture[k] >= t_mg) & (style[k] >= t_lma);
      const uint8_t kept = raw & playable[k];
      dropped += raw ^ kept;
      pass[k] = kept;
      kept_count += kept;
    }
  } else {
    for (int32_t k = r0; k < r1; ++k) {
      const uint8_t raw = posture[k] >= t_mg;
      const uint8_t kept = raw & playable[k];
      dropped += raw ^ kept;
      pass[k] = kept;
      kept_count += kept;
    }
  }
  unplayable += dropped;
  return kept_count;
}

// S per entry r0 … r1 − 1 in one pass over the four columns. Components with weight 0 add 0
// rather than their product, so a NaN there (e.g. SPACE in the 27-feature ablation) does not
// make S NaN; a NaN in a used component does, and such an entry never passes T_LMA.
void weigh_style(const GraphLibrary& lib, const float key[5], int32_t r0, int32_t r1,
                 float* style) {
  const float w0 = key[0], w1 = key[1], w2 = key[2], w3 = key[3];
  const bool u0 = w0 != 0.0f, u1 = w1 != 0.0f, u2 = w2 != 0.0f, u3 = w3 != 0.0f;
  const float *x0 = lib.s_body.data(), *x1 = lib.s_effort.data();
  const float *x2 = lib.s_shape.data(), *x3 = lib.s_space.data();
  for (int32_t k = r0; k < r1; ++k) {
    float sum = 0.0f;
    sum += u0 ? w0 * x0[k] : 0.0f;
    sum += u1 ? w1 * x1[k] : 0.0f;
    sum += u2 ? w2 * x2[k] : 0.0f;
    sum += u3 ? w3 * x3[k] : 0.0f;
    style[k] = sum;
  }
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
  Chunk& ch = chunks_[item];
  const int32_t c0 = chunk_clip_begin_[item], c1 = chunk_clip_begin_[item + 1];
  const int32_t r0 = lib.row_begin[lib.clip_node_begin[c0]];
  const int32_t r1 = lib.row_begin[lib.clip_node_begin[c1]];
  // S is recomputed only when the normalised weights change.
  float* style = style_.data();
  if (rebuild.restyle) weigh_style(lib, rebuild.key, r0, r1, style);
  // Thresholds in float (the table's precision, so a stored 0.9f passes T = 0.9). Passing
  // entries with nowhere to continue are counted, then dropped.
  int64_t unplayable = 0;
  ch.playable = apply_thresholds(lib.posture.data(), rebuild.lma ? style : nullptr, rebuild.t_mg,
                                 rebuild.lma ? rebuild.t_lma : 0.0f, playable_.data(), r0, r1,
                                 rebuild.pass, unplayable);
  ch.unplayable = unplayable;
}

}  // namespace ks
