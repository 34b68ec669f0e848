#pragma once
// How well a dance moves to its music: the Beat Align Score of AIST++ (its kinematic beats
// against the music's beats) and the share of its cuts that fall on a beat. Times are seconds
// of the dance; the music's beats come from core/audio, the kinematic beats from
// core/analysis/kinematic_beats.h.

#include <span>
#include <vector>

#include "core/analysis/kinematic_beats.h"
#include "core/base/result.h"
#include "core/synthesis/composition.h"

namespace ks {

/// σ of the Beat Align Score, seconds (AIST++: 3 frames at 60 fps).
inline constexpr double kBeatAlignSigma = 0.05;

/// The Beat Align Score: (1 / |B_k|) Σ over kinematic beats t_k of
/// exp(−min over music beats t_m of (t_k − t_m)² / (2σ²)). 0 without kinematic beats or without
/// music beats. Fails for a σ that is not positive and finite, a time that is not finite, or
/// music beats that are not in increasing order.
Result<double> beat_align_score(std::span<const double> kinematic_beats,
                                std::span<const double> music_beats,
                                double sigma = kBeatAlignSigma);

/// The share of `cuts` within `tolerance` seconds (inclusive) of a music beat; 0 without cuts.
/// Fails like beat_align_score for times and order, and for a negative tolerance.
Result<double> cuts_on_beat_share(std::span<const double> cuts, std::span<const double> music_beats,
                                  double tolerance);

/// The dance time of each cut of a composition played at `fps`: the first frame of the segment
/// after the cut, seconds.
std::vector<double> cut_times(const Composition& composition, double fps);

/// The beat alignment of one motion against a piece of music.
struct BeatAlignment {
  /// The Beat Align Score.
  double bas = 0.0;
  /// Kinematic beats of the motion.
  int kinematic_beats = 0;
  /// Music beats it was scored against.
  int music_beats = 0;
  /// σ of the score, seconds.
  double sigma = kBeatAlignSigma;
  /// Frame rate of the motion, frames a second (it bounds how near a kinematic beat can be).
  double fps = 0.0;
};

/// The kinematic beats of positions (frame-major, `joints` a frame, at `fps`) scored against
/// `music_beats`. Fails as kinematic_beats and beat_align_score do.
Result<BeatAlignment> beat_alignment(const std::vector<Vec3>& positions, int joints, double fps,
                                     std::span<const double> music_beats,
                                     const KinematicBeatOptions& options = {},
                                     double sigma = kBeatAlignSigma);

}  // namespace ks
