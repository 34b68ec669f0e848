#pragma once
// Checks what three.js computed from an exported .glb against Kinesphere's own forward
// kinematics of the clip that was exported.

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <vector>

#include "core/io/gltf_export_mesh.h"
#include "core/motion/forward_kinematics.h"

namespace ks::test {

/// Times worth sampling: the first, a third, two thirds and the last frame, and halfway
/// between two frames (where three.js interpolates).
inline std::vector<double> sample_times(const Clip& clip) {
  const int n = clip.frame_count;
  std::vector<double> t = {0.0, (n / 3) / clip.fps, (2 * n / 3) / clip.fps, (n - 1) / clip.fps};
  if (n > 1) t.push_back((n / 2 + 0.5) / clip.fps);
  return t;
}

/// The clip's world pose at time t: local rotations slerped and translations lerped between
/// the two frames around t, then forward kinematics (what LINEAR keys mean in glTF).
inline Pose pose_at(const Clip& clip, double t) {
  const double u = std::clamp(t * clip.fps, 0.0, double(clip.frame_count - 1));
  const int i0 = std::min(static_cast<int>(std::floor(u)), clip.frame_count - 1);
  const int i1 = std::min(i0 + 1, clip.frame_count - 1);
  const double w = u - i0;
  const int joints = clip.joint_count();
  std::vector<Vec3> translations(joints);
  std::vector<Quat> rotations(joints);
  for (int j = 0; j < joints; ++j) {
    translations[j] = (1 - w) * clip.translation(i0, j) + w * clip.translation(i1, j);
    rotations[j] = clip.rotation(i0, j).normalized().slerp(w, clip.rotation(i1, j).normalized());
  }
  Pose pose;
  forward_kinematics(clip.skeleton, translations.data(), rotations.data(), pose);
  return pose;
}

inline Vec3 to_vec3(const nlohmann::json& a) {
  return Vec3(a[0].get<double>(), a[1], a[2]);
}

// Distance from p to the segment a-b.
inline double segment_distance(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 d = b - a;
  const double len2 = d.squaredNorm();
  const double s = len2 > 0 ? std::clamp((p - a).dot(d) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + s * d)).norm();
}

/// Checks that three.js found every joint by name and that its joint world positions equal
/// forward kinematics within `tolerance` metres at every sampled time; and that every skinned
/// vertex lies on the skeleton (within a bone's radius of a parent-child or End Site segment).
/// Returns the largest joint position error.
inline double check_three_against_fk(const Clip& clip, const nlohmann::json& sampled,
                                     double tolerance = 1e-3) {
  const std::vector<double> times = sampled["times"].get<std::vector<double>>();
  const int joints = clip.joint_count();
  std::vector<int> node_of(joints, -1);
  const nlohmann::json& nodes = sampled["nodes"];
  for (size_t i = 0; i < nodes.size(); ++i) {
    const int j = clip.skeleton.find(nodes[i]["name"].get<std::string>());
    if (j >= 0) node_of[j] = static_cast<int>(i);
  }
  for (int j = 0; j < joints; ++j) {
    INFO("joint " << clip.skeleton.joints[j].name);
    REQUIRE(node_of[j] >= 0);
  }
  double worst = 0, worst_vertex = 0;
  std::string per_time;
  for (size_t k = 0; k < times.size(); ++k) {
    const Pose pose = pose_at(clip, times[k]);
    double worst_now = 0;
    for (int j = 0; j < joints; ++j) {
      const Vec3 three = to_vec3(nodes[node_of[j]]["positions"][k]);
      worst_now = std::max(worst_now, (three - pose.positions[j]).norm());
    }
    per_time += " t=" + std::to_string(times[k]) + ": " + std::to_string(worst_now) + " m;";
    worst = std::max(worst, worst_now);
    for (const nlohmann::json& v : sampled["vertices"][k]) {
      const Vec3 p = to_vec3(v);
      double nearest = std::numeric_limits<double>::infinity();
      for (int j = 0; j < joints; ++j) {
        const Joint& joint = clip.skeleton.joints[j];
        if (joint.parent >= 0)
          nearest = std::min(nearest,
                             segment_distance(p, pose.positions[joint.parent], pose.positions[j]));
        if (joint.end_site)
          nearest = std::min(
              nearest, segment_distance(p, pose.positions[j],
                                        pose.positions[j] + pose.rotations[j] * *joint.end_site));
      }
      worst_vertex = std::max(worst_vertex, nearest);
    }
  }
  INFO("joint errors:" << per_time);
  INFO(clip.name << ": largest joint error " << worst << " m, vertex off the skeleton by up to "
                 << worst_vertex << " m");
  CHECK(worst <= tolerance);
  CHECK(worst_vertex <= gltf::kMaxBoneRadius + tolerance);
  return worst;
}

}  // namespace ks::test
