#pragma once
// Mouse gestures over the 3D viewport, turned into camera moves.

#include "render/camera.h"
#include "ui/panel_layout.h"

namespace ks::ui {

/// Tracks drags that start in the viewport and moves the camera with them: left drag orbits,
/// right or middle drag (or Shift + left drag) pans, the wheel zooms. Gestures that start over
/// a panel belong to the panel.
class ViewportInput {
 public:
  /// Applies this frame's mouse input to `camera`; `viewport` is in window coordinates.
  /// Returns true when the camera moved.
  bool update(render::OrbitCamera& camera, const Rect& viewport);

 private:
  bool orbiting_ = false;
  bool panning_ = false;
};

}  // namespace ks::ui
