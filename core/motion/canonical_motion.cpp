#include "core/motion/canonical_motion.h"

#include "core/motion/forward_kinematics.h"

namespace ks {

CanonicalMotion canonical_motion(const Clip& clip, const JointMap& map) {
  CanonicalMotion out;
  out.frame_count = clip.frame_count;
  out.fps = clip.fps;
  out.positions.resize(static_cast<size_t>(clip.frame_count) * kRoleCount);
  out.head_rotations.resize(clip.frame_count);
  out.pelvis_rotations.resize(clip.frame_count);
  Pose pose;
  for (int f = 0; f < clip.frame_count; ++f) {
    forward_kinematics(clip, f, pose);
    for (int r = 0; r < kRoleCount; ++r) {
      const int j = map.joint[r];
      out.positions[static_cast<size_t>(f) * kRoleCount + r] =
          j >= 0 ? pose.positions[j] : Vec3::Zero();
    }
    const int head = map[Role::head], pelvis = map[Role::pelvis];
    out.head_rotations[f] = head >= 0 ? pose.rotations[head] : Quat::Identity();
    out.pelvis_rotations[f] = pelvis >= 0 ? pose.rotations[pelvis] : Quat::Identity();
  }
  return out;
}

}  // namespace ks
