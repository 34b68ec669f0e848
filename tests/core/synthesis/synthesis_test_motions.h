#pragma once
// Synthetic clips for the synthesis tests: a three-joint dancer walking a circle while swaying,
// so that root position, root heading and joint rotations all change smoothly every frame.

#include <cmath>

#include "core/motion/clip.h"

namespace ks::test {

inline Skeleton dancer_skeleton() {
  Skeleton s;
  s.joints.push_back({"Hips",
                      -1,
                      Vec3(0, 0.9, 0),
                      {Channel::Xposition, Channel::Yposition, Channel::Zposition,
                       Channel::Zrotation, Channel::Xrotation, Channel::Yrotation},
                      std::nullopt});
  s.joints.push_back({"Spine",
                      0,
                      Vec3(0, 0.3, 0),
                      {Channel::Zrotation, Channel::Xrotation, Channel::Yrotation},
                      std::nullopt});
  s.joints.push_back({"Head",
                      1,
                      Vec3(0, 0.3, 0),
                      {Channel::Zrotation, Channel::Xrotation, Channel::Yrotation},
                      Vec3(0, 0.1, 0)});
  return s;
}

/// Frame t (at 30 fps) of the base dance: the root on a circle of radius 2 m at 0.5 rad/s
/// (1 m/s), facing along the path, with a sway of the spine. `spine_offset` tilts the spine by
/// a constant extra angle (radians) and `root_offset` shifts the root, to make a similar but
/// not identical dance.
inline void base_pose(double t, Vec3* translations, Quat* rotations, double spine_offset = 0.0,
                      const Vec3& root_offset = Vec3::Zero()) {
  const double s = t / 30.0, w = 0.5;
  translations[0] =
      Vec3(2.0 * std::cos(w * s), 0.9 + 0.03 * std::sin(3.0 * s), 2.0 * std::sin(w * s)) +
      root_offset;
  rotations[0] = Quat(Eigen::AngleAxisd(-w * s, Vec3::UnitY())) *
                 Quat(Eigen::AngleAxisd(0.1 * std::sin(2.0 * s), Vec3::UnitZ()));
  translations[1] = Vec3(0, 0.3, 0);
  rotations[1] = Quat(Eigen::AngleAxisd(0.3 * std::sin(1.5 * s) + spine_offset, Vec3::UnitX()));
  translations[2] = Vec3(0, 0.3, 0);
  rotations[2] = Quat(Eigen::AngleAxisd(0.2 * std::cos(s), Vec3::UnitY()));
}

/// A clip of `frames` frames showing base frames start … start + frames − 1, placed on the floor
/// by rotation `phi` about +y and translation (tx, 0, tz).
inline Clip dancer_clip(int start, int frames, double phi, double tx, double tz,
                        double spine_offset = 0.0, const Vec3& root_offset = Vec3::Zero()) {
  Clip c;
  c.name = "dancer";
  c.skeleton = dancer_skeleton();
  c.fps = 30.0;
  c.frame_count = frames;
  c.translations.resize(static_cast<size_t>(frames) * 3);
  c.rotations.resize(c.translations.size());
  const Quat g(Eigen::AngleAxisd(phi, Vec3::UnitY()));
  for (int f = 0; f < frames; ++f) {
    Vec3* t = &c.translations[static_cast<size_t>(f) * 3];
    Quat* r = &c.rotations[static_cast<size_t>(f) * 3];
    base_pose(start + f, t, r, spine_offset, root_offset);
    t[0] = g * t[0] + Vec3(tx, 0, tz);
    r[0] = g * r[0];
  }
  return c;
}

}  // namespace ks::test
