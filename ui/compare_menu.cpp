#include "ui/compare_menu.h"

#include <imgui.h>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "ui/item_probe.h"
#include "ui/widgets.h"

namespace ks::ui {

CompareMenuRequest draw_compare_menu(const CompareMenuView& view) {
  CompareMenuRequest r;
  const ImGuiIO& io = ImGui::GetIO();
  if (!io.WantTextInput && !ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId)) {
    if (ImGui::IsKeyPressed(GLFW_KEY_F2, false) && (view.can_compare || view.side_by_side)) {
      r.side_by_side = true;
    }
    if (ImGui::IsKeyPressed(GLFW_KEY_F3, false) && (view.can_compare || view.ab_study)) {
      r.ab_study = true;
    }
  }
  const ImVec2 at = ImGui::GetCursorScreenPos();
  note_point("menu.Compare", at.x + ImGui::CalcTextSize("Compare").x * 0.5f,
             at.y + ImGui::GetFrameHeight() * 0.5f);
  if (ImGui::BeginMenu("Compare")) {
    if (ImGui::MenuItem("Side by side", "F2", view.side_by_side,
                        view.can_compare || view.side_by_side)) {
      r.side_by_side = true;
    }
    note_item("menu.Side by side");
    hover_tip(
        "Two dancers in sync from the same start, MG and LMA MG at first; pick each "
        "one's method and seed on the timeline.");
    if (ImGui::MenuItem("Blind A/B study", "F3", view.ab_study,
                        view.can_compare || view.ab_study)) {
      r.ab_study = true;
    }
    note_item("menu.Blind A/B study");
    hover_tip(
        "Pairs of 25 s dances, MG and LMA MG in random order: pick the one that keeps "
        "its character better. Answers go to a CSV file.");
    ImGui::Separator();
    if (ImGui::MenuItem("Leave comparing", nullptr, false, view.side_by_side || view.ab_study)) {
      r.leave = true;
    }
    note_item("menu.Leave comparing");
    ImGui::EndMenu();
  }
  return r;
}

}  // namespace ks::ui
