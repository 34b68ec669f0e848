#include "ui/export_dialog.h"

#include <imgui.h>

#include <algorithm>
#include <cstdio>

#include "core/io/clip_export.h"
#include "core/motion/clip.h"
#include "ui/item_probe.h"
#include "ui/plain_words.h"
#include "ui/widgets.h"

namespace ks::ui {
namespace {

constexpr const char* kTitle = "Export dance";
}  // namespace

void ExportDialog::keep_choices(bool mesh, int fps, bool source_units) {
  settings_.mesh = mesh;
  settings_.fps = std::clamp(fps, 1, 240);
  settings_.source_units = source_units;
}

void ExportDialog::open(const std::string& path, bool gltf, int frame_count, int fps,
                        double source_units_per_metre) {
  settings_.path = path;
  source_units_ = source_units_per_metre > 0.0 ? source_units_per_metre : 1.0;
  settings_.gltf = gltf;
  frame_count_ = std::max(frame_count, 1);
  dance_fps_ = std::max(fps, 1);
  settings_.first = 0;
  settings_.last = frame_count_ - 1;
  if (settings_.fps <= 0) settings_.fps = fps;
  error_.clear();
  open_ = true;
  opening_ = true;
  closing_ = false;
}

void ExportDialog::finish(bool ok, const std::string& message) {
  if (ok) {
    closing_ = true;
  } else {
    error_ = message;
  }
}

std::string ExportDialog::selection_text() const {
  const int frames = settings_.last - settings_.first + 1;
  char seconds[32];
  std::snprintf(seconds, sizeof seconds, ", %.2f s of the dance", play_seconds(frames, dance_fps_));
  return count_of(frames, "frame") + seconds;
}

std::string ExportDialog::units_text() const {
  if (!settings_.source_units) return "Lengths in metres";
  return "Lengths in " + length_unit_name(source_units_) + ", the source clips' unit";
}

std::optional<ExportSettings> ExportDialog::draw() {
  if (!open_) return std::nullopt;
  if (opening_) {
    ImGui::OpenPopup(kTitle);
    opening_ = false;
  }
  centre_next_window();
  bool keep = true;
  if (!ImGui::BeginPopupModal(kTitle, &keep, ImGuiWindowFlags_AlwaysAutoResize)) {
    open_ = false;
    return std::nullopt;
  }
  std::optional<ExportSettings> asked;
  ImGui::Text("%s: %s", settings_.gltf ? "glTF" : "BVH", settings_.path.c_str());
  ImGui::Separator();
  if (settings_.gltf) {
    ImGui::Checkbox("Skinned bone mesh", &settings_.mesh);
  } else {
    ImGui::TextDisabled("BVH holds the skeleton and its motion only");
    const std::string source = "Source unit (" + length_unit_name(source_units_) + ")";
    if (ImGui::RadioButton(source.c_str(), settings_.source_units)) settings_.source_units = true;
    note_item("export.source_units");
    hover_tip("Write offsets and positions in the unit the library's clips were recorded in.");
    ImGui::SameLine();
    if (ImGui::RadioButton("Metres", !settings_.source_units)) settings_.source_units = false;
    note_item("export.metres");
    hover_tip("Write offsets and positions in metres, whatever the source clips used.");
    ImGui::TextDisabled("%s", units_text().c_str());
  }
  const int last_frame = frame_count_ - 1;
  ImGui::SetNextItemWidth(240.0f);
  if (ImGui::DragIntRange2("Frames", &settings_.first, &settings_.last, 1.0f, 0, last_frame,
                           "first %d", "last %d")) {
    settings_.first = std::clamp(settings_.first, 0, last_frame);
    settings_.last = std::clamp(settings_.last, settings_.first, last_frame);
  }
  ImGui::SameLine();
  if (ImGui::SmallButton("All")) {
    settings_.first = 0;
    settings_.last = last_frame;
  }
  ImGui::TextDisabled("%s", selection_text().c_str());
  ImGui::SetNextItemWidth(240.0f);
  if (ImGui::InputInt("Frame rate (fps)", &settings_.fps)) {
    settings_.fps = std::clamp(settings_.fps, 1, 240);
  }
  if (!error_.empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, kErrorColour);
    ImGui::PushTextWrapPos(ImGui::GetCursorPosX() + 480.0f);
    ImGui::TextUnformatted(error_.c_str());
    ImGui::PopTextWrapPos();
    ImGui::PopStyleColor();
  }
  ImGui::Separator();
  if (ImGui::Button("Export")) {
    error_.clear();
    asked = settings_;
  }
  note_item("export.Export");
  ImGui::SameLine();
  const bool cancel =
      ImGui::Button("Cancel") || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape));
  if (cancel || closing_) {
    open_ = false;
    closing_ = false;
    ImGui::CloseCurrentPopup();
  }
  ImGui::EndPopup();
  if (!keep) open_ = false;
  return asked;
}

}  // namespace ks::ui
