#include "app/desktop/stage.h"

#include <algorithm>
#include <cmath>

namespace ks::desktop {
namespace {

// The floor sits this far below the lowest joint centre, so the joint spheres rest on it.
constexpr float kFootClearance = 0.02f;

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
  float lowest = INFINITY;
  for (size_t i = 0; i < world.size(); ++i) {
    positions_[i] = glm::vec3(world[i].x(), world[i].y(), world[i].z());
    lowest = std::min(lowest, positions_[i].y);
  }
  floor_height_ = std::isfinite(lowest) ? lowest - kFootClearance : 0.0f;

  envelope_min_ = glm::vec3(INFINITY);
  envelope_max_ = glm::vec3(-INFINITY);
  for (size_t i = 0; i < positions_.size(); ++i) {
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
  skeleton_.draw(clip.skeleton, pose_, camera);
}

glm::vec3 Stage::root_position(int frame) const {
  if (joint_count_ == 0 || positions_.empty()) return glm::vec3(0.0f);
  const int frames = static_cast<int>(positions_.size()) / joint_count_;
  frame = std::clamp(frame, 0, frames - 1);
  return positions_[static_cast<size_t>(frame) * static_cast<size_t>(joint_count_)];
}

void Stage::body_envelope(int frame, glm::vec3& box_min, glm::vec3& box_max) const {
  const glm::vec3 root = root_position(frame);
  const glm::vec3 on_floor(root.x, 0.0f, root.z);
  box_min = on_floor + envelope_min_;
  box_max = on_floor + envelope_max_;
}

}  // namespace ks::desktop
