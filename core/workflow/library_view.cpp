#include "core/workflow/library_view.h"

#include <map>
#include <string>

namespace ks {

LibraryView library_view(const AnalysedLibrary& library) {
  return {library.path, &library.analysis, library.canonical};
}

Result<StyleGuide> make_library_guide(const LibraryView& library, const CanonicalMotion* example,
                                      const std::string& example_name) {
  const std::string& named = example != nullptr ? example_name : library.name;
  if (library.analysis == nullptr) return Error{named + ": style guide: no analysis"};
  const CachedAnalysis& a = *library.analysis;
  if (library.canonical.size() != a.clips.size()) {
    return Error{named + ": style guide: " + library.name + " was opened without its motions"};
  }
  Result<StyleGuide> guide =
      make_style_guide(library.canonical, a.style_stats, a.distance_min, a.distance_max, example);
  if (!guide) return Error{named + ": " + guide.error().message};
  // A mirrored copy is read from its original's file: one take per path.
  std::map<std::string, int32_t> take_of;
  for (const LibraryClip& c : a.clips) {
    const auto it = take_of.emplace(c.path, static_cast<int32_t>(take_of.size())).first;
    guide->takes.push_back(it->second);
  }
  return guide;
}

}  // namespace ks
