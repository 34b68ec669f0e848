#pragma once
// The joint-map fix-it editor: a small window for one file whose joints Kinesphere could not
// match to its 16 body parts. It lists the parts, the joint each one uses now (or "missing"),
// and a picker of the skeleton's joints, likeliest names first. "Apply" hands the picks back
// as overrides; the program reloads the file with them and analyses the library again. The
// logic is in ui/joint_map_fixit.h.

#include <string>

#include "core/motion/joint_map.h"
#include "ui/joint_map_fixit.h"

namespace ks::ui {

/// What the user asked for in the editor this frame.
struct JointMapEditorAction {
  /// "Apply" was pressed: reload `path` with `overrides`.
  bool apply = false;
  /// The window was closed without applying.
  bool closed = false;
  /// The file to reload (valid when apply).
  std::string path;
  /// The overrides to load it with (valid when apply).
  JointMapOverrides overrides;
};

/// Draws the editor for `fix` while `open` is true (a window the user can move; closing it sets
/// `open` to false). Picks edit fix.chosen. Returns what the user asked for.
JointMapEditorAction draw_joint_map_editor(JointMapFix& fix, bool& open);

}  // namespace ks::ui
