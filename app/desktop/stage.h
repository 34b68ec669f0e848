#pragma once
// What the viewport shows for the current clip: the floor with the dancer's shadow, the root's
// path and the skeleton, with the per-clip data they need prepared once.

#include <vector>

#include <glm/glm.hpp>

#include "app/desktop/figure_placement.h"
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

  /// World position of the body's anchor at `frame` of the prepared clip (see FigurePlacement).
  glm::vec3 root_position(int frame) const { return figure_.root_position(frame); }
  /// Where the body is over the prepared clip: what the camera frames.
  const FigurePlacement& figure() const { return figure_; }

 private:
  render::SkeletonDrawer skeleton_;
  render::FloorGrid floor_;
  render::TrajectoryDrawer trajectory_;
  FigurePlacement figure_;
  Pose pose_;
  Pose ghost_pose_;
};

}  // namespace ks::desktop
