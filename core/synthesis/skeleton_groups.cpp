#include "core/synthesis/skeleton_groups.h"

namespace ks {

bool blendable(const Clip& a, const Clip& b) {
  if (a.fps != b.fps || a.skeleton.joints.size() != b.skeleton.joints.size()) return false;
  for (size_t j = 0; j < a.skeleton.joints.size(); ++j) {
    if (a.skeleton.joints[j].parent != b.skeleton.joints[j].parent) return false;
  }
  return true;
}

std::vector<int32_t> skeleton_groups(std::span<const Clip> clips) {
  std::vector<int32_t> group(clips.size(), -1);
  std::vector<size_t> first_of_group;
  for (size_t i = 0; i < clips.size(); ++i) {
    for (size_t g = 0; g < first_of_group.size() && group[i] < 0; ++g) {
      if (blendable(clips[i], clips[first_of_group[g]])) group[i] = static_cast<int32_t>(g);
    }
    if (group[i] < 0) {
      group[i] = static_cast<int32_t>(first_of_group.size());
      first_of_group.push_back(i);
    }
  }
  return group;
}

}  // namespace ks
