#include "ui/unsaved_prompt.h"

#include <imgui.h>

#include "ui/item_probe.h"
#include "ui/widgets.h"

namespace ks::ui {

UnsavedAnswer draw_unsaved_prompt(const std::string& step) {
  constexpr const char* kTitle = "Save changes?";
  if (!ImGui::IsPopupOpen(kTitle)) ImGui::OpenPopup(kTitle);
  centre_next_window();
  if (!ImGui::BeginPopupModal(kTitle, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    return UnsavedAnswer::none;
  }
  ImGui::Text("The project has changes that are not saved. Save them before %s?", step.c_str());
  ImGui::TextDisabled("Discard goes on without them; the autosave keeps a copy.");
  UnsavedAnswer answer = UnsavedAnswer::none;
  if (ImGui::Button("Save")) answer = UnsavedAnswer::save;
  note_item("prompt.Save");
  ImGui::SameLine();
  if (ImGui::Button("Discard")) answer = UnsavedAnswer::discard;
  note_item("prompt.Discard");
  ImGui::SameLine();
  if (ImGui::Button("Cancel") || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) {
    answer = UnsavedAnswer::cancel;
  }
  note_item("prompt.Cancel");
  if (answer != UnsavedAnswer::none) ImGui::CloseCurrentPopup();
  ImGui::EndPopup();
  return answer;
}

}  // namespace ks::ui
