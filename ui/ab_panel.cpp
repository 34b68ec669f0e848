#include "ui/ab_panel.h"

#include <imgui.h>

#include <cstdio>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "ui/item_probe.h"
#include "ui/panel_placement.h"
#include "ui/widgets.h"

namespace ks::ui {
namespace {

// The GLFW backend of ImGui 1.86 files keys under their GLFW codes.
bool key_pressed(int glfw_key) {
  return ImGui::IsKeyPressed(glfw_key, false);
}

}  // namespace

std::string share_text(const WilsonShare& share) {
  char text[96];
  std::snprintf(text, sizeof text, "%lld of %lld (%.1f %%, 95 %% CI %.1f-%.1f %%)",
                static_cast<long long>(share.count), static_cast<long long>(share.total),
                100.0 * share.share, 100.0 * share.low, 100.0 * share.high);
  return text;
}

AbPanelRequest draw_ab_panel(const AbPanelView& view, const Rect& rect, bool relayout) {
  place_next_panel(rect, relayout);
  AbPanelRequest request;
  if (!ImGui::Begin("A/B study")) {
    ImGui::End();
    return request;
  }
  ImGui::Text("Pair %d", view.pair);
  ImGui::SameLine();
  ImGui::TextDisabled("Which dance keeps its character better?");
  ImGui::BeginDisabled(view.waiting);
  const struct {
    const char* label;
    const char* item;
    AbChoice choice;
    int key;
  } answers[] = {{"Left (1)", "ab.Left", AbChoice::left, GLFW_KEY_1},
                 {"Right (2)", "ab.Right", AbChoice::right, GLFW_KEY_2},
                 {"Can't tell (0)", "ab.Can't tell", AbChoice::cannot_tell, GLFW_KEY_0}};
  const bool keys = !ImGui::GetIO().WantTextInput && !view.waiting;
  for (const auto& a : answers) {
    if (&a != answers) ImGui::SameLine();
    if (ImGui::Button(a.label) || (keys && key_pressed(a.key))) {
      request.answered = true;
      request.choice = a.choice;
    }
    note_item(a.item);
  }
  ImGui::EndDisabled();
  if (view.waiting) ImGui::TextDisabled("Composing the pair...");
  if (!view.message.empty()) wrapped_text(kErrorColour, view.message);
  ImGui::Separator();
  const AbSummary& s = view.summary;
  if (s.lmamg.total == 0) {
    ImGui::TextDisabled("No answers yet.");
  } else {
    ImGui::Text("LMA MG preferred: %s", share_text(s.lmamg).c_str());
    ImGui::Text("MG preferred:     %s", share_text(s.mg).c_str());
    ImGui::Text("Can't tell:       %s", share_text(s.cannot_tell).c_str());
    ImGui::TextDisabled("Left picked %lld times; %.1f s an answer on average",
                        static_cast<long long>(s.left), s.mean_seconds);
  }
  ImGui::TextDisabled("Answers go to %s", view.path.c_str());
  ImGui::End();
  return request;
}

}  // namespace ks::ui
