#include "ui/autosave_offer.h"

#include <imgui.h>

namespace ks::ui {

AutosaveAnswer draw_autosave_offer(const std::string& project) {
  constexpr const char* kTitle = "Restore autosave?";
  if (!ImGui::IsPopupOpen(kTitle)) ImGui::OpenPopup(kTitle);
  if (!ImGui::BeginPopupModal(kTitle, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    return AutosaveAnswer::none;
  }
  ImGui::Text("%s has an autosave newer than the project file.", project.c_str());
  ImGui::TextUnformatted("It holds changes made after the last save.");
  AutosaveAnswer answer = AutosaveAnswer::none;
  if (ImGui::Button("Restore the autosave")) answer = AutosaveAnswer::restore;
  ImGui::SameLine();
  if (ImGui::Button("Open the saved project")) answer = AutosaveAnswer::open_saved;
  if (answer != AutosaveAnswer::none) ImGui::CloseCurrentPopup();
  ImGui::EndPopup();
  return answer;
}

}  // namespace ks::ui
