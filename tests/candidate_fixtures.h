#pragma once
// Hand-made candidate rows for tests of the graph, the policies, the metrics and the UI logic.

#include "core/analysis/candidates.h"

namespace ks::test {

/// One candidate row (clip a, frame i) → (clip b, frame j) with posture P = p and every style
/// similarity = s.
inline Candidate row(int a, int i, int b, int j, float p, float s = 0.9f) {
  Candidate c;
  c.src_clip = a;
  c.src_frame = i;
  c.dst_clip = b;
  c.dst_frame = j;
  c.posture = p;
  c.s_body = c.s_effort = c.s_shape = c.s_space = s;
  return c;
}

}  // namespace ks::test
