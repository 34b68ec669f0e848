#pragma once
// Constructed canonical motions for the LMA tests: a rest pose with hand-computable distances
// and volumes, and rigid transforms of whole motions.

#include <array>
#include <cmath>
#include <functional>

#include "core/motion/canonical_motion.h"

namespace ks::test {

/// The rest pose: facing +z, y up, the right side at -x, hands at shoulder height and 0.1 m in
/// front of the body, ankles 0.05 m behind it (so every bounding box has depth).
inline std::array<Vec3, kRoleCount> rest_pose() {
  std::array<Vec3, kRoleCount> p;
  auto set = [&](Role r, double x, double y, double z) { p[static_cast<int>(r)] = Vec3(x, y, z); };
  set(Role::pelvis, 0.0, 1.0, 0.0);
  set(Role::chest, 0.0, 1.3, 0.0);
  set(Role::neck, 0.0, 1.5, 0.0);
  set(Role::head, 0.0, 1.6, 0.0);
  set(Role::l_shoulder, 0.2, 1.45, 0.0);
  set(Role::r_shoulder, -0.2, 1.45, 0.0);
  set(Role::l_elbow, 0.45, 1.45, 0.0);
  set(Role::r_elbow, -0.45, 1.45, 0.0);
  set(Role::l_hand, 0.7, 1.45, 0.1);
  set(Role::r_hand, -0.7, 1.45, 0.1);
  set(Role::l_hip, 0.1, 0.95, 0.0);
  set(Role::r_hip, -0.1, 0.95, 0.0);
  set(Role::l_knee, 0.1, 0.5, 0.02);
  set(Role::r_knee, -0.1, 0.5, 0.02);
  set(Role::l_foot, 0.1, 0.08, -0.05);
  set(Role::r_foot, -0.1, 0.08, -0.05);
  return p;
}

/// A motion whose frame t is pose(t) (16 world positions) with identity head and pelvis
/// rotations (head local +z is forward, like the rest pose).
inline CanonicalMotion make_motion(int frames, double fps,
                                   const std::function<std::array<Vec3, kRoleCount>(int)>& pose) {
  CanonicalMotion m;
  m.frame_count = frames;
  m.fps = fps;
  for (int t = 0; t < frames; ++t) {
    const auto p = pose(t);
    m.positions.insert(m.positions.end(), p.begin(), p.end());
    m.head_rotations.push_back(Quat::Identity());
    m.pelvis_rotations.push_back(Quat::Identity());
  }
  return m;
}

/// The rest pose translated by `offset(t)` at frame t.
inline CanonicalMotion translated_rest(int frames, double fps,
                                       const std::function<Vec3(int)>& offset) {
  return make_motion(frames, fps, [&](int t) {
    auto p = rest_pose();
    for (Vec3& v : p) v += offset(t);
    return p;
  });
}

/// Rotation about the vertical axis by `angle` radians.
inline Quat yaw(double angle) {
  return Quat(Eigen::AngleAxisd(angle, Vec3::UnitY()));
}

/// The whole motion rotated about the world vertical axis and moved on the floor.
inline CanonicalMotion rigidly_moved(const CanonicalMotion& m, double angle,
                                     const Vec3& floor_offset) {
  CanonicalMotion out = m;
  const Quat q = yaw(angle);
  for (Vec3& p : out.positions) p = q * p + floor_offset;
  for (Quat& r : out.head_rotations) r = q * r;
  for (Quat& r : out.pelvis_rotations) r = q * r;
  return out;
}

}  // namespace ks::test
