#pragma once
// Synthetic inputs for the posture tests: point clouds and smooth random "dances" of the 16
// canonical joints at 30 fps, and the rigid transform of LMA_SPEC §9.2 to move them around.

#include <cmath>
#include <random>
#include <vector>

#include "core/motion/canonical_motion.h"

namespace ks::test {

/// R_y(θ) of LMA_SPEC §9.2 followed by (tx, 0, tz): x ↦ x cos θ + z sin θ + tx,
/// z ↦ −x sin θ + z cos θ + tz.
inline Vec3 rigid(const Vec3& p, double theta, double tx, double tz) {
  const double c = std::cos(theta), s = std::sin(theta);
  return Vec3(p.x() * c + p.z() * s + tx, p.y(), -p.x() * s + p.z() * c + tz);
}

/// `n` points uniformly in a 2 m box above the floor.
inline std::vector<Vec3> random_cloud(std::mt19937& rng, int n) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Vec3> out;
  for (int k = 0; k < n; ++k) out.emplace_back(u(rng), 1.0 + u(rng), u(rng));
  return out;
}

/// A smooth random motion: the pelvis wanders over a few metres with a turning heading and
/// every joint swings about a body-shaped rest offset with its own frequencies. `jitter` adds
/// per-frame noise (metres) so that D has many local minima.
inline CanonicalMotion synthetic_motion(unsigned seed, int frames, double jitter = 0.0) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double rest[kRoleCount][3] = {
      {0, 1.0, 0},     {0, 1.35, 0},   {0, 1.5, 0},     {0, 1.65, 0},
      {-0.2, 1.45, 0}, {0.2, 1.45, 0}, {-0.45, 1.4, 0}, {0.45, 1.4, 0},
      {-0.7, 1.4, 0},  {0.7, 1.4, 0},  {-0.1, 0.95, 0}, {0.1, 0.95, 0},
      {-0.1, 0.5, 0},  {0.1, 0.5, 0},  {-0.1, 0.08, 0}, {0.1, 0.08, 0}};
  double freq[kRoleCount][3], phase[kRoleCount][3], amp[kRoleCount][3];
  for (int r = 0; r < kRoleCount; ++r)
    for (int a = 0; a < 3; ++a) {
      freq[r][a] = 0.3 + 2.0 * u(rng);
      phase[r][a] = 6.283 * u(rng);
      amp[r][a] = 0.05 + 0.25 * u(rng);
    }
  const double speed = 0.5 + u(rng), turn = 0.8 * (u(rng) - 0.5), heading0 = 6.283 * u(rng);
  const double px0 = 4.0 * (u(rng) - 0.5), pz0 = 4.0 * (u(rng) - 0.5);
  std::normal_distribution<double> noise(0.0, 1.0);
  CanonicalMotion m;
  m.frame_count = frames;
  m.fps = 30.0;
  double px = px0, pz = pz0;
  for (int f = 0; f < frames; ++f) {
    const double t = f / 30.0;
    const double heading = heading0 + turn * t + 0.3 * std::sin(0.7 * t);
    px += speed * std::sin(heading) / 30.0 * std::sin(0.5 * t);
    pz += speed * std::cos(heading) / 30.0 * std::sin(0.5 * t);
    for (int r = 0; r < kRoleCount; ++r) {
      Vec3 local(rest[r][0], rest[r][1], rest[r][2]);
      for (int a = 0; a < 3; ++a)
        local[a] += amp[r][a] * std::sin(freq[r][a] * 6.283 * t + phase[r][a]);
      if (jitter > 0.0) local += Vec3(noise(rng), noise(rng), noise(rng)) * jitter;
      m.positions.push_back(rigid(local, heading, px, pz));
    }
  }
  m.head_rotations.assign(frames, Quat::Identity());
  m.pelvis_rotations.assign(frames, Quat::Identity());
  return m;
}

/// The motion with every point moved by rigid(·, theta, tx, tz).
inline CanonicalMotion transformed(CanonicalMotion m, double theta, double tx, double tz) {
  for (Vec3& p : m.positions) p = rigid(p, theta, tx, tz);
  return m;
}

}  // namespace ks::test
