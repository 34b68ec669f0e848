#include "ui/playback_panel.h"

#include <string>

#include <imgui.h>

#include "ui/panel_placement.h"

namespace ks::ui {
namespace {

// A button with its tooltip; returns true when clicked.
bool button(const char* label, const char* tooltip) {
  const bool clicked = ImGui::Button(label);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", tooltip);
  return clicked;
}

bool key_pressed(ImGuiKey key, bool repeat) {
  return ImGui::IsKeyPressed(ImGui::GetKeyIndex(key), repeat);
}

}  // namespace

void draw_playback_panel(Transport& transport, std::string_view clip_name, const Rect& rect,
                         bool relayout) {
  place_next_panel(rect, relayout);
  if (!ImGui::Begin("Playback")) {
    ImGui::End();
    return;
  }
  const int last = transport.frame_count() > 0 ? transport.frame_count() - 1 : 0;

  if (button("|<", "Back to the first frame of the phrase (Home).")) transport.seek(0);
  ImGui::SameLine();
  if (button("<", "One frame back, to study a moment (Left arrow).")) transport.step(-1);
  ImGui::SameLine();
  if (button(transport.playing() ? "Pause###play" : "Play###play",
             "Play or hold the movement (Space).")) {
    transport.toggle_playing();
  }
  ImGui::SameLine();
  if (button(">", "One frame on, to study a moment (Right arrow).")) transport.step(1);
  ImGui::SameLine();
  if (button(">|", "Jump to the last frame of the phrase (End).")) transport.seek(last);

  ImGui::SameLine();
  bool loop = transport.loop();
  if (ImGui::Checkbox("Loop", &loop)) transport.set_loop(loop);
  if (ImGui::IsItemHovered()) {
    ImGui::SetTooltip("Dance the phrase again from the start each time it ends.");
  }

  ImGui::SameLine();
  float speed = static_cast<float>(transport.speed());
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 9.0f);
  if (ImGui::SliderFloat("Speed", &speed, 0.1f, 2.0f, "%.2fx")) transport.set_speed(speed);
  if (ImGui::IsItemHovered()) {
    ImGui::SetTooltip(
        "Slow the movement down to see its detail, or speed it up to feel its "
        "flow. Ctrl+click to type a value.");
  }
  ImGui::SameLine();
  if (button("1x", "Back to the speed it was danced at.")) transport.set_speed(1.0);

  ImGui::SameLine();
  ImGui::TextDisabled("|");
  ImGui::SameLine();
  const std::string name(clip_name);
  ImGui::Text("%s   %.2f s / %.2f s", name.empty() ? "(no clip)" : name.c_str(), transport.time(),
              transport.duration());

  int frame = transport.frame();
  ImGui::SetNextItemWidth(-1.0f);
  if (ImGui::SliderInt("##frame", &frame, 0, last, "frame %d")) transport.seek(frame);
  if (ImGui::IsItemHovered()) {
    ImGui::SetTooltip("Scrub through the phrase: drag to any moment of the movement.");
  }
  ImGui::End();
}

void apply_playback_shortcuts(Transport& transport) {
  if (ImGui::GetIO().WantTextInput) return;
  if (key_pressed(ImGuiKey_Space, false)) transport.toggle_playing();
  if (key_pressed(ImGuiKey_LeftArrow, true)) transport.step(-1);
  if (key_pressed(ImGuiKey_RightArrow, true)) transport.step(1);
  if (key_pressed(ImGuiKey_Home, false)) transport.seek(0);
  if (key_pressed(ImGuiKey_End, false)) transport.seek(transport.frame_count() - 1);
}

}  // namespace ks::ui
