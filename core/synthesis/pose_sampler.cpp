#include "core/synthesis/pose_sampler.h"

#include <cmath>

namespace ks {

double sample_frame_position(const Clip& clip, double seconds, SampleWrap wrap) {
  const int n = clip.frame_count;
  if (n <= 1 || !(clip.fps > 0.0) || !std::isfinite(seconds)) return 0.0;
  const double x = seconds * clip.fps;
  if (wrap == SampleWrap::loop) {
    const double m = std::fmod(x, static_cast<double>(n));
    const double wrapped = m < 0.0 ? m + n : m;
    return wrapped >= n ? 0.0 : wrapped;  // fmod rounding can land exactly on n
  }
  return std::clamp(x, 0.0, static_cast<double>(n - 1));
}

Status sample_clip(const Clip& clip, double seconds, SampleWrap wrap, SampledPose& out) {
  const int joints = clip.joint_count();
  if (clip.frame_count < 1 || joints < 1) return Error{"sample: clip '" + clip.name + "' is empty"};
  if (!(clip.fps > 0.0) || !std::isfinite(clip.fps)) {
    return Error{"sample: clip '" + clip.name + "' has no valid frame rate"};
  }
  if (!std::isfinite(seconds)) return Error{"sample: time is not a number"};
  if (clip.translations.size() != static_cast<size_t>(clip.frame_count) * joints ||
      clip.rotations.size() != clip.translations.size()) {
    return Error{"sample: clip '" + clip.name + "' has incomplete frame data"};
  }
  const double x = sample_frame_position(clip, seconds, wrap);
  const int f0 = std::min(static_cast<int>(std::floor(x)), clip.frame_count - 1);
  // The frame after the last is the last (clamp) or the first (loop).
  const int f1 = f0 + 1 < clip.frame_count ? f0 + 1 : (wrap == SampleWrap::loop ? 0 : f0);
  const double u = x - f0;
  out.translations.resize(joints);
  out.rotations.resize(joints);
  for (int j = 0; j < joints; ++j) {
    out.translations[j] = (1.0 - u) * clip.translation(f0, j) + u * clip.translation(f1, j);
    out.rotations[j] = clip.rotation(f0, j).slerp(u, clip.rotation(f1, j)).normalized();
  }
  return Ok{};
}

Status sample_world_pose(const Clip& clip, double seconds, SampleWrap wrap, SampledPose& scratch,
                         Pose& out) {
  if (Status s = sample_clip(clip, seconds, wrap, scratch); !s) return s;
  forward_kinematics(clip.skeleton, scratch.translations.data(), scratch.rotations.data(), out);
  return Ok{};
}

}  // namespace ks
