#pragma once
// Kinematic beats of a motion: the moments its joints slow down together, the local minima of
// the mean joint speed after light smoothing. They are what a dance's timing is matched to
// the music's beats by (the Beat Align Score of core/eval/beat_alignment.h).

#include <cstdint>
#include <span>
#include <vector>

#include "core/base/result.h"
#include "core/motion/canonical_motion.h"
#include "core/motion/math_types.h"

namespace ks {

/// Choices of kinematic beat detection.
struct KinematicBeatOptions {
  /// Gaussian sigma of the smoothing of the mean joint speed, seconds (1.5 frames at 30 fps;
  /// 0 smooths nothing).
  double smoothing_seconds = 0.05;
  /// A beat is a frame slower than every other frame within this many seconds on either side
  /// (rounded to whole frames, at least one).
  double window_seconds = 0.1;
};

/// A speed must be below its neighbours' by more than this (m/s) to be a minimum, so that
/// rounding noise on a steady speed makes no beat.
inline constexpr double kKinematicBeatMargin = 1e-6;

/// The kinematic beats of a motion.
struct KinematicBeats {
  /// Frames of the beats, increasing.
  std::vector<int32_t> frames;
  /// Their times, frame / fps, seconds.
  std::vector<double> times;
  /// The smoothed mean joint speed of every frame, m/s.
  std::vector<double> speed;
};

/// The mean over joints of each frame's joint speed, m/s: central differences of `positions`
/// (frame-major, `joints` a frame; one-sided at the first and last frame) times `fps`.
std::vector<double> mean_joint_speed(const std::vector<Vec3>& positions, int joints, double fps);

/// The indices i in [1, n − 2] whose value is below every other within `window` indices on
/// either side (cut at the ends) by more than `margin`.
std::vector<int32_t> local_minima(std::span<const double> values, int window, double margin);

/// The kinematic beats of positions (frame-major, `joints` a frame) at `fps`. Fails for no
/// joints, a position count that is not a multiple of them, a frame rate that is not positive
/// and finite, or options that are negative, zero (the window) or not finite. Fewer than three
/// frames have no beat.
Result<KinematicBeats> kinematic_beats(const std::vector<Vec3>& positions, int joints, double fps,
                                       const KinematicBeatOptions& options = {});

/// The kinematic beats of the 16 canonical joints of a motion.
Result<KinematicBeats> kinematic_beats(const CanonicalMotion& motion,
                                       const KinematicBeatOptions& options = {});

}  // namespace ks
