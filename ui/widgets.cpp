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

void wrapped_text(const ImVec4& colour, std::string_view text) {
  ImGui::PushTextWrapPos(0.0f);
  ImGui::TextColored(colour, "%.*s", static_cast<int>(text.size()), text.data());
  ImGui::PopTextWrapPos();
}

void centre_next_window() {
  const ImGuiViewport* screen = ImGui::GetMainViewport();
  ImGui::SetNextWindowPos(ImVec2(screen->WorkPos.x + screen->WorkSize.x * 0.5f,
                                 screen->WorkPos.y + screen->WorkSize.y * 0.5f),
                          ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
}

}  // namespace ks::ui
