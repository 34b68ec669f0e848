#pragma once
// The library panel: the clips that are loaded, with their facts, and the files that could not
// be opened, each with the reason.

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
};

/// Draws the library panel at `rect` (see place_next_panel). Returns the index of the clip the
/// user picked to play, or -1 when nothing was picked this frame.
int draw_library_panel(const LibraryListing& listing, const Rect& rect, bool relayout);

}  // namespace ks::ui
