#include "core/motion/forward_kinematics.h"

namespace ks {

void forward_kinematics(const Skeleton& skeleton, const Vec3* translations, const Quat* rotations,
                        Pose& out) {
  const size_t n = skeleton.joints.size();
  out.positions.resize(n);
  out.rotations.resize(n);
  for (size_t j = 0; j < n; ++j) {
    const int p = skeleton.joints[j].parent;
    if (p < 0) {
      out.positions[j] = translations[j];
      out.rotations[j] = rotations[j];
    } else {
      out.positions[j] = out.positions[p] + out.rotations[p] * translations[j];
      out.rotations[j] = out.rotations[p] * rotations[j];
    }
  }
}

void forward_kinematics(const Clip& clip, int frame, Pose& out) {
  const size_t base = static_cast<size_t>(frame) * clip.skeleton.joints.size();
  forward_kinematics(clip.skeleton, &clip.translations[base], &clip.rotations[base], out);
}

std::vector<Vec3> world_positions(const Clip& clip) {
  const int joints = clip.joint_count();
  std::vector<Vec3> out(static_cast<size_t>(clip.frame_count) * joints);
  Pose pose;
  for (int f = 0; f < clip.frame_count; ++f) {
    forward_kinematics(clip, f, pose);
    std::copy(pose.positions.begin(), pose.positions.end(), out.begin() + size_t(f) * joints);
  }
  return out;
}

}  // namespace ks
