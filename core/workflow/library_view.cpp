#include "core/workflow/library_view.h"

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
  return guide;
}

}  // namespace ks
