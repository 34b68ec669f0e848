#pragma once
// An example clip (the dance a guided policy follows, or the by-example evaluation's reference)
// read the way an analysed library's recipe read its clips: the same units, up axis and joint
// map corrections, at 30 fps, so its style windows compare with the library's.

#include <string>

#include "core/base/result.h"
#include "core/io/analysis_cache.h"
#include "core/motion/canonical_motion.h"

namespace ks {

/// Which example to read.
struct ExampleOptions {
  /// Path of the example BVH file.
  std::string path;
};

/// Reads the example at options.path with the recipe's load options at 30 fps and returns its
/// canonical joints. The reader's warnings are dropped; its errors name the file.
Result<CanonicalMotion> load_example(const AnalysisRecipe& recipe, const ExampleOptions& options);

}  // namespace ks
