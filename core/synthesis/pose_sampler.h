#pragma once
// Sampling a clip (typically a baked composition) at any time for a pose: the two frames around
// the time are interpolated, translations linearly and rotations by slerp.

#include <vector>

#include "core/base/result.h"
#include "core/motion/clip.h"
#include "core/motion/forward_kinematics.h"

namespace ks {

/// What happens to times outside the clip.
enum class SampleWrap {
  /// Times before the start or after the end show the first or last frame.
  clamp,
  /// Time wraps around (the clip plays in a loop, the last frame followed by the first).
  loop,
};

/// Local joint transforms of one sampled pose.
struct SampledPose {
  /// Local translation of each joint.
  std::vector<Vec3> translations;
  /// Local rotation of each joint.
  std::vector<Quat> rotations;
};

/// The frame position (fractional frame index in [0, frame_count)) shown at `seconds`.
double sample_frame_position(const Clip& clip, double seconds, SampleWrap wrap);

/// Samples the local pose of `clip` at `seconds` into `out` (buffers reused). Fails for a clip
/// without frames or joints, a non-positive frame rate or a non-finite time.
Status sample_clip(const Clip& clip, double seconds, SampleWrap wrap, SampledPose& out);

/// Samples and runs forward kinematics: the world pose at `seconds`.
Status sample_world_pose(const Clip& clip, double seconds, SampleWrap wrap, SampledPose& scratch,
                         Pose& out);

}  // namespace ks
