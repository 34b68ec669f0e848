#pragma once
// The graph panel: the thresholds and style weights the motion graphs are built with, the rule
// that picks transitions when a dance is generated, and live counts comparing the Motion Graph
// with the LMA Motion Graph. The panel only shows and asks; the program rebuilds the graphs (in
// the same frame a slider moves) and generates the dance.

#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "core/graph/motion_graph.h"
#include "core/synthesis/policy.h"
#include "ui/panel_layout.h"
#include "ui/panel_settings.h"
#include "ui/posture_histogram.h"

namespace ks::ui {

/// The method the LMA column compares against the Motion Graph: the walked method when it is an
/// LMA one, else the full LMA Motion Graph.
GraphMethod compared_lma_method(GraphMethod walked);

/// What the panel shows this frame. The pointers are read after `rebuild` ran, so the counts
/// of a slider's move show in the frame it moved.
struct GraphView {
  /// True once the analysis is ready and the graphs exist.
  bool ready = false;
  /// The Motion Graph's counts (nullptr before the first build).
  const GraphStats* mg = nullptr;
  /// The LMA graph's counts (nullptr before the first build).
  const GraphStats* lma = nullptr;
  /// Milliseconds the last rebuild of both graphs took (nullptr before the first build).
  const double* rebuild_ms = nullptr;
  /// Lowest T_MG the analysis kept candidates for (the slider's floor).
  double posture_floor = 0.5;
  /// The candidates' P under the chosen normalisation (nullptr before the first build); its
  /// left edge is the Posture slider's floor.
  const PostureHistogram* posture_histogram = nullptr;
  /// Candidate transitions left out because they join clips of different skeletons.
  int64_t mixed_skeleton_cuts = 0;
  /// Why the graphs could not be built (empty when they could), or nullptr.
  const std::string* message = nullptr;
  /// Why the LMA column is empty although the walked Motion Graph was built (every style
  /// weight at 0), or empty.
  std::string lma_note;
  /// Why Generate cannot make a dance with the settings as they are (e.g. no cut is left), or
  /// empty; Generate is disabled while it is not.
  std::string cannot_generate;
  /// Which settings the dance on the timeline was made with, where they differ from the
  /// panel's, or empty.
  std::string made_with;
  /// Why each rule (indexed by PolicyKind) cannot run now, or empty when it can; a rule with a
  /// reason is offered disabled, the reason as its tooltip.
  std::span<const std::string> policy_problems;
  /// Names of the library's clips (analysis order), for the example the rule follows.
  std::span<const std::string> clip_names;
  /// The "keep dance" toggle (nullptr: not shown): while set, slider moves leave the dance.
  bool* keep_dance = nullptr;
  /// True while a dance is being composed in the background.
  bool composing = false;
  /// Called at once when a threshold, weight or the method moves, before the counts are drawn.
  std::function<void()> rebuild;
};

/// What the user asked for this frame.
struct GraphRequest {
  /// A threshold, weight or the method moved (GraphView::rebuild was called).
  bool rebuild = false;
  /// Generate a new dance with the current settings.
  bool generate = false;
};

/// The tooltips of the thresholds, the weights, the methods and the table's columns (for
/// checking that they speak plain words).
std::vector<const char*> graph_panel_tips();

/// Draws the panel at `rect` (see place_next_panel), editing `settings`.
GraphRequest draw_graph_panel(GraphSettings& settings, const GraphView& view, const Rect& rect,
                              bool relayout);

}  // namespace ks::ui
