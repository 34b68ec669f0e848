#include "core/io/analysed_library.h"

#include <map>
#include <optional>

#include "core/motion/clip_loader.h"
#include "core/motion/mirror.h"

namespace ks {

namespace {

// The entry each mirrored copy is made from: the unmirrored entry of the same file, else -1.
std::vector<int64_t> mirror_sources(const std::vector<LibraryClip>& clips) {
  std::map<std::string, int64_t> plain;
  for (size_t i = 0; i < clips.size(); ++i)
    if (!clips[i].mirror) plain.emplace(clips[i].path, static_cast<int64_t>(i));
  std::vector<int64_t> out(clips.size(), -1);
  for (size_t i = 0; i < clips.size(); ++i) {
    const auto it = plain.find(clips[i].path);
    if (clips[i].mirror && it != plain.end()) out[i] = it->second;
  }
  return out;
}

}  // namespace

Result<AnalysedLibrary> open_analysed_library(const std::string& path,
                                              const OpenLibraryOptions& options) {
  Result<CachedAnalysis> cached = load_analysis(path);
  if (!cached) return cached.error();
  if (!is_fresh(*cached)) return stale_analysis_error(path, cached->recipe);
  AnalysedLibrary out;
  out.path = path;
  out.analysis = std::move(*cached);
  const std::vector<LibraryClip>& clips = out.analysis.clips;
  for (const LibraryClip& c : clips) out.frame_counts.push_back(c.frames);
  if (!options.load_motions) return out;

  LoadOptions load = recipe_options(out.analysis.recipe).load;
  load.fps = 30.0;
  // Each file is read once: a mirrored copy is made from its file's own entry when it has one.
  const std::vector<int64_t> source = mirror_sources(clips);
  std::vector<std::optional<Result<LoadedClip>>> loaded(clips.size());
  out.canonical.resize(clips.size());
  out.maps.resize(clips.size());
  ThreadPool& pool = options.pool ? *options.pool : shared_thread_pool();
  pool.parallel_for(static_cast<int64_t>(clips.size()), [&](int64_t i, int) {
    if (!clips[i].mirror || source[i] < 0) loaded[i] = load_clip(clips[i].path, load);
  });
  pool.parallel_for(static_cast<int64_t>(clips.size()), [&](int64_t i, int) {
    if (clips[i].mirror) {
      const Result<LoadedClip>& from = *loaded[source[i] >= 0 ? source[i] : i];
      loaded[i] = from ? mirror_loaded_clip(*from) : Result<LoadedClip>(from.error());
    }
    if (loaded[i]->ok()) {
      out.canonical[i] = canonical_motion((*loaded[i])->clip, (*loaded[i])->map);
      out.maps[i] = (*loaded[i])->map;
    }
  });
  for (size_t i = 0; i < clips.size(); ++i) {
    Result<LoadedClip>& r = *loaded[i];
    if (!r)
      return Error{
          path +
          (clips[i].mirror ? ": cannot make its mirrored clip: " : ": cannot read its clip: ") +
          r.error().message};
    if (r->clip.frame_count != clips[i].frames)
      return Error{path + ": " + clips[i].path + " now has " + std::to_string(r->clip.frame_count) +
                   " frames, the analysis " + std::to_string(clips[i].frames) +
                   "; re-run the analysis"};
    out.motions.push_back(std::move(r->clip));
  }
  return out;
}

}  // namespace ks
