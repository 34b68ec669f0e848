#pragma once
// The loaded clip each entry of an analysis stands for. The desktop program loads every file once
// (ClipLibrary) and finds the analysed clips among them by file; a mirrored copy is the mirror of
// its file's clip, made again from it.

#include <map>
#include <span>
#include <string>

#include "core/analysis/library_analysis.h"
#include "core/base/result.h"
#include "core/motion/clip_loader.h"

namespace ks::desktop {

/// The loaded clips by file (however each file was spelled), to find those an analysis names.
class AnalysedClipFinder {
 public:
  /// Indexes `clips`, read from `paths` (parallel); both must outlive the finder.
  AnalysedClipFinder(std::span<const LoadedClip> clips, std::span<const std::string> paths);
  /// The loaded clip of `analysed`, mirrored when it is a mirrored copy. Fails, naming the file,
  /// when it is not loaded, was loaded with another length than analysed, or cannot be mirrored.
  Result<LoadedClip> find(const LibraryClip& analysed) const;

 private:
  std::span<const LoadedClip> clips_;
  std::map<std::string, size_t> index_;
};

}  // namespace ks::desktop
