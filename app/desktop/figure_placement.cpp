#include "app/desktop/figure_placement.h"

#include <algorithm>
#include <cmath>

#include "core/motion/forward_kinematics.h"

namespace ks::desktop {
namespace {

// The floor sits this far below the lowest joint centre, so the joint spheres rest on it.
constexpr float kFootClearance = 0.02f;
// A joint whose local translation never changes more than this (metres) only carries its
// offset; one that does carries the body's travel.
constexpr double kStaticOffset = 0.01;

bool translation_varies(const Clip& clip, int joint) {
  const size_t joints = static_cast<size_t>(clip.joint_count());
  const Vec3& first = clip.translations[static_cast<size_t>(joint)];
  for (int f = 1; f < clip.frame_count; ++f) {
    const Vec3& t = clip.translations[static_cast<size_t>(f) * joints + static_cast<size_t>(joint)];
    if ((t - first).norm() > kStaticOffset) return true;
  }
  return false;
}

// The joint that carries the body: the root for most files; for files whose root is a reference
// joint with the hips below it carrying the travel (Bandai), the hips. Only a chain of single
// children from the root is looked at, so a body joint with branches ends the search.
int body_anchor(const Clip& clip) {
  const int joints = clip.joint_count();
  if (clip.frame_count < 2 || joints == 0 ||
      clip.translations.size() != static_cast<size_t>(clip.frame_count) * joints) {
    return 0;
  }
  int anchor = 0;
  for (int at = 0;;) {
    int child = -1, children = 0;
    for (int j = at + 1; j < joints; ++j) {
      if (clip.skeleton.joints[static_cast<size_t>(j)].parent == at) {
        child = j;
        ++children;
      }
    }
    if (children != 1) return anchor;
    if (translation_varies(clip, child)) anchor = child;
    at = child;
  }
}

}  // namespace

FigurePlacement::FigurePlacement(const Clip& clip) {
  const std::vector<Vec3> world = world_positions(clip);
  joint_count_ = clip.joint_count();
  positions_.resize(world.size());
  for (size_t i = 0; i < world.size(); ++i) {
    positions_[i] = glm::vec3(world[i].x(), world[i].y(), world[i].z());
  }
  anchor_ = body_anchor(clip);
  const size_t joints = static_cast<size_t>(std::max(joint_count_, 1));
  // The hidden reference joints neither stand on the floor nor take part in the framing.
  float lowest = INFINITY;
  for (size_t i = 0; i < positions_.size(); ++i) {
    if (static_cast<int>(i % joints) < anchor_) continue;
    lowest = std::min(lowest, positions_[i].y);
  }
  floor_height_ = std::isfinite(lowest) ? lowest - kFootClearance : 0.0f;

  envelope_min_ = glm::vec3(INFINITY);
  envelope_max_ = glm::vec3(-INFINITY);
  for (size_t i = 0; i < positions_.size(); ++i) {
    if (static_cast<int>(i % joints) < anchor_) continue;
    const glm::vec3 root = root_position(static_cast<int>(i / joints));
    const glm::vec3 relative = positions_[i] - glm::vec3(root.x, 0.0f, root.z);
    envelope_min_ = glm::min(envelope_min_, relative);
    envelope_max_ = glm::max(envelope_max_, relative);
  }
  if (positions_.empty()) envelope_min_ = envelope_max_ = glm::vec3(0.0f);
}

int FigurePlacement::frame_count() const {
  return joint_count_ > 0 ? static_cast<int>(positions_.size()) / joint_count_ : 0;
}

glm::vec3 FigurePlacement::root_position(int frame) const {
  if (joint_count_ == 0 || positions_.empty()) return glm::vec3(0.0f);
  frame = std::clamp(frame, 0, frame_count() - 1);
  return positions_[static_cast<size_t>(frame) * static_cast<size_t>(joint_count_) +
                    static_cast<size_t>(anchor_)];
}

void FigurePlacement::body_envelope(int frame, glm::vec3& box_min, glm::vec3& box_max) const {
  const glm::vec3 root = root_position(frame);
  const glm::vec3 on_floor(root.x, 0.0f, root.z);
  box_min = on_floor + envelope_min_;
  box_max = on_floor + envelope_max_;
}

bool FigurePlacement::framing_box(int first, int frames, glm::vec3& box_min,
                                  glm::vec3& box_max) const {
  const int last = std::min(first + std::max(frames, 1), frame_count());
  box_min = glm::vec3(INFINITY);
  box_max = glm::vec3(-INFINITY);
  for (int f = std::max(first, 0); f < std::max(last, 1); f += 5) {
    glm::vec3 lo, hi;
    body_envelope(f, lo, hi);
    box_min = glm::min(box_min, lo);
    box_max = glm::max(box_max, hi);
  }
  return box_min.x <= box_max.x;
}

}  // namespace ks::desktop
