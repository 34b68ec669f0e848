#include "app/desktop/stage.h"

#include <algorithm>
#include <cmath>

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

Result<Stage> Stage::create() {
  auto skeleton = render::SkeletonDrawer::create();
  if (!skeleton) return skeleton.error();
  auto floor = render::FloorGrid::create();
  if (!floor) return floor.error();
  auto trajectory = render::TrajectoryDrawer::create();
  if (!trajectory) return trajectory.error();
  Stage stage;
  stage.skeleton_ = std::move(skeleton).value();
  stage.floor_ = std::move(floor).value();
  stage.trajectory_ = std::move(trajectory).value();
  return stage;
}

void Stage::prepare(const Clip& clip) {
  const std::vector<Vec3> world = world_positions(clip);
  joint_count_ = clip.joint_count();
  positions_.resize(world.size());
  for (size_t i = 0; i < world.size(); ++i) {
    positions_[i] = glm::vec3(world[i].x(), world[i].y(), world[i].z());
  }
  anchor_ = body_anchor(clip);
  // The hidden reference joints neither stand on the floor nor take part in the framing.
  float lowest = INFINITY;
  for (size_t i = 0; i < positions_.size(); ++i) {
    if (static_cast<int>(i % static_cast<size_t>(std::max(joint_count_, 1))) < anchor_) continue;
    lowest = std::min(lowest, positions_[i].y);
  }
  floor_height_ = std::isfinite(lowest) ? lowest - kFootClearance : 0.0f;

  envelope_min_ = glm::vec3(INFINITY);
  envelope_max_ = glm::vec3(-INFINITY);
  for (size_t i = 0; i < positions_.size(); ++i) {
    if (static_cast<int>(i % static_cast<size_t>(std::max(joint_count_, 1))) < anchor_) continue;
    const glm::vec3 root = root_position(static_cast<int>(i) / std::max(joint_count_, 1));
    const glm::vec3 relative = positions_[i] - glm::vec3(root.x, 0.0f, root.z);
    envelope_min_ = glm::min(envelope_min_, relative);
    envelope_max_ = glm::max(envelope_max_, relative);
  }
  if (positions_.empty()) envelope_min_ = envelope_max_ = glm::vec3(0.0f);

  std::vector<glm::vec3> path(static_cast<size_t>(clip.frame_count));
  for (int f = 0; f < clip.frame_count; ++f) path[static_cast<size_t>(f)] = root_position(f);
  trajectory_.set_path(path, floor_height_);
}

void Stage::draw(const Clip& clip, int frame, float phase, const render::CameraMatrices& camera) {
  if (clip.frame_count == 0 || joint_count_ == 0) return;
  frame = std::clamp(frame, 0, clip.frame_count - 1);
  forward_kinematics(clip, frame, pose_);
  // The floor is centred under the dancer, so its faded edge stays far from them.
  const glm::vec3 root = root_position(frame);
  const glm::vec3 floor_centre(root.x, floor_height_, root.z);
  floor_.draw(camera, floor_centre, render::contact_shadow(pose_, floor_height_));
  trajectory_.draw(camera, phase);
  skeleton_.draw(clip.skeleton, pose_, camera, {}, anchor_);
}

void Stage::draw_ghost(const Clip& clip, int frame, int place_at,
                       const render::CameraMatrices& camera) {
  if (clip.frame_count == 0 || joint_count_ == 0) return;
  forward_kinematics(clip, std::clamp(frame, 0, clip.frame_count - 1), ghost_pose_);
  const glm::vec3 shift = root_position(place_at) - root_position(frame);
  for (Vec3& p : ghost_pose_.positions) p += Vec3(shift.x, 0.0, shift.z);
  // Pale blue, thinner: clearly not the dancer, and far from the bones' orange.
  render::SkeletonStyle style;
  style.bone_colour = glm::vec3(0.45f, 0.62f, 0.85f);
  style.joint_colour = glm::vec3(0.70f, 0.80f, 0.92f);
  style.bone_radius *= 0.7f;
  style.joint_radius *= 0.7f;
  skeleton_.draw(clip.skeleton, ghost_pose_, camera, style, anchor_);
}

glm::vec3 Stage::root_position(int frame) const {
  if (joint_count_ == 0 || positions_.empty()) return glm::vec3(0.0f);
  const int frames = static_cast<int>(positions_.size()) / joint_count_;
  frame = std::clamp(frame, 0, frames - 1);
  return positions_[static_cast<size_t>(frame) * static_cast<size_t>(joint_count_) +
                    static_cast<size_t>(anchor_)];
}

void Stage::body_envelope(int frame, glm::vec3& box_min, glm::vec3& box_max) const {
  const glm::vec3 root = root_position(frame);
  const glm::vec3 on_floor(root.x, 0.0f, root.z);
  box_min = on_floor + envelope_min_;
  box_max = on_floor + envelope_max_;
}

}  // namespace ks::desktop
