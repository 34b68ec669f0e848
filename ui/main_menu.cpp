#include "ui/main_menu.h"

#include <imgui.h>

#include <filesystem>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "ui/item_probe.h"
#include "ui/widgets.h"

namespace ks::ui {
namespace {

// The GLFW backend of ImGui 1.86 files keys under their GLFW codes.
bool pressed(int glfw_key) {
  return ImGui::IsKeyPressed(glfw_key, false);
}

}  // namespace

float main_menu_height() {
  return ImGui::GetFrameHeight();
}

MainMenuRequest draw_main_menu(const MainMenuView& view) {
  MainMenuRequest r;
  const ImGuiIO& io = ImGui::GetIO();
  if (io.KeyCtrl && !io.WantTextInput && !ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId)) {
    if (pressed(GLFW_KEY_S)) (io.KeyShift ? r.save_as : r.save) = true;
    if (pressed(GLFW_KEY_O) && !io.KeyShift) r.open = true;
    if (pressed(GLFW_KEY_N) && !io.KeyShift && !view.busy) r.new_project = true;
    if (pressed(GLFW_KEY_Q) && !io.KeyShift) r.quit = true;
  }
  if (!ImGui::BeginMainMenuBar()) return r;
  const ImVec2 file_at = ImGui::GetCursorScreenPos();
  note_point("menu.File", file_at.x + ImGui::CalcTextSize("File").x * 0.5f,
             file_at.y + ImGui::GetFrameHeight() * 0.5f);
  if (ImGui::BeginMenu("File")) {
    if (ImGui::MenuItem("New project", "Ctrl+N", false, !view.busy)) r.new_project = true;
    note_item("menu.New project");
    if (ImGui::MenuItem("Open project...", "Ctrl+O", false, !view.busy)) r.open = true;
    if (ImGui::BeginMenu("Recent projects", !view.recent.empty() && !view.busy)) {
      for (const std::string& path : view.recent) {
        const std::string name = std::filesystem::path(path).filename().string();
        if (ImGui::MenuItem(name.c_str())) r.open_recent = path;
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", path.c_str());
      }
      ImGui::EndMenu();
    }
    ImGui::Separator();
    if (ImGui::MenuItem("Save", "Ctrl+S")) r.save = true;
    note_item("menu.Save");
    if (ImGui::MenuItem("Save As...", "Ctrl+Shift+S")) r.save_as = true;
    ImGui::Separator();
    if (ImGui::MenuItem("Add clips...", nullptr, false, !view.busy)) r.add_clips = true;
    ImGui::Separator();
    if (ImGui::MenuItem("Export glTF...", nullptr, false, view.can_export)) r.export_gltf = true;
    if (ImGui::MenuItem("Export BVH...", nullptr, false, view.can_export)) r.export_bvh = true;
    note_item("menu.Export BVH...");
    ImGui::Separator();
    if (ImGui::MenuItem("Quit", "Ctrl+Q")) r.quit = true;
    note_item("menu.Quit");
    ImGui::EndMenu();
  }
  const ImVec2 view_at = ImGui::GetCursorScreenPos();
  note_point("menu.View", view_at.x + ImGui::CalcTextSize("View").x * 0.5f,
             view_at.y + ImGui::GetFrameHeight() * 0.5f);
  if (ImGui::BeginMenu("View")) {
    if (ImGui::MenuItem("Frame the dancer")) r.frame_dancer = true;
    note_item("menu.Frame the dancer");
    hover_tip("Aim the camera at the dancer and fit the whole figure in the view.");
    if (ImGui::MenuItem("Reset camera")) r.reset_camera = true;
    note_item("menu.Reset camera");
    hover_tip("Back to the camera the program starts with, then frame the dancer.");
    static const char* const kPresets[3] = {"Front view", "Side view", "Top view"};
    for (int k = 0; k < 3; ++k) {
      if (ImGui::MenuItem(kPresets[k])) r.camera_preset = k;
      note_item(k == 0 ? "menu.Front view" : k == 1 ? "menu.Side view" : "menu.Top view");
    }
    hover_tip("Look at the dancer from the front, the side or above, at the same distance.");
    if (ImGui::MenuItem("Follow the dancer", nullptr, view.following)) r.toggle_follow = true;
    note_item("menu.Follow the dancer");
    hover_tip("The camera travels with the dancer across the floor (off: it stays put).");
    if (ImGui::MenuItem("Mirror the view", nullptr, view.mirrored)) r.toggle_mirror = true;
    note_item("menu.Mirror the view");
    hover_tip("Show the view left to right as in a rehearsal-room mirror.");
    ImGui::Separator();
    if (ImGui::MenuItem("Reset layout")) r.reset_layout = true;
    note_item("menu.Reset layout");
    hover_tip("Put every panel back in its default place and size for this window.");
    ImGui::EndMenu();
  }
  r.compare = draw_compare_menu(view.compare);
  if (view.status != nullptr && !view.status->empty()) {
    ImGui::Separator();
    if (view.status_failed) ImGui::PushStyleColor(ImGuiCol_Text, kErrorColour);
    ImGui::TextUnformatted(view.status->c_str());
    if (view.status_failed) ImGui::PopStyleColor();
  }
  ImGui::EndMainMenuBar();
  return r;
}

}  // namespace ks::ui
