#include "core/motion/resample.h"

#include <cmath>

namespace ks {

namespace {

// Gaussian low-pass along time of every joint's translation and rotation, with point reflection
// past the ends (x[-k] = 2 x[0] - x[k]) so constant and linear motion stay exact. Rotations are
// filtered as quaternion components, each aligned to the centre sample's hemisphere, then
// renormalised: fine for the small sigma used before downsampling.
Clip low_pass(const Clip& clip, double sigma) {
  const int radius = static_cast<int>(std::ceil(3 * sigma));
  std::vector<double> taps(2 * radius + 1);
  double sum = 0;
  for (int k = -radius; k <= radius; ++k)
    sum += taps[k + radius] = std::exp(-0.5 * k * k / (sigma * sigma));
  for (double& t : taps) t /= sum;

  Clip out = clip;
  const int n = clip.frame_count, joints = clip.joint_count();
  auto at = [&](int f, int j) { return static_cast<size_t>(f) * joints + j; };
  for (int j = 0; j < joints; ++j) {
    for (int f = 0; f < n; ++f) {
      Vec3 t = Vec3::Zero();
      Eigen::Vector4d q = Eigen::Vector4d::Zero();
      const Eigen::Vector4d centre = clip.rotations[at(f, j)].coeffs();
      for (int k = -radius; k <= radius; ++k) {
        const int g = f + k;
        Vec3 tk;
        Eigen::Vector4d qk;
        auto sample = [&](int i) {
          Eigen::Vector4d c = clip.rotations[at(i, j)].coeffs();
          return c.dot(centre) < 0 ? Eigen::Vector4d(-c) : c;
        };
        if (g < 0) {
          const int m = std::min(-g, n - 1);
          tk = 2 * clip.translations[at(0, j)] - clip.translations[at(m, j)];
          qk = 2 * sample(0) - sample(m);
        } else if (g >= n) {
          const int m = std::max(2 * (n - 1) - g, 0);
          tk = 2 * clip.translations[at(n - 1, j)] - clip.translations[at(m, j)];
          qk = 2 * sample(n - 1) - sample(m);
        } else {
          tk = clip.translations[at(g, j)];
          qk = sample(g);
        }
        t += taps[k + radius] * tk;
        q += taps[k + radius] * qk;
      }
      out.translations[at(f, j)] = t;
      out.rotations[at(f, j)] = Quat(q.normalized());
    }
  }
  return out;
}

}  // namespace

Clip resample(const Clip& clip, double fps) {
  if (clip.frame_count == 0 || !(fps > 0) || std::abs(clip.fps - fps) < 1e-9 * fps) return clip;
  const double ratio = clip.fps / fps;  // source frames per output frame
  Clip filtered;
  if (ratio > 2.5) filtered = low_pass(clip, 0.5 * ratio);
  const Clip& src = ratio > 2.5 ? filtered : clip;

  Clip out;
  out.name = clip.name;
  out.path = clip.path;
  out.skeleton = clip.skeleton;
  out.source_scale = clip.source_scale;
  out.fps = fps;
  out.frame_count = static_cast<int>(std::floor(clip.duration() * fps + 1e-9)) + 1;
  const int joints = clip.joint_count();
  out.translations.resize(static_cast<size_t>(out.frame_count) * joints);
  out.rotations.resize(static_cast<size_t>(out.frame_count) * joints);
  for (int k = 0; k < out.frame_count; ++k) {
    const double u = k * ratio;
    const int i0 = std::min(static_cast<int>(std::floor(u + 1e-9)), clip.frame_count - 1);
    const int i1 = std::min(i0 + 1, clip.frame_count - 1);
    const double w = std::clamp(u - i0, 0.0, 1.0);
    for (int j = 0; j < joints; ++j) {
      const size_t o = static_cast<size_t>(k) * joints + j;
      out.translations[o] = (1 - w) * src.translation(i0, j) + w * src.translation(i1, j);
      out.rotations[o] = src.rotation(i0, j).slerp(w, src.rotation(i1, j)).normalized();
    }
  }
  return out;
}

}  // namespace ks
