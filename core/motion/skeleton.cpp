#include "core/motion/skeleton.h"

namespace ks {

const char* channel_name(Channel c) {
  switch (c) {
    case Channel::Xposition:
      return "Xposition";
    case Channel::Yposition:
      return "Yposition";
    case Channel::Zposition:
      return "Zposition";
    case Channel::Xrotation:
      return "Xrotation";
    case Channel::Yrotation:
      return "Yrotation";
    case Channel::Zrotation:
      return "Zrotation";
  }
  return "?";
}

int Skeleton::channel_count() const {
  int n = 0;
  for (const Joint& j : joints) n += static_cast<int>(j.channels.size());
  return n;
}

int Skeleton::find(const std::string& name) const {
  for (size_t i = 0; i < joints.size(); ++i)
    if (joints[i].name == name) return static_cast<int>(i);
  return -1;
}

int Skeleton::depth(int j) const {
  int d = 0;
  while (j >= 0 && joints[j].parent >= 0) {
    j = joints[j].parent;
    ++d;
  }
  return d;
}

std::vector<int> Skeleton::depth_first_order() const {
  const int n = static_cast<int>(joints.size());
  std::vector<std::vector<int>> children(n);
  for (int j = 1; j < n; ++j) children[joints[j].parent].push_back(j);
  std::vector<int> order, stack = {0};
  order.reserve(n);
  while (!stack.empty() && n > 0) {
    const int j = stack.back();
    stack.pop_back();
    order.push_back(j);
    for (auto c = children[j].rbegin(); c != children[j].rend(); ++c) stack.push_back(*c);
  }
  return order;
}

Status validate_skeleton(const Skeleton& skeleton) {
  if (skeleton.joints.empty()) return Error{"the skeleton has no joints"};
  if (skeleton.joints[0].parent != -1) return Error{"joint 0 must be the root"};
  for (size_t j = 1; j < skeleton.joints.size(); ++j) {
    const int p = skeleton.joints[j].parent;
    if (p < 0 || p >= static_cast<int>(j))
      return Error{"joint '" + skeleton.joints[j].name +
                   "' must come after its parent (one root only)"};
  }
  return Ok{};
}

}  // namespace ks
