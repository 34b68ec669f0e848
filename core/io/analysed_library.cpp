#include "core/io/analysed_library.h"

#include <filesystem>
#include <optional>

#include "core/motion/clip_loader.h"

namespace ks {

Result<AnalysedLibrary> open_analysed_library(const std::string& path,
                                              const OpenLibraryOptions& options) {
  Result<CachedAnalysis> cached = load_analysis(path);
  if (!cached) return cached.error();
  if (!is_fresh(*cached)) {
    std::string message = path +
                          ": stale analysis: its BVH files or folders changed since it was made "
                          "(run analyze again)";
    // A relative input is read from the working folder: from another folder it is missing and
    // the cache looks stale although nothing changed.
    for (const std::string& input : cached->recipe.inputs) {
      if (std::filesystem::path(input).is_relative() && !std::filesystem::exists(input)) {
        message += "; its input " + input +
                   " is relative to the folder analyze ran in: run from there, or analyse "
                   "with absolute paths";
        break;
      }
    }
    return Error{message};
  }
  AnalysedLibrary out;
  out.path = path;
  out.analysis = std::move(*cached);
  const std::vector<LibraryClip>& clips = out.analysis.clips;
  for (const LibraryClip& c : clips) out.frame_counts.push_back(c.frames);
  if (!options.load_motions) return out;

  LoadOptions load = recipe_options(out.analysis.recipe).load;
  load.fps = 30.0;
  std::vector<std::optional<Result<LoadedClip>>> loaded(clips.size());
  out.canonical.resize(clips.size());
  ThreadPool& pool = options.pool ? *options.pool : shared_thread_pool();
  pool.parallel_for(static_cast<int64_t>(clips.size()), [&](int64_t i, int) {
    loaded[i] = load_clip(clips[i].path, load);
    if (loaded[i]->ok()) out.canonical[i] = canonical_motion((*loaded[i])->clip, (*loaded[i])->map);
  });
  for (size_t i = 0; i < clips.size(); ++i) {
    Result<LoadedClip>& r = *loaded[i];
    if (!r) return Error{path + ": cannot read its clip: " + r.error().message};
    if (r->clip.frame_count != clips[i].frames)
      return Error{path + ": " + clips[i].path + " now has " + std::to_string(r->clip.frame_count) +
                   " frames, the analysis " + std::to_string(clips[i].frames) +
                   "; re-run the analysis"};
    out.motions.push_back(std::move(r->clip));
  }
  return out;
}

}  // namespace ks
