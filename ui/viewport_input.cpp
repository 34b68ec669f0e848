#include "ui/viewport_input.h"

#include <cmath>

#include <imgui.h>

namespace ks::ui {
namespace {

// Radians of orbit per pixel of drag.
constexpr float kOrbitPerPixel = 0.008f;
// Distance factor per wheel notch.
constexpr float kZoomPerNotch = 0.88f;

}  // namespace

bool ViewportInput::update(render::OrbitCamera& camera, const Rect& viewport) {
  const ImGuiIO& io = ImGui::GetIO();
  const bool over_viewport =
      !io.WantCaptureMouse && viewport.contains(io.MousePos.x, io.MousePos.y);
  const bool shift = io.KeyShift;

  if (over_viewport && ImGui::IsMouseClicked(ImGuiMouseButton_Left)) {
    (shift ? panning_ : orbiting_) = true;
  }
  if (over_viewport && (ImGui::IsMouseClicked(ImGuiMouseButton_Right) ||
                        ImGui::IsMouseClicked(ImGuiMouseButton_Middle))) {
    panning_ = true;
  }
  if (!ImGui::IsMouseDown(ImGuiMouseButton_Left)) orbiting_ = false;
  if (!ImGui::IsMouseDown(ImGuiMouseButton_Left) && !ImGui::IsMouseDown(ImGuiMouseButton_Right) &&
      !ImGui::IsMouseDown(ImGuiMouseButton_Middle)) {
    panning_ = false;
  }

  bool moved = false;
  const ImVec2 delta = io.MouseDelta;
  if ((orbiting_ || panning_) && (delta.x != 0.0f || delta.y != 0.0f)) {
    if (orbiting_) {
      camera.orbit(-delta.x * kOrbitPerPixel, delta.y * kOrbitPerPixel);
    } else if (viewport.height > 0.0f) {
      camera.pan(-delta.x / viewport.height, delta.y / viewport.height);
    }
    moved = true;
  }
  if (over_viewport && io.MouseWheel != 0.0f) {
    camera.zoom(std::pow(kZoomPerNotch, io.MouseWheel));
    moved = true;
  }
  return moved;
}

}  // namespace ks::ui
