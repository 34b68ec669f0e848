#pragma once
// What the viewport shows for the current clip: the floor with the dancer's shadow, the root's
// path and the skeleton, with the per-clip data they need prepared once.

#include <vector>

#include <glm/glm.hpp>

#include "core/base/result.h"
#include "core/motion/clip.h"
#include "core/motion/forward_kinematics.h"
#include "render/camera.h"
#include "render/floor_grid.h"
#include "render/skeleton_drawer.h"
#include "render/trajectory_drawer.h"

namespace ks::desktop {

/// The drawers of the viewport and the current clip's derived data. Needs a current GL context.
class Stage {
 public:
  /// Builds the drawers; the error says which shader failed and why.
  static Result<Stage> create();

  /// Prepares `clip` for drawing: its floor height (the lowest any joint goes) and its path.
  void prepare(const Clip& clip);
  /// Draws `clip` (the one last prepared) at `frame` with the current viewport; `phase` in
  /// [0, 1] marks how much of the path has been travelled.
  void draw(const Clip& clip, int frame, float phase, const render::CameraMatrices& camera);

  /// Draws a pale "ghost" of `clip` (the one last prepared) in its pose at `frame`, moved
  /// across the floor to where the body is at frame `place_at`: e.g. the pose a coming cut
  /// leads into, shown where the cut happens.
  void draw_ghost(const Clip& clip, int frame, int place_at, const render::CameraMatrices& camera);

  /// World position of the body's anchor at `frame` of the prepared clip: the root joint, or,
  /// when the root stays put while the body travels (a Bandai reference joint), the first joint
  /// below it that moves.
  glm::vec3 root_position(int frame) const;
  /// The space the dancer's body takes over the whole prepared clip (every joint, relative to
  /// the root's place on the floor), placed where the root is at `frame`: what the camera
  /// frames so that no later reach or jump leaves the picture.
  void body_envelope(int frame, glm::vec3& box_min, glm::vec3& box_max) const;

 private:
  render::SkeletonDrawer skeleton_;
  render::FloorGrid floor_;
  render::TrajectoryDrawer trajectory_;
  std::vector<glm::vec3> positions_;  // every joint at every frame, frame-major
  int joint_count_ = 0;
  int anchor_ = 0;  // the joint the camera follows; the joints before it are not drawn
  float floor_height_ = 0.0f;
  glm::vec3 envelope_min_{0.0f};  // relative to the root's (x, 0, z)
  glm::vec3 envelope_max_{0.0f};
  Pose pose_;
  Pose ghost_pose_;
};

}  // namespace ks::desktop
