#pragma once
// Two dancers side by side, without any drawing: each composed on its own graph (the Motion
// Graph or the LMA graph of the composer), seed and plan, both from the same start, baked for
// the viewport, with the figures of what each has played so far (same-style share when the
// clips are labelled, style drift, repeats; core/eval's functions). The side-by-side mode and
// the blind A/B study (app/desktop/ab_study_controller.h) both show one of these.

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "app/desktop/dance_composer.h"
#include "core/base/result.h"
#include "core/graph/motion_graph.h"
#include "core/io/plan_file.h"
#include "core/synthesis/composition.h"
#include "core/synthesis/plan.h"
#include "core/synthesis/policy.h"
#include "core/synthesis/transition_blend.h"

namespace ks::desktop {

/// What one side is asked to dance.
struct CompareSideSpec {
  /// The graph walked: GraphMethod::mg walks the Motion Graph, any other the composer's LMA graph.
  GraphMethod method = GraphMethod::lmamg;
  /// Seed of the policy (and of the common start, from the first side's).
  uint64_t seed = 1;
  /// A plan followed by this side (its policy, seed, start and length replace the request's).
  std::optional<PlanSpec> plan;
};

/// What both sides are composed with.
struct CompareRequest {
  /// The two sides, left first.
  std::array<CompareSideSpec, 2> sides;
  /// The policy options (kind and the project's intervals; seed and start are the sides').
  PolicyOptions policy;
  /// Cuts of each dance, when `seconds` is not set.
  int transitions = 12;
  /// Length of each dance in seconds, when set.
  std::optional<double> seconds;
  /// The blend windows both are baked with.
  BlendOptions blend;
  /// The style weights the drift is measured with.
  StyleWeights weights;
};

/// The figures of the part of a dance played so far.
struct CompareFigures {
  /// Cuts played.
  int cuts = 0;
  /// Cuts played whose both clips have a label (0: no labels, no share).
  int64_t labelled = 0;
  /// Of the labelled cuts, the share between clips of the same label.
  double same_style_share = 0.0;
  /// True when `drift` was measured (the library has a style guide).
  bool has_drift = false;
  /// Mean style drift of the cuts played from the dance's first window (metrics.h).
  double drift = 0.0;
  /// Share of the frames played that replay a clip frame of the previous minute.
  double repeat_share = 0.0;
};

/// One composed side.
struct CompareDancer {
  /// What it was asked.
  CompareSideSpec spec;
  /// "MG", "LMA MG" or the plan's file name, with the seed.
  std::string name;
  /// The dance.
  Composition composition;
  /// Dance frame each segment starts at, plus the total.
  std::vector<int64_t> starts;
  /// The dance baked for the viewport.
  std::optional<Clip> clip;
  /// The rule it was walked with.
  PolicyKind policy = PolicyKind::highest;
  /// The blend window of its cuts, frames.
  int blend = 10;
  /// The figures at the frame last given to update_figures.
  CompareFigures figures;
};

/// The two dancers of a comparison.
class CompareSession {
 public:
  /// Composes both sides on the graphs of `composer` (which must have them; for a side other
  /// than MG also the LMA graph): the same start for both (a seeded frame both graphs keep,
  /// unless a side's plan sets its own), each with its seed and plan, baked with the request's
  /// blend. On error (naming the side) the dancers shown before are kept.
  Status compose(const DanceComposer& composer, const CompareRequest& request);
  /// Forgets the dancers.
  void clear();
  /// True once both sides are composed.
  bool ready() const { return ready_; }
  /// The dancers, left first.
  const std::array<CompareDancer, 2>& dancers() const { return dancers_; }
  /// The composer's graph version the dancers were composed on.
  int graph_version() const { return graph_version_; }
  /// Frames of the shorter dance (both play in sync, looping together).
  int64_t frame_count() const;
  /// Recounts each side's figures over its dance frames 0 … `frame` (each side's own when
  /// shorter). `labels` holds the label of every analysed clip ("" for none), or is empty.
  void update_figures(int64_t frame, const DanceComposer& composer,
                      std::span<const std::string> labels, const StyleWeights& weights);

 private:
  std::array<CompareDancer, 2> dancers_;
  bool ready_ = false;
  int graph_version_ = -1;
};

/// MG on the left and LMA MG on the right, both with seed 1: what side by side starts with.
std::array<CompareSideSpec, 2> mg_and_lma_sides();

/// The two sides of `kinesphere --compare A,B`: each a method name (mg, lmamg, lmamg27) or a
/// plan file (.json, read now; walked on the LMA graph, with its seed when it sets one).
/// Errors name the argument or the plan file.
Result<std::array<CompareSideSpec, 2>> parse_compare_sides(const std::string& text);

/// The figures of `composition` (segment starts `starts`) over its frames 0 … `frame`: labels
/// per analysed clip ("" for none, or empty for no labels); the drift is measured with `guide`
/// when it is not null.
CompareFigures figures_until(const Composition& composition, std::span<const int64_t> starts,
                             int64_t frame, std::span<const std::string> labels,
                             const StyleGuide* guide, const StyleWeights& weights);

}  // namespace ks::desktop
