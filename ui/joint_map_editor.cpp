#include "ui/joint_map_editor.h"
#include "ui/widgets.h"

#include <algorithm>
#include <filesystem>
#include <vector>

#include <imgui.h>

namespace ks::ui {
namespace {

const ImVec4 kChangedColour(0.55f, 0.85f, 1.0f, 1.0f);

// Plain words for each role, for the tooltip.
const char* role_hint(Role role) {
  switch (role) {
    case Role::pelvis:
      return "the hips, where the legs meet the body";
    case Role::chest:
      return "the upper back, below the neck";
    case Role::neck:
      return "the base of the neck";
    case Role::head:
      return "the head";
    case Role::l_shoulder:
      return "the left upper arm, at the shoulder";
    case Role::r_shoulder:
      return "the right upper arm, at the shoulder";
    case Role::l_elbow:
      return "the left elbow";
    case Role::r_elbow:
      return "the right elbow";
    case Role::l_hand:
      return "the left wrist or hand";
    case Role::r_hand:
      return "the right wrist or hand";
    case Role::l_hip:
      return "the left thigh, at the hip";
    case Role::r_hip:
      return "the right thigh, at the hip";
    case Role::l_knee:
      return "the left knee";
    case Role::r_knee:
      return "the right knee";
    case Role::l_foot:
      return "the left ankle or foot";
    case Role::r_foot:
      return "the right ankle or foot";
  }
  return "";
}

const char* joint_label(const JointMapFix& fix, int joint) {
  if (joint < 0 || joint >= static_cast<int>(fix.skeleton.joints.size())) return "missing";
  return fix.skeleton.joints[static_cast<size_t>(joint)].name.c_str();
}

// One body part: its name (coloured when missing, doubled or changed) and its joint picker.
void role_row(JointMapFix& fix, int r, const std::vector<Role>& duplicates) {
  const Role role = static_cast<Role>(r);
  int& chosen = fix.chosen[static_cast<size_t>(r)];
  const bool is_missing = chosen < 0;
  const bool is_duplicate =
      std::find(duplicates.begin(), duplicates.end(), role) != duplicates.end();
  ImGui::TableNextRow();
  ImGui::TableNextColumn();
  if (is_missing || is_duplicate) {
    ImGui::TextColored(kErrorColour, "%s", role_name(role));
  } else if (chosen != fix.guessed.joint[static_cast<size_t>(r)]) {
    ImGui::TextColored(kChangedColour, "%s", role_name(role));
  } else {
    ImGui::TextUnformatted(role_name(role));
  }
  if (ImGui::IsItemHovered()) {
    ImGui::SetTooltip("%s%s", role_hint(role),
                      is_duplicate ? "\nThis joint is already used by another part." : "");
  }
  ImGui::TableNextColumn();
  ImGui::PushID(r);
  ImGui::SetNextItemWidth(-1.0f);
  if (ImGui::BeginCombo("##joint", joint_label(fix, chosen))) {
    if (ImGui::Selectable("missing", chosen < 0)) chosen = -1;
    for (int j : candidate_joints(fix.skeleton, role)) {
      if (ImGui::Selectable(joint_label(fix, j), j == chosen)) chosen = j;
      if (j == chosen) ImGui::SetItemDefaultFocus();
    }
    ImGui::EndCombo();
  }
  ImGui::PopID();
}

// The table of body parts; it scrolls, so the status line and the buttons below it always show.
void roles_table(JointMapFix& fix, const std::vector<Role>& duplicates) {
  const ImGuiTableFlags flags = ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV |
                                ImGuiTableFlags_SizingFixedFit | ImGuiTableFlags_ScrollY;
  const float footer = ImGui::GetTextLineHeightWithSpacing() + ImGui::GetFrameHeightWithSpacing();
  if (!ImGui::BeginTable("roles", 2, flags, ImVec2(0.0f, -footer))) return;
  ImGui::TableSetupScrollFreeze(0, 1);
  ImGui::TableSetupColumn("Body part");
  ImGui::TableSetupColumn("Joint", ImGuiTableColumnFlags_WidthStretch);
  ImGui::TableHeadersRow();
  for (int r = 0; r < kRoleCount; ++r) role_row(fix, r, duplicates);
  ImGui::EndTable();
}

// What still stops Apply: missing parts, or a joint picked twice.
void status_line(const std::vector<Role>& missing, const std::vector<Role>& duplicates) {
  if (!missing.empty()) {
    ImGui::TextColored(kErrorColour, "%d part%s still missing", static_cast<int>(missing.size()),
                       missing.size() == 1 ? " is" : "s are");
  } else if (!duplicates.empty()) {
    ImGui::TextColored(kErrorColour, "A joint is picked for two parts");
  } else {
    ImGui::TextDisabled("Every part has its joint.");
  }
}

// Apply (once every part has its own joint) and Cancel; either one closes the window.
void editor_buttons(const JointMapFix& fix, JointMapEditorAction& action, bool& still_open) {
  const bool ready = joint_map_fix_ready(fix);
  ImGui::BeginDisabled(!ready);
  if (ImGui::Button("Apply")) {
    action.apply = true;
    action.path = fix.path;
    action.overrides = joint_map_fix_overrides(fix);
    still_open = false;
  }
  ImGui::EndDisabled();
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) {
    ImGui::SetTooltip(ready ? "Load the file again with these joints and add it to the library."
                            : "Pick a different joint for every part first.");
  }
  ImGui::SameLine();
  if (ImGui::Button("Cancel")) still_open = false;
}

}  // namespace

JointMapEditorAction draw_joint_map_editor(JointMapFix& fix, bool& open) {
  JointMapEditorAction action;
  if (!open) return action;
  const std::string name = std::filesystem::path(fix.path).filename().string();
  const std::string title = "Fix joints: " + name + "###joint_map_editor";
  ImGui::SetNextWindowSize(ImVec2(ImGui::GetFontSize() * 30.0f, ImGui::GetFontSize() * 32.0f),
                           ImGuiCond_Appearing);
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos(ImVec2(0.5f * display.x, 0.5f * display.y), ImGuiCond_Appearing,
                          ImVec2(0.5f, 0.5f));
  bool still_open = true;
  if (ImGui::Begin(title.c_str(), &still_open)) {
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextUnformatted(
        "Kinesphere follows 16 body parts of every dancer. Pick the joint of this skeleton that "
        "is each part; the likeliest names come first.");
    ImGui::PopTextWrapPos();
    const std::vector<Role> missing = missing_roles(fix.chosen);
    const std::vector<Role> duplicates = duplicate_roles(fix.chosen);
    roles_table(fix, duplicates);
    status_line(missing, duplicates);
    editor_buttons(fix, action, still_open);
  }
  ImGui::End();
  if (!still_open) {
    open = false;
    if (!action.apply) action.closed = true;
  }
  return action;
}

}  // namespace ks::ui
