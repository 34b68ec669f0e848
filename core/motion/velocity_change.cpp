#include "core/motion/velocity_change.h"

#include <algorithm>
#include <cstdint>

namespace ks {

std::vector<double> velocity_changes(std::span<const Vec3> positions, int joints, double fps) {
  const int64_t frames = joints > 0 ? static_cast<int64_t>(positions.size()) / joints : 0;
  std::vector<double> out(static_cast<size_t>(frames), 0.0);
  for (int64_t t = 1; t + 1 < frames; ++t) {
    double m = 0.0;
    for (int j = 0; j < joints; ++j) {
      const Vec3 d2 = positions[(t + 1) * joints + j] - 2.0 * positions[t * joints + j] +
                      positions[(t - 1) * joints + j];
      m = std::max(m, d2.norm());
    }
    out[t] = m * fps;
  }
  return out;
}

}  // namespace ks
