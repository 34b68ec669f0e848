#include "ui/panel_placement.h"

#include <imgui.h>

namespace ks::ui {

void place_next_panel(const Rect& rect, bool relayout) {
  const ImGuiCond condition = relayout ? ImGuiCond_Always : ImGuiCond_FirstUseEver;
  ImGui::SetNextWindowPos(ImVec2(rect.x, rect.y), condition);
  ImGui::SetNextWindowSize(ImVec2(rect.width, rect.height), condition);
}

}  // namespace ks::ui
