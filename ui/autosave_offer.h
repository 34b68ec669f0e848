#pragma once
// The modal that asks, when a project being opened has an autosave newer than its file, which
// of the two to open. The modal only asks; the program opens what was picked.

#include <string>

namespace ks::ui {

/// What the user picked in the modal.
enum class AutosaveAnswer {
  /// Nothing yet (the modal stays open).
  none,
  /// Open the autosave, with the changes made after the last save.
  restore,
  /// Open the project file as it was saved.
  open_saved,
};

/// Draws the modal about `project` (opening it in the first frame). Returns the user's pick in
/// the frame a button is pressed; the modal closes then.
AutosaveAnswer draw_autosave_offer(const std::string& project);

}  // namespace ks::ui
