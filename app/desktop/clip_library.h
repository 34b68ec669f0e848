#pragma once
// The clips the desktop program has loaded, in the order they came, and the files that failed.

#include <string>
#include <vector>

#include "core/motion/clip_loader.h"
#include "ui/library_panel.h"

namespace ks::desktop {

/// Loaded clips and load failures; clips are never removed, so indices stay valid.
class ClipLibrary {
 public:
  /// Loads every BVH file found in `inputs` (files or folders). Files that fail, and inputs
  /// that do not exist, are recorded with their error. Returns the index of the first clip
  /// added, or -1 when none was.
  int add(const std::vector<std::string>& inputs);
  /// Loads failed file `failed_index` again with `options` (e.g. joint map overrides from the
  /// fix-it editor). On success it leaves the failed list and joins the clips, and its clip index
  /// is returned; otherwise its message is replaced by the new error and -1 is returned.
  int retry(size_t failed_index, const LoadOptions& options);

  /// The loaded clips.
  const std::vector<LoadedClip>& clips() const { return clips_; }
  /// The file each clip was read from (same order as clips()).
  const std::vector<std::string>& paths() const { return paths_; }
  /// The files that could not be loaded.
  const std::vector<ui::FailedFile>& failed() const { return failed_; }

 private:
  void load(const std::string& path);
  Result<LoadedClip> try_load(const std::string& path, const LoadOptions& options);

  std::vector<LoadedClip> clips_;
  std::vector<std::string> paths_;
  std::vector<ui::FailedFile> failed_;
};

}  // namespace ks::desktop
