#include "app/desktop/stage.h"

#include <algorithm>
#include <cmath>

namespace ks::desktop {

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
  figure_ = FigurePlacement(clip);
  const int frames = figure_.frame_count();
  std::vector<glm::vec3> path(static_cast<size_t>(frames));
  for (int f = 0; f < frames; ++f) path[static_cast<size_t>(f)] = figure_.root_position(f);
  trajectory_.set_path(path, figure_.floor_height());
}

void Stage::draw(const Clip& clip, int frame, float phase, const render::CameraMatrices& camera) {
  if (clip.frame_count == 0 || figure_.joint_count() == 0) return;
  frame = std::clamp(frame, 0, clip.frame_count - 1);
  forward_kinematics(clip, frame, pose_);
  // The floor is centred under the dancer, so its faded edge stays far from them.
  const glm::vec3 root = root_position(frame);
  const glm::vec3 floor_centre(root.x, figure_.floor_height(), root.z);
  floor_.draw(camera, floor_centre, render::contact_shadow(pose_, figure_.floor_height()));
  trajectory_.draw(camera, phase);
  skeleton_.draw(clip.skeleton, pose_, camera, {}, figure_.anchor());
}

void Stage::draw_ghost(const Clip& clip, int frame, int place_at,
                       const render::CameraMatrices& camera) {
  if (clip.frame_count == 0 || figure_.joint_count() == 0) return;
  forward_kinematics(clip, std::clamp(frame, 0, clip.frame_count - 1), ghost_pose_);
  const glm::vec3 shift = root_position(place_at) - root_position(frame);
  for (Vec3& p : ghost_pose_.positions) p += Vec3(shift.x, 0.0, shift.z);
  // Pale blue, thinner: clearly not the dancer, and far from the bones' orange.
  render::SkeletonStyle style;
  style.bone_colour = glm::vec3(0.45f, 0.62f, 0.85f);
  style.joint_colour = glm::vec3(0.70f, 0.80f, 0.92f);
  style.bone_radius *= 0.7f;
  style.joint_radius *= 0.7f;
  skeleton_.draw(clip.skeleton, ghost_pose_, camera, style, figure_.anchor());
}

}  // namespace ks::desktop
