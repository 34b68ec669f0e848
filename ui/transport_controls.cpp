#include "ui/transport_controls.h"

#include <string>

#include <imgui.h>

namespace ks::ui {
namespace {

// A button with its tooltip; returns true when clicked.
bool button(const char* label, const char* tooltip) {
  const bool clicked = ImGui::Button(label);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", tooltip);
  return clicked;
}

}  // namespace

void draw_transport_controls(Transport& transport, std::string_view title) {
  const int last = transport.frame_count() > 0 ? transport.frame_count() - 1 : 0;

  if (button("|<", "Back to the first frame of the dance (Home).")) transport.seek(0);
  ImGui::SameLine();
  if (button("<", "One frame back, to study a moment (Left arrow; Shift+Left: one second)."))
    transport.step(-1);
  ImGui::SameLine();
  if (button(transport.playing() ? "Pause###play" : "Play###play",
             "Play or hold the movement (Space).")) {
    transport.toggle_playing();
  }
  ImGui::SameLine();
  if (button(">", "One frame on, to study a moment (Right arrow; Shift+Right: one second)."))
    transport.step(1);
  ImGui::SameLine();
  if (button(">|", "Jump to the last frame of the dance (End).")) transport.seek(last);

  ImGui::SameLine();
  bool loop = transport.loop();
  if (ImGui::Checkbox("Loop", &loop)) transport.set_loop(loop);
  if (ImGui::IsItemHovered()) {
    ImGui::SetTooltip("Dance it again from the start each time it ends.");
  }

  ImGui::SameLine();
  if (button("A", "Mark the playhead as the start of a passage to repeat (A-B loop).")) {
    transport.set_loop_a(transport.frame());
  }
  ImGui::SameLine();
  if (button("B",
             "Mark the playhead as the end of the passage: playing past it goes back to "
             "A.")) {
    transport.set_loop_b(transport.frame());
  }
  if (transport.loop_a() >= 0 || transport.loop_b() >= 0) {
    ImGui::SameLine();
    if (button("x##ab", "Forget the A-B marks.")) transport.clear_loop_range();
  }

  ImGui::SameLine();
  float speed = static_cast<float>(transport.speed());
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 7.0f);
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
  const std::string name(title);
  ImGui::Text("%s   %.2f s / %.2f s  (frame %d)", name.empty() ? "(nothing loaded)" : name.c_str(),
              transport.time(), transport.length(), transport.frame());
}

}  // namespace ks::ui
