#pragma once
// A small modal file dialog in Dear ImGui: the folder's listing with ".." to go up, a name field,
// a filter by extension, and errors shown in the dialog. The logic (listing, sorting, filtering,
// joining) is in ui/file_listing, which tests use without a window.

#include <optional>
#include <string>
#include <vector>

#include "ui/file_listing.h"

namespace ks::ui {

/// What a dialog is opened for.
struct FileDialogConfig {
  /// Title of the dialog (also its ImGui id, so one title per purpose).
  std::string title = "Open";
  /// Open a file, save one, or pick files and folders to add.
  FileDialogMode mode = FileDialogMode::open;
  /// Files shown (with their dots, e.g. ".json"); folders are always shown. Empty: every file.
  std::vector<std::string> extensions;
  /// Added to a saved file's name when it has none of `extensions` (e.g. ".json").
  std::string default_extension;
  /// Folder shown first; empty means the current folder.
  std::string folder;
  /// Name filled in first.
  std::string name;
  /// Label of the confirming button ("Open", "Save", "Add").
  std::string confirm = "Open";
};

/// One modal file dialog; open() it, then draw() it every frame.
class FileDialog {
 public:
  /// Shows the dialog from the next draw() on.
  void open(FileDialogConfig config);
  /// True while the dialog is shown.
  bool is_open() const { return open_; }
  /// What the dialog was opened with.
  const FileDialogConfig& config() const { return config_; }
  /// Draws the dialog when it is open. Returns the chosen path in the frame the user confirms
  /// (the dialog then closes); nothing otherwise, and nothing when cancelled.
  std::optional<std::string> draw();

 private:
  void go_to(const std::string& folder);
  // The sections of draw(), top to bottom; the bool ones return true when the user confirmed.
  bool draw_listing();
  bool draw_name_field();
  void draw_notes() const;
  // Acts on a confirmed name: goes into a folder, returns the chosen path, or keeps the error.
  std::optional<std::string> follow_choice();

  FileDialogConfig config_;
  FolderListing listing_;
  char name_[1024] = {};
  std::string error_;
  bool open_ = false;
  bool opening_ = false;  // OpenPopup is called in the next draw()
};

}  // namespace ks::ui
