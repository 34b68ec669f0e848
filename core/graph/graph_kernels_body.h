// The graph rebuild kernels of one instruction set. No include guard: graph_kernels_baseline,
// _avx2 and _avx512.cpp each include this once, after defining KS_ISA_NS (the namespace of their
// functions) and KS_ISA_TABLE (the table they define). Only plain loops and builtins here: an
// inline function of a shared header would be one symbol for every level (see
// tests/layers/check_isa_symbols.py).

#include <cstdint>
#include <cstring>

#include "core/graph/graph_kernels.h"

namespace ks::graph_detail::KS_ISA_NS {

int64_t apply_thresholds(const float* __restrict posture, const float* __restrict style, float t_mg,
                         float t_lma, const uint8_t* __restrict playable, int32_t r0, int32_t r1,
                         uint8_t* __restrict pass, int64_t* unplayable) {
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
  *unplayable += dropped;
  return kept_count;
}

// Components with weight 0 add 0 rather than their product, so a NaN there (e.g. SPACE in the
// 27-feature ablation) does not make S NaN; a NaN in a used component does.
void weigh_style(const float* __restrict x0, const float* __restrict x1, const float* __restrict x2,
                 const float* __restrict x3, const float w[4], int32_t r0, int32_t r1,
                 float* __restrict style) {
  const float w0 = w[0], w1 = w[1], w2 = w[2], w3 = w[3];
  const bool u0 = w0 != 0.0f, u1 = w1 != 0.0f, u2 = w2 != 0.0f, u3 = w3 != 0.0f;
  for (int32_t k = r0; k < r1; ++k) {
    float sum = 0.0f;
    sum += u0 ? w0 * x0[k] : 0.0f;
    sum += u1 ? w1 * x1[k] : 0.0f;
    sum += u2 ? w2 * x2[k] : 0.0f;
    sum += u3 ? w3 * x3[k] : 0.0f;
    style[k] = sum;
  }
}

int64_t compact_passing(const uint8_t* __restrict pass, const int32_t* __restrict next_node,
                        int32_t r0, int32_t r1, int32_t* __restrict passing,
                        int32_t* __restrict passing_next) {
  int64_t count = 0;
  int32_t k = r0;
  for (; k + 8 <= r1; k += 8) {
    // Eight pass bytes (0 or 1) as one word: one set bit per passing entry, entry k + i at
    // bit 8i on a little-endian machine.
    uint64_t word;
    std::memcpy(&word, pass + k, 8);
    for (; word != 0; word &= word - 1) {
      const int32_t q = k + __builtin_ctzll(word) / 8;
      passing[count] = q;
      passing_next[count++] = next_node[q];
    }
  }
  for (; k < r1; ++k) {
    if (!pass[k]) continue;
    passing[count] = k;
    passing_next[count++] = next_node[k];
  }
  return count;
}

}  // namespace ks::graph_detail::KS_ISA_NS

namespace ks::graph_detail {

constinit const GraphKernels KS_ISA_TABLE = {KS_ISA_NS::apply_thresholds, KS_ISA_NS::weigh_style,
                                             KS_ISA_NS::compact_passing};

}  // namespace ks::graph_detail
