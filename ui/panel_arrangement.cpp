#include "ui/panel_arrangement.h"

#include <algorithm>

#include <imgui.h>
#include <imgui_internal.h>

namespace ks::ui {

namespace {

// How far a panel may stick out of the window and still count as inside (window borders).
constexpr float kSlack = 4.0f;
// The share of the window the panels must reach to the right and bottom.
constexpr float kReach = 0.9f;

}  // namespace

bool saved_layout_fits(std::span<const Rect> panels, float width, float height) {
  if (panels.empty()) return true;
  float right = 0.0f, bottom = 0.0f;
  for (const Rect& r : panels) {
    if (r.x < -kSlack || r.y < -kSlack || r.x + r.width > width + kSlack ||
        r.y + r.height > height + kSlack) {
      return false;
    }
    right = std::max(right, r.x + r.width);
    bottom = std::max(bottom, r.y + r.height);
  }
  return right >= kReach * width && bottom >= kReach * height;
}

std::vector<Rect> panel_rects(std::span<const char* const> names) {
  std::vector<Rect> out;
  for (const char* name : names) {
    const ImGuiWindow* w = ImGui::FindWindowByName(name);
    // Active: drawn this frame (on the first frame WasActive is still false).
    if (w == nullptr || !(w->Active || w->WasActive)) continue;
    out.push_back({w->Pos.x, w->Pos.y, w->Size.x, w->Size.y});
  }
  return out;
}

void make_panels_opaque(ImGuiStyle& style) {
  for (ImGuiCol c : {ImGuiCol_WindowBg, ImGuiCol_ChildBg, ImGuiCol_PopupBg}) {
    style.Colors[c].w = 1.0f;
  }
}

}  // namespace ks::ui
