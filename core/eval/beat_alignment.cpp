#include "core/eval/beat_alignment.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace ks {
namespace {

Status check_times(std::span<const double> times, const char* what) {
  for (const double t : times) {
    if (!std::isfinite(t)) return Error{std::string(what) + " must be finite"};
  }
  return Ok{};
}

Status check_music(std::span<const double> music_beats) {
  if (Status s = check_times(music_beats, "music beat times"); !s) return s;
  if (!std::is_sorted(music_beats.begin(), music_beats.end())) {
    return Error{"music beat times must be in increasing order"};
  }
  return Ok{};
}

// Distance from t to the nearest of the sorted, non-empty `beats`.
double nearest_distance(std::span<const double> beats, double t) {
  const auto after = std::lower_bound(beats.begin(), beats.end(), t);
  double d = std::numeric_limits<double>::infinity();
  if (after != beats.end()) d = *after - t;
  if (after != beats.begin()) d = std::min(d, t - *(after - 1));
  return d;
}

}  // namespace

Result<double> beat_align_score(std::span<const double> kinematic_beats,
                                std::span<const double> music_beats, double sigma) {
  if (!(sigma > 0.0) || !std::isfinite(sigma)) {
    return Error{"the Beat Align Score's sigma must be positive and finite"};
  }
  if (Status s = check_music(music_beats); !s) return s.error();
  if (Status s = check_times(kinematic_beats, "kinematic beat times"); !s) return s.error();
  if (kinematic_beats.empty() || music_beats.empty()) return 0.0;
  double sum = 0.0;
  for (const double t : kinematic_beats) {
    const double d = nearest_distance(music_beats, t);
    sum += std::exp(-d * d / (2.0 * sigma * sigma));
  }
  return sum / static_cast<double>(kinematic_beats.size());
}

Result<double> cuts_on_beat_share(std::span<const double> cuts, std::span<const double> music_beats,
                                  double tolerance) {
  if (!(tolerance >= 0.0)) return Error{"the tolerance of a cut on a beat must not be negative"};
  if (Status s = check_music(music_beats); !s) return s.error();
  if (Status s = check_times(cuts, "cut times"); !s) return s.error();
  if (cuts.empty() || music_beats.empty()) return 0.0;
  int on_beat = 0;
  for (const double t : cuts) {
    if (nearest_distance(music_beats, t) <= tolerance) ++on_beat;
  }
  return static_cast<double>(on_beat) / static_cast<double>(cuts.size());
}

std::vector<double> cut_times(const Composition& composition, double fps) {
  const std::vector<int64_t> starts = segment_start_frames(composition);
  std::vector<double> out;
  for (size_t k = 1; k + 1 < starts.size(); ++k)
    out.push_back(static_cast<double>(starts[k]) / fps);
  return out;
}

Result<BeatAlignment> beat_alignment(const std::vector<Vec3>& positions, int joints, double fps,
                                     std::span<const double> music_beats,
                                     const KinematicBeatOptions& options, double sigma) {
  Result<KinematicBeats> beats = kinematic_beats(positions, joints, fps, options);
  if (!beats) return beats.error();
  Result<double> bas = beat_align_score(beats->times, music_beats, sigma);
  if (!bas) return bas.error();
  BeatAlignment out;
  out.bas = *bas;
  out.kinematic_beats = static_cast<int>(beats->times.size());
  out.music_beats = static_cast<int>(music_beats.size());
  out.sigma = sigma;
  out.fps = fps;
  return out;
}

}  // namespace ks
