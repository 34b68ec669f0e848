#include "core/analysis/kinematic_beats.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/analysis/lma_kinematics.h"
#include "core/analysis/style.h"

namespace ks {
namespace {

// Gaussian smoothing of a track; the taps past its ends are left out and the rest renormalised.
std::vector<double> smoothed(const std::vector<double>& x, double sigma) {
  if (!(sigma > 0.0) || x.size() < 2) return x;
  const std::vector<double> g = gaussian_taps(sigma);
  const int t = static_cast<int>(g.size()) / 2, n = static_cast<int>(x.size());
  std::vector<double> out(x.size());
  for (int i = 0; i < n; ++i) {
    double sum = 0.0, weight = 0.0;
    for (int k = std::max(-t, -i); k <= std::min(t, n - 1 - i); ++k) {
      sum += g[k + t] * x[i + k];
      weight += g[k + t];
    }
    out[i] = sum / weight;
  }
  return out;
}

Status check_options(const KinematicBeatOptions& o) {
  if (!(o.smoothing_seconds >= 0.0) || !std::isfinite(o.smoothing_seconds)) {
    return Error{"kinematic beats: the smoothing must be finite and not negative"};
  }
  if (!(o.window_seconds > 0.0) || !std::isfinite(o.window_seconds)) {
    return Error{"kinematic beats: the window must be positive and finite"};
  }
  return Ok{};
}

}  // namespace

std::vector<double> mean_joint_speed(const std::vector<Vec3>& positions, int joints, double fps) {
  if (joints <= 0) return {};
  const std::vector<Vec3> v = gradient(positions, joints, fps);
  const size_t frames = positions.size() / joints;
  std::vector<double> out(frames, 0.0);
  for (size_t f = 0; f < frames; ++f) {
    double sum = 0.0;
    for (int j = 0; j < joints; ++j) sum += v[f * joints + j].norm();
    out[f] = sum / joints;
  }
  return out;
}

std::vector<int32_t> local_minima(std::span<const double> values, int window, double margin) {
  std::vector<int32_t> out;
  const int n = static_cast<int>(values.size());
  for (int i = 1; i + 1 < n; ++i) {
    bool lowest = true;
    for (int k = std::max(0, i - window); k <= std::min(n - 1, i + window) && lowest; ++k) {
      if (k != i && !(values[i] < values[k] - margin)) lowest = false;
    }
    if (lowest) out.push_back(i);
  }
  return out;
}

Result<KinematicBeats> kinematic_beats(const std::vector<Vec3>& positions, int joints, double fps,
                                       const KinematicBeatOptions& options) {
  if (joints <= 0) return Error{"kinematic beats: a motion needs joints"};
  if (positions.size() % static_cast<size_t>(joints) != 0) {
    return Error{"kinematic beats: the positions are not whole frames of " +
                 std::to_string(joints) + " joints"};
  }
  if (!(fps > 0.0) || !std::isfinite(fps)) {
    return Error{"kinematic beats: the frame rate must be positive"};
  }
  if (Status s = check_options(options); !s) return s.error();
  KinematicBeats out;
  out.speed = smoothed(mean_joint_speed(positions, joints, fps), options.smoothing_seconds * fps);
  const int window = std::max(1, static_cast<int>(std::lround(options.window_seconds * fps)));
  out.frames = local_minima(out.speed, window, kKinematicBeatMargin);
  for (const int32_t f : out.frames) out.times.push_back(f / fps);
  return out;
}

Result<KinematicBeats> kinematic_beats(const CanonicalMotion& motion,
                                       const KinematicBeatOptions& options) {
  return kinematic_beats(motion.positions, kRoleCount, motion.fps, options);
}

}  // namespace ks
