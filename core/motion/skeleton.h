#pragma once
// Skeleton: the joint hierarchy of a clip, as a BVH file declares it.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/base/result.h"
#include "core/motion/math_types.h"

namespace ks {

/// One animated value of a joint, in the order a BVH CHANNELS line lists them.
enum class Channel : std::uint8_t {
  Xposition,
  Yposition,
  Zposition,
  Xrotation,
  Yrotation,
  Zrotation
};

/// True for the three rotation channels.
inline bool is_rotation(Channel c) {
  return c >= Channel::Xrotation;
}
/// The axis (0 = x, 1 = y, 2 = z) a channel acts on.
inline int channel_axis(Channel c) {
  return static_cast<int>(c) % 3;
}
/// The BVH spelling of a channel ("Xposition", ...).
const char* channel_name(Channel c);

/// A joint of the hierarchy. Joints are stored parents first, so a loop in index order visits a
/// parent before its children.
struct Joint {
  /// The joint's name as written in the file.
  std::string name;
  /// Index of the parent joint, or -1 for the root.
  int parent = -1;
  /// Rest translation from the parent joint (the BVH OFFSET), in the clip's length unit.
  Vec3 offset = Vec3::Zero();
  /// The animated channels in file order; position channels replace the OFFSET component they
  /// cover, rotation channels compose as intrinsic rotations in the listed order.
  std::vector<Channel> channels;
  /// The OFFSET of the joint's End Site, when it has one (kept so files write back unchanged).
  std::optional<Vec3> end_site;
};

/// The joint hierarchy of a clip.
struct Skeleton {
  /// All joints, parents before children; joint 0 is the root.
  std::vector<Joint> joints;

  /// Number of animated values per frame (sum of every joint's channels).
  int channel_count() const;
  /// Index of the joint with this exact name, or -1.
  int find(const std::string& name) const;
  /// Number of edges between joint j and the root.
  int depth(int j) const;
  /// Joint indices in depth-first order from the root (children in index order), the order in
  /// which a BVH file nests them.
  std::vector<int> depth_first_order() const;
};

/// Checks the invariant every skeleton keeps: at least one joint, joint 0 is the only root, and
/// every other joint's parent comes before it.
Status validate_skeleton(const Skeleton& skeleton);

}  // namespace ks
