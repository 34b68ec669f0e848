#pragma once
// What the style-reading policies of the desktop program read besides the graph: the library's
// style guide (every clip's window style vectors and canonical joints, on the analysis's frozen
// statistics) and, for `example` (and `global` when one is picked), a library clip the dance
// follows as its example. Built once per analysis, off the UI thread; an example is picked on
// the UI thread (it copies one clip's joints and scores its windows: milliseconds).

#include <span>
#include <string>
#include <vector>

#include "core/base/result.h"
#include "core/io/analysis_cache.h"
#include "core/motion/canonical_motion.h"
#include "core/motion/clip_loader.h"
#include "core/synthesis/policy.h"
#include "core/synthesis/style_guide.h"

namespace ks::desktop {

/// Canonical joints of the loaded clips in the analysis's order, matched as
/// clips_in_analysis_order matches them (mirrored copies mirrored). Fails naming the clip.
Result<std::vector<CanonicalMotion>> canonical_in_analysis_order(
    const CachedAnalysis& analysis, std::span<const LoadedClip> clips,
    std::span<const std::string> paths);

/// The style guide of one analysed library and the example picked in it. Not copied or moved:
/// the guides point into the joints it keeps.
class ComposerGuide {
 public:
  ComposerGuide() = default;
  ComposerGuide(const ComposerGuide&) = delete;
  ComposerGuide& operator=(const ComposerGuide&) = delete;

  /// Builds the library's guide from `analysis` and its clips' joints (analysis order); on
  /// failure (an analysis without the style stage) the policies that read it cannot run and
  /// error() says why. The example is cleared.
  void set_library(const CachedAnalysis& analysis, std::vector<CanonicalMotion> canonical);
  /// Forgets the library.
  void clear();
  /// True when the library's guide exists.
  bool ready() const { return ready_; }
  /// Why there is no guide, or empty.
  const std::string& error() const { return error_; }

  /// Makes library clip `clip` the example (−1: none). Fails, keeping the example as it was, on
  /// a clip out of range or one too short for a style window.
  Status set_example(int clip);
  /// The example clip, or −1.
  int example() const { return example_; }
  /// The library clips' canonical joints (analysis order; empty before set_library).
  std::span<const CanonicalMotion> canonical() const { return canonical_; }

  /// Why `kind` cannot run with this guide (no guide; `example` without an example clip), or
  /// empty when it can.
  std::string problem(PolicyKind kind) const;
  /// `options` with the guide its policy reads, unless it brings its own: the library's for
  /// compose, the example's for example and for global once an example is picked.
  PolicyOptions guided(PolicyOptions options) const;

 private:
  const CachedAnalysis* analysis_ = nullptr;
  std::vector<CanonicalMotion> canonical_;
  StyleGuide library_guide_;
  StyleGuide example_guide_;
  bool ready_ = false;
  std::string error_ = "no analysis";
  int example_ = -1;
};

}  // namespace ks::desktop
