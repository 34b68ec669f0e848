#pragma once
// Forward kinematics: local joint transforms to world positions and rotations.

#include <vector>

#include "core/motion/clip.h"

namespace ks {

/// World transform of every joint at one frame.
struct Pose {
  /// World position of each joint (same unit as the clip).
  std::vector<Vec3> positions;
  /// World rotation of each joint.
  std::vector<Quat> rotations;
};

/// Computes the world pose of one frame of a clip.
void forward_kinematics(const Clip& clip, int frame, Pose& out);

/// Computes the world pose from explicit local translations and rotations (one per joint).
void forward_kinematics(const Skeleton& skeleton, const Vec3* translations, const Quat* rotations,
                        Pose& out);

/// World positions of every joint at every frame, frame-major: [frame * joints + joint].
std::vector<Vec3> world_positions(const Clip& clip);

}  // namespace ks
