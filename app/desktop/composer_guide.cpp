#include "app/desktop/composer_guide.h"

#include "app/desktop/analysed_clips.h"
#include "core/workflow/library_view.h"

namespace ks::desktop {

Result<std::vector<CanonicalMotion>> canonical_in_analysis_order(
    const CachedAnalysis& analysis, std::span<const LoadedClip> clips,
    std::span<const std::string> paths) {
  const AnalysedClipFinder finder(clips, paths);
  std::vector<CanonicalMotion> out;
  out.reserve(analysis.clips.size());
  for (const LibraryClip& analysed : analysis.clips) {
    Result<LoadedClip> found = finder.find(analysed);
    if (!found) return found.error();
    out.push_back(canonical_motion(found->clip, found->map));
  }
  return out;
}

void ComposerGuide::clear() {
  analysis_ = nullptr;
  canonical_.clear();
  library_guide_ = StyleGuide{};
  example_guide_ = StyleGuide{};
  ready_ = false;
  error_ = "no analysis";
  example_ = -1;
}

void ComposerGuide::set_library(const CachedAnalysis& analysis,
                                std::vector<CanonicalMotion> canonical) {
  clear();
  analysis_ = &analysis;
  canonical_ = std::move(canonical);
  Result<StyleGuide> made = make_library_guide(LibraryView{"library", analysis_, canonical_});
  if (!made) {
    error_ = made.error().message;
    return;
  }
  library_guide_ = std::move(*made);
  ready_ = true;
  error_.clear();
}

Status ComposerGuide::set_example(int clip) {
  if (clip < 0) {
    example_ = -1;
    example_guide_ = StyleGuide{};
    return Ok{};
  }
  if (!ready_) return Error{"no style guide: " + error_};
  if (static_cast<size_t>(clip) >= canonical_.size()) {
    return Error{"no library clip " + std::to_string(clip)};
  }
  const std::string& name = analysis_->clips[static_cast<size_t>(clip)].name;
  Result<StyleGuide> made = make_library_guide(LibraryView{"library", analysis_, canonical_},
                                               &canonical_[static_cast<size_t>(clip)], name);
  if (!made) return made.error();
  example_guide_ = std::move(*made);
  example_ = clip;
  return Ok{};
}

std::string ComposerGuide::problem(PolicyKind kind) const {
  if (kind == PolicyKind::highest || kind == PolicyKind::random) return "";
  if (!ready_) return "it reads the library's style, which is missing: " + error_;
  if (kind == PolicyKind::example && example_ < 0) return "pick the clip it follows first";
  return "";
}

PolicyOptions ComposerGuide::guided(PolicyOptions options) const {
  if (options.guide != nullptr || !ready_) return options;
  if (options.kind == PolicyKind::compose) options.guide = &library_guide_;
  if (options.kind == PolicyKind::example || options.kind == PolicyKind::global) {
    options.guide = example_ >= 0 ? &example_guide_ : &library_guide_;
  }
  return options;
}

}  // namespace ks::desktop
