#pragma once
// Composing the dance off the UI thread: what a background run needs (a copy of the walked
// graph, the dance as it was, the policy with its plan) and what it hands back (the new dance,
// its composer terms and the dance baked into one clip). The same rest-of-the-dance step serves
// "regenerate from the playhead" on the UI thread, so both give the same dance.

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "app/desktop/background_run.h"
#include "core/base/result.h"
#include "core/graph/motion_graph.h"
#include "core/motion/clip.h"
#include "core/synthesis/composition.h"
#include "core/synthesis/policy.h"
#include "core/synthesis/transition_blend.h"

namespace ks {
struct CandidateTable;
}

namespace ks::desktop {

/// The composer's terms of each cut of a dance (none for a cut it did not choose).
using CutTermsList = std::vector<std::optional<ComposeCutTerms>>;

/// Keeps `dance` (segment starts `starts`) up to dance frame `frame` and composes the rest anew
/// on `graph`, `transitions` cuts in all (at least one after the playhead); the first new cut
/// comes after `frame`. `terms` holds the dance's cut terms and becomes the new dance's. On
/// error `dance` may be half changed (callers work on a copy).
Status compose_rest(const MotionGraph& graph, const CandidateTable& table,
                    const PolicyOptions& options, int64_t frame, std::span<const int64_t> starts,
                    int transitions, Composition& dance, CutTermsList& terms);

/// One background composition: from the playhead on (`frame` ≥ 0) or a whole new dance.
struct RecomposeRequest {
  /// A copy of the walked graph as the sliders set it when the run was asked for.
  std::shared_ptr<const MotionGraph> graph;
  /// The analysis's candidate table, and the library's clips (analysis order). Both belong to
  /// the composer, which outlives every run (the program waits for runs before replacing it).
  const CandidateTable* table = nullptr;
  std::span<const Clip> clips;
  /// The policy; its guide is the composer's (not changed while a run is alive), its plan is
  /// `plan` (the run's own copy).
  PolicyOptions options;
  std::optional<ComposePlan> plan;
  /// The blend the result is baked with.
  BlendOptions blend;
  /// The dance as it was, its segment starts and its cut terms.
  Composition dance;
  std::vector<int64_t> starts;
  CutTermsList terms;
  /// Dance frame the rest is composed from, or −1 for a new dance.
  int64_t frame = -1;
  /// Cuts of the dance, or its length in seconds for a new dance when given.
  int transitions = 1;
  std::optional<double> seconds;
  /// The composer's dance version when asked: a result for an older dance is not taken.
  int dance_version = 0;
};

/// What a background composition made.
struct RecomposedDance {
  Composition dance;
  CutTermsList terms;
  /// The dance baked with the request's blend, or why it could not be.
  std::optional<Clip> baked;
  std::string bake_error;
  BlendOptions blend;
  int dance_version = 0;
  bool anew = false;
  /// Wall time of the run (composing and baking), milliseconds.
  double ms = 0.0;
};

/// Runs `request`: composes, then bakes; the error "cancelled" when `cancel` is set between
/// the two. The result depends on the request alone, whatever ran before it.
Result<RecomposedDance> recompose(const RecomposeRequest& request, const CancelFlag& cancel);

}  // namespace ks::desktop
