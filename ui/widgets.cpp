#include "ui/widgets.h"

namespace ks::ui {

const ImVec4 kErrorColour(1.0f, 0.45f, 0.40f, 1.0f);

void hover_tip(const char* text) {
  if (!ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) return;
  ImGui::BeginTooltip();
  ImGui::PushTextWrapPos(ImGui::GetFontSize() * 26.0f);
  ImGui::TextUnformatted(text);
  ImGui::PopTextWrapPos();
  ImGui::EndTooltip();
}

}  // namespace ks::ui
