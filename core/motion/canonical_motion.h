#pragma once
// CanonicalMotion: the 16 canonical joints of a clip in world space, the input of every analysis.

#include <vector>

#include "core/motion/clip.h"
#include "core/motion/joint_map.h"

namespace ks {

/// World positions (metres, y up) of the 16 canonical roles per frame, plus the world rotations
/// the LMA features need (head facing, pelvis facing).
struct CanonicalMotion {
  /// Number of frames.
  int frame_count = 0;
  /// Frames per second (30 after loading, see clip_loader.h).
  double fps = 30.0;
  /// positions[frame * kRoleCount + role].
  std::vector<Vec3> positions;
  /// World rotation of the head joint per frame.
  std::vector<Quat> head_rotations;
  /// World rotation of the pelvis joint per frame.
  std::vector<Quat> pelvis_rotations;

  const Vec3& position(int frame, Role role) const {
    return positions[static_cast<size_t>(frame) * kRoleCount + static_cast<int>(role)];
  }
};

/// Runs forward kinematics over the whole clip and keeps the canonical joints.
CanonicalMotion canonical_motion(const Clip& clip, const JointMap& map);

}  // namespace ks
