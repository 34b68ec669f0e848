#pragma once
// The bone mesh of a .glb export: one flat-shaded octahedron per bone, built in the bind pose
// and skinned rigidly to the joint the bone hangs from, so any viewer shows a moving dancer.

#include <cstdint>
#include <vector>

#include "core/motion/skeleton.h"

namespace ks::gltf {

/// Non-indexed triangles, three vertices each, as flat float arrays ready for a glTF buffer.
struct BoneMesh {
  /// Vertex positions in the bind pose, x y z per vertex (metres).
  std::vector<float> positions;
  /// Unit face normals, x y z per vertex.
  std::vector<float> normals;
  /// Skin joint indices, four per vertex (the first one carries all the weight).
  std::vector<std::uint16_t> joints;
  /// Skin weights, four per vertex: 1 0 0 0.
  std::vector<float> weights;

  /// Number of vertices.
  size_t vertex_count() const { return positions.size() / 3; }
};

/// Widest radius of a bone octahedron, in metres (bones are 0.1 of their length wide up to it).
inline constexpr double kMaxBoneRadius = 0.04;

/// Builds the bone mesh for a skeleton whose joints sit at `bind_positions` (world, bind pose
/// with identity rotations). A bone joins a joint to each child whose translation is `rigid`
/// (does not move over the animation) and to its End Site; bones shorter than 1 mm are left out.
/// A skeleton without any bone gets a 10 cm upright marker on the root.
BoneMesh build_bone_mesh(const Skeleton& skeleton, const std::vector<Vec3>& bind_positions,
                         const std::vector<bool>& rigid);

}  // namespace ks::gltf
