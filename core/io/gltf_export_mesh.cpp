#include "core/io/gltf_export_mesh.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace ks::gltf {

namespace {

constexpr double kMinBoneLength = 1e-3;

// Appends one triangle whose normal points away from `inside`.
void add_triangle(BoneMesh& mesh, Vec3 a, Vec3 b, Vec3 c, const Vec3& inside, int joint) {
  Vec3 n = (b - a).cross(c - a);
  if (n.dot((a + b + c) / 3 - inside) < 0) {
    std::swap(b, c);
    n = -n;
  }
  n.normalize();
  for (const Vec3* v : {&a, &b, &c}) {
    for (int k = 0; k < 3; ++k) {
      mesh.positions.push_back(static_cast<float>((*v)[k]));
      mesh.normals.push_back(static_cast<float>(n[k]));
    }
    mesh.joints.insert(mesh.joints.end(), {static_cast<std::uint16_t>(joint), 0, 0, 0});
    mesh.weights.insert(mesh.weights.end(), {1.0f, 0.0f, 0.0f, 0.0f});
  }
}

// Appends an octahedron from `start` to `end`, widest a fifth of the way along.
void add_bone(BoneMesh& mesh, const Vec3& start, const Vec3& end, int joint) {
  const Vec3 d = end - start;
  const double length = d.norm();
  const Vec3 axis = d / length;
  // Any unit vector perpendicular to the bone: cross with the world axis least aligned to it.
  int least = 0;
  for (int k = 1; k < 3; ++k)
    if (std::abs(axis[k]) < std::abs(axis[least])) least = k;
  const Vec3 u = axis.cross(Vec3::Unit(least)).normalized();
  const Vec3 v = axis.cross(u);
  const double radius = std::min(0.1 * length, kMaxBoneRadius);
  const Vec3 centre = start + 0.2 * d;
  std::array<Vec3, 4> ring;
  for (int k = 0; k < 4; ++k) {
    const double angle = k * EIGEN_PI / 2;
    ring[k] = centre + radius * (std::cos(angle) * u + std::sin(angle) * v);
  }
  for (int k = 0; k < 4; ++k) {
    const Vec3& a = ring[k];
    const Vec3& b = ring[(k + 1) % 4];
    add_triangle(mesh, start, a, b, centre, joint);
    add_triangle(mesh, end, b, a, centre, joint);
  }
}

}  // namespace

BoneMesh build_bone_mesh(const Skeleton& skeleton, const std::vector<Vec3>& bind_positions,
                         const std::vector<bool>& rigid) {
  BoneMesh mesh;
  const int n = static_cast<int>(skeleton.joints.size());
  for (int j = 0; j < n; ++j) {
    const Joint& joint = skeleton.joints[j];
    const int p = joint.parent;
    if (p >= 0 && rigid[j] && (bind_positions[j] - bind_positions[p]).norm() >= kMinBoneLength)
      add_bone(mesh, bind_positions[p], bind_positions[j], p);
    if (joint.end_site && joint.end_site->norm() >= kMinBoneLength)
      add_bone(mesh, bind_positions[j], bind_positions[j] + *joint.end_site, j);
  }
  if (mesh.positions.empty() && n > 0)
    add_bone(mesh, bind_positions[0], bind_positions[0] + Vec3(0, 0.1, 0), 0);
  return mesh;
}

}  // namespace ks::gltf
