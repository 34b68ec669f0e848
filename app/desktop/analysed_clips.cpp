#include "app/desktop/analysed_clips.h"

#include "app/desktop/file_paths.h"
#include "core/motion/mirror.h"

namespace ks::desktop {

AnalysedClipFinder::AnalysedClipFinder(std::span<const LoadedClip> clips,
                                       std::span<const std::string> paths)
    : clips_(clips) {
  for (size_t i = 0; i < clips.size() && i < paths.size(); ++i) {
    index_.emplace(same_file_key(paths[i]), i);  // the first load of a file counts
  }
}

Result<LoadedClip> AnalysedClipFinder::find(const LibraryClip& analysed) const {
  const auto it = index_.find(same_file_key(analysed.path));
  if (it == index_.end()) return Error{"the analysed clip " + analysed.path + " is not loaded"};
  const LoadedClip& loaded = clips_[it->second];
  if (loaded.clip.frame_count != analysed.frames) {
    return Error{"the analysed clip " + analysed.path + " has " + std::to_string(analysed.frames) +
                 " frames but was loaded with " + std::to_string(loaded.clip.frame_count) +
                 "; analyse the library again"};
  }
  if (!analysed.mirror) return loaded;
  Result<LoadedClip> mirrored = mirror_loaded_clip(loaded);
  if (!mirrored) return Error{"the analysed mirrored copy of " + mirrored.error().message};
  return mirrored;
}

}  // namespace ks::desktop
