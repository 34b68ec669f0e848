#include "core/motion/clip.h"

namespace ks {

void scale_clip(Clip& clip, double factor) {
  for (Joint& j : clip.skeleton.joints) {
    j.offset *= factor;
    if (j.end_site) *j.end_site *= factor;
  }
  for (Vec3& t : clip.translations) t *= factor;
}

void z_up_to_y_up(Clip& clip) {
  // A world rotation of -90 degrees about x maps +z (up) to +y and +y to -z. Only the root's
  // transform lives in world space; everything below it is relative and stays as it is.
  const Quat to_y_up(Eigen::AngleAxisd(-EIGEN_PI / 2, Vec3::UnitX()));
  const int joints = clip.joint_count();
  if (joints == 0) return;
  for (int f = 0; f < clip.frame_count; ++f) {
    const size_t root = static_cast<size_t>(f) * joints;
    clip.translations[root] = to_y_up * clip.translations[root];
    clip.rotations[root] = to_y_up * clip.rotations[root];
  }
  clip.skeleton.joints[0].offset = to_y_up * clip.skeleton.joints[0].offset;
}

}  // namespace ks
