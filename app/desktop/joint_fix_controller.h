#pragma once
// Joint fixing in the desktop program, without any drawing: which failed files the joint
// editor can fix, the editor of the one being fixed, the joints the user picked for each fixed
// file (kept in the project, with its joint map for every clip), and the one joint map the
// analysis can take from those picks.

#include <cstdint>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/base/result.h"
#include "core/motion/clip_loader.h"
#include "core/motion/joint_map.h"
#include "ui/joint_map_fixit.h"
#include "ui/library_panel.h"

namespace ks::desktop {

class ClipLibrary;

/// How applying the picked joints of a file went.
struct JointFixOutcome {
  /// Library index of the clip the file became, or -1 when it still failed.
  int added = -1;
  /// Why the file failed again, or why the analysis leaves it out; empty when all went well.
  std::string problem;
};

/// The joint editor of a failed file and the joints picked for each fixed file.
class JointFixController {
 public:
  /// Reads which of the library's failed files (those not seen yet) the editor can fix; each
  /// file is read once, with core's BVH reader.
  void refresh(std::span<const ui::FailedFile> failed);
  /// Per failed file: 1 when the editor can fix it (parallel to the library's failed list).
  std::span<const uint8_t> fixable() const { return fixable_; }

  /// Opens the editor on `path` (its skeleton read again, with the joints picked for it before,
  /// if any). Fails with the reader's message.
  Status open(const std::string& path);
  /// The file being fixed, or nullptr when the editor is closed.
  ui::JointMapFix* editing() { return fix_ ? &*fix_ : nullptr; }
  /// Whether the editor window is open; the editor clears it when the user closes it.
  bool& window_open() { return open_; }
  /// Forgets the file being fixed once the user closed the editor.
  void close_if_done();

  /// Keeps `overrides` as the picks of `path` and loads the failed file again with them; it
  /// joins `library` when it loads. `problem` says why it did not, or that the analysis cannot
  /// take the picks (they are not in every clip).
  JointFixOutcome apply(const std::string& path, const JointMapOverrides& overrides,
                        ClipLibrary& library);

  /// The picked joints of every fixed file, over the project's map for every clip, as one map
  /// for the analysis (which reads every file with the same overrides): only when they agree
  /// and every clip in `clips` has the joints they name, since a clip without one of them would
  /// fail to map. Otherwise none.
  JointMapOverrides analysis_overrides(std::span<const LoadedClip> clips) const;
  /// The joints picked for each fixed file.
  const std::map<std::string, JointMapOverrides>& fixes() const { return fixes_; }
  /// The joints a project names for every clip (its "joint_map").
  const JointMapOverrides& every_clip() const { return every_clip_; }

  /// Starts over with a project's joints: `every_clip` for all files and `fixes` per file (the
  /// editor closes).
  void restore(JointMapOverrides every_clip, std::map<std::string, JointMapOverrides> fixes);
  /// Loads again, with its picks, each failed file of `library` that has picks (or, when the
  /// project names joints for every clip, each failed file); returns the clip indices added.
  std::vector<int> retry_fixed(ClipLibrary& library);

 private:
  std::vector<uint8_t> fixable_;  // per library failed file: the editor can fix it
  std::optional<ui::JointMapFix> fix_;
  bool open_ = false;
  std::map<std::string, JointMapOverrides> fixes_;
  JointMapOverrides every_clip_;
};

}  // namespace ks::desktop
