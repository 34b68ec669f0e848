// The View menu (frame the dancer, front / side / top views, following the dancer, a mirrored
// view, reset the camera, reset the layout), the framing of a clip when it starts, placing anew a
// saved layout that no longer fits the window (issue 14, points 12 and 15), and the camera and
// timeline zoom a project keeps (point 6).

#include <algorithm>
#include <array>

#include "app/desktop/desktop_app.h"
#include "ui/panel_arrangement.h"
#include "ui/timeline_panel.h"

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
  glm::vec3 box_min, box_max;
  if (!stage_.figure().framing_box(first, frames, box_min, box_max)) return;  // nothing to frame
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

// The camera (its target relative to the dancer's place on the floor, since it follows the
// dancer) and the timeline's zoom, as a project keeps them.
ProjectView DesktopApp::view_shown() const {
  ProjectView v;
  v.has_camera = dance_.shown_clip() != nullptr;
  v.yaw = camera_.yaw();
  v.pitch = camera_.pitch();
  v.distance = camera_.distance();
  const glm::vec3 root = stage_.root_position(static_cast<int>(transport_.frame()));
  const glm::vec3 t = camera_.target() - glm::vec3(root.x, 0.0f, root.z);
  v.target = {t.x, t.y, t.z};
  const ui::TimelineZoom zoom = ui::kept_timeline_zoom();
  v.timeline_zoom = zoom.zoom;
  v.timeline_scroll = zoom.scroll;
  return v;
}

// An opened project's view, once its dance is shown (which framed the dancer).
void DesktopApp::restore_view(const ProjectView& v) {
  if (v.has_camera) {
    const glm::vec3 root = stage_.root_position(static_cast<int>(transport_.frame()));
    const glm::vec3 t(v.target[0], v.target[1], v.target[2]);
    camera_.restore(v.yaw, v.pitch, v.distance, t + glm::vec3(root.x, 0.0f, root.z));
    followed_root_ = root;
  }
  ui::keep_timeline_zoom({v.timeline_zoom, v.timeline_scroll});
}

}  // namespace ks::desktop
