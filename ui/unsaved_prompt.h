#pragma once
// The modal that asks, before a step that would drop unsaved changes (a new project, opening
// another one, quitting), whether to save them first: Save, Discard or Cancel (Escape). The
// modal only asks; the program saves, goes on or stays.

#include <string>

namespace ks::ui {

/// What the user picked in the modal.
enum class UnsavedAnswer {
  /// Nothing yet (the modal stays open).
  none,
  /// Save the project, then go on.
  save,
  /// Go on without saving (the autosave written just before keeps the changes).
  discard,
  /// Stay: nothing happens.
  cancel,
};

/// Draws the modal before `step` (e.g. "starting a new project"), opening it in the first
/// frame. Returns the user's pick in the frame a button (or Escape) is pressed; the modal closes
/// then.
UnsavedAnswer draw_unsaved_prompt(const std::string& step);

}  // namespace ks::ui
