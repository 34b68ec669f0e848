#include "ui/file_dialog.h"

#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <cstring>

#include "ui/item_probe.h"
#include "ui/widgets.h"

namespace ks::ui {
namespace {

void copy_name(char (&buffer)[1024], const std::string& text) {
  std::snprintf(buffer, sizeof buffer, "%s", text.c_str());
}

}  // namespace

void FileDialog::open(FileDialogConfig config) {
  config_ = std::move(config);
  copy_name(name_, config_.name);
  error_.clear();
  go_to(config_.folder);
  open_ = true;
  opening_ = true;
}

void FileDialog::go_to(const std::string& folder) {
  listing_ = list_folder(folder, config_.extensions);
}

std::optional<std::string> FileDialog::draw() {
  if (!open_) return std::nullopt;
  const char* id = config_.title.c_str();
  if (opening_) {
    ImGui::OpenPopup(id);
    opening_ = false;
  }
  centre_next_window();
  const ImGuiViewport* screen = ImGui::GetMainViewport();
  ImGui::SetNextWindowSize(
      ImVec2(std::min(640.0f, screen->WorkSize.x), std::min(460.0f, screen->WorkSize.y)),
      ImGuiCond_Appearing);
  bool keep = true;
  if (!ImGui::BeginPopupModal(id, &keep)) {
    open_ = keep && ImGui::IsPopupOpen(id);
    return std::nullopt;
  }
  if (ImGui::Button("Up")) go_to(parent_folder(listing_.folder));
  ImGui::SameLine();
  ImGui::TextUnformatted(listing_.folder.c_str());
  bool confirm = draw_listing();
  if (draw_name_field()) confirm = true;
  draw_notes();
  if (ImGui::Button(config_.confirm.c_str())) confirm = true;
  ImGui::SameLine();
  bool cancel = ImGui::Button("Cancel");
  if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) cancel = true;

  std::optional<std::string> chosen;
  if (confirm) chosen = follow_choice();
  if (chosen || cancel) {
    open_ = false;
    ImGui::CloseCurrentPopup();
  }
  ImGui::EndPopup();
  if (!keep) open_ = false;
  return chosen;
}

bool FileDialog::draw_listing() {
  bool confirm = false;
  // The listing takes what the name field, the messages and the buttons leave.
  const float footer = ImGui::GetFrameHeightWithSpacing() * 3.0f + ImGui::GetTextLineHeight();
  ImGui::BeginChild("##files", ImVec2(0.0f, -footer), true);
  std::string navigate;
  if (ImGui::Selectable("..", false, ImGuiSelectableFlags_AllowDoubleClick) &&
      ImGui::IsMouseDoubleClicked(0)) {
    navigate = parent_folder(listing_.folder);
  }
  for (const FileEntry& entry : listing_.entries) {
    const std::string label = entry.folder ? entry.name + "/" : entry.name;
    const bool selected = entry.name == name_;
    if (ImGui::Selectable(label.c_str(), selected, ImGuiSelectableFlags_AllowDoubleClick)) {
      copy_name(name_, entry.name);
      error_.clear();
      if (ImGui::IsMouseDoubleClicked(0)) {
        if (entry.folder && config_.mode != FileDialogMode::add_inputs) {
          navigate = join_path(listing_.folder, entry.name);
        } else {
          confirm = true;
        }
      }
    }
    if (!entry.folder) {
      ImGui::SameLine(ImGui::GetWindowContentRegionMax().x - 90.0f);
      ImGui::TextDisabled("%s", format_size(entry.size).c_str());
    }
  }
  if (listing_.entries.empty() && listing_.error.empty()) ImGui::TextDisabled("(nothing here)");
  ImGui::EndChild();
  if (!navigate.empty()) {
    go_to(navigate);
    if (config_.mode != FileDialogMode::save) name_[0] = '\0';
  }
  return confirm;
}

bool FileDialog::draw_name_field() {
  ImGui::SetNextItemWidth(-1.0f);
  const bool entered = ImGui::InputTextWithHint(
      "##name",
      config_.mode == FileDialogMode::add_inputs ? "file or folder name (empty: this folder)"
                                                 : "file name",
      name_, sizeof name_, ImGuiInputTextFlags_EnterReturnsTrue);
  note_item("file.name");
  return entered;
}

void FileDialog::draw_notes() const {
  std::string filter = "Shows folders and ";
  for (size_t k = 0; k < config_.extensions.size(); ++k) {
    filter += (k > 0 ? ", " : "") + config_.extensions[k];
  }
  filter += config_.extensions.empty() ? "all files" : " files";
  ImGui::TextDisabled("%s", filter.c_str());
  const std::string& message = !error_.empty() ? error_ : listing_.error;
  if (!message.empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, kErrorColour);
    ImGui::TextWrapped("%s", message.c_str());
    ImGui::PopStyleColor();
  }
}

std::optional<std::string> FileDialog::follow_choice() {
  const FileChoice choice = choose_path(config_.mode, listing_.folder, name_, config_.extensions,
                                        config_.default_extension);
  switch (choice.kind) {
    case FileChoice::Kind::navigate:
      go_to(choice.path);
      name_[0] = '\0';
      error_.clear();
      break;
    case FileChoice::Kind::accept:
      return choice.path;
    case FileChoice::Kind::reject:
      error_ = choice.error;
      break;
  }
  return std::nullopt;
}

}  // namespace ks::ui
