// The View menu (frame the dancer, front / side / top views, following the dancer, a mirrored
// view, reset the camera, reset the layout), the framing of a clip
// when it starts, and placing anew a saved layout that no longer fits the window (issue 14,
// points 12 and 15).

#include <algorithm>
#include <array>

#include "app/desktop/desktop_app.h"
#include "ui/panel_arrangement.h"

namespace ks::desktop {

void DesktopApp::apply_view_menu(const ui::MainMenuRequest& asked) {
  if (asked.reset_camera) camera_.reset();
  if ((asked.frame_dancer || asked.reset_camera) && dance_.shown_clip() != nullptr) {
    frame_dancer(static_cast<int>(transport_.frame()), 1);
  }
  if (asked.camera_preset >= 0) {
    camera_.look_from(static_cast<render::CameraPreset>(asked.camera_preset));
  }
  if (asked.toggle_follow) {
    follow_ = !follow_;
    // Following again starts from where the dancer is now, so the camera does not jump.
    if (follow_ && dance_.shown_clip() != nullptr) {
      followed_root_ = stage_.root_position(transport_.frame());
    }
  }
  if (asked.toggle_mirror) camera_.set_mirrored(!camera_.mirrored());
  if (asked.reset_camera) follow_ = true;
  if (asked.reset_layout) relayout_next_ = true;
}

// Aims the camera at the figure over `frames` frames from `first` (its envelope at every fifth
// of them), keeping the direction it looks from, and fits it in the viewport.
void DesktopApp::frame_dancer(int first, int frames) {
  const int last =
      std::min(first + std::max(frames, 1), static_cast<int>(transport_.frame_count()));
  glm::vec3 box_min(INFINITY), box_max(-INFINITY);
  for (int f = std::max(first, 0); f < std::max(last, 1); f += 5) {
    glm::vec3 lo, hi;
    stage_.body_envelope(f, lo, hi);
    box_min = glm::min(box_min, lo);
    box_max = glm::max(box_max, hi);
  }
  if (!(box_min.x <= box_max.x)) return;  // nothing to frame
  const ui::Rect& view = layout_.viewport;
  camera_.frame(box_min, box_max, view.height > 0.0f ? view.width / view.height : 16.0f / 9.0f);
  followed_root_ = stage_.root_position(transport_.frame());
}

// After the first frame (ImGui has placed the panels from its ini): a saved arrangement that no
// longer fits the window is replaced by the default layout in the next frame.
void DesktopApp::check_saved_layout() {
  if (layout_checked_ || display_size_.x <= 0.0f) return;
  layout_checked_ = true;
  constexpr std::array<const char*, 4> kPanels = {"Library", "Analysis", "Graph", "Timeline"};
  const std::vector<ui::Rect> saved = ui::panel_rects(kPanels);
  if (!ui::saved_layout_fits(saved, display_size_.x, display_size_.y)) relayout_next_ = true;
}

}  // namespace ks::desktop
