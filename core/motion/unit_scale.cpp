#include "core/motion/unit_scale.h"

#include <cmath>
#include <vector>

namespace ks {

namespace {

// Summed bone lengths from joint a up to (not including the bone of) its ancestor `top`.
double chain_length(const Skeleton& s, const Vec3* t, int a, int top) {
  double len = 0;
  for (int j = a; j >= 0 && j != top; j = s.joints[j].parent)
    len += (t ? t[j] : s.joints[j].offset).norm();
  return len;
}

}  // namespace

double rest_height(const Skeleton& skeleton, const JointMap& map, const Vec3* t) {
  const int pelvis = map[Role::pelvis], head = map[Role::head];
  const int lf = map[Role::l_foot], rf = map[Role::r_foot];
  if (pelvis >= 0 && head >= 0 && (lf >= 0 || rf >= 0)) {
    const double leg = std::max(lf >= 0 ? chain_length(skeleton, t, lf, pelvis) : 0.0,
                                rf >= 0 ? chain_length(skeleton, t, rf, pelvis) : 0.0);
    return leg + chain_length(skeleton, t, head, pelvis);
  }
  // Without a map: the longest path from the root's first child down to any joint, twice for
  // the two halves of a body hanging off the root (a rough but unit-revealing length).
  const size_t n = skeleton.joints.size();
  std::vector<double> depth(n, 0.0);
  double longest = 0;
  for (size_t j = 1; j < n; ++j) {
    depth[j] = depth[skeleton.joints[j].parent] + (t ? t[j] : skeleton.joints[j].offset).norm();
    longest = std::max(longest, depth[j]);
  }
  return 2 * longest;
}

double detect_scale(double height) {
  if (!(height > 0) || !std::isfinite(height)) return 1.0;
  constexpr double kHumanHeight = 1.45;  // foot (ankle) to head joint, metres
  constexpr double kUnits[] = {1.0, 0.01, 0.001, 0.0254, 0.0254 / 0.45};
  double best = 1.0, best_error = 1e300;
  for (double u : kUnits) {
    const double error = std::abs(std::log(height * u / kHumanHeight));
    if (error < best_error) {
      best_error = error;
      best = u;
    }
  }
  return best;
}

double automatic_scale(const Clip& clip, const JointMap& map) {
  return detect_scale(
      rest_height(clip.skeleton, map, clip.frame_count > 0 ? &clip.translations[0] : nullptr));
}

}  // namespace ks
