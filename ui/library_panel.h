#pragma once
// The library panel: the clips that are loaded, with their facts, and the files that could not
// be opened, each with the reason.

#include <cstdint>
#include <span>
#include <string>

#include "core/motion/clip_loader.h"
#include "ui/panel_layout.h"

namespace ks::ui {

/// A file that could not be loaded.
struct FailedFile {
  /// The path as the user gave it (or as found in a folder).
  std::string path;
  /// Why it failed, as one line that names the file (and line) where it is known.
  std::string message;
};

/// What the library panel lists.
struct LibraryListing {
  /// The loaded clips, in library order.
  std::span<const LoadedClip> clips;
  /// The files that failed to load.
  std::span<const FailedFile> failed;
  /// Index of the clip in the viewport, or -1.
  int current = -1;
  /// Style label of each clip under the evaluation's label rule ("" for none), parallel to
  /// `clips`; empty when no rule is set (the column is then not shown).
  std::span<const std::string> labels = {};
  /// Per failed file: 1 when its joints could not be matched and the fix-it editor can help
  /// (ui/joint_map_fixit.h, joint_map_fixable), parallel to `failed`; may be empty.
  std::span<const uint8_t> fixable = {};
};

/// What the user asked for in the library panel this frame.
struct LibraryAction {
  /// Index of the clip picked to play, or -1.
  int picked = -1;
  /// Index (into LibraryListing::failed) of the file whose joints the user wants to fix, or -1.
  int fix_failed = -1;
  /// The empty library's "Add clips..." was pressed: open the file dialog for clips.
  bool add_clips = false;
  /// The empty library's button for the demo clips was pressed.
  bool add_demo = false;
};

/// Draws the library panel at `rect` (see place_next_panel). Returns what the user asked for.
LibraryAction draw_library_panel_actions(const LibraryListing& listing, const Rect& rect,
                                         bool relayout);

}  // namespace ks::ui
