#pragma once
// What the workflows read of an analysed library, however the front end holds it: the command
// line opens a .ksa (core/io/analysed_library.h), the desktop program keeps its analysis and the
// clips it loaded. Borrowed, never owned.

#include <span>
#include <string>

#include "core/base/result.h"
#include "core/io/analysed_library.h"
#include "core/io/analysis_cache.h"
#include "core/motion/canonical_motion.h"
#include "core/synthesis/style_guide.h"

namespace ks {

/// An analysed library as the workflows read it.
struct LibraryView {
  /// The library's name in messages ("lib.ksa: ...").
  std::string name;
  /// The analysis: clips, candidate table, frozen style statistics, recipe.
  const CachedAnalysis* analysis = nullptr;
  /// Canonical joints of every clip in analysis order (empty when the motions were not read).
  std::span<const CanonicalMotion> canonical;
};

/// A view of an opened library, named by its path.
LibraryView library_view(const AnalysedLibrary& library);

/// The style guide of the library and, when `example` is given, of that example (copied). The
/// guide borrows the library's canonical joints. Errors start with the example's name when an
/// example is given, else with the library's.
Result<StyleGuide> make_library_guide(const LibraryView& library,
                                      const CanonicalMotion* example = nullptr,
                                      const std::string& example_name = "");

}  // namespace ks
