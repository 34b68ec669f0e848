#include "core/analysis/library_analysis.h"

#include <chrono>
#include <exception>
#include <optional>

#include "core/motion/mirror.h"

namespace ks {

namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

constexpr int kWindow = 35;

}  // namespace

int64_t LibraryAnalysis::frame_count() const {
  int64_t n = 0;
  for (const LibraryClip& c : clips) n += c.frames;
  return n;
}

namespace {

// Load: one slot per file, filled in parallel, merged in file order; clips without a window
// become warnings.
Status load_library(const std::vector<std::string>& inputs, const LibraryAnalysisOptions& options,
                    ThreadPool& pool, LibraryAnalysis& out, std::vector<JointMap>& maps) {
  std::vector<std::string> paths = find_bvh_files(inputs, out.warnings);
  LoadOptions load = options.load;
  load.fps = 30.0;
  std::vector<std::optional<Result<LoadedClip>>> loaded(paths.size());
  std::vector<CanonicalMotion> canonical(paths.size());
  const bool finished = pool.parallel_for(
      static_cast<int64_t>(paths.size()),
      [&](int64_t i, int) {
        // One file must never stop the others: even an exception becomes that file's error.
        try {
          loaded[i] = load_clip(paths[i], load);
          if (loaded[i]->ok())
            canonical[i] = canonical_motion((*loaded[i])->clip, (*loaded[i])->map);
        } catch (const std::exception& e) {
          loaded[i] = Result<LoadedClip>(Error{paths[i] + ": " + e.what()});
        }
      },
      options.cancel, options.progress ? &options.progress->load : nullptr);
  if (!finished) return Error{"analysis cancelled"};
  for (size_t i = 0; i < paths.size(); ++i) {
    Result<LoadedClip>& r = *loaded[i];
    if (!r) {
      out.warnings.push_back(r.error().message + " (skipped)");
      continue;
    }
    for (const std::string& w : r->warnings) out.warnings.push_back(w);
    if (r->clip.frame_count < kWindow) {
      out.warnings.push_back(paths[i] + ": " + std::to_string(r->clip.frame_count) +
                             " frames at 30 fps, shorter than one 35-frame window (skipped)");
      continue;
    }
    LibraryClip c;
    c.path = paths[i];
    c.name = r->clip.name;
    c.frames = r->clip.frame_count;
    c.source_fps = r->source_fps;
    c.scale = r->clip.source_scale;
    out.clips.push_back(std::move(c));
    out.motions.push_back(std::move(r->clip));
    out.canonical.push_back(std::move(canonical[i]));
    maps.push_back(r->map);
  }
  return Ok{};
}

// Mirror: a mirrored copy of every clip, in the clips' order after them; a clip that cannot be
// mirrored becomes a warning.
Status add_mirrored_copies(const LibraryAnalysisOptions& options, ThreadPool& pool,
                           const std::vector<JointMap>& maps, LibraryAnalysis& out) {
  const size_t clips = out.clips.size();
  std::vector<std::optional<Result<Clip>>> mirrored(clips);
  std::vector<CanonicalMotion> canonical(clips);
  const bool finished = pool.parallel_for(
      static_cast<int64_t>(clips),
      [&](int64_t i, int) {
        try {
          mirrored[i] = mirror_clip(out.motions[i], maps[i]);
          if (mirrored[i]->ok()) canonical[i] = canonical_motion(**mirrored[i], maps[i]);
        } catch (const std::exception& e) {
          mirrored[i] = Result<Clip>(Error{out.clips[i].path + ": cannot mirror: " + e.what()});
        }
      },
      options.cancel);
  if (!finished) return Error{"analysis cancelled"};
  for (size_t i = 0; i < clips; ++i) {
    Result<Clip>& r = *mirrored[i];
    if (!r) {
      out.warnings.push_back(r.error().message + " (no mirrored copy)");
      continue;
    }
    LibraryClip c = out.clips[i];
    c.name = r->name;
    c.mirror = true;
    out.clips.push_back(std::move(c));
    out.motions.push_back(std::move(*r));
    out.canonical.push_back(std::move(canonical[i]));
  }
  return Ok{};
}

// Posture: the candidates and the distance range.
Status analyze_library_posture(const LibraryAnalysisOptions& options, ThreadPool& pool,
                               LibraryAnalysis& out) {
  const auto posture_start = std::chrono::steady_clock::now();
  PostureOptions posture;
  posture.min_posture = options.min_posture;
  posture.candidates_per_frame = options.candidates_per_frame;
  posture.pool = &pool;
  posture.progress = options.progress ? &options.progress->posture : nullptr;
  posture.cancel = options.cancel;
  Result<PostureAnalysis> p = analyze_posture(out.canonical, posture);
  if (!p) return p.error();
  if (p->cancelled) return Error{"analysis cancelled"};
  out.candidates = std::move(p->candidates);
  out.distance_min = p->distance_min;
  out.distance_max = p->distance_max;
  out.window_pairs = p->window_pairs;
  out.posture_stats = p->stats;
  out.seconds.posture_isa = p->stats.isa;
  out.seconds.posture = seconds_since(posture_start);
  return Ok{};
}

// Style: the four similarities of every candidate.
Status analyze_library_lma(const LibraryAnalysisOptions& options, ThreadPool& pool,
                           LibraryAnalysis& out) {
  const auto lma_start = std::chrono::steady_clock::now();
  if (options.progress) options.progress->lma.start(1);
  StyleLibraryOptions style;
  style.pool = &pool;
  style.cancel = options.cancel;
  Result<LibraryStyle> s = analyze_library_style(out.canonical, style);
  if (!s) return cancel_requested(options.cancel) ? Error{"analysis cancelled"} : s.error();
  Status filled = fill_style_columns(out.candidates, s->vectors, style);
  if (!filled)
    return cancel_requested(options.cancel) ? Error{"analysis cancelled"} : filled.error();
  out.style_stats = s->stats;
  if (options.progress) options.progress->lma.advance();
  out.seconds.lma = seconds_since(lma_start);
  return Ok{};
}

}  // namespace

Result<LibraryAnalysis> analyze_library(const std::vector<std::string>& inputs,
                                        const LibraryAnalysisOptions& options) {
  if (!(options.min_posture >= 0 && options.min_posture <= 1))
    return Error{"the posture floor must be between 0 and 1"};
  const auto start = std::chrono::steady_clock::now();
  ThreadPool& pool = options.pool ? *options.pool : shared_thread_pool();
  LibraryAnalysis out;
  std::vector<JointMap> maps;
  if (Status s = load_library(inputs, options, pool, out, maps); !s) return s.error();
  if (options.mirror && !out.clips.empty()) {
    if (Status s = add_mirrored_copies(options, pool, maps, out); !s) return s.error();
  }
  out.seconds.load = seconds_since(start);
  if (out.clips.empty()) {
    // Say why, file by file: that is what the user has to fix.
    std::string why = "no clip could be analysed (no readable BVH file with a 35-frame window)";
    for (size_t k = 0; k < out.warnings.size() && k < 5; ++k) why += "\n  " + out.warnings[k];
    if (out.warnings.size() > 5)
      why += "\n  ... and " + std::to_string(out.warnings.size() - 5) + " more";
    return Error{why};
  }
  if (Status s = analyze_library_posture(options, pool, out); !s) return s.error();
  if (options.style) {
    if (Status s = analyze_library_lma(options, pool, out); !s) return s.error();
  }
  out.seconds.total = seconds_since(start);
  return out;
}

}  // namespace ks
