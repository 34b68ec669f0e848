#include "core/motion/resample.h"

#include <algorithm>
#include <cmath>
#include <optional>

namespace ks {

namespace {

// Gaussian low-pass along time, evaluated only at the source frames an output sample needs (so
// the cost follows the output length, not the source's). Past the ends the track is extended by
// point reflection (x[-k] = 2 x[0] - x[k]), which keeps constant and linear motion exact.
// Rotations are filtered as quaternion components aligned to the centre sample's hemisphere,
// then renormalised: fine for the small sigma used before downsampling.
class LowPass {
 public:
  LowPass(const Clip& clip, double sigma)
      : clip_(clip), radius_(static_cast<int>(std::ceil(3 * sigma))) {
    double sum = 0;
    for (int k = -radius_; k <= radius_; ++k)
      sum += taps_.emplace_back(std::exp(-0.5 * k * k / (sigma * sigma)));
    for (double& t : taps_) t /= sum;
  }

  // Filtered local translation and rotation of joint j at source frame f.
  void sample(int f, int j, Vec3& t, Quat& q) const {
    const int n = clip_.frame_count;
    const Eigen::Vector4d centre = clip_.rotation(f, j).coeffs();
    auto rot = [&](int i) {
      Eigen::Vector4d c = clip_.rotation(i, j).coeffs();
      return c.dot(centre) < 0 ? Eigen::Vector4d(-c) : c;
    };
    Vec3 ts = Vec3::Zero();
    Eigen::Vector4d qs = Eigen::Vector4d::Zero();
    for (int k = -radius_; k <= radius_; ++k) {
      const int g = f + k;
      Vec3 tk;
      Eigen::Vector4d qk;
      if (g < 0) {
        const int m = std::min(-g, n - 1);
        tk = 2 * clip_.translation(0, j) - clip_.translation(m, j);
        qk = 2 * rot(0) - rot(m);
      } else if (g >= n) {
        const int m = std::max(2 * (n - 1) - g, 0);
        tk = 2 * clip_.translation(n - 1, j) - clip_.translation(m, j);
        qk = 2 * rot(n - 1) - rot(m);
      } else {
        tk = clip_.translation(g, j);
        qk = rot(g);
      }
      ts += taps_[k + radius_] * tk;
      qs += taps_[k + radius_] * qk;
    }
    t = ts;
    q = Quat(qs.normalized());
  }

 private:
  const Clip& clip_;
  int radius_;
  std::vector<double> taps_;
};

}  // namespace

int resampled_frame_count(const Clip& clip, double fps) {
  if (clip.frame_count == 0) return 0;
  return static_cast<int>(std::floor(clip.duration() * fps + 1e-9)) + 1;
}

Clip resample(const Clip& clip, double fps) {
  if (clip.frame_count == 0 || !(fps > 0) || std::abs(clip.fps - fps) < 1e-9 * fps) return clip;
  const double ratio = clip.fps / fps;  // source frames per output frame
  std::optional<LowPass> low_pass;
  if (ratio > 2.5) low_pass.emplace(clip, 0.5 * ratio);

  Clip out;
  out.name = clip.name;
  out.path = clip.path;
  out.skeleton = clip.skeleton;
  out.source_scale = clip.source_scale;
  out.fps = fps;
  out.frame_count = resampled_frame_count(clip, fps);
  const int joints = clip.joint_count();
  out.translations.resize(static_cast<size_t>(out.frame_count) * joints);
  out.rotations.resize(static_cast<size_t>(out.frame_count) * joints);
  for (int k = 0; k < out.frame_count; ++k) {
    const double u = k * ratio;
    const int i0 = std::min(static_cast<int>(std::floor(u + 1e-9)), clip.frame_count - 1);
    const int i1 = std::min(i0 + 1, clip.frame_count - 1);
    const double w = std::clamp(u - i0, 0.0, 1.0);
    for (int j = 0; j < joints; ++j) {
      Vec3 t0 = clip.translation(i0, j), t1 = clip.translation(i1, j);
      Quat q0 = clip.rotation(i0, j), q1 = clip.rotation(i1, j);
      if (low_pass) {
        low_pass->sample(i0, j, t0, q0);
        low_pass->sample(i1, j, t1, q1);
      }
      const size_t o = static_cast<size_t>(k) * joints + j;
      out.translations[o] = (1 - w) * t0 + w * t1;
      out.rotations[o] = q0.slerp(w, q1).normalized();
    }
  }
  return out;
}

}  // namespace ks
