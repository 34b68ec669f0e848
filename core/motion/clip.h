#pragma once
// Clip: a skeleton and its animation as local joint translations and rotations per frame.

#include <cstdint>
#include <string>
#include <vector>

#include "core/motion/skeleton.h"

namespace ks {

/// An editable motion: every frame holds each joint's local translation and rotation.
/// Lengths are in metres once a clip has been loaded (see clip_loader.h), y is up.
struct Clip {
  /// Display name (the file name without folder and extension).
  std::string name;
  /// The file this clip was read from, as given by the user (empty for generated clips).
  std::string path;
  /// The joint hierarchy; offsets are in the same unit as `translations`.
  Skeleton skeleton;
  /// Frames per second.
  double fps = 30.0;
  /// Number of frames.
  int frame_count = 0;
  /// Local translation of each joint, frame-major: translations[frame * joints + joint].
  std::vector<Vec3> translations;
  /// Local rotation of each joint, frame-major: rotations[frame * joints + joint].
  std::vector<Quat> rotations;
  /// Metres per unit of the source file (1 for metres, 0.01 for centimetres, ...).
  double source_scale = 1.0;

  int joint_count() const { return static_cast<int>(skeleton.joints.size()); }
  const Vec3& translation(int frame, int joint) const {
    return translations[static_cast<size_t>(frame) * skeleton.joints.size() + joint];
  }
  const Quat& rotation(int frame, int joint) const {
    return rotations[static_cast<size_t>(frame) * skeleton.joints.size() + joint];
  }
  /// Duration in seconds from the first to the last frame (the span resampling covers; for
  /// the length shown to a user, see play_seconds).
  double duration() const { return frame_count > 1 ? (frame_count - 1) / fps : 0.0; }
};

/// How long `frames` frames play at `fps`, in seconds: frames / fps, each frame lasting 1 / fps
/// (0 for no frame or no rate). The one length the timeline, the export dialog and
/// kinesphere-cli print, so a dance of 778 frames is 25.93 s everywhere.
inline double play_seconds(int64_t frames, double fps) {
  return frames > 0 && fps > 0.0 ? static_cast<double>(frames) / fps : 0.0;
}

/// Multiplies every length of the clip (offsets, end sites, translations) by `factor`.
void scale_clip(Clip& clip, double factor);

/// Rotates a z-up clip into y-up (x stays, z becomes y, y becomes -z).
void z_up_to_y_up(Clip& clip);

}  // namespace ks
