#pragma once
// The main menu bar along the top of the window: File (new, open, save, save as, recent
// projects, add clips, export glTF and BVH, quit) and, at the right, the last message of a save
// or an export. The menu only asks; the program does the work.

#include <span>
#include <string>

#include "ui/compare_menu.h"

namespace ks::ui {

/// What the menu shows this frame.
struct MainMenuView {
  /// Recent projects, newest first.
  std::span<const std::string> recent;
  /// True when there is a dance to export.
  bool can_export = false;
  /// True while the library cannot change (a dance is being prepared from it).
  bool busy = false;
  /// The last message for the user (a save, an export), or empty.
  const std::string* status = nullptr;
  /// True when `status` reports a failure (drawn in red).
  bool status_failed = false;
  /// True while the camera follows the dancer.
  bool following = true;
  /// True while the view is mirrored.
  bool mirrored = false;
  /// What the Compare menu shows.
  CompareMenuView compare;
};

/// What the user asked for this frame.
struct MainMenuRequest {
  /// File > New project (or Ctrl+N).
  bool new_project = false;
  /// File > Open project... (or Ctrl+O).
  bool open = false;
  /// File > Save (or Ctrl+S).
  bool save = false;
  /// File > Save As... (or Ctrl+Shift+S).
  bool save_as = false;
  /// File > Recent projects > one of them: its path, else empty.
  std::string open_recent;
  /// File > Add clips...
  bool add_clips = false;
  /// File > Export glTF...
  bool export_gltf = false;
  /// File > Export BVH...
  bool export_bvh = false;
  /// File > Quit (or Ctrl+Q).
  bool quit = false;
  /// View > Frame the dancer: aim the camera at the figure and fit it in the viewport.
  bool frame_dancer = false;
  /// View > Reset camera: the camera the program starts with.
  bool reset_camera = false;
  /// View > Front, Side or Top view: the camera looks from there (0, 1, 2), or −1.
  int camera_preset = -1;
  /// View > Follow the dancer was toggled.
  bool toggle_follow = false;
  /// View > Mirror the view was toggled.
  bool toggle_mirror = false;
  /// View > Reset layout: every panel back to its default place and size.
  bool reset_layout = false;
  /// What the Compare menu asked.
  CompareMenuRequest compare;
};

/// Draws the menu bar and reads its shortcuts (while no text field has the keyboard).
MainMenuRequest draw_main_menu(const MainMenuView& view);

/// Height of the menu bar in window coordinates for the current font and style (valid between
/// ImGui::NewFrame and ImGui::Render).
float main_menu_height();

}  // namespace ks::ui
