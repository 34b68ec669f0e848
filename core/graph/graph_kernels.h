#pragma once
// The hot loops of a graph rebuild (internal to core/graph): S for new weights, the threshold
// filter and the compaction of the passing entries, built once per instruction set like the
// posture kernels (graph_kernels_baseline.cpp, _avx2.cpp, _avx512.cpp compile
// graph_kernels_body.h into their own namespaces); graph_kernels(isa) hands out the table.

#include <cstdint>

#include "core/base/cpu_isa.h"

namespace ks::graph_detail {

/// One instruction set's kernels.
struct GraphKernels {
  /// pass[k] = P ≥ T_MG (and S ≥ T_LMA when `style` is not null) for playable entries
  /// r0 … r1 − 1, 0 otherwise. Returns the passing count; adds to `unplayable` the entries that
  /// pass but have nowhere to continue.
  int64_t (*apply_thresholds)(const float* posture, const float* style, float t_mg, float t_lma,
                              const uint8_t* playable, int32_t r0, int32_t r1, uint8_t* pass,
                              int64_t* unplayable);
  /// style[k] = Σ_c w[c]·x_c[k] over the components with w[c] ≠ 0, for k in r0 … r1 − 1.
  void (*weigh_style)(const float* x0, const float* x1, const float* x2, const float* x3,
                      const float w[4], int32_t r0, int32_t r1, float* style);
  /// The entries k in r0 … r1 − 1 with pass[k] ≠ 0 (pass bytes are 0 or 1), in order, into
  /// passing[], and next_node[k] of each into passing_next[]; returns how many.
  int64_t (*compact_passing)(const uint8_t* pass, const int32_t* next_node, int32_t r0, int32_t r1,
                             int32_t* passing, int32_t* passing_next);
};

/// The kernels of each level (defined in their own translation units).
extern const GraphKernels kGraphKernelsBaseline;
extern const GraphKernels kGraphKernelsAvx2;
extern const GraphKernels kGraphKernelsAvx512;

/// The kernels of level `isa`.
const GraphKernels& graph_kernels(Isa isa);

}  // namespace ks::graph_detail
